#include "reports/suite_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "reports/compare_stats.hpp"
#include "reports/gnuplot.hpp"
#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "support/format.hpp"

namespace auvtune {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string cell(double x) { return std::isfinite(x) ? format_double(x) : (std::isnan(x) ? "" : "inf"); }

// Evaluations 1 … budget, log-spaced (81 points, duplicates dropped).
std::vector<int> eval_grid(int budget) {
  std::vector<int> g;
  for (int i = 0; i <= 80; ++i) {
    const int e = static_cast<int>(std::lround(std::exp(std::log(static_cast<double>(budget)) * i / 80)));
    if (g.empty() || e > g.back()) g.push_back(e);
  }
  return g;
}

struct ProblemRuns {
  const CompareConfig* config;
  double f_ref = kNaN;
  std::string f_ref_status;  // "committed", "provisional", "best found (no f_ref)"
  std::map<std::string, std::vector<RunRecord>> runs;  // tuner → finished or failed runs
  int loaded = 0;
};

// Evaluations to reach `target`, or -1.
int first_hit(const RunRecord& r, double target) {
  if (r.failed) return -1;
  for (size_t i = 0; i < r.eval.size(); ++i)
    if (r.best[i] <= target) return r.eval[i];
  return -1;
}

// Expected running time: evaluations of all runs until they hit (or all they used) / hits.
double ert(const std::vector<RunRecord>& runs, double target, double* success) {
  double evals = 0;
  int hits = 0;
  for (const RunRecord& r : runs) {
    const int h = first_hit(r, target);
    if (h >= 0) {
      ++hits;
      evals += h;
    } else {
      evals += r.failed ? 0 : r.evaluations_used;
    }
  }
  *success = runs.empty() ? kNaN : static_cast<double>(hits) / static_cast<double>(runs.size());
  return hits ? evals / hits : kInf;
}

}  // namespace

std::vector<double> suite_target_epsilons() {
  std::vector<double> eps;
  for (int i = 0; i <= 8; ++i) eps.push_back(std::pow(10.0, 1.0 - 0.5 * i));
  return eps;
}

int build_suite_report(const SuiteTournament& suite, const ReportSetup& setup) {
  std::vector<std::string> tuners;
  std::vector<ProblemRuns> problems;
  int loaded = 0;
  int budget = 1;
  for (const CompareConfig& c : suite.problems) {
    ProblemRuns p;
    p.config = &c;
    budget = std::max(budget, c.budget);
    double best = kInf;
    for (const RunSpec& spec : plan_runs(c)) {
      std::optional<RunRecord> r = load_run(c, spec);
      if (!r) continue;
      ++p.loaded;
      if (!r->failed) best = std::min(best, r->found_cost);
      if (std::find(tuners.begin(), tuners.end(), spec.tuner) == tuners.end()) tuners.push_back(spec.tuner);
      p.runs[spec.tuner].push_back(std::move(*r));
    }
    if (c.f_ref) {
      p.f_ref = *c.f_ref;
      p.f_ref_status = c.f_ref_source.find("provisional") != std::string::npos ? "provisional" : "committed";
    } else {
      p.f_ref = best;
      p.f_ref_status = "best found (no f_ref)";
    }
    loaded += p.loaded;
    problems.push_back(std::move(p));
  }
  // Keep the tuners in the order of the first problem's plan.
  if (!suite.problems.empty()) {
    std::vector<std::string> ordered;
    for (const std::string& t : suite.problems.front().tuners)
      if (std::find(tuners.begin(), tuners.end(), t) != tuners.end()) ordered.push_back(t);
    for (const std::string& t : tuners)
      if (std::find(ordered.begin(), ordered.end(), t) == ordered.end()) ordered.push_back(t);
    tuners = ordered;
  }
  const std::vector<double> eps = suite_target_epsilons();
  const std::filesystem::path tables = suite.out_dir / "tables";
  std::filesystem::create_directories(tables);

  // The aggregated ECDF.
  std::ostringstream ecdf;
  ecdf << "eval";
  for (const std::string& t : tuners) ecdf << ',' << t;
  ecdf << '\n';
  for (int e : eval_grid(budget)) {
    ecdf << e;
    for (const std::string& t : tuners) {
      long hit = 0, pairs = 0;
      for (const ProblemRuns& p : problems) {
        const auto it = p.runs.find(t);
        if (it == p.runs.end() || !std::isfinite(p.f_ref)) continue;
        for (const RunRecord& r : it->second)
          for (double x : eps) {
            ++pairs;
            const int h = first_hit(r, p.f_ref * (1 + x));
            if (h >= 0 && h <= e) ++hit;
          }
      }
      ecdf << ',' << cell(pairs ? static_cast<double>(hit) / static_cast<double>(pairs) : kNaN);
    }
    ecdf << '\n';
  }
  write_file_atomically(tables / "suite_ecdf.csv", ecdf.str());

  // Per problem and tuner.
  std::ostringstream csv, md;
  csv << "problem,instance,dimension,rollouts_per_evaluation,f_ref,f_ref_status,tuner,runs,median_found,best_found,"
         "success_ref_x1.1,ert_ref_x1.1,success_ref_x1.01,ert_ref_x1.01\n";
  md << "# Tournament over " << suite.label << "\n\n"
     << "Every (problem, instance) below is a tournament of its own (`problems/…/compare.md`: its tables, "
        "rankings and IOHprofiler logs); all share the budget of " << budget
     << " evaluations per run (one evaluation = one θ; a problem averaged over K scenarios costs K rollouts per "
        "evaluation). Targets are f_ref · (1 + ε) for the problem's committed reference value f_ref "
        "(suites/<suite>_reference.csv), fixed whatever tuners take part; a problem without one uses the best "
        "cost found here and is flagged *best found (no f_ref)*. ERT = evaluations spent by all runs until they "
        "reached the target (all of their evaluations if they did not) / runs that reached it.\n\n"
     << "## Aggregated runtime ECDF\n\nFraction of (problem, target, run) triples reached within e evaluations, "
        "targets f_ref · (1 + ε), ε = 10 … 0.001 (9 values, log-spaced), over all "
     << problems.size() << " problem(s): `tables/suite_ecdf.csv`"
     << (setup.plots ? ", `plots/suite_ecdf.png`.\n\n![ECDF](plots/suite_ecdf.png)\n\n" : ".\n\n");
  md << "## Per problem\n\n";
  for (const ProblemRuns& p : problems) {
    const CompareConfig& c = *p.config;
    const int dim = parameter_spec(c.controllers.front(), c.scenario).dimension();
    const int k = c.objective.scenario_set.empty() ? 1 : static_cast<int>(c.objective.scenario_set.size());
    md << "### " << c.problem << ", instance " << c.instance << "\n\n"
       << "Dimension " << dim << ", objective `" << c.objective.kind << "`" << (k > 1 ? ", mean over " + std::to_string(k) + " scenarios" : "")
       << "; f_ref = " << cell(p.f_ref) << " (" << p.f_ref_status
       << (c.f_ref ? "; " + c.f_ref_source : std::string()) << "). Details: `"
       << std::filesystem::relative(c.out_dir / "compare.md", suite.out_dir).string() << "`.\n\n"
       << "| tuner | runs | median found | best found | success 1.1 f_ref | ERT 1.1 f_ref | success 1.01 f_ref | ERT 1.01 f_ref |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const std::string& t : tuners) {
      const auto it = p.runs.find(t);
      const std::vector<RunRecord> none;
      const std::vector<RunRecord>& runs = it == p.runs.end() ? none : it->second;
      std::vector<double> found;
      for (const RunRecord& r : runs)
        if (!r.failed) found.push_back(r.found_cost);
      const double med = found.empty() ? kNaN : stats::median(found);
      const double best = found.empty() ? kNaN : *std::min_element(found.begin(), found.end());
      double s11 = kNaN, s101 = kNaN;
      const double e11 = std::isfinite(p.f_ref) ? ert(runs, 1.1 * p.f_ref, &s11) : kNaN;
      const double e101 = std::isfinite(p.f_ref) ? ert(runs, 1.01 * p.f_ref, &s101) : kNaN;
      csv << c.problem << ',' << c.instance << ',' << dim << ',' << k << ',' << cell(p.f_ref) << ',' << p.f_ref_status
          << ',' << t << ',' << runs.size() << ',' << cell(med) << ',' << cell(best) << ',' << cell(s11) << ','
          << cell(e11) << ',' << cell(s101) << ',' << cell(e101) << '\n';
      md << "| " << t << " | " << runs.size() << " | " << cell(med) << " | " << cell(best) << " | " << cell(s11)
         << " | " << cell(e11) << " | " << cell(s101) << " | " << cell(e101) << " |\n";
    }
    md << '\n';
  }
  write_file_atomically(tables / "suite_problems.csv", csv.str());

  // Per problem, its best run (lowest validated cost over every tuner and seed) and that
  // run's peak applied force, from the problem's own tables/peak_force_<family>.csv.
  std::ostringstream peaks;
  peaks << "problem,instance,tuner,seed,validated_mean,peak_surge_N,peak_sway_N,peak_yaw_Nm,limit_surge_N,"
           "limit_sway_N,limit_yaw_Nm,within_limits\n";
  md << "## Best run per problem and its applied force\n\nThe run with the lowest validated cost of each problem "
        "(any tuner, any seed), and the peak |τ| its θ applies, taken at every evaluation point of the law "
        "after saturation (`tables/suite_peak_force.csv`):\n\n"
        "| problem | instance | best tuner (seed) | validated | peak surge N | peak sway N | peak yaw N·m | envelope |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const ProblemRuns& p : problems) {
    const CompareConfig& c = *p.config;
    const std::filesystem::path file = c.out_dir / "tables" / ("peak_force_" + family_name(c.controllers.front()) + ".csv");
    if (!std::filesystem::exists(file)) continue;
    const CsvTable t = CsvTable::read(file);
    std::size_t best = t.size();
    for (std::size_t r = 0; r < t.size(); ++r)
      if (best == t.size() || t.number(r, "validated_mean") < t.number(best, "validated_mean")) best = r;
    if (best == t.size()) continue;
    auto limit = [&](const char* column) { return t.cell(best, column).empty() ? std::string("none") : t.cell(best, column); };
    peaks << c.problem << ',' << c.instance << ',' << t.cell(best, "tuner") << ',' << t.cell(best, "seed") << ','
          << t.cell(best, "validated_mean") << ',' << t.cell(best, "peak_surge_N") << ',' << t.cell(best, "peak_sway_N")
          << ',' << t.cell(best, "peak_yaw_Nm") << ',' << t.cell(best, "limit_surge_N") << ','
          << t.cell(best, "limit_sway_N") << ',' << t.cell(best, "limit_yaw_Nm") << ',' << t.cell(best, "within_limits")
          << '\n';
    md << "| " << c.problem << " | " << c.instance << " | " << t.cell(best, "tuner") << " (" << t.cell(best, "seed")
       << ") | " << format_significant(t.number(best, "validated_mean"), 4) << " | "
       << format_significant(t.number(best, "peak_surge_N"), 4) << " | " << format_significant(t.number(best, "peak_sway_N"), 4)
       << " | " << format_significant(t.number(best, "peak_yaw_Nm"), 4) << " | " << limit("limit_surge_N") << " / "
       << limit("limit_sway_N") << " / " << limit("limit_yaw_Nm") << " |\n";
  }
  md << '\n';
  write_file_atomically(tables / "suite_peak_force.csv", peaks.str());
  if (setup.plots && !tuners.empty()) {
    std::ostringstream gp;
    gp << "set termoption noenhanced\nset logscale x\nset grid\nset key outside right top\nset yrange [0:1]\n"
       << "set title '" << suite.label << ": runtime ECDF over (problem, target f_ref(1+eps), run)'\n"
       << "set xlabel 'objective evaluations'\nset ylabel 'fraction of triples reached'\nplot ";
    for (size_t i = 0; i < tuners.size(); ++i)
      gp << (i ? ", " : "") << "'../tables/suite_ecdf.csv' using 1:" << (i + 2) << " with steps lw 2 title '"
         << tuners[i] << "'";
    gp << '\n';
    render_png(suite.out_dir / "plots" / "suite_ecdf.png", gp.str());
  }
  md << "## Files\n\n- `tables/suite_ecdf.csv`, `tables/suite_problems.csv`, `tables/suite_peak_force.csv`, "
        "`plots/suite_ecdf.png`\n"
        "- `problems/<suite>_<family>/instance-<k>/`: each problem's tournament (runs, tables, `ioh/` with the "
        "problem id as funcName, its instance and dimension, compare.md)\n";
  write_file_atomically(suite.out_dir / "compare.md", md.str());
  return loaded;
}

}  // namespace auvtune
