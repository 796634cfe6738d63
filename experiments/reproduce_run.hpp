// `auvtune reproduce`: the paper's experiment end to end. Two stages, so the
// report can always be rebuilt from the files alone (ARCHITECTURE.md):
//   1. run_reproduction() computes and writes data — parameter sets (JSON), PSO runs
//      (summary.json + trace.csv), Table 4 rebuilt, the improvement table, the 20 s and
//      step-refinement studies, the robustness grid, traces — into DIR as CSV/JSON;
//   2. build_reproduction_report() (report_reproduction.hpp) draws the figures from those
//      CSV files and writes DIR/reproduction.md from the CSV/JSON in DIR.
// Every file is written atomically (complete or absent).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"

namespace auvtune {

struct ReproduceOptions {
  // Builds the report from the files in `dir` (reports/report_reproduction.hpp; the CLI
  // passes build_reproduction_report). Experiments write data; reports are a layer above.
  std::function<void(const std::filesystem::path& dir, bool render_plots)> build_report;
  std::filesystem::path out_dir;  // empty: a new runs/reproduce-<UTC time>
  bool quick = false;          // smaller PSO budget (and says so in the report)
  int budget = -1;             // PSO evaluations per tuning; -1: 5000 (quick: 500)
  int threads = 2;             // population / study evaluation threads (results do not depend on it)
  std::uint64_t seed = 1;      // PSO seed (the same for the three tunings)
  int robustness_seeds = 10;   // disturbance seeds per (controller, level), seeds 1..n
  int trace_every = 20;        // trace one sample every n steps for the time plots
  double horizon_s = -1.0;     // > 0: override the scenario horizon (tests, quick looks); -1: keep
  std::string scenario_file;   // as `simulate --scenario`
  std::vector<std::string> overrides;  // as `simulate --set`
  bool resume = false;         // reuse the finished PSO runs in out_dir made with the same run key
  bool force = false;          // replace what an earlier reproduction wrote into out_dir
  bool quiet = false;          // no progress output on the terminal
  bool report_only = false;    // only rebuild figures + reproduction.md from DIR
  std::string command_line;    // recorded in run.json and the report

  // Throws std::invalid_argument naming the bad value.
  void validate() const;
  int effective_budget() const { return budget > 0 ? budget : (quick ? 500 : 5000); }
  // The scenario overrides actually applied (the user's, then the horizon override).
  std::vector<std::string> effective_overrides() const;
};

// One parameter set of the reproduction: a Table 3 set of the paper or one of our PSO runs.
struct ReproductionSet {
  std::string id;            // "paper-smc", ..., "fsmc-pso"; also params/<id>.json
  std::string label;         // "SMC (Table 3)", "FSMC-PSO (ours)"
  ControllerFamily family;
  std::string column;        // the Table 4 column: "SMC", "SMC-PSO", "STA-PSO", "FSMC-PSO"
  bool ours;                 // tuned by this run's PSO (else: printed in the paper)
};
const std::vector<ReproductionSet>& reproduction_sets();

// One FSMC scheduler variant of the scheduler study (docs/model.md, "Scheduler variants"):
// scenario overrides applied on top of the reproduction's scenario. Each variant sets every
// scheduler key, so the variants do not inherit a --set fuzzy.sdot of the user.
struct SchedulerVariant {
  std::string id;           // "difference", ...; traces/scheduler_<id>*.csv, tuning/fsmc-pso-<id>
  std::string description;  // one line for the report
  std::vector<std::string> overrides;
};
const std::vector<SchedulerVariant>& scheduler_variants();

// The thrust-envelope study: the scenario overrides that add the realistic suite's thrust
// envelope (suites/realistic.toml: |τ| ≤ 1000 N surge, 1000 N sway, 300 N·m yaw, by
// saturation) and nothing else. The committed sets are re-simulated under it, and SMC, STA
// and FSMC re-tuned by the same PSO into tuning/<family>-pso-thrust (thrust_envelope.csv).
const std::vector<std::string>& thrust_envelope_overrides();

// The robustness study's disturbance levels d1..d6 (docs/model.md), N or N·m per unit normal.
const std::vector<double>& robustness_levels();

// Runs stage 1 (unless report_only) and stage 2. Returns the process exit code (0).
// Throws std::invalid_argument for bad input (exit 2) and std::runtime_error for failures.
int run_reproduction(const ReproduceOptions& options);

}  // namespace auvtune
