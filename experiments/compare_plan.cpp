#include "experiments/compare_plan.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "experiments/json_numbers.hpp"
#include "experiments/run_store.hpp"
#include "experiments/tuning_run.hpp"
#include "objectives/auv_objective.hpp"
#include "tuners/trace.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune {

std::string RunSpec::id() const { return family_name(family) + "/" + tuner + "/" + std::to_string(seed); }

std::string tuner_dir_name(const std::string& tuner) {
  std::string out = tuner;
  for (char& c : out)
    if (c == ':' || c == '/') c = '_';
  return out;
}

bool is_included(const CompareConfig& config, const std::string& tuner) {
  return std::find(config.included_tuners.begin(), config.included_tuners.end(), tuner) != config.included_tuners.end();
}

bool is_stochastic(const CompareConfig& config, const std::string& tuner) {
  return is_included(config, tuner) || tuners::tuner_info(tuner).stochastic;
}

std::filesystem::path run_dir(const CompareConfig& config, const RunSpec& run) {
  return config.out_dir / "runs" / family_name(run.family) / tuner_dir_name(run.tuner) /
         ("seed-" + std::to_string(run.seed));
}

std::vector<RunSpec> plan_runs(const CompareConfig& config) {
  std::vector<RunSpec> out;
  for (int seed = 1; seed <= config.seeds; ++seed)
    for (ControllerFamily family : config.controllers)
      for (const std::string& tuner : config.tuners) {
        const bool deterministic = !is_stochastic(config, tuner);
        if (deterministic && seed > 1) continue;
        out.push_back({family, tuner, seed, deterministic});
      }
  return out;
}

TuningRequest request_of(const CompareConfig& config, const RunSpec& run) {
  TuningRequest r;
  r.family = run.family;
  r.scenario = config.scenario;
  r.problem = config.problem;
  r.instance = config.instance;
  r.objective = config.objective;
  r.tuner = run.tuner;
  r.budget = config.budget;
  r.seed = static_cast<std::uint64_t>(run.seed);
  r.threads = 1;  // one run per process/rank; population tuners still use SIMD lanes
  r.validate = true;
  r.early_abandoning = config.early_abandoning;
  return r;
}

namespace {

// eval,wall_time_s,value,best_so_far at each improvement of best-so-far and at the last row.
std::string best_so_far_csv(const std::vector<int>& eval, const std::vector<double>& time_s,
                            const std::vector<double>& value, const std::vector<double>& best) {
  std::ostringstream os;
  os << "eval,wall_time_s,value,best_so_far\n";
  double last = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < eval.size(); ++i) {
    if (best[i] < last || i + 1 == eval.size()) {
      os << eval[i] << ',' << tuners::format_double(time_s[i]) << ',' << tuners::format_double(value[i]) << ','
         << tuners::format_double(best[i]) << '\n';
      last = best[i];
    }
  }
  return os.str();
}

// Reads the first four columns (eval, wall_time_s, value, best_so_far) of a trace.csv or
// best_so_far.csv.
void read_progress(const std::filesystem::path& path, RunRecord* r) {
  const CsvTable t = CsvTable::read(path);
  for (std::size_t row = 0; row < t.size(); ++row) {
    r->eval.push_back(static_cast<int>(t.number(row, "eval")));
    r->time_s.push_back(t.number(row, "wall_time_s"));
    r->value.push_back(t.number(row, "value"));
    r->best.push_back(t.number(row, "best_so_far"));
  }
}

}  // namespace

nlohmann::json run_key_of(const CompareConfig& config, const RunSpec& run) { return run_key(request_of(config, run)); }

namespace {

// Throws std::invalid_argument unless `j` (a summary.json or failed.json) was made with
// the run key this compare asks for.
void check_run_key(const CompareConfig& config, const RunSpec& run, const std::filesystem::path& file,
                   const nlohmann::json& j) {
  const nlohmann::json wanted = run_key_of(config, run);
  const std::string hint = " (use another --out)";
  if (!j.contains("run_key") && config.accept_unkeyed_runs) return;
  if (!j.contains("run_key"))
    throw std::invalid_argument("run " + run.id() + " in " + file.string() +
                                " has no run key (made by an older auvtune): it cannot be told apart from a run with "
                                "other settings" + hint);
  if (j.value("fingerprint", std::string()) == fingerprint(wanted) && j["run_key"] == wanted) return;
  std::string diff = first_difference(j["run_key"], wanted);
  if (diff.empty()) diff = "fingerprint: " + j.value("fingerprint", std::string()) + " on disk, " + fingerprint(wanted) + " now";
  throw std::invalid_argument("run " + run.id() + " in " + file.string() + " was made with other settings: " + diff +
                              hint);
}

}  // namespace

namespace {

// The file parsed, or std::nullopt with *why set if it is not valid JSON.
std::optional<nlohmann::json> parse_run_file(const std::filesystem::path& file, std::string* why) {
  try {
    return nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    if (why) *why = file.string() + " is corrupt (" + e.what() + ")";
    return std::nullopt;
  }
}

}  // namespace

RunState run_state(const CompareConfig& config, const RunSpec& run, std::string* unreadable) {
  const std::filesystem::path dir = run_dir(config, run);
  if (std::filesystem::exists(dir / "summary.json")) {
    const std::optional<nlohmann::json> j = parse_run_file(dir / "summary.json", unreadable);
    if (!j) return RunState::kPending;  // done again
    check_run_key(config, run, dir / "summary.json", *j);
    return RunState::kFinished;
  }
  if (std::filesystem::exists(dir / "failed.json")) {
    const std::optional<nlohmann::json> j = parse_run_file(dir / "failed.json", unreadable);
    if (!j) return RunState::kPending;
    if (j->contains("run_key")) check_run_key(config, run, dir / "failed.json", *j);
    return RunState::kFailed;
  }
  return RunState::kPending;
}

std::filesystem::path tournament_file(const CompareConfig& config) { return config.out_dir / "compare.json"; }

nlohmann::json tournament_key(const CompareConfig& config) {
  nlohmann::json j;
  j["format"] = kRunFormat;
  j["code_version"] = project_version();
  j["budget"] = config.budget;
  j["scenario"] = scenario_to_json(config.scenario);
  if (!config.problem.empty()) {  // a problem's tournament: also its objective (as runs key it)
    j["problem"] = config.problem;
    j["instance"] = config.instance;
    TuningRequest r;
    r.scenario = config.scenario;
    r.objective = config.objective;
    if (run_key(r).contains("objective")) j["objective"] = run_key(r)["objective"];
  }
  if (config.early_abandoning) j["early_abandoning"] = true;
  return j;
}

void check_tournament(const CompareConfig& config) {
  const std::filesystem::path file = tournament_file(config);
  if (!std::filesystem::exists(file)) return;
  const nlohmann::json j = nlohmann::json::parse(read_file(file));
  const nlohmann::json wanted = tournament_key(config);
  if (j.contains("key") && j["key"] == wanted) return;
  const std::string diff = j.contains("key") ? first_difference(j["key"], wanted) : "key: (absent) on disk";
  throw std::invalid_argument("--out " + config.out_dir.string() + " holds a tournament made with other settings (" +
                              file.string() + "): " + diff +
                              " (use another --out)");
}

void write_tournament(const CompareConfig& config) {
  nlohmann::json j;
  j["key"] = tournament_key(config);
  j["fingerprint"] = fingerprint(j["key"]);
  std::vector<std::string> controllers;
  for (ControllerFamily f : config.controllers) controllers.push_back(family_name(f));
  j["controllers"] = controllers;
  j["tuners"] = config.tuners;
  j["included_tuners"] = config.included_tuners;
  j["seeds"] = config.seeds;
  j["scenario_file"] = config.scenario_file;
  j["overrides"] = config.overrides;
  write_file_atomically(tournament_file(config), j.dump(2) + "\n");
}

void check_included_run(const CompareConfig& config, const std::filesystem::path& dir, RunSpec* run) {
  const std::string what = "--include '" + dir.string() + "'";
  const std::filesystem::path file = dir / "summary.json";
  if (!std::filesystem::is_regular_file(file) || !std::filesystem::is_regular_file(dir / "trace.csv"))
    throw std::invalid_argument(what + ": not a run directory (summary.json and trace.csv, as written by auvtune.Run "
                                "or `tune --out`)");
  nlohmann::json j;
  std::uint64_t seed = 0;
  try {
    j = nlohmann::json::parse(read_file(file));
    run->tuner = j.at("tuner").get<std::string>();
    run->family = parse_family(j.at("controller").get<std::string>());
    seed = j.at("seed").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(what + ": " + file.string() + " is not a run summary (" + e.what() + ")");
  }
  run->deterministic = false;
  const std::vector<std::string> own = tuners::tuner_names();
  if (std::find(own.begin(), own.end(), run->tuner) != own.end())
    throw std::invalid_argument(what + ": tuner '" + run->tuner +
                                "' is one of auvtune's; compare runs those itself (--tuners)");
  if (std::find(config.controllers.begin(), config.controllers.end(), run->family) == config.controllers.end())
    throw std::invalid_argument(what + ": controller '" + family_name(run->family) +
                                "' is not in this tournament's --controllers");
  if (seed < 1 || seed > static_cast<std::uint64_t>(config.seeds))
    throw std::invalid_argument(what + ": seed " + std::to_string(seed) + " is outside this tournament's seeds 1.." +
                                std::to_string(config.seeds) + " (--seeds)");
  run->seed = static_cast<int>(seed);
  const nlohmann::json wanted = run_key_of(config, *run);
  if (!j.contains("run_key"))
    throw std::invalid_argument(what + ": " + file.string() + " has no run key");
  if (j["run_key"] != wanted || j.value("fingerprint", std::string()) != fingerprint(wanted)) {
    std::string diff = first_difference(j["run_key"], wanted);
    if (diff.empty()) diff = "fingerprint: " + j.value("fingerprint", std::string()) + " on disk, " + fingerprint(wanted) + " now";
    throw std::invalid_argument(what + ": the run was made with other settings than this tournament's: " + diff);
  }
}

void include_run(CompareConfig* config, const std::filesystem::path& dir) {
  RunSpec run;
  check_included_run(*config, dir, &run);
  StagedDirectory staged(run_dir(*config, run));
  for (const char* name : {"summary.json", "trace.csv", "best_so_far.csv"})
    if (std::filesystem::is_regular_file(dir / name))
      write_file_atomically(staged.path() / name, read_file(dir / name));
  staged.commit();
  if (std::find(config->tuners.begin(), config->tuners.end(), run.tuner) == config->tuners.end())
    config->tuners.push_back(run.tuner);
  if (!is_included(*config, run.tuner)) config->included_tuners.push_back(run.tuner);
}

void restore_included_tuners(CompareConfig* config) {
  const std::filesystem::path file = tournament_file(*config);
  if (!std::filesystem::exists(file)) return;
  const nlohmann::json j = nlohmann::json::parse(read_file(file));
  if (!j.contains("included_tuners")) return;
  for (const std::string& t : j["included_tuners"].get<std::vector<std::string>>()) {
    if (std::find(config->tuners.begin(), config->tuners.end(), t) == config->tuners.end()) config->tuners.push_back(t);
    if (!is_included(*config, t)) config->included_tuners.push_back(t);
  }
}

void write_failed(const CompareConfig& config, const RunSpec& run, const std::string& message) {
  nlohmann::json j;
  j["controller"] = family_name(run.family);
  j["tuner"] = run.tuner;
  j["seed"] = run.seed;
  j["budget"] = config.budget;
  j["message"] = message;
  j["run_key"] = run_key_of(config, run);
  j["fingerprint"] = fingerprint(j["run_key"]);
  // The run directory becomes exactly {failed.json}: nothing of an earlier attempt stays.
  StagedDirectory staged(run_dir(config, run));
  write_file_atomically(staged.path() / "failed.json", j.dump(2) + "\n");
  staged.commit();
}

bool execute_run(const CompareConfig& config, const RunSpec& run, const std::string& expected_fingerprint,
                 tuners::EvaluationBroker::Member* broker) {
  if (!config.crash_run.empty() && config.crash_run == run.id()) std::abort();  // test hook
  try {
    if (!config.fail_run.empty() && config.fail_run == run.id())
      throw std::runtime_error("injected failure (--fail-run " + run.id() + ")");
    const TuningRequest request = request_of(config, run);
    if (!expected_fingerprint.empty() && fingerprint(run_key(request)) != expected_fingerprint)
      throw std::logic_error("the worker's run key differs from the one its parent planned (" +
                             fingerprint(run_key(request)) + " vs " + expected_fingerprint + ")");
    // The whole run directory at once (summary.json, trace.csv, best_so_far.csv), replacing
    // an earlier failed attempt: never a new trace.csv beside an old summary.json. The trace
    // streams into it as the run goes, so memory does not grow with the budget.
    StagedDirectory staged(run_dir(config, run));
    TraceRecorder recorder(staged.path(), parameter_spec(request.family, request.scenario).dimension(),
                           /*best_so_far_csv=*/true, part_names(request.objective), request.early_abandoning);
    const tuners::Summary s = run_tuning(request, {}, &recorder, broker);
    recorder.close();
    write_file_atomically(staged.path() / "summary.json",
                          summary_to_json(s, request, recorder.nonfinite_rollouts()).dump(2) + "\n");
    staged.commit();
    return true;
  } catch (const std::exception& e) {
    write_failed(config, run, e.what());
  } catch (...) {
    write_failed(config, run, "unknown exception");
  }
  return false;
}

std::optional<RunRecord> load_run(const CompareConfig& config, const RunSpec& run) {
  const RunState state = run_state(config, run);
  if (state == RunState::kPending) return std::nullopt;
  const std::filesystem::path dir = run_dir(config, run);
  RunRecord r;
  r.spec = run;
  if (state == RunState::kFailed) {
    const nlohmann::json j = nlohmann::json::parse(read_file(dir / "failed.json"));
    r.failed = true;
    r.message = j.value("message", std::string("(no message)"));
    return r;
  }
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "summary.json"));
  r.found_cost = number_of(j.at("best_cost"));
  r.evaluations_used = j.at("evaluations_used").get<int>();
  r.wall_time_s = number_of(j.at("wall_time_s"));
  for (const nlohmann::json& x : j.at("best_theta")) r.best_theta.push_back(number_of(x));
  r.message = j.value("termination_reason", std::string());
  if (j.contains("validated")) {
    r.validated_mean = number_of(j["validated"].at("mean"));
    r.validated_stddev = number_of(j["validated"].at("stddev"));
  } else {
    r.validated_mean = r.found_cost;
  }
  const std::filesystem::path compact = dir / "best_so_far.csv";
  if (!std::filesystem::exists(compact)) {
    // A run written by `auvtune tune --out` (same summary.json/trace.csv): derive it.
    RunRecord full;
    read_progress(dir / "trace.csv", &full);
    write_file_atomically(compact, best_so_far_csv(full.eval, full.time_s, full.value, full.best));
  }
  read_progress(compact, &r);
  return r;
}

}  // namespace auvtune
