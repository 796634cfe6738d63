#include "reports/compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "support/atomic_file.hpp"
#include "reports/compare_stats.hpp"
#include "reports/gnuplot.hpp"
#include "tuners/trace.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSignificance = 0.05;
constexpr int kSlicePoints = 41;         // per parameter
constexpr double kSliceHalfWidth = 0.01; // ±1 %

using tuners::format_double;

std::string fmt(double x, int digits = 4) {
  if (!std::isfinite(x)) return std::isnan(x) ? "n/a" : (x > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}
// A CSV cell: shortest round-trip form, empty for NaN ("no value").
std::string cell(double x) { return std::isnan(x) ? "" : format_double(x); }

// Quantile over values that may hold +inf (a run that has no finite value yet).
double quantile_inf(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  if (!std::isfinite(v[hi]) || !std::isfinite(v[lo])) return v[hi];
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Log-spaced integer evaluation counts 1..budget (about 80 points, unique).
std::vector<int> eval_grid(int budget) {
  std::vector<int> g;
  const int n = 80;
  for (int i = 0; i <= n; ++i) {
    const int e = static_cast<int>(std::lround(std::exp(std::log(static_cast<double>(budget)) * i / n)));
    if (g.empty() || e > g.back()) g.push_back(e);
  }
  return g;
}

// Best-so-far of a run after `e` evaluations (+inf if none finite yet; a run that stopped
// early keeps its final best).
double best_at_eval(const RunRecord& r, int e) {
  double b = kInf;
  for (size_t i = 0; i < r.eval.size() && r.eval[i] <= e; ++i) b = r.best[i];
  return b;
}
double best_at_time(const RunRecord& r, double t) {
  double b = kInf;
  for (size_t i = 0; i < r.eval.size() && r.time_s[i] <= t; ++i) b = r.best[i];
  return b;
}

struct Hit {
  bool reached = false;
  int evals = 0;
  double time_s = 0.0;
};
Hit first_hit(const RunRecord& r, double target) {
  for (size_t i = 0; i < r.eval.size(); ++i)
    if (r.best[i] <= target) return {true, r.eval[i], r.time_s[i]};
  return {};
}

struct TunerData {
  std::string name, dir;
  bool deterministic = false;
  std::vector<RunRecord> runs;  // loaded (finished or failed), in seed order
  int planned = 0;
  std::vector<const RunRecord*> ok() const {
    std::vector<const RunRecord*> out;
    for (const RunRecord& r : runs)
      if (!r.failed) out.push_back(&r);
    return out;
  }
  std::vector<double> found() const {
    std::vector<double> v;
    for (const RunRecord* r : ok()) v.push_back(r->found_cost);
    return v;
  }
  std::vector<double> validated() const {
    std::vector<double> v;
    for (const RunRecord* r : ok()) v.push_back(r->validated_mean);
    return v;
  }
  std::vector<double> spreads() const {
    std::vector<double> v;
    for (const RunRecord* r : ok()) v.push_back(r->validated_stddev);
    return v;
  }
  // Validated cost at seed k (1-based): a deterministic tuner's single run stands for every
  // seed; +inf for a failed run; NaN if not on disk.
  double validated_at_seed(int k, bool found_cost = false) const {
    for (const RunRecord& r : runs)
      if (deterministic || r.spec.seed == k)
        return r.failed ? kInf : (found_cost ? r.found_cost : r.validated_mean);
    return std::numeric_limits<double>::quiet_NaN();
  }
};

struct Target {
  std::string name, label;
  double value;
};

struct Pairwise {
  std::string a, b, test, verdict;
  double p = 1.0, median_a = 0, median_b = 0, spread = 0;
  bool exact = false;
};

std::string markdown_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

class ControllerReport {
 public:
  ControllerReport(const CompareConfig& config, const ReportSetup& setup, ControllerFamily family)
      : config_(config), setup_(setup), family_(family), name_(family_name(family)) {}

  int load() {
    int loaded = 0;
    const std::vector<RunSpec> plan = plan_runs(config_);
    for (const std::string& t : config_.tuners) {
      TunerData d;
      d.name = t;
      d.dir = tuner_dir_name(t);
      d.deterministic = !tuners::tuner_info(t).stochastic;
      for (const RunSpec& s : plan) {
        if (s.family != family_ || s.tuner != t) continue;
        ++d.planned;
        if (std::optional<RunRecord> r = load_run(config_, s)) {
          d.runs.push_back(std::move(*r));
          ++loaded;
        }
      }
      tuners_.push_back(std::move(d));
    }
    return loaded;
  }

  void build() {
    std::filesystem::create_directories(config_.out_dir / "tables");
    std::filesystem::create_directories(config_.out_dir / "wall");
    compute_targets();
    write_runs();
    write_summary();
    write_curves();
    write_ecdf();
    write_ranking();
    write_slice();
    write_ioh();
    if (setup_.plots) plot();
  }

  std::string markdown() const { return md_.str(); }

 private:
  double best_found_overall() const {
    double b = kInf;
    for (const TunerData& t : tuners_)
      for (const RunRecord* r : t.ok()) b = std::min(b, r->found_cost);
    return b;
  }

  void compute_targets() {
    targets_.clear();
    for (const TunerData& t : tuners_)
      if (t.name == "pso" && !t.found().empty())
        targets_.push_back({"pso_median", "paper PSO's median final cost", stats::median(t.found())});
    const double best = best_found_overall();
    if (std::isfinite(best)) {
      targets_.push_back({"best_x1.1", "1.1 x best found by any tuner", 1.1 * best});
      targets_.push_back({"best_x1.01", "1.01 x best found by any tuner", 1.01 * best});
    }
    std::ostringstream os;
    os << "target,description,value\n";
    for (const Target& t : targets_) os << t.name << ',' << t.label << ',' << cell(t.value) << '\n';
    write_file_atomically(table("targets"), os.str());
  }

  std::filesystem::path table(const std::string& what, const std::string& suffix = "") const {
    return config_.out_dir / "tables" / (what + "_" + name_ + suffix + ".csv");
  }
  std::filesystem::path wall(const std::string& what, const std::string& suffix = "") const {
    return config_.out_dir / "wall" / (what + "_" + name_ + suffix + ".csv");
  }

  void write_runs() {
    std::ostringstream os, ws;
    os << "tuner,seed,status,found_cost,validated_mean,validated_stddev,evaluations_used,termination_or_message\n";
    ws << "tuner,seed,status,wall_time_s\n";
    for (const TunerData& t : tuners_)
      for (const RunRecord& r : t.runs) {
        std::string msg = r.message;
        for (char& c : msg)
          if (c == ',' || c == '\n' || c == '"') c = ' ';
        const char* status = r.failed ? "failed" : "finished";
        if (r.failed)
          os << t.name << ',' << r.spec.seed << ',' << status << ",,,,," << msg << '\n';
        else
          os << t.name << ',' << r.spec.seed << ',' << status << ',' << cell(r.found_cost) << ','
             << cell(r.validated_mean) << ',' << cell(r.validated_stddev) << ',' << r.evaluations_used << ',' << msg
             << '\n';
        ws << t.name << ',' << r.spec.seed << ',' << status << ',' << (r.failed ? "" : cell(r.wall_time_s)) << '\n';
      }
    write_file_atomically(table("runs"), os.str());
    write_file_atomically(wall("runs"), ws.str());
  }

  void write_summary() {
    std::ostringstream os, ws;
    os << "tuner,kind,runs,failed,pending,found_median,found_q25,found_q75,found_iqr,found_best,found_worst,"
          "validated_median,validated_q25,validated_q75,validated_spread_median,validated_best,validated_worst,"
          "evaluations_median";
    ws << "tuner,kind,runs,run_wall_s_median,run_wall_s_total";
    for (const Target& g : targets_) {
      os << ",success_" << g.name << ",evals_median_" << g.name << ",ert_" << g.name;
      ws << ",wall_s_median_" << g.name;
    }
    os << '\n';
    ws << '\n';
    md_ << "| tuner | runs | found median [IQR] | best / worst | validated median ± spread | evals | wall s |";
    for (const Target& g : targets_) md_ << " " << g.name << ": success, evals |";
    md_ << "\n|---|---|---|---|---|---|---|";
    for (size_t i = 0; i < targets_.size(); ++i) md_ << "---|";
    md_ << '\n';
    for (const TunerData& t : tuners_) {
      const std::vector<const RunRecord*> ok = t.ok();
      const int failed = static_cast<int>(t.runs.size() - ok.size());
      const int pending = t.planned - static_cast<int>(t.runs.size());
      const std::vector<double> f = t.found(), v = t.validated(), sp = t.spreads();
      std::vector<double> evals, walls;
      for (const RunRecord* r : ok) {
        evals.push_back(r->evaluations_used);
        walls.push_back(r->wall_time_s);
      }
      const char* kind = t.deterministic ? "deterministic" : "stochastic";
      const double q25 = stats::quantile(f, 0.25), q75 = stats::quantile(f, 0.75);
      double wall_total = 0;
      for (double w : walls) wall_total += w;
      os << t.name << ',' << kind << ',' << t.runs.size() << ',' << failed << ',' << pending << ','
         << cell(stats::median(f)) << ',' << cell(q25) << ',' << cell(q75) << ',' << cell(q75 - q25) << ','
         << cell(stats::quantile(f, 0)) << ',' << cell(stats::quantile(f, 1)) << ',' << cell(stats::median(v)) << ','
         << cell(stats::quantile(v, 0.25)) << ',' << cell(stats::quantile(v, 0.75)) << ',' << cell(stats::median(sp))
         << ',' << cell(stats::quantile(v, 0)) << ',' << cell(stats::quantile(v, 1)) << ','
         << cell(stats::median(evals));
      ws << t.name << ',' << kind << ',' << t.runs.size() << ',' << cell(stats::median(walls)) << ','
         << cell(wall_total);
      std::ostringstream md_targets;
      for (const Target& g : targets_) {
        std::vector<double> hit_evals, hit_walls;
        double spent = 0;
        for (const RunRecord* r : ok) {
          const Hit h = first_hit(*r, g.value);
          if (h.reached) {
            hit_evals.push_back(h.evals);
            hit_walls.push_back(h.time_s);
            spent += h.evals;
          } else {
            spent += r->evaluations_used;
          }
        }
        const double n_runs = static_cast<double>(t.runs.size());
        const double success = n_runs > 0 ? hit_evals.size() / n_runs : std::numeric_limits<double>::quiet_NaN();
        const double ert = hit_evals.empty() ? std::numeric_limits<double>::quiet_NaN() : spent / hit_evals.size();
        os << ',' << cell(success) << ',' << cell(stats::median(hit_evals)) << ',' << cell(ert);
        ws << ',' << cell(stats::median(hit_walls));
        md_targets << " " << hit_evals.size() << "/" << t.runs.size() << ", "
                   << (hit_evals.empty() ? std::string("-") : fmt(stats::median(hit_evals), 4)) << " |";
      }
      os << '\n';
      ws << '\n';
      std::string runs_md = std::to_string(t.runs.size());
      if (t.deterministic) runs_md += " (deterministic: 1 run stands for every seed)";
      if (failed) runs_md += ", " + std::to_string(failed) + " failed";
      if (pending) runs_md += ", " + std::to_string(pending) + " pending";
      md_ << "| " << markdown_escape(t.name) << " | " << runs_md << " | " << fmt(stats::median(f)) << " ["
          << fmt(q25) << ", " << fmt(q75) << "] | " << fmt(stats::quantile(f, 0)) << " / "
          << fmt(stats::quantile(f, 1)) << " | " << fmt(stats::median(v)) << " ± " << fmt(stats::median(sp), 2)
          << " | " << fmt(stats::median(evals), 4) << " | " << fmt(stats::median(walls), 3) << " |"
          << md_targets.str() << '\n';
    }
    write_file_atomically(table("summary"), os.str());
    write_file_atomically(wall("summary"), ws.str());
    md_ << "\nFound = best O(θ) the tuner saw; validated = mean of O over the 13 perturbed initial "
           "states of SPEC §3 at that θ, ± its standard deviation (the spread; median over runs). "
           "Targets (success = runs reaching it / runs; evals = median evaluations to reach it over the "
           "successful runs; ERT and wall seconds to each target are in the CSVs; wall s = median wall seconds of "
           "a run, single-threaded, on a shared machine):";
    for (const Target& g : targets_) md_ << " `" << g.name << "` = " << g.label << " = " << fmt(g.value, 6) << ";";
    md_ << "\n\n";
  }

  void write_curves() {
    const std::vector<int> grid = eval_grid(config_.budget);
    for (const TunerData& t : tuners_) {
      const std::vector<const RunRecord*> ok = t.ok();
      std::ostringstream os;
      os << "eval,median,q25,q75\n";
      for (int e : grid) {
        std::vector<double> v;
        for (const RunRecord* r : ok) v.push_back(best_at_eval(*r, e));
        const double m = quantile_inf(v, 0.5), lo = quantile_inf(v, 0.25), hi = quantile_inf(v, 0.75);
        if (std::isfinite(m) && std::isfinite(lo) && std::isfinite(hi))
          os << e << ',' << cell(m) << ',' << cell(lo) << ',' << cell(hi) << '\n';
      }
      write_file_atomically(table("curve", "_" + t.dir), os.str());
      // vs wall seconds: a log grid from the earliest first evaluation to the latest end.
      double t0 = kInf, t1 = 0;
      for (const RunRecord* r : ok)
        if (!r->time_s.empty()) {
          t0 = std::min(t0, std::max(r->time_s.front(), 1e-4));
          t1 = std::max(t1, r->time_s.back());
        }
      std::ostringstream ws;
      ws << "wall_s,median,q25,q75\n";
      if (std::isfinite(t0) && t1 > t0)
        for (int i = 0; i <= 80; ++i) {
          const double s = t0 * std::pow(t1 / t0, i / 80.0);
          std::vector<double> v;
          for (const RunRecord* r : ok) v.push_back(best_at_time(*r, s));
          const double m = quantile_inf(v, 0.5), lo = quantile_inf(v, 0.25), hi = quantile_inf(v, 0.75);
          if (std::isfinite(m) && std::isfinite(lo) && std::isfinite(hi))
            ws << cell(s) << ',' << cell(m) << ',' << cell(lo) << ',' << cell(hi) << '\n';
        }
      write_file_atomically(wall("curve", "_" + t.dir), ws.str());
    }
  }

  // Fixed-target runtime ECDF (COCO / IOHprofiler): for targets f* (1 + ε), ε = 10 ... 1e-3
  // (log-spaced, f* = best found by any tuner), the fraction of (run, target) pairs reached
  // within e evaluations. Failed runs count as never reaching.
  void write_ecdf() {
    const double best = best_found_overall();
    std::ostringstream os;
    os << "eval";
    for (const TunerData& t : tuners_) os << ',' << t.name;
    os << '\n';
    ecdf_eps_.clear();
    for (int i = 0; i <= 8; ++i) ecdf_eps_.push_back(std::pow(10.0, 1.0 - 0.5 * i));
    if (std::isfinite(best)) {
      for (int e : eval_grid(config_.budget)) {
        os << e;
        for (const TunerData& t : tuners_) {
          int hit = 0, pairs = 0;
          for (const RunRecord& r : t.runs)
            for (double eps : ecdf_eps_) {
              ++pairs;
              if (!r.failed) {
                const Hit h = first_hit(r, best * (1 + eps));
                if (h.reached && h.evals <= e) ++hit;
              }
            }
          os << ',' << cell(pairs ? static_cast<double>(hit) / pairs : std::numeric_limits<double>::quiet_NaN());
        }
        os << '\n';
      }
    }
    write_file_atomically(table("ecdf"), os.str());
  }

  // The seeds every tuner has on disk (so that ranks compare like with like).
  std::vector<int> common_seeds() const {
    std::vector<int> out;
    for (int k = 1; k <= config_.seeds; ++k) {
      bool all = true;
      for (const TunerData& t : tuners_) all = all && !std::isnan(t.validated_at_seed(k));
      if (all) out.push_back(k);
    }
    return out;
  }

  Pairwise compare_pair(const TunerData& a, const TunerData& b) const {
    Pairwise p;
    p.a = a.name;
    p.b = b.name;
    const std::vector<double> va = a.validated(), vb = b.validated();
    p.median_a = stats::median(va);
    p.median_b = stats::median(vb);
    p.spread = std::max(stats::median(a.spreads()), stats::median(b.spreads()));
    if (va.empty() || vb.empty()) {
      p.test = "none";
      p.verdict = "no data";
      return p;
    }
    bool tested = true;
    if (!a.deterministic && !b.deterministic) {
      const stats::TestResult r = stats::mann_whitney_u(va, vb);
      p.p = r.p_value;
      p.exact = r.exact;
      p.test = "mann_whitney_u";
    } else if (a.deterministic != b.deterministic) {
      const TunerData& s = a.deterministic ? b : a;
      const double c = (a.deterministic ? a : b).validated().front();
      const stats::TestResult r = stats::wilcoxon_signed_rank(s.validated(), c);
      p.p = r.p_value;
      p.exact = r.exact;
      p.test = "wilcoxon_signed_rank_vs_constant";
    } else {
      tested = false;  // two exact numbers: only the spread rule applies
      p.test = "none (both deterministic)";
      p.p = std::numeric_limits<double>::quiet_NaN();
    }
    const double d = p.median_a - p.median_b;
    if (tested && !(p.p < kSignificance)) p.verdict = "no significant difference";
    else if (std::fabs(d) <= p.spread) p.verdict = "difference within validated spread";
    else p.verdict = d < 0 ? a.name + " better" : b.name + " better";
    return p;
  }

  void write_ranking() {
    const std::vector<int> seeds = common_seeds();
    const size_t n = tuners_.size();
    std::vector<double> rank_v(n, 0.0), rank_f(n, 0.0);
    std::vector<std::vector<double>> wins(n, std::vector<double>(n, 0.0));
    for (int k : seeds) {
      std::vector<double> v(n), f(n);
      for (size_t i = 0; i < n; ++i) {
        v[i] = tuners_[i].validated_at_seed(k);
        f[i] = tuners_[i].validated_at_seed(k, true);
      }
      const std::vector<double> rv = stats::average_ranks(v), rf = stats::average_ranks(f);
      for (size_t i = 0; i < n; ++i) {
        rank_v[i] += rv[i] / seeds.size();
        rank_f[i] += rf[i] / seeds.size();
        for (size_t j = 0; j < n; ++j) {
          if (i == j) continue;
          if (v[i] < v[j]) wins[i][j] += 1.0 / seeds.size();
          else if (v[i] == v[j]) wins[i][j] += 0.5 / seeds.size();
        }
      }
    }
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank_v[a] < rank_v[b]; });

    std::ostringstream os;
    os << "tuner,kind,mean_rank_validated,mean_rank_found,seeds_ranked\n";
    for (size_t i : order)
      os << tuners_[i].name << ',' << (tuners_[i].deterministic ? "deterministic" : "stochastic") << ','
         << cell(seeds.empty() ? std::numeric_limits<double>::quiet_NaN() : rank_v[i]) << ','
         << cell(seeds.empty() ? std::numeric_limits<double>::quiet_NaN() : rank_f[i]) << ',' << seeds.size() << '\n';
    write_file_atomically(table("ranking"), os.str());

    std::ostringstream ws;
    ws << "tuner";
    for (size_t j = 0; j < n; ++j) ws << ',' << tuners_[j].name;
    ws << '\n';
    for (size_t i = 0; i < n; ++i) {
      ws << tuners_[i].name;
      for (size_t j = 0; j < n; ++j) ws << ',' << (i == j ? std::string() : cell(wins[i][j]));
      ws << '\n';
    }
    write_file_atomically(table("wins"), ws.str());

    std::ostringstream ps;
    ps << "tuner_a,tuner_b,test,exact,p_value,validated_median_a,validated_median_b,spread,verdict\n";
    pairs_.clear();
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        const Pairwise p = compare_pair(tuners_[i], tuners_[j]);
        pairs_.push_back(p);
        ps << p.a << ',' << p.b << ',' << p.test << ',' << (p.exact ? "exact" : "normal") << ',' << cell(p.p) << ','
           << cell(p.median_a) << ',' << cell(p.median_b) << ',' << cell(p.spread) << ',' << p.verdict << '\n';
      }
    write_file_atomically(table("pairwise"), ps.str());

    // Winner: lowest median validated cost.
    winner_ = -1;
    for (size_t i = 0; i < n; ++i) {
      const std::vector<double> v = tuners_[i].validated();
      if (v.empty()) continue;
      if (winner_ < 0 || stats::median(v) < stats::median(tuners_[winner_].validated())) winner_ = static_cast<int>(i);
    }

    md_ << "**Ranking** over " << seeds.size() << " seeds (every tuner's validated cost at seed k, ranks "
        << "1 = best, ties averaged; a deterministic tuner's single run at every seed; failed = last):\n\n"
        << "| tuner | mean rank (validated) | mean rank (found) |\n|---|---|---|\n";
    const double no_rank = std::numeric_limits<double>::quiet_NaN();
    for (size_t i : order)
      md_ << "| " << markdown_escape(tuners_[i].name) << " | " << fmt(seeds.empty() ? no_rank : rank_v[i], 3) << " | "
          << fmt(seeds.empty() ? no_rank : rank_f[i], 3) << " |\n";
    md_ << "\nWin matrix (fraction of seeds where the row's validated cost is lower than the column's; "
        << "`tables/wins_" << name_ << ".csv`) and every pairwise rank test: `tables/pairwise_" << name_ << ".csv`.\n\n";
    if (winner_ >= 0) {
      const TunerData& w = tuners_[winner_];
      md_ << "**Verdict.** Lowest median validated cost: **" << markdown_escape(w.name) << "** ("
          << fmt(stats::median(w.validated()), 6) << ", found " << fmt(stats::median(w.found()), 6) << "). "
          << "Against it (rank test at p < 0.05 — Mann–Whitney U between two stochastic tuners, Wilcoxon "
             "signed-rank of the seeds against a deterministic tuner's single value — and a difference "
             "larger than the validated spread):\n\n";
      for (const Pairwise& p : pairs_) {
        if (p.a != w.name && p.b != w.name) continue;
        const std::string other = p.a == w.name ? p.b : p.a;
        if (p.verdict == "no data") {
          md_ << "- vs " << markdown_escape(other) << ": no finished runs on disk\n";
          continue;
        }
        md_ << "- vs " << markdown_escape(other) << ": " << p.verdict;
        if (!std::isnan(p.p)) md_ << " (p = " << fmt(p.p, 3) << (p.exact ? ", exact" : ", normal approx.") << ")";
        md_ << "; medians " << fmt(p.a == w.name ? p.median_a : p.median_b, 5) << " vs "
            << fmt(p.a == w.name ? p.median_b : p.median_a, 5) << ", spread " << fmt(p.spread, 2) << "\n";
      }
      // The paper's PSO.
      for (size_t i = 0; i < n; ++i)
        if (tuners_[i].name == "pso" && tuners_[i].validated().empty()) {
          md_ << "\n**Paper's PSO:** no finished runs on disk yet.\n";
        } else if (tuners_[i].name == "pso" && static_cast<int>(i) != winner_) {
          for (const Pairwise& p : pairs_)
            if ((p.a == "pso" && p.b == w.name) || (p.b == "pso" && p.a == w.name)) {
              const bool competitive = p.verdict.find("better") == std::string::npos;
              md_ << "\n**Paper's PSO:** " << (competitive ? "competitive" : "not competitive") << " — "
                  << "median validated " << fmt(stats::median(tuners_[i].validated()), 5) << " vs the winner's "
                  << fmt(stats::median(w.validated()), 5) << " (" << p.verdict << "), mean rank "
                  << fmt(rank_v[i], 3) << ".\n";
            }
        } else if (tuners_[i].name == "pso") {
          md_ << "\n**Paper's PSO** is the winner here.\n";
        }
    }
    md_ << '\n';
  }

  // The objective along each parameter around the winner's best θ (its run with the lowest
  // validated cost): θ_i (1 + δ), δ ∈ [−1 %, +1 %] in 41 steps (θ_i = 0: θ_i + δ (ub − lb)).
  // Not clamped to the bounds: this shows the landscape, not a tuner's search space.
  void write_slice() {
    slice_ok_ = false;
    std::ostringstream os;
    os << "parameter,index,rel_offset,theta,cost,cost_rel_change\n";
    if (winner_ < 0) {
      write_file_atomically(table("slice"), os.str());
      return;
    }
    const RunRecord* best = nullptr;
    for (const RunRecord* r : tuners_[winner_].ok())
      if (!best || r->validated_mean < best->validated_mean) best = r;
    const std::vector<std::string> names = objective_names(family_, config_.scenario);
    const tuners::Bounds b = objective_bounds(family_, config_.scenario);
    Eigen::VectorXd theta(static_cast<Eigen::Index>(best->best_theta.size()));
    for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] = best->best_theta[static_cast<size_t>(i)];
    std::vector<Eigen::VectorXd> population{theta};
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      for (int j = 0; j < kSlicePoints; ++j) {
        const double delta = -kSliceHalfWidth + 2 * kSliceHalfWidth * j / (kSlicePoints - 1);
        Eigen::VectorXd p = theta;
        p[i] = theta[i] != 0 ? theta[i] * (1 + delta) : theta[i] + delta * (b.upper[i] - b.lower[i]);
        population.push_back(p);
      }
    const std::vector<double> values = evaluate_objective(family_, config_.scenario, population, setup_.threads);
    const double c0 = values[0];
    slice_centre_ = c0;
    slice_theta_from_ = tuners_[winner_].name + " seed " + std::to_string(best->spec.seed);
    slice_range_.clear();
    size_t k = 1;
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
      double lo = kInf, hi = -kInf;
      for (int j = 0; j < kSlicePoints; ++j, ++k) {
        const double delta = -kSliceHalfWidth + 2 * kSliceHalfWidth * j / (kSlicePoints - 1);
        os << names[static_cast<size_t>(i)] << ',' << i << ',' << cell(delta) << ',' << cell(population[k][i]) << ','
           << cell(values[k]) << ',' << cell(values[k] / c0 - 1) << '\n';
        lo = std::min(lo, values[k]);
        hi = std::max(hi, values[k]);
      }
      slice_range_.push_back({names[static_cast<size_t>(i)], lo, hi});
    }
    write_file_atomically(table("slice"), os.str());
    slice_ok_ = true;
  }

  // IOHprofiler format (IOHanalyzer's "Supported Data Format"): per tuner a folder with
  // IOHprofiler_f<id>_<C>.info and data_f<id>_<C>/IOHprofiler_f<id>_DIM<d>.dat; each run is
  // one block (header line, then a line per improvement of best-so-far and the last
  // evaluation). funcId 1/2/3 = SMC/STA/FSMC; instance 1 (the nominal scenario).
  void write_ioh() {
    const int fid = family_->ioh_id;
    const int dim = parameter_spec(family_, config_.scenario).dimension();
    std::string upper = name_;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const TunerData& t : tuners_) {
      const std::vector<const RunRecord*> ok = t.ok();
      if (ok.empty()) continue;
      const std::filesystem::path dir = config_.out_dir / "ioh" / t.dir;
      const std::string data_rel = "data_f" + std::to_string(fid) + "_" + upper + "/IOHprofiler_f" +
                                   std::to_string(fid) + "_DIM" + std::to_string(dim) + ".dat";
      std::ostringstream dat, info;
      info << "suite = 'auvtune', funcId = " << fid << ", funcName = '" << upper << "-ITAE', DIM = " << dim
           << ", maximization = 'F', algId = '" << t.name << "', algInfo = 'budget " << config_.budget << ", "
           << (t.deterministic ? "deterministic: 1 run" : std::to_string(ok.size()) + " seeds") << "'\n%\n"
           << data_rel;
      for (const RunRecord* r : ok) {
        dat << "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\"\n";
        for (size_t i = 0; i < r->eval.size(); ++i)
          dat << r->eval[i] << ' ' << format_double(r->value[i]) << ' ' << format_double(r->best[i]) << '\n';
        info << ", 1:" << (r->eval.empty() ? 0 : r->eval.back()) << '|' << format_double(r->found_cost);
      }
      info << '\n';
      write_file_atomically(dir / data_rel, dat.str());
      write_file_atomically(dir / ("IOHprofiler_f" + std::to_string(fid) + "_" + upper + ".info"), info.str());
    }
  }

  void plot() {
    const std::filesystem::path plots = config_.out_dir / "plots";
    const std::string title = family_label(family_).substr(0, family_label(family_).find('-'));
    auto series = [&](const std::string& folder, const std::string& what, const std::string& xcol) {
      std::ostringstream s;
      s << "set termoption noenhanced\nset logscale xy\nset grid\nset key outside right top\n";
      std::ostringstream p;
      int colour = 1;
      for (const TunerData& t : tuners_) {
        if (t.ok().empty()) continue;
        const std::string f = "../" + folder + "/" + what + "_" + name_ + "_" + t.dir + ".csv";
        p << (p.tellp() > 0 ? ", " : "plot ") << "'" << f << "' skip 1 using 1:3:4 with filledcurves fs transparent "
          << "solid 0.12 noborder lc " << colour << " notitle, '" << f << "' skip 1 using 1:2 with lines lw 2 lc "
          << colour << " title '" << t.name << (t.deterministic ? " (det.)" : "") << "'";
        ++colour;
      }
      (void)xcol;
      return std::make_pair(s.str(), p.str());
    };
    {
      auto [s, p] = series("tables", "curve", "eval");
      if (!p.empty())
        render_png(plots / ("convergence_" + name_ + ".png"),
                   s + "set title '" + title + ": best-so-far O vs evaluations (median, IQR band over seeds)'\n" +
                       "set xlabel 'objective evaluations'\nset ylabel 'best-so-far ITAE sum'\n" + p,
                   1000, 600);
    }
    {
      auto [s, p] = series("wall", "curve", "wall_s");
      if (!p.empty())
        render_png(plots / ("convergence_wall_" + name_ + ".png"),
                   s + "set title '" + title + ": best-so-far O vs wall seconds of the run (median, IQR)'\n" +
                       "set xlabel 'wall seconds (1 thread per run; machine shared)'\nset ylabel 'best-so-far ITAE sum'\n" + p,
                   1000, 600);
    }
    {
      std::ostringstream p;
      int col = 2;
      for (const TunerData& t : tuners_) {
        p << (p.tellp() > 0 ? ", " : "plot ") << "'../tables/ecdf_" << name_ << ".csv' skip 1 using 1:" << col
          << " with steps lw 2 lc " << (col - 1) << " title '" << t.name << "'";
        ++col;
      }
      render_png(plots / ("ecdf_" + name_ + ".png"),
                 "set termoption noenhanced\nset logscale x\nset grid\nset key outside right top\nset yrange [0:1.02]\n"
                 "set title '" + title + ": fixed-target runtime ECDF, targets f*(1+eps), eps = 10 ... 0.001'\n"
                 "set xlabel 'objective evaluations'\nset ylabel 'fraction of (run, target) pairs reached'\n" + p.str(),
                 1000, 600);
    }
    if (slice_ok_) {
      std::ostringstream p;
      for (size_t i = 0; i < slice_range_.size(); ++i)
        p << (i ? ", " : "plot ") << "'../tables/slice_" << name_ << ".csv' skip 1 using ($2==" << i
          << " ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc " << (i + 1) << " title '"
          << slice_range_[i].name << "'";
      render_png(plots / ("slice_" + name_ + ".png"),
                 "set termoption noenhanced\nset grid\nset key outside right top\nset datafile missing ''\n"
                 "set title '" + title + ": O along each parameter around the winning theta (" + slice_theta_from_ +
                     ")'\nset xlabel 'parameter change (%)'\nset ylabel 'change of O (%)'\n" + p.str(),
                 1000, 600);
    }
  }

 public:
  void write_markdown_plots(std::ostringstream& md) const {
    md << "![convergence](plots/convergence_" << name_ << ".png)\n\n"
       << "![convergence vs wall time](plots/convergence_wall_" << name_ << ".png)\n\n"
       << "![ECDF](plots/ecdf_" << name_ << ".png)\n\n";
    if (slice_ok_) {
      md << "![slice](plots/slice_" << name_ << ".png)\n\n"
         << "**Ruggedness.** O at the winner's θ (" << slice_theta_from_ << ") = " << fmt(slice_centre_, 6)
         << ". Range of O over ±1 % of each parameter (" << kSlicePoints << " points each, `tables/slice_" << name_
         << ".csv`):";
      for (const auto& r : slice_range_)
        md << " " << r.name << " [" << fmt(r.lo, 5) << ", " << fmt(r.hi, 5) << "]"
           << (r.lo < slice_centre_ * (1 - 1e-12) ? "*" : "") << ";";
      md << " (* = a point within ±1 % is lower than the centre: the tuner's θ is not a local minimum of "
            "this rugged function along that axis.)\n\n";
    }
  }

 private:
  struct SliceRange {
    std::string name;
    double lo, hi;
  };
  const CompareConfig& config_;
  const ReportSetup& setup_;
  ControllerFamily family_;
  std::string name_;
  std::vector<TunerData> tuners_;
  std::vector<Target> targets_;
  std::vector<double> ecdf_eps_;
  std::vector<Pairwise> pairs_;
  int winner_ = -1;
  bool slice_ok_ = false;
  double slice_centre_ = 0;
  std::string slice_theta_from_;
  std::vector<SliceRange> slice_range_;
  std::ostringstream md_;
};

struct SessionTotals {
  double elapsed_s = 0;
  int sessions = 0;
  std::string lines;
};

SessionTotals read_sessions(const CompareConfig& config) {
  SessionTotals t;
  std::ifstream in(config.out_dir / "wall" / "sessions.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream is(line);
    std::string started, elapsed, runs, execution;
    std::getline(is, started, ',');
    std::getline(is, elapsed, ',');
    std::getline(is, runs, ',');
    std::getline(is, execution);
    try {
      t.elapsed_s += std::stod(elapsed);
    } catch (const std::exception&) {
      continue;
    }
    ++t.sessions;
    t.lines += "| " + started + " | " + fmt(std::stod(elapsed), 5) + " | " + runs + " | " + execution + " |\n";
  }
  return t;
}

}  // namespace

void append_session(const CompareConfig& config, const std::string& started_utc, double elapsed_s, int runs_executed,
                    const std::string& execution) {
  const std::filesystem::path path = config.out_dir / "wall" / "sessions.csv";
  std::string contents = std::filesystem::exists(path) ? read_file(path) : "started_utc,elapsed_s,runs_executed,execution\n";
  std::string exec = execution;
  for (char& c : exec)
    if (c == ',' || c == '\n') c = ';';
  contents += started_utc + "," + format_double(elapsed_s) + "," + std::to_string(runs_executed) + "," + exec + "\n";
  write_file_atomically(path, contents);
}

int build_report(const CompareConfig& config, const ReportSetup& setup) {
  std::vector<std::unique_ptr<ControllerReport>> reports;
  int loaded = 0;
  for (ControllerFamily f : config.controllers) {
    reports.push_back(std::make_unique<ControllerReport>(config, setup, f));
    loaded += reports.back()->load();
    reports.back()->build();
  }
  const int planned = static_cast<int>(plan_runs(config).size());
  const SessionTotals sessions = read_sessions(config);

  std::ostringstream md;
  md << "# Tuner tournament (`auvtune compare`)\n\n## Setup\n\n";
  md << "- Controllers: ";
  for (size_t i = 0; i < config.controllers.size(); ++i)
    md << (i ? ", " : "") << family_name(config.controllers[i]);
  md << "; objective O(θ) = ITAE_x + ITAE_y + ITAE_ψ of one rollout (SPEC §3), the paper's bounds (SPEC §6).\n";
  md << "- Scenario: `" << config.scenario.name << "`" << (config.scenario_file.empty() ? " (built-in)" : " from " + config.scenario_file)
     << ", step " << format_double(config.scenario.step_s) << " s, horizon " << format_double(config.scenario.horizon_s)
     << " s, mode " << (config.scenario.mode == ControllerMode::kContinuous ? "continuous" : "sampled");
  if (!config.overrides.empty()) {
    md << ", overrides:";
    for (const std::string& o : config.overrides) md << " `" << o << "`";
  }
  md << ".\n- Budget: " << config.budget << " objective evaluations per run; seeds 1.." << config.seeds
     << " for stochastic tuners.\n- Tuners:";
  for (const std::string& t : config.tuners) {
    const tuners::TunerInfo& info = tuners::tuner_info(t);
    md << " `" << t << "`" << (info.stochastic ? "" : " (deterministic: run once, seed 1, the result stands for every seed)")
       << ";";
  }
  std::string left_out;
  for (const tuners::TunerInfo& info : tuners::tuner_catalog())
    if (std::find(config.tuners.begin(), config.tuners.end(), info.name) == config.tuners.end())
      left_out += (left_out.empty() ? "" : ", ") + ("`" + info.name + "`") + (info.uses_gradient ? " (gradient)" : "");
  if (!left_out.empty())
    md << "\n- Not in this tournament: " << left_out
       << ". A gradient evaluation (ceres::Jet forward-mode autodiff through the whole rollout) costs about "
          "20 rollouts, counts as one evaluation of the budget, and differentiates sign(), whose derivative is "
          "zero almost everywhere (SPEC §4): `--tuners all` runs them.";
  md << "\n- Every run: one thread, its own directory `runs/<controller>/<tuner>/seed-<k>/`; runs on disk: " << loaded
     << " of " << planned << ".\n- Execution: " << setup.execution << ".\n";
  double run_wall = 0;
  for (ControllerFamily f : config.controllers)
    for (const RunSpec& s : plan_runs(config))
      if (s.family == f)
        if (std::optional<RunRecord> r = load_run(config, s); r && !r->failed) run_wall += r->wall_time_s;
  md << "- Wall time: " << fmt(sessions.elapsed_s, 5) << " s over " << sessions.sessions
     << " session(s) (`wall/sessions.csv`); the runs themselves took " << fmt(run_wall, 5)
     << " s summed over runs (single-threaded each).\n";
  if (!sessions.lines.empty())
    md << "\n| session started (UTC) | elapsed s | runs executed | execution |\n|---|---|---|---|\n" << sessions.lines;
  md << "\nTimings were measured on a machine shared with other jobs: wall seconds (`wall/`) are indicative "
        "only. Everything in `tables/` and `ioh/` depends only on the runs' results and is byte-identical "
        "however the runs were scheduled or resumed.\n\n";
  md << "Honest verdicts: each run's best θ is re-evaluated under 12 tiny initial-state perturbations "
        "(x(0), y(0), ψ(0) ± 1e-9, ± 1e-6) plus the unperturbed rollout (SPEC §3); the verdicts use "
        "this validated cost, a two-sided rank test over seeds (p < 0.05), and never call a difference "
        "smaller than the validated spread (standard deviation over the 13 values) a win.\n\n";
  for (size_t i = 0; i < reports.size(); ++i) {
    md << "## " << family_name(config.controllers[i]) << "\n\n" << reports[i]->markdown();
    reports[i]->write_markdown_plots(md);
  }
  bool any_failed = false;
  std::ostringstream failed;
  for (const RunSpec& s : plan_runs(config))
    if (std::optional<RunRecord> r = load_run(config, s); r && r->failed) {
      any_failed = true;
      failed << "- `" << s.id() << "`: " << r->message << "\n";
    }
  if (any_failed) md << "## Failed runs\n\n" << failed.str() << "\n";
  md << "## Files\n\n- `tables/`: summary, runs, targets, ranking, wins, pairwise, curve_<c>_<tuner> "
        "(best-so-far vs evaluations), ecdf, slice — per controller (CSV).\n- `wall/`: the same with wall "
        "seconds, and sessions.csv.\n- `ioh/<tuner>/`: IOHprofiler .info + .dat (load the folder in "
        "IOHanalyzer; funcId 1/2/3 = SMC/STA/FSMC).\n- `plots/`: the PNGs and their gnuplot scripts.\n- "
        "Rebuild everything from the run directories: rerun the same `auvtune compare ... --resume` "
        "(nothing is rerun) or add `--report-only`.\n";
  write_file_atomically(config.out_dir / "compare.md", md.str());
  return loaded;
}

}  // namespace auvtune
