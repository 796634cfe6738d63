#include "experiments/reproduce_run.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "support/atomic_file.hpp"
#include "support/parallel_for.hpp"
#include "support/dir_lock.hpp"
#include "support/output_dir.hpp"
#include "experiments/indices_io.hpp"
#include "paper/paper_data.hpp"
#include "experiments/progress_line.hpp"
#include "experiments/run_store.hpp"
#include "support/csv.hpp"
#include "experiments/tuning_run.hpp"
#include "objectives/auv_objective.hpp"
#include "closed_loop/scenario_file.hpp"
#include "closed_loop/limit_cycle.hpp"

namespace auvtune {

namespace fs = std::filesystem;
using nlohmann::json;

// ---------------------------------------------------------------------------------------
// Options and the fixed parts of the experiment

void ReproduceOptions::validate() const {
  if (threads < 1) throw std::invalid_argument("--threads must be >= 1, got " + std::to_string(threads));
  if (budget != -1 && budget < 1) throw std::invalid_argument("--budget must be >= 1, got " + std::to_string(budget));
  if (robustness_seeds < 1)
    throw std::invalid_argument("--seeds must be >= 1, got " + std::to_string(robustness_seeds));
  if (trace_every < 1) throw std::invalid_argument("--trace-every must be >= 1, got " + std::to_string(trace_every));
  if (horizon_s != -1.0 && !(horizon_s > 0.0 && std::isfinite(horizon_s)))
    throw std::invalid_argument("--horizon must be a positive number of seconds, got " + format_double(horizon_s));
  if (resume && force) throw std::invalid_argument("--resume and --force exclude each other");
  if (horizon_s > 0)
    for (const std::string& assignment : overrides) {
      bool horizon = false;
      try {
        horizon = resolve_scenario_key(assignment.substr(0, assignment.find('='))) == "simulation.horizon";
      } catch (const std::invalid_argument&) {
        // an unknown key: load_scenario reports it with its context
      }
      if (horizon)
        throw std::invalid_argument("--horizon and --set simulation.horizon both give the horizon: give it once");
    }
  if (out_dir.empty() && (resume || force || report_only))
    throw std::invalid_argument(std::string(resume ? "--resume" : (force ? "--force" : "--report-only")) +
                                " needs --out DIR");
}

std::vector<std::string> ReproduceOptions::effective_overrides() const {
  std::vector<std::string> o = overrides;
  if (horizon_s > 0) o.push_back("simulation.horizon=" + format_double(horizon_s));
  return o;
}

const std::vector<ReproductionSet>& reproduction_sets() {
  static const std::vector<ReproductionSet> sets = {
      {"paper-smc", "SMC (Table 3)", parse_family("smc"), "SMC", false},
      {"paper-smc-pso", "SMC-PSO (Table 3)", parse_family("smc"), "SMC-PSO", false},
      {"paper-sta-pso", "STA-PSO (Table 3)", parse_family("sta"), "STA-PSO", false},
      {"smc-pso", "SMC-PSO (ours)", parse_family("smc"), "SMC-PSO", true},
      {"sta-pso", "STA-PSO (ours)", parse_family("sta"), "STA-PSO", true},
      {"fsmc-pso", "FSMC-PSO (ours)", parse_family("fsmc"), "FSMC-PSO", true},
  };
  return sets;
}

const std::vector<SchedulerVariant>& scheduler_variants() {
  static const std::vector<SchedulerVariant> variants = {
      {"difference", "ṡ = backward difference of s built with the λ in force (today's default)",
       {"fuzzy.sdot=difference", "fuzzy.lambda_rate_max=0", "fuzzy.k_rate_max=0"}},
      {"fixed_lambda", "ṡ = backward difference of ė + λ̄e, λ̄ = the middle λ peak",
       {"fuzzy.sdot=fixed_lambda", "fuzzy.lambda_rate_max=0", "fuzzy.k_rate_max=0"}},
      {"lowpass", "ṡ = the backward difference through a first-order low-pass, τ = 50 ms",
       {"fuzzy.sdot=lowpass", "fuzzy.sdot_tau=0.05", "fuzzy.lambda_rate_max=0", "fuzzy.k_rate_max=0"}},
      {"rate_limit", "backward-difference ṡ, |dλ/dt| ≤ 20 /s², |dk/dt| ≤ 300 /s",
       {"fuzzy.sdot=difference", "fuzzy.lambda_rate_max=20", "fuzzy.k_rate_max=300"}},
  };
  return variants;
}

const std::vector<std::string>& thrust_envelope_overrides() {
  static const std::vector<std::string> overrides = {"actuator.tau_max_surge=1000", "actuator.tau_max_sway=1000",
                                                     "actuator.tau_max_yaw=300"};
  return overrides;
}

const std::vector<double>& robustness_levels() {
  static const std::vector<double> levels = {10, 20, 40, 60, 80, 100};
  return levels;
}

namespace {

// Table 4's lower half as printed: FSMC-PSO improvement (%) vs SMC, SMC-PSO, STA-PSO,
// per index (IAE, ITAE, ISE, ITSE, RMSE) and channel (x, y, ψ). The STA-PSO block is
// printed with one decimal.
const double kPaperImprovement[3][5][3] = {
    {{36.56, 18.87, 45.27}, {59.75, 9.91, 22.77}, {34.39, 28.47, 47.33}, {60.07, 43.64, 73.53}, {18.66, 15.21, 26.74}},
    {{44.05, 25.59, 22.91}, {86.58, 33.76, 78.25}, {43.78, 37.39, 16.87}, {69.54, 56.31, 30.77}, {24.63, 20.64, 8.25}},
    {{31.3, 36.5, 23.5}, {59.0, 52.0, -12.4}, {26.0, 43.0, 27.4}, {51.4, 66.5, 47.1}, {13.6, 24.2, 14.1}},
};
const char* kBaselineColumns[3] = {"SMC", "SMC-PSO", "STA-PSO"};

// Everything reproduce writes into its directory (removed by --force; nothing else is).
const std::vector<std::string> kReproduceOutputs = {
    "run.json", "reproduction.md", "table4.csv", "sets.csv", "improvements.csv", "horizon_20s.csv",
    "step_refinement.csv", "integral_surface.csv", "bounds_check.csv", "robustness_runs.csv",
    "robustness_summary.csv", "fig05_pso_convergence.csv", "scheduler_study.csv", "thrust_envelope.csv", "tuning", "params", "traces", "robust_paths", "figures"};

const double kStepStudy_s[4] = {1e-3, 5e-4, 1e-4, 1e-5};  // docs/paper_discrepancies.md, observed property

// Progress and stage messages on a terminal only.
class Log {
 public:
  explicit Log(bool quiet) : enabled_(!quiet && ::isatty(2)) {}
  void stage(const std::string& what) const {
    if (enabled_) std::fprintf(stderr, "reproduce: %s\n", what.c_str());
  }

 private:
  bool enabled_;
};

class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};


std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
Eigen::VectorXd from_json(const json& a) {
  Eigen::VectorXd v(static_cast<int>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<int>(i)] = a[i].get<double>();
  return v;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  return "unknown";
}

double load_average_1min() {
  std::ifstream in("/proc/loadavg");
  double a = std::nan("");
  in >> a;
  return a;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// --out must be a directory we can write into: checked before any work (exit 2).
void check_writable(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::invalid_argument("--out '" + dir.string() + "': cannot create the directory" +
                                (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
  const fs::path probe = dir / (".write_probe." + std::to_string(::getpid()));
  {
    std::ofstream out(probe);
    if (!out || !(out << "probe")) {
      throw std::invalid_argument("--out '" + dir.string() + "': directory is not writable");
    }
  }
  fs::remove(probe, ec);
}

// ---------------------------------------------------------------------------------------
// The study itself

struct SetRun {
  const ReproductionSet* set;
  Eigen::VectorXd theta;
  Indices<double> nominal;
};

std::string tuning_dir_name(ControllerFamily f) { return family_name(f) + "-pso"; }

TuningRequest tuning_request(const ReproduceOptions& o, const Scenario& scenario, ControllerFamily family) {
  TuningRequest r;
  r.family = family;
  r.scenario = scenario;
  r.tuner = "pso";
  r.budget = o.effective_budget();
  r.seed = o.seed;
  r.threads = o.threads;
  r.validate = true;
  return r;
}

// With --resume, the finished tuning of DIR/tuning/<controller>-pso made with the same run
// key (experiments/run_store.hpp); std::nullopt if there is none or it is unreadable (said
// on stderr: it is run again). One made with other settings is refused (exit 2).
std::optional<json> reusable_tuning(const ReproduceOptions& o, const TuningRequest& r,
                                   const std::string& dir_name = std::string()) {
  const fs::path dir = o.out_dir / "tuning" / (dir_name.empty() ? tuning_dir_name(r.family) : dir_name);
  const fs::path summary_path = dir / "summary.json";
  if (!o.resume || !fs::exists(summary_path)) return std::nullopt;
  json j;
  try {
    j = json::parse(read_file(summary_path));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reproduce: %s is unreadable (%s); that tuning is run again\n", summary_path.string().c_str(),
                 e.what());
    return std::nullopt;
  }
  if (!fs::exists(dir / "trace.csv")) return std::nullopt;
  const json wanted = run_key(r);
  if (j.value("fingerprint", std::string()) == fingerprint(wanted) && j.contains("run_key") && j["run_key"] == wanted)
    return j;
  const std::string diff = j.contains("run_key") ? first_difference(j["run_key"], wanted)
                                                 : "run_key: (absent) on disk (made by an older auvtune)";
  throw std::invalid_argument("--resume: the tuning in " + dir.string() + " was made with other settings: " + diff +
                              " (use another --out, or --force to replace it)");
}

// One PSO tuning, written as a whole directory (summary.json + trace.csv).
json tune(const ReproduceOptions& o, const TuningRequest& r, const std::string& dir_name = std::string()) {
  const std::string name = dir_name.empty() ? tuning_dir_name(r.family) : dir_name;
  const ProgressLine progress(name + " (pso " + std::to_string(r.budget) + " evals)", o.quiet);
  const tuners::Summary s = run_tuning(r, progress.callback());
  StagedDirectory staged(o.out_dir / "tuning" / name);
  write_tuning_outputs(staged.path(), s, r);
  staged.commit();
  return summary_to_json(s, r);
}

void write_params(const fs::path& path, const ReproductionSet& set, const Scenario& scenario,
                  const Eigen::VectorXd& theta) {
  json j;
  j["controller"] = family_name(set.family);
  j["set"] = set.id;
  j["label"] = set.label;
  j["source"] = set.ours ? "PSO tuning of this reproduction (tuning/" + tuning_dir_name(set.family) + ")"
                         : "paper Table 3, as printed";
  j["parameter_names"] = parameter_spec(set.family, scenario).names;
  j["params"] = to_std(theta);
  write_file_atomically(path, j.dump(2) + "\n");
}

std::vector<std::string> index_cells(const Indices<double>& r) {
  std::vector<std::string> cells;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 5; ++i) cells.push_back(num(index_value(r.channel[c], i)));
  return cells;
}
std::vector<std::string> index_header(const std::string& prefix = "") {
  std::vector<std::string> h;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 5; ++i) h.push_back(prefix + kIndexNames[i] + "_" + channel_name(c));
  return h;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Trace rows inside [t0, t1] only.
Trace window(const Trace& t, double t0, double t1) {
  Trace out;
  for (const auto& row : t)
    if (row.t_s >= t0 - 1e-12 && row.t_s <= t1 + 1e-12) out.push_back(row);
  return out;
}

// ζ_d, ζ̇_d and the body-frame reference velocity ν_d = J(ψ_d)ᵀ ζ̇_d, every `every` steps.
std::string reference_csv(const Scenario& s, int every) {
  CsvWriter w({"t_s", "x_ref_m", "y_ref_m", "psi_ref_rad", "xdot_ref_mps", "ydot_ref_mps", "psidot_ref_radps",
               "u_ref_mps", "v_ref_mps", "r_ref_radps"});
  for (long n = 0; n <= s.steps(); n += every) {
    const double t = static_cast<double>(n) * s.step_s;
    const Reference::Sample r = s.reference.at(t);
    const double c = std::cos(r.pose[2]), sn = std::sin(r.pose[2]);
    w.row({num(t), num(r.pose[0]), num(r.pose[1]), num(r.pose[2]), num(r.rate[0]), num(r.rate[1]), num(r.rate[2]),
           num(c * r.rate[0] + sn * r.rate[1]), num(-sn * r.rate[0] + c * r.rate[1]), num(r.rate[2])});
  }
  return w.text();
}

struct Moments {
  double mean = 0, stddev = 0, min = 0, max = 0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  m.min = *std::min_element(v.begin(), v.end());
  m.max = *std::max_element(v.begin(), v.end());
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.stddev = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

// 7 significant digits: enough for plots, a third of the round-trip size.
std::string g7(double x) {
  if (x != x) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return buf;
}

double rel_dev(double ours, double paper) { return paper != 0 ? (ours - paper) / paper : std::nan(""); }
double improvement_pct(double baseline, double fsmc) { return 100.0 * (baseline - fsmc) / baseline; }

// The FSMC scheduler study (docs/model.md, "Scheduler variants"): each variant re-tuned by
// the same PSO (settings, budget, seed) as FSMC-PSO, then the committed-style θ of
// FSMC-PSO and the re-tuned θ rolled out under the variant with a trace at every step:
// ITAE sum, chattering, and the limit-cycle statistics of the first 2 s.
void run_scheduler_study(const ReproduceOptions& o, const Scenario& scenario, const json& fsmc_tuning,
                         const Log& log, json* info) {
  constexpr double kEarly_s = 2.0;
  const ControllerFamily fsmc = parse_family("fsmc");
  const fs::path out = o.out_dir;
  const std::vector<SchedulerVariant>& variants = scheduler_variants();
  const int n = static_cast<int>(variants.size());
  std::vector<Scenario> sc(n, scenario);
  std::vector<std::string> dirs(n);
  std::vector<std::optional<json>> reusable(n);
  for (int i = 0; i < n; ++i) {
    apply_scenario_overrides(&sc[i], variants[i].overrides);
    if (scenario_to_json(sc[i]) == scenario_to_json(scenario)) {
      dirs[i] = tuning_dir_name(fsmc);  // today's scheduler: the FSMC-PSO tuning itself
      continue;
    }
    dirs[i] = tuning_dir_name(fsmc) + "-" + variants[i].id;
    reusable[i] = reusable_tuning(o, tuning_request(o, sc[i], fsmc), dirs[i]);  // refused before any tuning
  }
  std::vector<json> tuned(n);
  json reused = json::array(), wall = json::object();
  for (int i = 0; i < n; ++i) {
    if (dirs[i] == tuning_dir_name(fsmc)) {
      tuned[i] = fsmc_tuning;
    } else if (reusable[i]) {
      tuned[i] = *reusable[i];
      reused.push_back(dirs[i]);
    } else {
      log.stage("PSO tuning of FSMC-PSO with the " + variants[i].id + " scheduler (" +
                std::to_string(o.effective_budget()) + " evaluations)");
      tuned[i] = tune(o, tuning_request(o, sc[i], fsmc), dirs[i]);
    }
    wall[variants[i].id] = tuned[i]["wall_time_s"];
  }

  // Rollouts: variant i with θ of FSMC-PSO (job 2i) and with its own re-tuned θ (job 2i + 1).
  struct Row {
    Indices<double> indices;
    LimitCycleStats whole, early;
  };
  const Eigen::VectorXd theta_fsmc_pso = from_json(fsmc_tuning["params"]);
  std::vector<Row> rows(2 * n);
  parallel_for(2 * n, o.threads, [&](int job) {
    const int i = job / 2;
    const bool retuned = job % 2 == 1;
    Trace trace;
    rows[job].indices = simulate(fsmc, sc[i], retuned ? from_json(tuned[i]["params"]) : theta_fsmc_pso, &trace, 1);
    rows[job].whole = limit_cycle_stats(trace, kEarly_s);
    const Trace early = window(trace, 0.0, kEarly_s);
    rows[job].early = limit_cycle_stats(early, kEarly_s);
    write_file_atomically(out / "traces" / ("scheduler_" + variants[i].id + (retuned ? "" : "_fsmc-pso") + ".csv"),
                          trace_to_csv(early));
  });

  std::vector<std::string> header = {"variant", "overrides", "theta", "tuning_dir", "itae_sum",
                                     "found_cost", "chattering_stages_N", "chattering_samples_N", "chattering_first_2s_N",
                                     "chattering_first_2s_fraction"};
  for (int c = 0; c < 3; ++c) {
    const std::string ch = channel_name(c);
    for (const char* col : {"s_flips_per_s_", "s_flips_per_s_first_2s_", "dlambda_mean_first_2s_",
                            "dlambda_max_first_2s_", "dlambda_alternation_first_2s_", "dk_mean_first_2s_",
                            "dk_max_first_2s_"})
      header.push_back(col + ch);
  }
  CsvWriter w(header);
  for (int job = 0; job < 2 * n; ++job) {
    const int i = job / 2;
    const bool retuned = job % 2 == 1;
    const Row& r = rows[job];
    std::string overrides;
    for (const std::string& a : variants[i].overrides) overrides += (overrides.empty() ? "" : " ") + a;
    std::vector<std::string> cells = {variants[i].id, overrides,
                                      retuned ? "retuned" : "fsmc-pso", retuned ? "tuning/" + dirs[i] : "tuning/fsmc-pso",
                                      num(r.indices.objective),
                                      retuned ? num(tuned[i]["best_cost"].get<double>()) : std::string(),
                                      num(r.indices.chattering_stages), num(r.indices.chattering_samples),
                                      num(r.whole.chattering_early_N),
                                      num(r.whole.chattering_early_fraction)};
    for (int c = 0; c < 3; ++c) {
      const ChannelLimitCycle& e = r.early.channel[c];
      for (double x : {r.whole.channel[c].surface_sign_flips_per_s, e.surface_sign_flips_per_s, e.lambda_step_mean,
                       e.lambda_step_max, e.lambda_step_alternation, e.k_step_mean, e.k_step_max})
        cells.push_back(num(x));
    }
    w.row(cells);
  }
  w.write(out / "scheduler_study.csv");

  json v = json::array();
  for (int i = 0; i < n; ++i)
    v.push_back({{"id", variants[i].id}, {"description", variants[i].description},
                 {"overrides", variants[i].overrides}, {"tuning_dir", "tuning/" + dirs[i]}});
  (*info)["scheduler_study"] = {{"variants", v}, {"reused_tunings", reused}, {"tuning_wall_time_s", wall},
                                {"early_s", kEarly_s}};
}

// The paper scenario with the thrust envelope and nothing else changed.
Scenario with_thrust_envelope(const Scenario& scenario) {
  Scenario s = scenario;
  apply_scenario_overrides(&s, thrust_envelope_overrides());
  validate_scenario(s);
  return s;
}

std::string thrust_dir_name(ControllerFamily f) { return tuning_dir_name(f) + "-thrust"; }

// The thrust-envelope study: the committed sets of the comparison (Table 3 SMC and our three
// PSO tunings) rolled out unchanged under the envelope, and SMC, STA and FSMC re-tuned under
// it by the same PSO (settings, budget, seed). Each row is also rolled out without the
// envelope, so the report can say what the envelope costs. `reusable` is decided before any
// tuning of the reproduction runs (a mismatching --resume is refused before any work).
void run_thrust_study(const ReproduceOptions& o, const Scenario& scenario, const std::vector<SetRun>& runs,
                      const std::vector<ControllerFamily>& families,
                      const std::vector<std::optional<json>>& reusable, const Log& log, json* info) {
  const Scenario enveloped = with_thrust_envelope(scenario);
  const int n_families = static_cast<int>(families.size());
  std::vector<json> tuned(n_families);
  json reused = json::array(), wall = json::object(), dirs = json::array();
  for (int i = 0; i < n_families; ++i) {
    const std::string dir = thrust_dir_name(families[i]);
    dirs.push_back("tuning/" + dir);
    if (reusable[i]) {
      tuned[i] = *reusable[i];
      reused.push_back(dir);
    } else {
      log.stage("PSO tuning of " + family_label(families[i]) + " under the thrust envelope (" +
                std::to_string(o.effective_budget()) + " evaluations)");
      tuned[i] = tune(o, tuning_request(o, enveloped, families[i]), dir);
    }
    wall[family_name(families[i])] = tuned[i]["wall_time_s"];
  }

  struct Row {
    std::string id, label, theta_kind, source;
    ControllerFamily family{};
    Eigen::VectorXd theta;
    double found_cost = std::nan("");
    Indices<double> enveloped, unlimited;
  };
  std::vector<Row> rows;
  auto add_row = [&](const std::string& id, const std::string& label, const std::string& kind,
                     const std::string& source, ControllerFamily family, const Eigen::VectorXd& theta) {
    Row r;
    r.id = id;
    r.label = label;
    r.theta_kind = kind;
    r.source = source;
    r.family = family;
    r.theta = theta;
    rows.push_back(std::move(r));
  };
  for (const char* id : {"paper-smc", "smc-pso", "sta-pso", "fsmc-pso"})
    for (const SetRun& r : runs)
      if (r.set->id == id)
        add_row(r.set->id, r.set->label, "committed", "params/" + r.set->id + ".json", r.set->family, r.theta);
  for (int i = 0; i < n_families; ++i) {
    std::string upper = family_name(families[i]);
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    add_row(thrust_dir_name(families[i]), upper + "-PSO (re-tuned under the envelope)", "retuned",
            "tuning/" + thrust_dir_name(families[i]), families[i], from_json(tuned[i]["params"]));
    rows.back().found_cost = tuned[i]["best_cost"].get<double>();
  }
  const int n = static_cast<int>(rows.size());
  parallel_for(2 * n, o.threads, [&](int job) {
    Row& r = rows[job / 2];
    if (job % 2 == 0)
      r.enveloped = simulate(r.family, enveloped, r.theta);
    else
      r.unlimited = simulate(r.family, scenario, r.theta);
  });

  // Rank by the ITAE sum under the envelope, a non-finite rollout last, ties in row order.
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  auto key = [&](int i) { return rows[i].enveloped.nonfinite || !std::isfinite(rows[i].enveloped.objective)
                                     ? INFINITY : rows[i].enveloped.objective; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> rank(n);
  for (int k = 0; k < n; ++k) rank[order[k]] = k + 1;

  CsvWriter w({"row", "label", "controller", "theta", "source", "ITAE_x", "ITAE_y", "ITAE_psi", "itae_sum",
               "found_cost", "itae_sum_unlimited", "peak_tau_surge_N", "peak_tau_sway_N", "peak_tau_yaw_Nm",
               "tau_max_surge_N", "tau_max_sway_N", "tau_max_yaw_Nm", "chattering_stages_N", "chattering_samples_N",
               "control_effort_stages_N2s", "nonfinite", "rank"});
  for (int i = 0; i < n; ++i) {
    const Row& r = rows[i];
    const Indices<double>& e = r.enveloped;
    w.row({r.id, r.label, family_name(r.family), r.theta_kind, r.source, num(e.channel[0].itae), num(e.channel[1].itae),
           num(e.channel[2].itae), num(e.objective), r.theta_kind == "retuned" ? num(r.found_cost) : std::string(),
           num(r.unlimited.objective), num(e.peak_abs_tau[0]), num(e.peak_abs_tau[1]), num(e.peak_abs_tau[2]),
           num(enveloped.disturbance.tau_max[0]), num(enveloped.disturbance.tau_max[1]),
           num(enveloped.disturbance.tau_max[2]), num(e.chattering_stages), num(e.chattering_samples),
           num(e.control_effort_stages), e.nonfinite ? "1" : "0", std::to_string(rank[i])});
  }
  w.write(o.out_dir / "thrust_envelope.csv");
  (*info)["thrust_envelope"] = {{"overrides", thrust_envelope_overrides()},
                                {"tau_max", {enveloped.disturbance.tau_max[0], enveloped.disturbance.tau_max[1],
                                             enveloped.disturbance.tau_max[2]}},
                                {"tuning_dirs", dirs},
                                {"reused_tunings", reused},
                                {"tuning_wall_time_s", wall}};
}

void run_study(const ReproduceOptions& o, json* run_info) {
  const Log log(o.quiet);
  Stopwatch total;
  json stages = json::object();
  const fs::path out = o.out_dir;

  const Scenario scenario = load_scenario(o.scenario_file, o.effective_overrides());
  validate_scenario(scenario);
  const auto& sets = reproduction_sets();

  // 1-2. Parameter sets: Table 3 as printed, and our three PSO tunings.
  json tunings = json::object();
  json reused = json::array();
  const std::vector<ControllerFamily> tuned = {parse_family("smc"), parse_family("sta"), parse_family("fsmc")};
  std::vector<std::optional<json>> reusable;  // decided before any tuning runs
  for (ControllerFamily f : tuned) reusable.push_back(reusable_tuning(o, tuning_request(o, scenario, f)));
  const Scenario enveloped = with_thrust_envelope(scenario);
  std::vector<std::optional<json>> thrust_reusable;
  for (ControllerFamily f : tuned)
    thrust_reusable.push_back(reusable_tuning(o, tuning_request(o, enveloped, f), thrust_dir_name(f)));
  for (std::size_t i = 0; i < tuned.size(); ++i) {
    const ControllerFamily f = tuned[i];
    Stopwatch sw;
    if (reusable[i]) {
      log.stage("reusing the finished " + family_label(f) + " run in " +
                (o.out_dir / "tuning" / tuning_dir_name(f)).string());
      tunings[family_name(f)] = *reusable[i];
      reused.push_back(family_name(f));
    } else {
      log.stage("PSO tuning of " + family_label(f) + " (" + std::to_string(o.effective_budget()) + " evaluations)");
      tunings[family_name(f)] = tune(o, tuning_request(o, scenario, f));
    }
    stages["tuning_" + family_name(f)] = sw.seconds();
  }

  std::vector<SetRun> runs;
  for (const auto& set : sets) {
    SetRun r{&set, set.ours ? from_json(tunings[family_name(set.family)]["params"])
                            : named_parameters(set.family, set.id), {}};
    write_params(out / "params" / (set.id + ".json"), set, scenario, r.theta);
    runs.push_back(std::move(r));
  }

  // 3. Nominal rollouts (Table 4), their traces, validated costs, bounds.
  Stopwatch sw_nominal;
  log.stage("nominal rollouts, traces and validated costs");
  const int n_sets = static_cast<int>(runs.size());
  std::vector<tuners::ValidatedCost> validated(n_sets);
  std::vector<double> clamped_sum(n_sets, std::nan(""));
  const double zoom_t0 = 0.5 * scenario.horizon_s;
  const double zoom_t1 = zoom_t0 + std::min(0.5, 0.25 * scenario.horizon_s);
  parallel_for(n_sets, o.threads, [&](int i) {
    SetRun& r = runs[i];
    Trace trace;
    r.nominal = simulate(r.set->family, scenario, r.theta, &trace, o.trace_every);
    write_file_atomically(out / "traces" / (r.set->id + ".csv"), trace_to_csv(trace));
    Trace fine;
    simulate(r.set->family, scenario, r.theta, &fine, 1);
    write_file_atomically(out / "traces" / (r.set->id + "_zoom.csv"), trace_to_csv(window(fine, zoom_t0, zoom_t1)));
    validated[i] = AuvObjective(r.set->family, scenario).validate(r.theta, 1);  // one job of this parallel loop
    const ParameterSpec spec = parameter_spec(r.set->family, scenario);
    const Eigen::VectorXd clamped = r.theta.cwiseMax(spec.lower).cwiseMin(spec.upper);
    clamped_sum[i] = simulate(r.set->family, scenario, clamped).objective;
  });
  write_file_atomically(out / "traces" / "reference.csv", reference_csv(scenario, o.trace_every));

  {
    CsvWriter t4({"set", "label", "controller", "column", "source", "params_file", "index", "channel", "ours", "paper",
                  "rel_dev"});
    for (const SetRun& r : runs)
      for (int i = 0; i < 5; ++i)
        for (int c = 0; c < 3; ++c) {
          const double ours = index_value(r.nominal.channel[c], i);
          const double theirs = paper_table4(r.set->column, kIndexNames[i], c).value_or(std::nan(""));
          t4.row({r.set->id, r.set->label, family_name(r.set->family), r.set->column,
                  r.set->ours ? "ours" : "table3", "params/" + r.set->id + ".json", kIndexNames[i], channel_name(c),
                  num(ours), num(theirs), num(rel_dev(ours, theirs))});
        }
    t4.write(out / "table4.csv");

    CsvWriter sc({"set", "label", "controller", "column", "source", "params_file", "itae_sum", "paper_itae_sum",
                  "found_cost", "validated_mean", "validated_stddev", "validated_min", "validated_max",
                  "validated_n", "itae_sum_clamped_to_bounds", "control_effort_stages_N2s", "chattering_stages_N",
                  "control_effort_samples_N2s", "chattering_samples_N", "peak_tau_surge_N", "peak_tau_sway_N",
                  "peak_tau_yaw_Nm", "nonfinite",
                  "tuning_wall_time_s", "tuning_evaluations", "tuning_termination"});
    for (int k = 0; k < n_sets; ++k) {
      const SetRun& r = runs[k];
      double paper_sum = 0;
      for (int c = 0; c < 3; ++c) paper_sum += paper_table4(r.set->column, "ITAE", c).value_or(std::nan(""));
      const json* tj = r.set->ours ? &tunings[family_name(r.set->family)] : nullptr;
      sc.row({r.set->id, r.set->label, family_name(r.set->family), r.set->column, r.set->ours ? "ours" : "table3",
              "params/" + r.set->id + ".json", num(r.nominal.objective), num(paper_sum),
              tj ? num((*tj)["best_cost"].get<double>()) : "", num(validated[k].mean), num(validated[k].stddev),
              num(validated[k].min), num(validated[k].max), std::to_string(validated[k].values.size()),
              num(clamped_sum[k]), num(r.nominal.control_effort_stages), num(r.nominal.chattering_stages),
              num(r.nominal.control_effort_samples), num(r.nominal.chattering_samples), num(r.nominal.peak_abs_tau[0]),
              num(r.nominal.peak_abs_tau[1]), num(r.nominal.peak_abs_tau[2]),
              r.nominal.nonfinite ? "1" : "0", tj ? num((*tj)["wall_time_s"].get<double>()) : "",
              tj ? std::to_string((*tj)["evaluations_used"].get<int>()) : "",
              tj ? (*tj)["termination_reason"].get<std::string>() : ""});
    }
    sc.write(out / "sets.csv");

    CsvWriter bc({"set", "parameter", "value", "lower", "upper", "outside"});
    for (const SetRun& r : runs) {
      const ParameterSpec spec = parameter_spec(r.set->family, scenario);
      for (int i = 0; i < spec.dimension(); ++i) {
        const bool outside = r.theta[i] < spec.lower[i] || r.theta[i] > spec.upper[i];
        bc.row({r.set->id, spec.names[i], num(r.theta[i]), num(spec.lower[i]), num(spec.upper[i]), outside ? "1" : "0"});
      }
    }
    bc.write(out / "bounds_check.csv");
  }
  stages["nominal"] = sw_nominal.seconds();

  // Improvement of FSMC-PSO (ours) over each baseline, as Table 4's lower half.
  {
    const SetRun* fsmc = nullptr;
    for (const SetRun& r : runs)
      if (r.set->id == "fsmc-pso") fsmc = &r;
    auto find = [&](const std::string& id) -> const SetRun& {
      for (const SetRun& r : runs)
        if (r.set->id == id) return r;
      throw std::logic_error("no set " + id);
    };
    const char* table3_ids[3] = {"paper-smc", "paper-smc-pso", "paper-sta-pso"};
    const char* ours_ids[3] = {"paper-smc", "smc-pso", "sta-pso"};
    CsvWriter w({"versus", "index", "channel", "paper_printed", "paper_recomputed", "ours_vs_table3",
                 "ours_vs_ours", "baseline_table3_set", "baseline_ours_set"});
    for (int b = 0; b < 3; ++b)
      for (int i = 0; i < 5; ++i)
        for (int c = 0; c < 3; ++c) {
          const double pf = *paper_table4("FSMC-PSO", kIndexNames[i], c);
          const double pb = *paper_table4(kBaselineColumns[b], kIndexNames[i], c);
          const double f = index_value(fsmc->nominal.channel[c], i);
          w.row({kBaselineColumns[b], kIndexNames[i], channel_name(c), num(kPaperImprovement[b][i][c]),
                 num(improvement_pct(pb, pf)),
                 num(improvement_pct(index_value(find(table3_ids[b]).nominal.channel[c], i), f)),
                 num(improvement_pct(index_value(find(ours_ids[b]).nominal.channel[c], i), f)), table3_ids[b],
                 ours_ids[b]});
        }
    w.write(out / "improvements.csv");
  }

  // 5a. The 20 s horizon (docs/paper_discrepancies.md (D9)).
  {
    Stopwatch sw;
    log.stage("20 s horizon comparison");
    Scenario s20 = scenario;
    s20.horizon_s = 20.0;
    validate_scenario(s20);
    std::vector<Indices<double>> r20(n_sets);
    parallel_for(n_sets, o.threads, [&](int k) { r20[k] = simulate(runs[k].set->family, s20, runs[k].theta); });
    CsvWriter w({"set", "label", "column", "index", "channel", "ours_full_horizon", "ours_20s", "paper",
                 "rel_dev_full_horizon", "rel_dev_20s"});
    for (int k = 0; k < n_sets; ++k)
      for (int i = 0; i < 5; ++i)
        for (int c = 0; c < 3; ++c) {
          const double full = index_value(runs[k].nominal.channel[c], i);
          const double t20 = index_value(r20[k].channel[c], i);
          const double theirs = paper_table4(runs[k].set->column, kIndexNames[i], c).value_or(std::nan(""));
          w.row({runs[k].set->id, runs[k].set->label, runs[k].set->column, kIndexNames[i], channel_name(c), num(full),
                 num(t20), num(theirs), num(rel_dev(full, theirs)), num(rel_dev(t20, theirs))});
        }
    w.write(out / "horizon_20s.csv");
    stages["horizon_20s"] = sw.seconds();
  }

  // 5b. Step refinement (docs/paper_discrepancies.md, observed property): every set at h = 1e-3 … 1e-5 s.
  {
    Stopwatch sw;
    log.stage("step-refinement study (h = 1e-3 ... 1e-5 s)");
    const int n_steps = 4;
    std::vector<Indices<double>> res(n_sets * n_steps);
    std::vector<double> wall(n_sets * n_steps, 0.0);
    std::vector<std::string> skipped(n_sets * n_steps);
    parallel_for(n_sets * n_steps, o.threads, [&](int job) {
      const int k = job / n_steps, h = job % n_steps;
      Scenario s = scenario;
      s.step_s = kStepStudy_s[h];
      try {
        validate_scenario(s);
      } catch (const std::invalid_argument& e) {
        skipped[job] = e.what();
        return;
      }
      Stopwatch one;
      res[job] = simulate(runs[k].set->family, s, runs[k].theta);
      wall[job] = one.seconds();
    });
    CsvWriter w(concat({"set", "label", "step_s", "steps", "itae_sum", "ITAE_x", "ITAE_y", "ITAE_psi", "RMSE_y",
                        "chattering_stages_N", "chattering_samples_N", "wall_time_s"}, {}));
    for (int job = 0; job < n_sets * n_steps; ++job) {
      const int k = job / n_steps, h = job % n_steps;
      if (!skipped[job].empty()) continue;
      const Indices<double>& r = res[job];
      w.row({runs[k].set->id, runs[k].set->label, num(kStepStudy_s[h]), std::to_string(r.steps_completed),
             num(r.objective), num(r.channel[0].itae), num(r.channel[1].itae), num(r.channel[2].itae),
             num(r.channel[1].rmse), num(r.chattering_stages), num(r.chattering_samples), num(wall[job])});
    }
    w.write(out / "step_refinement.csv");
    stages["step_refinement"] = sw.seconds();
  }

  // docs/paper_discrepancies.md (D4): the printed integral surface with the Table 3 SMC gains.
  {
    CsvWriter w(concat({"surface", "itae_sum", "final_abs_error_x_m", "final_abs_error_y_m", "final_abs_error_psi_rad",
                        "mean_abs_error_y_last_quarter_m"},
                       index_header()));
    for (SurfaceKind kind : {SurfaceKind::kProportional, SurfaceKind::kIntegral}) {
      Scenario s = scenario;
      s.surface = kind;
      Trace tr;
      const Indices<double> r = simulate(parse_family("smc"), s, named_parameters(parse_family("smc"), "paper-smc"),
                                         &tr, o.trace_every);
      const TraceRow& last = tr.back();
      double sum = 0;
      int n = 0;
      for (const auto& row : tr)
        if (row.t_s >= 0.75 * s.horizon_s) {
          sum += std::abs(row.pose[1] - row.pose_ref[1]);
          ++n;
        }
      w.row(concat({kind == SurfaceKind::kIntegral ? "integral" : "proportional", num(r.objective),
                    num(std::abs(last.pose[0] - last.pose_ref[0])), num(std::abs(last.pose[1] - last.pose_ref[1])),
                    num(std::abs(last.pose[2] - last.pose_ref[2])), num(n ? sum / n : std::nan(""))},
                   index_cells(r)));
      if (kind == SurfaceKind::kIntegral)
        write_file_atomically(out / "traces" / "paper-smc_integral_surface.csv", trace_to_csv(tr));
    }
    w.write(out / "integral_surface.csv");
  }

  // 4. Robustness (Fig. 14): every set × d1..d6 × seeds 1..n.
  {
    Stopwatch sw;
    const auto& levels = robustness_levels();
    const int n_levels = static_cast<int>(levels.size()), n_seeds = o.robustness_seeds;
    log.stage("robustness study: " + std::to_string(n_sets) + " controllers x " + std::to_string(n_levels) +
              " levels x " + std::to_string(n_seeds) + " seeds");
    const int n_jobs = n_sets * n_levels * n_seeds;
    std::vector<Indices<double>> res(n_jobs);
    const int path_every = std::max(1, static_cast<int>(std::lround(0.05 / scenario.step_s)));
    std::vector<Trace> paths(n_sets * n_levels);
    parallel_for(n_jobs, o.threads, [&](int job) {
      const int k = job / (n_levels * n_seeds), l = (job / n_seeds) % n_levels, sd = job % n_seeds;
      Scenario s = scenario;
      s.disturbance.level = levels[l];
      s.disturbance.seed = static_cast<std::uint64_t>(sd + 1);
      res[job] = simulate(runs[k].set->family, s, runs[k].theta, sd == 0 ? &paths[k * n_levels + l] : nullptr,
                          path_every);
    });
    CsvWriter all(concat({"set", "label", "level", "seed", "itae_sum", "control_effort_stages_N2s",
                          "chattering_stages_N", "control_effort_samples_N2s", "chattering_samples_N", "nonfinite"},
                         index_header()));
    for (int job = 0; job < n_jobs; ++job) {
      const int k = job / (n_levels * n_seeds), l = (job / n_seeds) % n_levels, sd = job % n_seeds;
      const Indices<double>& r = res[job];
      all.row(concat({runs[k].set->id, runs[k].set->label, num(levels[l]), std::to_string(sd + 1), num(r.objective),
                      num(r.control_effort_stages), num(r.chattering_stages), num(r.control_effort_samples),
                      num(r.chattering_samples), r.nonfinite ? "1" : "0"},
                     index_cells(r)));
    }
    all.write(out / "robustness_runs.csv");

    const std::vector<std::pair<std::string, std::function<double(const Indices<double>&)>>> metrics = {
        {"itae_sum", [](const Indices<double>& r) { return r.objective; }},
        {"IAE_sum", [](const Indices<double>& r) { return r.channel[0].iae + r.channel[1].iae + r.channel[2].iae; }},
        {"RMSE_x", [](const Indices<double>& r) { return r.channel[0].rmse; }},
        {"RMSE_y", [](const Indices<double>& r) { return r.channel[1].rmse; }},
        {"RMSE_psi", [](const Indices<double>& r) { return r.channel[2].rmse; }},
        {"chattering_stages_N", [](const Indices<double>& r) { return r.chattering_stages; }},
        {"chattering_samples_N", [](const Indices<double>& r) { return r.chattering_samples; }},
    };
    std::vector<std::string> header = {"set", "label", "level", "seeds", "nonfinite"};
    for (const auto& m : metrics)
      for (const char* st : {"mean", "stddev", "min", "max"}) header.push_back(m.first + "_" + st);
    CsvWriter summary(header);
    for (int k = 0; k < n_sets; ++k)
      for (int l = 0; l < n_levels; ++l) {
        std::vector<std::string> row = {runs[k].set->id, runs[k].set->label, num(levels[l]), std::to_string(n_seeds)};
        int nonfinite = 0;
        for (int sd = 0; sd < n_seeds; ++sd) nonfinite += res[(k * n_levels + l) * n_seeds + sd].nonfinite;
        row.push_back(std::to_string(nonfinite));
        for (const auto& m : metrics) {
          std::vector<double> v;
          for (int sd = 0; sd < n_seeds; ++sd) v.push_back(m.second(res[(k * n_levels + l) * n_seeds + sd]));
          const Moments mo = moments(v);
          for (double x : {mo.mean, mo.stddev, mo.min, mo.max}) row.push_back(num(x));
        }
        summary.row(row);
      }
    summary.write(out / "robustness_summary.csv");

    // xy paths under each level, seed 1 (Fig. 14 a-d).
    for (int k = 0; k < n_sets; ++k) {
      std::vector<std::string> h = {"t_s", "x_ref_m", "y_ref_m"};
      for (int l = 0; l < n_levels; ++l) {
        h.push_back("x_d" + std::to_string(l + 1));
        h.push_back("y_d" + std::to_string(l + 1));
      }
      CsvWriter w(h);
      const std::size_t rows = paths[k * n_levels].size();
      for (std::size_t i = 0; i < rows; ++i) {
        const TraceRow& base = paths[k * n_levels][i];
        std::vector<std::string> row = {g7(base.t_s), g7(base.pose_ref[0]), g7(base.pose_ref[1])};
        for (int l = 0; l < n_levels; ++l) {
          const Trace& p = paths[k * n_levels + l];
          const bool have = i < p.size();  // a diverged run ends early
          row.push_back(have ? g7(p[i].pose[0]) : "");
          row.push_back(have ? g7(p[i].pose[1]) : "");
        }
        w.row(row);
      }
      w.write(out / "robust_paths" / (runs[k].set->id + ".csv"));
    }
    stages["robustness"] = sw.seconds();
  }

  // Fig. 5 data: best cost after each PSO iteration.
  {
    const json& a = tunings["smc"]["iteration_best_cost"];
    const json& b = tunings["sta"]["iteration_best_cost"];
    const json& c = tunings["fsmc"]["iteration_best_cost"];
    const std::size_t n = std::max({a.size(), b.size(), c.size()});
    CsvWriter w({"iteration", "smc_pso", "sta_pso", "fsmc_pso"});
    auto at = [](const json& v, std::size_t i) { return i < v.size() ? num(v[i].get<double>()) : std::string(); };
    for (std::size_t i = 0; i < n; ++i) w.row({std::to_string(i + 1), at(a, i), at(b, i), at(c, i)});
    w.write(out / "fig05_pso_convergence.csv");
  }

  json& ri = *run_info;
  {
    Stopwatch sw;
    run_scheduler_study(o, scenario, tunings["fsmc"], log, &ri);
    stages["scheduler_study"] = sw.seconds();
  }
  {
    Stopwatch sw;
    run_thrust_study(o, scenario, runs, tuned, thrust_reusable, log, &ri);
    stages["thrust_envelope"] = sw.seconds();
  }
  ri["format"] = 1;
  ri["command_line"] = o.command_line;
  ri["quick"] = o.quick;
  ri["budget"] = o.effective_budget();
  ri["pso"] = {{"swarm_size", 50}, {"iterations_configured", 100},
               {"iterations_run", (o.effective_budget() + 49) / 50}, {"inertia", 0.72}, {"c1", 1.5}, {"c2", 1.5},
               {"velocity_clamp_fraction", 0.2}};
  ri["seed"] = o.seed;
  ri["threads"] = o.threads;
  ri["robustness"] = {{"levels", robustness_levels()}, {"seeds", o.robustness_seeds}};
  ri["trace_every"] = o.trace_every;
  ri["zoom_window_s"] = {zoom_t0, zoom_t1};
  ri["scenario_file"] = o.scenario_file;
  ri["overrides"] = o.effective_overrides();
  ri["scenario"] = scenario_to_json(scenario);
  ri["reused_tunings"] = reused;
  ri["tuning_wall_time_s"] = {{"smc", tunings["smc"]["wall_time_s"]}, {"sta", tunings["sta"]["wall_time_s"]},
                              {"fsmc", tunings["fsmc"]["wall_time_s"]}};
  ri["stages_s"] = stages;
  ri["compute_wall_time_s"] = total.seconds();
  ri["machine"] = {{"cpu", cpu_model()}, {"hardware_threads", static_cast<int>(std::thread::hardware_concurrency())}};
  ri["finished_utc"] = utc_now();
}

}  // namespace

int run_reproduction(const ReproduceOptions& options) {
  options.validate();
  if (options.report_only) {
    if (!fs::exists(options.out_dir / "run.json"))
      throw std::invalid_argument("--report-only: '" + (options.out_dir / "run.json").string() +
                                  "' not found (run the reproduction first)");
    const DirectoryLock lock(options.out_dir, "reproduce");
    if (options.build_report) options.build_report(options.out_dir, true);
    return 0;
  }
  // Bad input is reported before any work or any file.
  validate_scenario(load_scenario(options.scenario_file, options.effective_overrides()));
  ReproduceOptions o = options;
  std::unique_ptr<DirectoryLock> lock;  // one reproduction at a time per directory
  if (o.out_dir.empty()) {
    o.out_dir = claim_default_output_dir("reproduce");
    lock = std::make_unique<DirectoryLock>(o.out_dir, "reproduce");
  } else {
    check_output_dir(o.out_dir, true, false);  // a file in the way
    check_writable(o.out_dir);
    lock = std::make_unique<DirectoryLock>(o.out_dir, "reproduce");
    check_output_dir(o.out_dir, o.resume, o.force);  // read under the lock
    if (o.force) remove_owned_entries(o.out_dir, kReproduceOutputs);
  }
  check_writable(o.out_dir);
  Stopwatch total;
  json run_info;
  const double load_start = load_average_1min();
  run_study(o, &run_info);
  run_info["load_average_start"] = load_start;
  run_info["load_average_end"] = load_average_1min();
  write_file_atomically(o.out_dir / "run.json", run_info.dump(2) + "\n");
  Stopwatch sw_report;
  if (o.build_report) o.build_report(o.out_dir, true);
  run_info["stages_s"]["report_and_plots"] = sw_report.seconds();
  run_info["total_wall_time_s"] = total.seconds();
  run_info["load_average_end"] = load_average_1min();
  write_file_atomically(o.out_dir / "run.json", run_info.dump(2) + "\n");
  if (o.build_report) o.build_report(o.out_dir, false);  // the report states the final wall time
  std::printf("reproduction written to %s (%.1f s)\n", (o.out_dir / "reproduction.md").string().c_str(),
              run_info["total_wall_time_s"].get<double>());
  return 0;
}

}  // namespace auvtune
