// The tuner tournament's plan and its on-disk state (`auvtune compare`).
//
// Layout of DIR (every file is written atomically, each run as it completes):
//   DIR/runs/<controller>/<tuner_dir>/seed-<k>/   one run: summary.json + trace.csv +
//       best_so_far.csv (eval,wall_time_s,value,best_so_far at every improvement and at
//       the last evaluation), or failed.json {"message": ...} if the run threw / crashed.
//       <tuner_dir> is the registry name with ':' replaced by '_' (nlopt_LN_BOBYQA).
//   DIR/tables/    every table that does not depend on timing: byte-identical between an
//                  uninterrupted compare and an interrupted one finished with --resume.
//   DIR/wall/      everything measured in wall seconds (depends on the machine and load).
//   DIR/ioh/       IOHprofiler-format logs (one folder per tuner) for IOHanalyzer.
//   DIR/plots/     PNGs (gnuplot), each with its .gp script and drawn from tables/ or wall/.
//   DIR/compare.md the report.
//
// Deterministic tuners (TunerInfo::stochastic == false) give the same result for every
// seed, so they are run once (seed 1) and that one run stands for every seed in the
// rankings; the tables say so ("deterministic", runs = 1).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/scenario.hpp"
#include "experiments/tuning_run.hpp"
#include "objectives/objective_spec.hpp"
#include "tuners/objective.hpp"

namespace auvtune {

struct CompareConfig {
  std::vector<ControllerFamily> controllers;
  std::vector<std::string> tuners;     // registry names, in table order
  int seeds = 10;                      // seeds 1..seeds for stochastic tuners
  int budget = 5000;
  Scenario scenario;
  std::string scenario_file;           // as given (for the report)
  std::vector<std::string> overrides;  // --set, as given (for the report and workers)
  std::filesystem::path out_dir;
  // --report-only runs nothing: it also reads runs made before runs carried a run key
  // (a run with a different key is still refused).
  bool accept_unkeyed_runs = false;
  // Tuners of config.tuners that are not auvtune's: their runs were made elsewhere (a
  // Python optimiser through auvtune.Run, docs/python.md) and brought in by `--include`;
  // compare never runs them, and treats them as stochastic (one run per seed).
  std::vector<std::string> included_tuners;
  // A tournament on one suite problem (`compare --problem`, and each problem of `compare
  // --suite`): its id and instance, its objective (objectives/objective_spec.hpp; the
  // default: the ITAE sum of `scenario`), and its committed reference value f_ref, from
  // which the targets are set (f_ref · (1 + ε)); without one, the best found is used and the
  // report says so.
  std::string problem;
  int instance = 0;
  ObjectiveSpec objective;
  std::optional<double> f_ref;
  std::string f_ref_source;  // how f_ref was found, for the report
  // `--early-abandoning` (TuningRequest::early_abandoning): the same runs, faster; their
  // traces mark lower bounds, and their run keys say so (a resume must give it too).
  bool early_abandoning = false;
  // Test hooks (hidden options): the run "<controller>/<tuner>/<seed>" throws / aborts.
  std::string fail_run, crash_run;
};

struct RunSpec {
  ControllerFamily family;
  std::string tuner;
  int seed = 1;
  bool deterministic = false;
  std::string id() const;  // "smc/pso/3"
};

std::string tuner_dir_name(const std::string& tuner);

// Whether `tuner` came in by --include (CompareConfig::included_tuners).
bool is_included(const CompareConfig& config, const std::string& tuner);
// TunerInfo::stochastic for auvtune's tuners, true for included ones.
bool is_stochastic(const CompareConfig& config, const std::string& tuner);

// `compare --include DIR`: DIR is one run directory (summary.json + trace.csv) of a tuner
// that is not auvtune's, written by auvtune.Run (or any writer of the same files). Checks
// that its controller is in the tournament, its seed in 1..seeds, and its run key equal to
// the one this tournament gives that (controller, tuner, seed) — same scenario, budget and
// code version — then copies it to its place run_dir(config, run) (staged: whole or not at
// all, replacing what was there) and adds its tuner to config->tuners and
// config->included_tuners. Throws std::invalid_argument naming DIR and the offending field.
void check_included_run(const CompareConfig& config, const std::filesystem::path& dir, RunSpec* run);
void include_run(CompareConfig* config, const std::filesystem::path& dir);

// --resume / --report-only: the included tuners that DIR/compare.json records, added to
// config->tuners and config->included_tuners (their runs are already in DIR/runs).
void restore_included_tuners(CompareConfig* config);
std::filesystem::path run_dir(const CompareConfig& config, const RunSpec& run);

// Every run of the tournament in a fixed order: seed-major (seed 1 of every controller and
// tuner first), so that a partial tournament holds whole seeds.
std::vector<RunSpec> plan_runs(const CompareConfig& config);

// The tuning request of one run of the tournament, and its run key (run_store.hpp).
TuningRequest request_of(const CompareConfig& config, const RunSpec& run);
nlohmann::json run_key_of(const CompareConfig& config, const RunSpec& run);

enum class RunState { kPending, kFinished, kFailed };
// Finished: summary.json exists; failed: failed.json exists. Throws std::invalid_argument
// naming the first differing field if the run on disk was made with another run key
// (another scenario, budget, seed, tuner options, code version, ...): a --resume into a
// directory of another tournament. A summary.json or failed.json that is not valid JSON
// makes the run pending (it is done again) and, if `unreadable` is given, says which
// file and why there.
RunState run_state(const CompareConfig& config, const RunSpec& run, std::string* unreadable = nullptr);

// DIR/compare.json: the settings every run of the tournament shares (format, code
// version, budget, the resolved scenario), plus the lists it was last run with.
// check_tournament throws std::invalid_argument naming the first differing field.
void check_tournament(const CompareConfig& config);
void write_tournament(const CompareConfig& config);

// Executes one run in this process and writes its directory (summary.json, trace.csv,
// best_so_far.csv, or failed.json if it throws). Never throws for a failing run.
// Returns true if the run succeeded. A non-empty `expected_fingerprint` (what the parent
// planned) must equal the run's own, else the run fails. With a `broker`, the run's
// evaluations are batched with those of the other runs of its group (same result).
bool execute_run(const CompareConfig& config, const RunSpec& run, const std::string& expected_fingerprint = "",
                 tuners::EvaluationBroker::Member* broker = nullptr);

// failed.json with `message`.
void write_failed(const CompareConfig& config, const RunSpec& run, const std::string& message);


// What the report reads back from a run directory.
struct RunRecord {
  RunSpec spec;
  bool failed = false;
  std::string message;                // failed.json's message, or the termination reason
  double found_cost = 0.0;            // best_cost
  double validated_mean = 0.0, validated_stddev = 0.0;
  int evaluations_used = 0;
  double wall_time_s = 0.0;
  std::vector<double> best_theta;
  // best_so_far.csv
  std::vector<int> eval;
  std::vector<double> time_s, value, best;
};
// Reads it (pending runs are not records: std::nullopt).
std::optional<RunRecord> load_run(const CompareConfig& config, const RunSpec& run);

}  // namespace auvtune
