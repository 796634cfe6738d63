#include "reports/compare_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/atomic_file.hpp"
#include "reports/compare_stats.hpp"
#include "reports/gnuplot.hpp"
#include "experiments/landscape_slice.hpp"
#include "support/csv.hpp"
#include "tuners/trace.hpp"
#include "tuners/tuner_registry.hpp"

// The report in three layers: (a) loading the run directories into data structs, (b)
// statistics over them (targets, curves, ECDF, ranks, verdicts) that format nothing, and
// (c) writers of the tables, IOHprofiler logs, plots and markdown that compute nothing.
// build_report() runs them controller by controller, then writes compare.md.

namespace auvtune {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSignificance = 0.05;

using tuners::format_double;

std::string fmt(double x, int digits = 4) { return format_significant(x, digits); }
std::string cell(double x) { return format_cell(x); }

// One controller's files: DIR/tables/WHAT_<controller>SUFFIX.csv and the same under DIR/wall.
struct ControllerFiles {
  std::filesystem::path out_dir;
  std::string name;  // the controller (family_name)

  std::filesystem::path table(const std::string& what, const std::string& suffix = "") const {
    return out_dir / "tables" / (what + "_" + name + suffix + ".csv");
  }
  std::filesystem::path wall(const std::string& what, const std::string& suffix = "") const {
    return out_dir / "wall" / (what + "_" + name + suffix + ".csv");
  }
};

// =======================================================================================
// (a) Loading: the run directories (and the slice table) into data structs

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
    return kNaN;
  }
};

// Every tuner of the tournament on one controller, in the order of config.tuners.
struct ControllerRuns {
  ControllerFamily family;
  std::string name;  // family_name(family)
  std::vector<TunerData> tuners;
  int loaded = 0;  // runs on disk (finished or failed)
};

ControllerRuns load_controller_runs(const CompareConfig& config, ControllerFamily family) {
  ControllerRuns c{family, family_name(family), {}, 0};
  const std::vector<RunSpec> plan = plan_runs(config);
  for (const std::string& t : config.tuners) {
    TunerData d;
    d.name = t;
    d.dir = tuner_dir_name(t);
    d.deterministic = !is_stochastic(config, t);
    for (const RunSpec& s : plan) {
      if (s.family != family || s.tuner != t) continue;
      ++d.planned;
      if (std::optional<RunRecord> r = load_run(config, s)) {
        d.runs.push_back(std::move(*r));
        ++c.loaded;
      }
    }
    c.tuners.push_back(std::move(d));
  }
  return c;
}

// The objective along each parameter around the tournament's best θ: the table that
// experiments/landscape_slice.hpp wrote (this report only reads it), reduced to the range
// of O per parameter.
struct SliceRange {
  std::string name;
  double lo, hi;
};
struct Slice {
  bool ok = false;  // the table exists and has rows
  double centre = 0;
  std::string theta_from;
  std::vector<SliceRange> ranges;  // in the table's parameter order
};

Slice load_slice(const ControllerFiles& files) {
  Slice s;
  const std::filesystem::path csv = files.table("slice");
  if (!std::filesystem::exists(csv)) return s;
  const CsvTable t = CsvTable::read(csv);
  const std::filesystem::path meta = files.out_dir / "tables" / ("slice_" + files.name + ".json");
  s.theta_from = "source run not recorded";
  s.centre = std::nan("");
  if (std::filesystem::exists(meta)) {
    const nlohmann::json j = nlohmann::json::parse(read_file(meta));
    s.theta_from = j.at("from").get<std::string>();
    s.centre = j.at("centre_cost").get<double>();
  }
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string& name = t.cell(r, "parameter");
    const double cost = t.number(r, "cost");
    if (std::isnan(s.centre) && t.number(r, "rel_offset") == 0.0) s.centre = cost;
    if (s.ranges.empty() || s.ranges.back().name != name) s.ranges.push_back({name, kInf, -kInf});
    s.ranges.back().lo = std::min(s.ranges.back().lo, cost);
    s.ranges.back().hi = std::max(s.ranges.back().hi, cost);
  }
  s.ok = !s.ranges.empty();
  return s;
}

// The sessions of the tournament (DIR/wall/sessions.csv, written by append_session).
struct Session {
  std::string started_utc;
  double elapsed_s;
  std::string runs_executed, execution;
};
struct Sessions {
  double elapsed_s = 0;  // summed over the sessions
  std::vector<Session> list;
};

Sessions load_sessions(const CompareConfig& config) {
  Sessions t;
  const std::filesystem::path path = config.out_dir / "wall" / "sessions.csv";
  if (!std::filesystem::exists(path)) return t;
  const CsvTable table = CsvTable::read(path, /*last_column_keeps_commas=*/true);
  for (std::size_t r = 0; r < table.size(); ++r) {
    const double elapsed = table.number(r, table.header().at(1));
    if (std::isnan(elapsed)) continue;
    t.elapsed_s += elapsed;
    t.list.push_back({table.cell(r, table.header().at(0)), elapsed, table.cell(r, table.header().at(2)),
                      table.cell(r, table.header().at(3))});
  }
  return t;
}

// Wall seconds of the finished runs of the tournament, summed over runs.
double summed_run_wall_s(const CompareConfig& config) {
  double run_wall = 0;
  for (ControllerFamily f : config.controllers)
    for (const RunSpec& s : plan_runs(config))
      if (s.family == f)
        if (std::optional<RunRecord> r = load_run(config, s); r && !r->failed) run_wall += r->wall_time_s;
  return run_wall;
}

struct FailedRun {
  std::string id, message;
};

std::vector<FailedRun> load_failed_runs(const CompareConfig& config) {
  std::vector<FailedRun> failed;
  for (const RunSpec& s : plan_runs(config))
    if (std::optional<RunRecord> r = load_run(config, s); r && r->failed) failed.push_back({s.id(), r->message});
  return failed;
}

// =======================================================================================
// (b) Statistics

// Quantile over values that may hold +inf (a run that has no finite value yet).
double quantile_inf(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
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

double best_found_overall(const std::vector<TunerData>& tuners) {
  double b = kInf;
  for (const TunerData& t : tuners)
    for (const RunRecord* r : t.ok()) b = std::min(b, r->found_cost);
  return b;
}

struct Target {
  std::string name, label;
  double value;
};

// The reference value the targets and the ECDF are relative to: the committed f_ref of a
// problem's tournament, else the best cost found by any tuner.
double reference_value(const CompareConfig& config, const std::vector<TunerData>& tuners) {
  return config.f_ref ? *config.f_ref : best_found_overall(tuners);
}

// With a committed f_ref: 2, 1.1 and 1.01 x f_ref (fixed whatever the tuners). Otherwise the
// paper's PSO's median final cost (if PSO is in the tournament), and 1.1 and 1.01 x the
// best cost found by any tuner.
std::vector<Target> compute_targets(const CompareConfig& config, const std::vector<TunerData>& tuners) {
  std::vector<Target> targets;
  if (config.f_ref) {
    const double f = *config.f_ref;
    targets.push_back({"ref_x2", "2 x the reference value f_ref", 2.0 * f});
    targets.push_back({"ref_x1.1", "1.1 x the reference value f_ref", 1.1 * f});
    targets.push_back({"ref_x1.01", "1.01 x the reference value f_ref", 1.01 * f});
    return targets;
  }
  for (const TunerData& t : tuners)
    if (t.name == "pso" && !t.found().empty())
      targets.push_back({"pso_median", "paper PSO's median final cost", stats::median(t.found())});
  const double best = best_found_overall(tuners);
  if (std::isfinite(best)) {
    targets.push_back({"best_x1.1", "1.1 x best found by any tuner", 1.1 * best});
    targets.push_back({"best_x1.01", "1.01 x best found by any tuner", 1.01 * best});
  }
  return targets;
}

// How one tuner's runs reached one target.
struct TargetReach {
  int hits = 0;         // runs that reached it
  double success;       // hits / runs on disk (NaN without runs)
  double evals_median;  // evaluations to reach it, median over the successful runs
  double ert;           // expected running time: evaluations spent by all runs / hits
  double wall_median;   // wall seconds to reach it, median over the successful runs
};

// One tuner's row of the summary.
struct TunerSummary {
  int finished = 0, failed = 0, pending = 0;
  double found_median, found_q25, found_q75, found_iqr, found_best, found_worst;
  double validated_median, validated_q25, validated_q75, spread_median, validated_best, validated_worst;
  double evals_median, wall_median, wall_total;
  std::vector<TargetReach> reach;  // per target
};

TunerSummary summarise(const TunerData& t, const std::vector<Target>& targets) {
  TunerSummary s;
  const std::vector<const RunRecord*> ok = t.ok();
  s.finished = static_cast<int>(ok.size());
  s.failed = static_cast<int>(t.runs.size() - ok.size());
  s.pending = t.planned - static_cast<int>(t.runs.size());
  const std::vector<double> f = t.found(), v = t.validated(), sp = t.spreads();
  std::vector<double> evals, walls;
  for (const RunRecord* r : ok) {
    evals.push_back(r->evaluations_used);
    walls.push_back(r->wall_time_s);
  }
  s.found_median = stats::median(f);
  s.found_q25 = stats::quantile(f, 0.25);
  s.found_q75 = stats::quantile(f, 0.75);
  s.found_iqr = s.found_q75 - s.found_q25;
  s.found_best = stats::quantile(f, 0);
  s.found_worst = stats::quantile(f, 1);
  s.validated_median = stats::median(v);
  s.validated_q25 = stats::quantile(v, 0.25);
  s.validated_q75 = stats::quantile(v, 0.75);
  s.spread_median = stats::median(sp);
  s.validated_best = stats::quantile(v, 0);
  s.validated_worst = stats::quantile(v, 1);
  s.evals_median = stats::median(evals);
  s.wall_median = stats::median(walls);
  s.wall_total = 0;
  for (double w : walls) s.wall_total += w;
  for (const Target& g : targets) {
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
    TargetReach reach;
    reach.hits = static_cast<int>(hit_evals.size());
    reach.success = n_runs > 0 ? hit_evals.size() / n_runs : kNaN;
    reach.evals_median = stats::median(hit_evals);
    reach.ert = hit_evals.empty() ? kNaN : spent / hit_evals.size();
    reach.wall_median = stats::median(hit_walls);
    s.reach.push_back(reach);
  }
  return s;
}

// Median and interquartile range of the runs' best-so-far on a grid of evaluations and of
// wall seconds; grid points where any of the three is still +inf are left out.
struct EvalCurvePoint {
  int eval;
  double median, q25, q75;
};
struct WallCurvePoint {
  double wall_s;
  double median, q25, q75;
};
struct ConvergenceCurves {
  std::vector<EvalCurvePoint> by_eval;
  std::vector<WallCurvePoint> by_wall;  // a log grid from the earliest first evaluation to the latest end
};

ConvergenceCurves convergence_curves(const TunerData& t, int budget) {
  ConvergenceCurves c;
  const std::vector<const RunRecord*> ok = t.ok();
  for (int e : eval_grid(budget)) {
    std::vector<double> v;
    for (const RunRecord* r : ok) v.push_back(best_at_eval(*r, e));
    const double m = quantile_inf(v, 0.5), lo = quantile_inf(v, 0.25), hi = quantile_inf(v, 0.75);
    if (std::isfinite(m) && std::isfinite(lo) && std::isfinite(hi)) c.by_eval.push_back({e, m, lo, hi});
  }
  double t0 = kInf, t1 = 0;
  for (const RunRecord* r : ok)
    if (!r->time_s.empty()) {
      t0 = std::min(t0, std::max(r->time_s.front(), 1e-4));
      t1 = std::max(t1, r->time_s.back());
    }
  if (std::isfinite(t0) && t1 > t0)
    for (int i = 0; i <= 80; ++i) {
      const double s = t0 * std::pow(t1 / t0, i / 80.0);
      std::vector<double> v;
      for (const RunRecord* r : ok) v.push_back(best_at_time(*r, s));
      const double m = quantile_inf(v, 0.5), lo = quantile_inf(v, 0.25), hi = quantile_inf(v, 0.75);
      if (std::isfinite(m) && std::isfinite(lo) && std::isfinite(hi)) c.by_wall.push_back({s, m, lo, hi});
    }
  return c;
}

// Fixed-target runtime ECDF (COCO / IOHprofiler): for targets f* (1 + ε), ε = 10 ... 1e-3
// (log-spaced, f* = the committed f_ref of a problem's tournament, else the best found by any tuner), the fraction of (run, target) pairs reached
// within e evaluations. Failed runs count as never reaching.
struct Ecdf {
  std::vector<int> evals;                      // no rows if no tuner found a finite cost
  std::vector<std::vector<double>> fraction;  // [row][tuner]; NaN for a tuner without runs
};

Ecdf runtime_ecdf(const std::vector<TunerData>& tuners, int budget, double best) {
  Ecdf ecdf;
  std::vector<double> eps;
  for (int i = 0; i <= 8; ++i) eps.push_back(std::pow(10.0, 1.0 - 0.5 * i));
  if (!std::isfinite(best)) return ecdf;
  for (int e : eval_grid(budget)) {
    std::vector<double> row;
    for (const TunerData& t : tuners) {
      int hit = 0, pairs = 0;
      for (const RunRecord& r : t.runs)
        for (double x : eps) {
          ++pairs;
          if (!r.failed) {
            const Hit h = first_hit(r, best * (1 + x));
            if (h.reached && h.evals <= e) ++hit;
          }
        }
      row.push_back(pairs ? static_cast<double>(hit) / pairs : kNaN);
    }
    ecdf.evals.push_back(e);
    ecdf.fraction.push_back(std::move(row));
  }
  return ecdf;
}

struct Pairwise {
  std::string a, b, test, verdict;
  double p = 1.0, median_a = 0, median_b = 0, spread = 0;
  bool exact = false;
};

// The rank test between two tuners' validated costs and the verdict: a difference counts
// only if the test is significant and the medians differ by more than the validated spread.
Pairwise compare_pair(const TunerData& a, const TunerData& b) {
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
    p.p = kNaN;
  }
  const double d = p.median_a - p.median_b;
  if (tested && !(p.p < kSignificance)) p.verdict = "no significant difference";
  else if (std::fabs(d) <= p.spread) p.verdict = "difference within validated spread";
  else p.verdict = d < 0 ? a.name + " better" : b.name + " better";
  return p;
}

// The seeds every tuner has on disk (so that ranks compare like with like).
std::vector<int> common_seeds(const std::vector<TunerData>& tuners, int seeds) {
  std::vector<int> out;
  for (int k = 1; k <= seeds; ++k) {
    bool all = true;
    for (const TunerData& t : tuners) all = all && !std::isnan(t.validated_at_seed(k));
    if (all) out.push_back(k);
  }
  return out;
}

struct Ranking {
  std::vector<int> seeds;                        // ranked: the seeds every tuner has on disk
  std::vector<double> rank_validated, rank_found;  // mean rank per tuner over those seeds
  std::vector<std::vector<double>> wins;         // [i][j]: fraction of seeds where i's validated cost < j's
  std::vector<size_t> order;                     // tuners by mean validated rank (stable)
  std::vector<Pairwise> pairs;                   // every pair (i, j), i < j
  int winner = -1;                               // lowest median validated cost; -1 if none finished
};

Ranking rank_tuners(const std::vector<TunerData>& tuners, int seed_count) {
  Ranking k;
  k.seeds = common_seeds(tuners, seed_count);
  const std::vector<int>& seeds = k.seeds;
  const size_t n = tuners.size();
  k.rank_validated.assign(n, 0.0);
  k.rank_found.assign(n, 0.0);
  k.wins.assign(n, std::vector<double>(n, 0.0));
  for (int s : seeds) {
    std::vector<double> v(n), f(n);
    for (size_t i = 0; i < n; ++i) {
      v[i] = tuners[i].validated_at_seed(s);
      f[i] = tuners[i].validated_at_seed(s, true);
    }
    const std::vector<double> rv = stats::average_ranks(v), rf = stats::average_ranks(f);
    for (size_t i = 0; i < n; ++i) {
      k.rank_validated[i] += rv[i] / seeds.size();
      k.rank_found[i] += rf[i] / seeds.size();
      for (size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        if (v[i] < v[j]) k.wins[i][j] += 1.0 / seeds.size();
        else if (v[i] == v[j]) k.wins[i][j] += 0.5 / seeds.size();
      }
    }
  }
  k.order.resize(n);
  for (size_t i = 0; i < n; ++i) k.order[i] = i;
  std::stable_sort(k.order.begin(), k.order.end(),
                   [&](size_t a, size_t b) { return k.rank_validated[a] < k.rank_validated[b]; });
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) k.pairs.push_back(compare_pair(tuners[i], tuners[j]));
  for (size_t i = 0; i < n; ++i) {
    const std::vector<double> v = tuners[i].validated();
    if (v.empty()) continue;
    if (k.winner < 0 || stats::median(v) < stats::median(tuners[k.winner].validated())) k.winner = static_cast<int>(i);
  }
  return k;
}

// =======================================================================================
// (c) Writing: tables, IOHprofiler logs, plots, markdown

std::string markdown_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

const char* kind(const TunerData& t) { return t.deterministic ? "deterministic" : "stochastic"; }

void write_targets_table(const ControllerFiles& files, const std::vector<Target>& targets) {
  std::ostringstream os;
  os << "target,description,value\n";
  for (const Target& t : targets) os << t.name << ',' << t.label << ',' << cell(t.value) << '\n';
  write_file_atomically(files.table("targets"), os.str());
}

// tables/runs_<c>.csv (one line per run on disk) and wall/runs_<c>.csv (its wall seconds).
void write_runs_tables(const ControllerFiles& files, const std::vector<TunerData>& tuners) {
  std::ostringstream os, ws;
  os << "tuner,seed,status,found_cost,validated_mean,validated_stddev,evaluations_used,termination_or_message\n";
  ws << "tuner,seed,status,wall_time_s\n";
  for (const TunerData& t : tuners)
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
  write_file_atomically(files.table("runs"), os.str());
  write_file_atomically(files.wall("runs"), ws.str());
}

// tables/summary_<c>.csv (costs, evaluations, success per target) and wall/summary_<c>.csv.
void write_summary_tables(const ControllerFiles& files, const std::vector<TunerData>& tuners,
                          const std::vector<TunerSummary>& summaries, const std::vector<Target>& targets) {
  std::ostringstream os, ws;
  os << "tuner,kind,runs,failed,pending,found_median,found_q25,found_q75,found_iqr,found_best,found_worst,"
        "validated_median,validated_q25,validated_q75,validated_spread_median,validated_best,validated_worst,"
        "evaluations_median";
  ws << "tuner,kind,runs,run_wall_s_median,run_wall_s_total";
  for (const Target& g : targets) {
    os << ",success_" << g.name << ",evals_median_" << g.name << ",ert_" << g.name;
    ws << ",wall_s_median_" << g.name;
  }
  os << '\n';
  ws << '\n';
  for (size_t i = 0; i < tuners.size(); ++i) {
    const TunerData& t = tuners[i];
    const TunerSummary& s = summaries[i];
    os << t.name << ',' << kind(t) << ',' << t.runs.size() << ',' << s.failed << ',' << s.pending << ','
       << cell(s.found_median) << ',' << cell(s.found_q25) << ',' << cell(s.found_q75) << ',' << cell(s.found_iqr)
       << ',' << cell(s.found_best) << ',' << cell(s.found_worst) << ',' << cell(s.validated_median) << ','
       << cell(s.validated_q25) << ',' << cell(s.validated_q75) << ',' << cell(s.spread_median) << ','
       << cell(s.validated_best) << ',' << cell(s.validated_worst) << ',' << cell(s.evals_median);
    ws << t.name << ',' << kind(t) << ',' << t.runs.size() << ',' << cell(s.wall_median) << ','
       << cell(s.wall_total);
    for (const TargetReach& r : s.reach) {
      os << ',' << cell(r.success) << ',' << cell(r.evals_median) << ',' << cell(r.ert);
      ws << ',' << cell(r.wall_median);
    }
    os << '\n';
    ws << '\n';
  }
  write_file_atomically(files.table("summary"), os.str());
  write_file_atomically(files.wall("summary"), ws.str());
}

void write_summary_markdown(std::ostream& md, const std::vector<TunerData>& tuners,
                            const std::vector<TunerSummary>& summaries, const std::vector<Target>& targets) {
  md << "| tuner | runs | found median [IQR] | best / worst | validated median ± spread | evals | wall s |";
  for (const Target& g : targets) md << " " << g.name << ": success, evals |";
  md << "\n|---|---|---|---|---|---|---|";
  for (size_t i = 0; i < targets.size(); ++i) md << "---|";
  md << '\n';
  for (size_t i = 0; i < tuners.size(); ++i) {
    const TunerData& t = tuners[i];
    const TunerSummary& s = summaries[i];
    std::string runs_md = std::to_string(t.runs.size());
    if (t.deterministic) runs_md += " (deterministic: 1 run stands for every seed)";
    if (s.failed) runs_md += ", " + std::to_string(s.failed) + " failed";
    if (s.pending) runs_md += ", " + std::to_string(s.pending) + " pending";
    md << "| " << markdown_escape(t.name) << " | " << runs_md << " | " << fmt(s.found_median) << " ["
       << fmt(s.found_q25) << ", " << fmt(s.found_q75) << "] | " << fmt(s.found_best) << " / " << fmt(s.found_worst)
       << " | " << fmt(s.validated_median) << " ± " << fmt(s.spread_median, 2) << " | " << fmt(s.evals_median, 4)
       << " | " << fmt(s.wall_median, 3) << " |";
    for (const TargetReach& r : s.reach)
      md << " " << r.hits << "/" << t.runs.size() << ", " << (r.hits == 0 ? std::string("-") : fmt(r.evals_median, 4))
         << " |";
    md << '\n';
  }
  md << "\nFound = best O(θ) the tuner saw; validated = mean of O over the 13 perturbed initial "
        "states of docs/indices.md at that θ, ± its standard deviation (the spread; median over runs). "
        "Targets (success = runs reaching it / runs; evals = median evaluations to reach it over the "
        "successful runs; ERT and wall seconds to each target are in the CSVs; wall s = median wall seconds of "
        "a run, single-threaded, on a shared machine; a run made in a worker's group of runs whose evaluations "
        "were batched together waits for its group, so its wall time is the group's, not its own cost):";
  for (const Target& g : targets) md << " `" << g.name << "` = " << g.label << " = " << fmt(g.value, 6) << ";";
  md << "\n\n";
}

// The peak applied force of each tuner's best run, from tables/peak_force_<c>.csv
// (experiments/peak_force.hpp wrote it; this report only reads it).
void write_peak_force_markdown(std::ostream& md, const ControllerFiles& files) {
  if (!std::filesystem::exists(files.table("peak_force"))) return;
  const CsvTable t = CsvTable::read(files.table("peak_force"));
  if (t.size() == 0) return;
  auto envelope = [&](const char* column) {
    return t.cell(0, column).empty() ? std::string("none") : fmt(t.number(0, column), 4);
  };
  md << "Peak applied force of each tuner's best run (lowest validated cost), its θ simulated again with the force "
        "taken at every evaluation point of the law (every RK4 stage), after saturation; envelope "
     << envelope("limit_surge_N") << " N surge / " << envelope("limit_sway_N") << " N sway / " << envelope("limit_yaw_Nm")
     << " N·m yaw (`tables/peak_force_" << files.name
     << ".csv`):\n\n| tuner | seed | validated | peak surge N | peak sway N | peak yaw N·m |\n|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.size(); ++r)
    md << "| " << markdown_escape(t.cell(r, "tuner")) << " | " << t.cell(r, "seed") << " | "
       << fmt(t.number(r, "validated_mean")) << " | " << fmt(t.number(r, "peak_surge_N"), 4) << " | "
       << fmt(t.number(r, "peak_sway_N"), 4) << " | " << fmt(t.number(r, "peak_yaw_Nm"), 4) << " |\n";
  md << '\n';
}

// tables/curve_<c>_<tuner>.csv (vs evaluations) and wall/curve_<c>_<tuner>.csv (vs wall seconds).
void write_curve_tables(const ControllerFiles& files, const TunerData& t, const ConvergenceCurves& c) {
  std::ostringstream os;
  os << "eval,median,q25,q75\n";
  for (const EvalCurvePoint& p : c.by_eval)
    os << p.eval << ',' << cell(p.median) << ',' << cell(p.q25) << ',' << cell(p.q75) << '\n';
  write_file_atomically(files.table("curve", "_" + t.dir), os.str());
  std::ostringstream ws;
  ws << "wall_s,median,q25,q75\n";
  for (const WallCurvePoint& p : c.by_wall)
    ws << cell(p.wall_s) << ',' << cell(p.median) << ',' << cell(p.q25) << ',' << cell(p.q75) << '\n';
  write_file_atomically(files.wall("curve", "_" + t.dir), ws.str());
}

void write_ecdf_table(const ControllerFiles& files, const std::vector<TunerData>& tuners, const Ecdf& ecdf) {
  std::ostringstream os;
  os << "eval";
  for (const TunerData& t : tuners) os << ',' << t.name;
  os << '\n';
  for (size_t row = 0; row < ecdf.evals.size(); ++row) {
    os << ecdf.evals[row];
    for (double f : ecdf.fraction[row]) os << ',' << cell(f);
    os << '\n';
  }
  write_file_atomically(files.table("ecdf"), os.str());
}

// tables/ranking_<c>.csv, wins_<c>.csv (the win matrix) and pairwise_<c>.csv (every test).
void write_ranking_tables(const ControllerFiles& files, const std::vector<TunerData>& tuners, const Ranking& k) {
  const size_t n = tuners.size();
  std::ostringstream os;
  os << "tuner,kind,mean_rank_validated,mean_rank_found,seeds_ranked\n";
  for (size_t i : k.order)
    os << tuners[i].name << ',' << kind(tuners[i]) << ',' << cell(k.seeds.empty() ? kNaN : k.rank_validated[i])
       << ',' << cell(k.seeds.empty() ? kNaN : k.rank_found[i]) << ',' << k.seeds.size() << '\n';
  write_file_atomically(files.table("ranking"), os.str());

  std::ostringstream ws;
  ws << "tuner";
  for (size_t j = 0; j < n; ++j) ws << ',' << tuners[j].name;
  ws << '\n';
  for (size_t i = 0; i < n; ++i) {
    ws << tuners[i].name;
    for (size_t j = 0; j < n; ++j) ws << ',' << (i == j ? std::string() : cell(k.wins[i][j]));
    ws << '\n';
  }
  write_file_atomically(files.table("wins"), ws.str());

  std::ostringstream ps;
  ps << "tuner_a,tuner_b,test,exact,p_value,validated_median_a,validated_median_b,spread,verdict\n";
  for (const Pairwise& p : k.pairs)
    ps << p.a << ',' << p.b << ',' << p.test << ',' << (p.exact ? "exact" : "normal") << ',' << cell(p.p) << ','
       << cell(p.median_a) << ',' << cell(p.median_b) << ',' << cell(p.spread) << ',' << p.verdict << '\n';
  write_file_atomically(files.table("pairwise"), ps.str());
}

// The ranking table, then the verdict: the winner against every other tuner, and where the
// paper's PSO stands.
void write_ranking_markdown(std::ostream& md, const std::string& controller, const std::vector<TunerData>& tuners,
                            const std::vector<TunerSummary>& summaries, const Ranking& k) {
  const size_t n = tuners.size();
  md << "**Ranking** over " << k.seeds.size() << " seeds (every tuner's validated cost at seed k, ranks "
     << "1 = best, ties averaged; a deterministic tuner's single run at every seed; failed = last):\n\n"
     << "| tuner | mean rank (validated) | mean rank (found) |\n|---|---|---|\n";
  for (size_t i : k.order)
    md << "| " << markdown_escape(tuners[i].name) << " | " << fmt(k.seeds.empty() ? kNaN : k.rank_validated[i], 3)
       << " | " << fmt(k.seeds.empty() ? kNaN : k.rank_found[i], 3) << " |\n";
  md << "\nWin matrix (fraction of seeds where the row's validated cost is lower than the column's; "
     << "`tables/wins_" << controller << ".csv`) and every pairwise rank test: `tables/pairwise_" << controller
     << ".csv`.\n\n";
  if (k.winner >= 0) {
    const TunerData& w = tuners[k.winner];
    const TunerSummary& ws = summaries[k.winner];
    md << "**Verdict.** Lowest median validated cost: **" << markdown_escape(w.name) << "** ("
       << fmt(ws.validated_median, 6) << ", found " << fmt(ws.found_median, 6) << "). "
       << "Against it (rank test at p < 0.05 — Mann–Whitney U between two stochastic tuners, Wilcoxon "
          "signed-rank of the seeds against a deterministic tuner's single value — and a difference "
          "larger than the validated spread):\n\n";
    for (const Pairwise& p : k.pairs) {
      if (p.a != w.name && p.b != w.name) continue;
      const std::string other = p.a == w.name ? p.b : p.a;
      if (p.verdict == "no data") {
        md << "- vs " << markdown_escape(other) << ": no finished runs on disk\n";
        continue;
      }
      md << "- vs " << markdown_escape(other) << ": " << p.verdict;
      if (!std::isnan(p.p)) md << " (p = " << fmt(p.p, 3) << (p.exact ? ", exact" : ", normal approx.") << ")";
      md << "; medians " << fmt(p.a == w.name ? p.median_a : p.median_b, 5) << " vs "
         << fmt(p.a == w.name ? p.median_b : p.median_a, 5) << ", spread " << fmt(p.spread, 2) << "\n";
    }
    // The paper's PSO.
    for (size_t i = 0; i < n; ++i)
      if (tuners[i].name == "pso" && summaries[i].finished == 0) {
        md << "\n**Paper's PSO:** no finished runs on disk yet.\n";
      } else if (tuners[i].name == "pso" && static_cast<int>(i) != k.winner) {
        for (const Pairwise& p : k.pairs)
          if ((p.a == "pso" && p.b == w.name) || (p.b == "pso" && p.a == w.name)) {
            const bool competitive = p.verdict.find("better") == std::string::npos;
            md << "\n**Paper's PSO:** " << (competitive ? "competitive" : "not competitive") << " — "
               << "median validated " << fmt(summaries[i].validated_median, 5) << " vs the winner's "
               << fmt(ws.validated_median, 5) << " (" << p.verdict << "), mean rank " << fmt(k.rank_validated[i], 3)
               << ".\n";
          }
      } else if (tuners[i].name == "pso") {
        md << "\n**Paper's PSO** is the winner here.\n";
      }
  }
  md << '\n';
}

// IOHprofiler format (IOHanalyzer's "Supported Data Format"): per tuner a folder with
// IOHprofiler_f<id>_<C>.info and data_f<id>_<C>/IOHprofiler_f<id>_DIM<d>.dat; each run is
// one block (header line, then a line per improvement of best-so-far and the last
// evaluation). funcId 1/2/3 = SMC/STA/FSMC; instance 1 (the nominal scenario).
void write_ioh(const CompareConfig& config, const ControllerRuns& c) {
  const int fid = c.family->ioh_id;
  const int dim = parameter_spec(c.family, config.scenario).dimension();
  std::string upper = c.name;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const TunerData& t : c.tuners) {
    const std::vector<const RunRecord*> ok = t.ok();
    if (ok.empty()) continue;
    const std::filesystem::path dir = config.out_dir / "ioh" / t.dir;
    const std::string data_rel = "data_f" + std::to_string(fid) + "_" + upper + "/IOHprofiler_f" +
                                 std::to_string(fid) + "_DIM" + std::to_string(dim) + ".dat";
    std::ostringstream dat, info;
    // A problem's tournament names the problem (its suite, id and instance).
    const std::string suite = config.problem.empty() ? "auvtune" : "auvtune-" + config.problem.substr(0, config.problem.find('/'));
    const std::string func = config.problem.empty() ? upper + "-ITAE" : config.problem;
    const int instance = config.instance > 0 ? config.instance : 1;
    info << "suite = '" << suite << "', funcId = " << fid << ", funcName = '" << func << "', DIM = " << dim
         << ", maximization = 'F', algId = '" << t.name << "', algInfo = 'budget " << config.budget << ", "
         << (t.deterministic ? "deterministic: 1 run" : std::to_string(ok.size()) + " seeds") << "'\n%\n"
         << data_rel;
    for (const RunRecord* r : ok) {
      dat << "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\"\n";
      for (size_t i = 0; i < r->eval.size(); ++i)
        dat << r->eval[i] << ' ' << format_double(r->value[i]) << ' ' << format_double(r->best[i]) << '\n';
      info << ", " << instance << ":" << (r->eval.empty() ? 0 : r->eval.back()) << '|' << format_double(r->found_cost);
    }
    info << '\n';
    write_file_atomically(dir / data_rel, dat.str());
    write_file_atomically(dir / ("IOHprofiler_f" + std::to_string(fid) + "_" + upper + ".info"), info.str());
  }
}

// plots/convergence_<c>, convergence_wall_<c>, ecdf_<c> and slice_<c> (.png and .gp), each
// drawn from the tables written above.
void render_plots(const CompareConfig& config, const ControllerRuns& c, const Slice& slice) {
  const std::filesystem::path plots = config.out_dir / "plots";
  const std::string& name = c.name;
  const std::string title = family_label(c.family).substr(0, family_label(c.family).find('-'));
  // Median line and IQR band per tuner with finished runs, from FOLDER/WHAT_<c>_<tuner>.csv.
  auto series = [&](const std::string& folder, const std::string& what) {
    std::ostringstream s;
    s << "set termoption noenhanced\nset logscale xy\nset grid\nset key outside right top\n";
    std::ostringstream p;
    int colour = 1;
    for (const TunerData& t : c.tuners) {
      if (t.ok().empty()) continue;
      const std::string f = "../" + folder + "/" + what + "_" + name + "_" + t.dir + ".csv";
      p << (p.tellp() > 0 ? ", " : "plot ") << "'" << f << "' skip 1 using 1:3:4 with filledcurves fs transparent "
        << "solid 0.12 noborder lc " << colour << " notitle, '" << f << "' skip 1 using 1:2 with lines lw 2 lc "
        << colour << " title '" << t.name << (t.deterministic ? " (det.)" : "") << "'";
      ++colour;
    }
    return std::make_pair(s.str(), p.str());
  };
  {
    auto [s, p] = series("tables", "curve");
    if (!p.empty())
      render_png(plots / ("convergence_" + name + ".png"),
                 s + "set title '" + title + ": best-so-far O vs evaluations (median, IQR band over seeds)'\n" +
                     "set xlabel 'objective evaluations'\nset ylabel 'best-so-far ITAE sum'\n" + p,
                 1000, 600);
  }
  {
    auto [s, p] = series("wall", "curve");
    if (!p.empty())
      render_png(plots / ("convergence_wall_" + name + ".png"),
                 s + "set title '" + title + ": best-so-far O vs wall seconds of the run (median, IQR)'\n" +
                     "set xlabel 'wall seconds (1 thread per run; machine shared)'\nset ylabel 'best-so-far ITAE sum'\n" + p,
                 1000, 600);
  }
  {
    std::ostringstream p;
    int col = 2;
    for (const TunerData& t : c.tuners) {
      p << (p.tellp() > 0 ? ", " : "plot ") << "'../tables/ecdf_" << name << ".csv' skip 1 using 1:" << col
        << " with steps lw 2 lc " << (col - 1) << " title '" << t.name << "'";
      ++col;
    }
    render_png(plots / ("ecdf_" + name + ".png"),
               "set termoption noenhanced\nset logscale x\nset grid\nset key outside right top\nset yrange [0:1.02]\n"
               "set title '" + title + ": fixed-target runtime ECDF, targets f*(1+eps), eps = 10 ... 0.001'\n"
               "set xlabel 'objective evaluations'\nset ylabel 'fraction of (run, target) pairs reached'\n" + p.str(),
               1000, 600);
  }
  if (slice.ok) {
    std::ostringstream p;
    for (size_t i = 0; i < slice.ranges.size(); ++i)
      p << (i ? ", " : "plot ") << "'../tables/slice_" << name << ".csv' skip 1 using ($2==" << i
        << " ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc " << (i + 1) << " title '"
        << slice.ranges[i].name << "'";
    render_png(plots / ("slice_" + name + ".png"),
               "set termoption noenhanced\nset grid\nset key outside right top\nset datafile missing ''\n"
               "set title '" + title + ": O along each parameter around the best theta (" + slice.theta_from +
                   ")'\nset xlabel 'parameter change (%)'\nset ylabel 'change of O (%)'\n" + p.str(),
               1000, 600);
  }
}

// The plots of one controller, and the ruggedness seen along the slice.
void write_plots_markdown(std::ostream& md, const std::string& controller, const Slice& slice) {
  md << "![convergence](plots/convergence_" << controller << ".png)\n\n"
     << "![convergence vs wall time](plots/convergence_wall_" << controller << ".png)\n\n"
     << "![ECDF](plots/ecdf_" << controller << ".png)\n\n";
  if (slice.ok) {
    md << "![slice](plots/slice_" << controller << ".png)\n\n"
       << "**Ruggedness.** O at the best validated θ (" << slice.theta_from << ") = " << fmt(slice.centre, 6)
       << ". Range of O over ±1 % of each parameter (" << kSlicePoints << " points each, `tables/slice_" << controller
       << ".csv`):";
    for (const auto& r : slice.ranges)
      md << " " << r.name << " [" << fmt(r.lo, 5) << ", " << fmt(r.hi, 5) << "]"
         << (r.lo < slice.centre * (1 - 1e-12) ? "*" : "") << ";";
    md << " (* = a point within ±1 % is lower than the centre: the tuner's θ is not a local minimum of "
          "this rugged function along that axis.)\n\n";
  }
}

// What a scenario adds to the paper's nominal one, for the Setup line ("" for none).
std::string scenario_features(const Scenario& s) {
  std::ostringstream o;
  const Disturbance& d = s.disturbance;
  if (s.mode == ControllerMode::kSampled && s.control_period_steps() > 1)
    o << ", control period " << format_double(static_cast<double>(s.control_period_steps()) * s.step_s) << " s";
  if (d.tau_max[0] > 0.0 || d.tau_max[1] > 0.0 || d.tau_max[2] > 0.0)
    o << ", |τ| ≤ " << format_double(d.tau_max[0]) << " N / " << format_double(d.tau_max[1]) << " N / "
      << format_double(d.tau_max[2]) << " N·m (0 = unlimited)";
  if (s.measurement.active()) o << ", measurement noise on the fed-back state";
  if (d.current_speed_mps != 0.0)
    o << ", current " << format_double(d.current_speed_mps) << " m/s at " << format_double(d.current_direction_rad) << " rad";
  if (d.level != 0.0) o << ", process noise " << format_double(d.level) << " per unit normal";
  if (!same_bits(s.simulated_plant(), s.controller_model)) {  // the rollout's own test
    o << ", a plant that differs from the model the law inverts";
    if (s.plant_mass_scale != 1.0 || s.plant_damping_scale != 1.0)
      o << " (mass ×" << format_double(s.plant_mass_scale) << ", damping ×" << format_double(s.plant_damping_scale) << ")";
  }
  return o.str();
}

// compare.md's "Setup": controllers, scenario, budget, tuners, runs on disk, wall time.
void write_setup_markdown(std::ostream& md, const CompareConfig& config, const ReportSetup& setup, int loaded,
                          int planned, const Sessions& sessions, double run_wall) {
  md << "# Tuner tournament (`auvtune compare`)\n\n## Setup\n\n";
  md << "- Controllers: ";
  for (size_t i = 0; i < config.controllers.size(); ++i)
    md << (i ? ", " : "") << family_name(config.controllers[i]);
  if (config.problem.empty()) {
    md << "; objective O(θ) = ITAE_x + ITAE_y + ITAE_ψ of one rollout (docs/indices.md), the paper's bounds (docs/tuners.md).\n";
    md << "- Scenario: `" << config.scenario.name << "`" << (config.scenario_file.empty() ? " (built-in)" : " from " + config.scenario_file);
  } else {  // a suite problem: its own objective and scenario(s), the family's bounds
    md << "; objective O(θ) of problem `" << config.problem << "` (below; docs/problems.md), the family's bounds "
          "(docs/tuners.md).\n";
    md << "- Scenario: instance " << config.instance << " of `" << config.problem << "`";
    if (config.objective.scenario_set.size() > 1)
      md << " (what the first of its " << config.objective.scenario_set.size()
         << " scenarios adds; the others are further instances of the same class)";
  }
  md << ", step " << format_double(config.scenario.step_s) << " s, horizon " << format_double(config.scenario.horizon_s)
     << " s, mode " << (config.scenario.mode == ControllerMode::kContinuous ? "continuous" : "sampled")
     << scenario_features(config.scenario);
  if (!config.overrides.empty()) {
    md << ", overrides:";
    for (const std::string& o : config.overrides) md << " `" << o << "`";
  }
  md << ".\n- Budget: " << config.budget << " objective evaluations per run; seeds 1.." << config.seeds
     << " for stochastic tuners.\n- Tuners:";
  for (const std::string& t : config.tuners) {
    if (is_included(config, t)) {
      md << " `" << t << "` (not auvtune's: its runs were made elsewhere, e.g. a Python optimiser through auvtune.Run, "
            "and brought in with --include);";
      continue;
    }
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
          "zero almost everywhere (docs/model.md): `--tuners all` runs them.";
  md << "\n- Every run made here: one thread; every run in its own directory "
        "`runs/<controller>/<tuner>/seed-<k>/`"
     << (config.included_tuners.empty() ? std::string()
                                        : std::string(" (an included run keeps the threads it was made with, in its "
                                                      "summary.json)"))
     << "; runs on disk: " << loaded
     << " of " << planned << ".\n- Execution: " << setup.execution << ".\n";
  md << "- Wall time: " << fmt(sessions.elapsed_s, 5) << " s over " << sessions.list.size()
     << " session(s) (`wall/sessions.csv`); the runs themselves took " << fmt(run_wall, 5)
     << " s summed over runs (single-threaded each; runs made in a batched group overlap, so the sum counts "
        "their shared time once per run).\n";
  if (!sessions.list.empty()) {
    md << "\n| session started (UTC) | elapsed s | runs executed | execution |\n|---|---|---|---|\n";
    for (const Session& s : sessions.list)
      md << "| " << s.started_utc << " | " << fmt(s.elapsed_s, 5) << " | " << s.runs_executed << " | " << s.execution
         << " |\n";
  }
  md << "\nTimings were measured on a machine shared with other jobs: wall seconds (`wall/`) are indicative "
        "only. Everything in `tables/` and `ioh/` depends only on the runs' results and is byte-identical "
        "however the runs were scheduled or resumed.\n\n";
  md << "Honest verdicts: each run's best θ is re-evaluated under 12 tiny initial-state perturbations "
        "(x(0), y(0), ψ(0) ± 1e-9, ± 1e-6) plus the unperturbed rollout (docs/indices.md); the verdicts use "
        "this validated cost, a two-sided rank test over seeds (p < 0.05), and never call a difference "
        "smaller than the validated spread (standard deviation over the 13 values) a win.\n\n";
}

void write_failed_runs_markdown(std::ostream& md, const std::vector<FailedRun>& failed) {
  if (failed.empty()) return;
  md << "## Failed runs\n\n";
  for (const FailedRun& f : failed) md << "- `" << f.id << "`: " << f.message << "\n";
  md << "\n";
}

void write_files_markdown(std::ostream& md) {
  md << "## Files\n\n- `tables/`: summary, runs, targets, ranking, wins, pairwise, curve_<c>_<tuner> "
        "(best-so-far vs evaluations), ecdf, slice — per controller (CSV).\n- `wall/`: the same with wall "
        "seconds, and sessions.csv.\n- `ioh/<tuner>/`: IOHprofiler .info + .dat (load the folder in "
        "IOHanalyzer; funcId 1/2/3 = SMC/STA/FSMC).\n- `plots/`: the PNGs and their gnuplot scripts.\n- "
        "Rebuild everything from the run directories: rerun the same `auvtune compare ... --resume` "
        "(nothing is rerun) or add `--report-only`.\n";
}

// =======================================================================================
// One controller: load, compute, write

struct ControllerReport {
  ControllerRuns runs;
  Slice slice;
  std::string markdown;  // the summary and the ranking; the plots' part is write_plots_markdown
};

ControllerReport build_controller_report(const CompareConfig& config, const ReportSetup& setup,
                                         ControllerFamily family) {
  ControllerReport rep;
  rep.runs = load_controller_runs(config, family);
  const ControllerFiles files{config.out_dir, rep.runs.name};
  const std::vector<TunerData>& tuners = rep.runs.tuners;
  std::filesystem::create_directories(config.out_dir / "tables");
  std::filesystem::create_directories(config.out_dir / "wall");
  std::ostringstream md;

  const std::vector<Target> targets = compute_targets(config, tuners);
  write_targets_table(files, targets);
  write_runs_tables(files, tuners);

  std::vector<TunerSummary> summaries;
  for (const TunerData& t : tuners) summaries.push_back(summarise(t, targets));
  write_summary_tables(files, tuners, summaries, targets);
  write_summary_markdown(md, tuners, summaries, targets);

  for (const TunerData& t : tuners) write_curve_tables(files, t, convergence_curves(t, config.budget));
  write_ecdf_table(files, tuners, runtime_ecdf(tuners, config.budget, reference_value(config, tuners)));

  const Ranking ranking = rank_tuners(tuners, config.seeds);
  write_ranking_tables(files, tuners, ranking);
  write_ranking_markdown(md, rep.runs.name, tuners, summaries, ranking);

  write_peak_force_markdown(md, files);

  rep.slice = load_slice(files);
  write_ioh(config, rep.runs);
  if (setup.plots) render_plots(config, rep.runs, rep.slice);
  rep.markdown = md.str();
  return rep;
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
  std::vector<ControllerReport> reports;
  int loaded = 0;
  for (ControllerFamily f : config.controllers) {
    reports.push_back(build_controller_report(config, setup, f));
    loaded += reports.back().runs.loaded;
  }
  const int planned = static_cast<int>(plan_runs(config).size());
  const Sessions sessions = load_sessions(config);
  const double run_wall = summed_run_wall_s(config);

  std::ostringstream md;
  write_setup_markdown(md, config, setup, loaded, planned, sessions, run_wall);
  if (!config.problem.empty()) {
    md << "Problem `" << config.problem << "`, instance " << config.instance << ", objective `"
       << config.objective.kind << "`";
    if (!config.objective.scenario_set.empty())
      md << " averaged over " << config.objective.scenario_set.size()
         << " scenarios (one evaluation = one θ = that many rollouts)";
    md << ". Targets are relative to ";
    if (config.f_ref)
      md << "the committed reference value f_ref = " << format_double(*config.f_ref) << " (" << config.f_ref_source
         << "), so they do not move when tuners are added.\n\n";
    else
      md << "the best cost found in this tournament: **no committed f_ref** for this (problem, instance), so the "
            "targets move with the tuners (flagged).\n\n";
  }
  for (size_t i = 0; i < reports.size(); ++i) {
    md << "## " << family_name(config.controllers[i]) << "\n\n" << reports[i].markdown;
    write_plots_markdown(md, reports[i].runs.name, reports[i].slice);
  }
  write_failed_runs_markdown(md, load_failed_runs(config));
  write_files_markdown(md);
  write_file_atomically(config.out_dir / "compare.md", md.str());
  return loaded;
}

}  // namespace auvtune
