#include "experiments/compare_plan.hpp"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "experiments/tuning_run.hpp"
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

std::filesystem::path run_dir(const CompareConfig& config, const RunSpec& run) {
  return config.out_dir / "runs" / family_name(run.family) / tuner_dir_name(run.tuner) /
         ("seed-" + std::to_string(run.seed));
}

std::vector<RunSpec> plan_runs(const CompareConfig& config) {
  std::vector<RunSpec> out;
  for (int seed = 1; seed <= config.seeds; ++seed)
    for (ControllerFamily family : config.controllers)
      for (const std::string& tuner : config.tuners) {
        const bool deterministic = !tuners::tuner_info(tuner).stochastic;
        if (deterministic && seed > 1) continue;
        out.push_back({family, tuner, seed, deterministic});
      }
  return out;
}

namespace {

TuningRequest request_of(const CompareConfig& config, const RunSpec& run) {
  TuningRequest r;
  r.family = run.family;
  r.scenario = config.scenario;
  r.tuner = run.tuner;
  r.budget = config.budget;
  r.seed = static_cast<std::uint64_t>(run.seed);
  r.threads = 1;  // one run per process/rank; population tuners still use SIMD lanes
  r.validate = true;
  return r;
}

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

RunState run_state(const CompareConfig& config, const RunSpec& run) {
  const std::filesystem::path dir = run_dir(config, run);
  if (std::filesystem::exists(dir / "summary.json")) {
    const nlohmann::json j = nlohmann::json::parse(read_file(dir / "summary.json"));
    auto mismatch = [&](const std::string& what, const std::string& have, const std::string& want) {
      throw std::invalid_argument("run " + run.id() + " in " + dir.string() + " was made with " + what + " " + have +
                                  ", this compare asks for " + want +
                                  " (use another --out, or delete that run directory)");
    };
    if (j.value("budget", 0) != config.budget)
      mismatch("budget", std::to_string(j.value("budget", 0)), std::to_string(config.budget));
    if (j.value("seed", 0) != run.seed) mismatch("seed", std::to_string(j.value("seed", 0)), std::to_string(run.seed));
    if (j.value("step_s", 0.0) != config.scenario.step_s)
      mismatch("step", tuners::format_double(j.value("step_s", 0.0)), tuners::format_double(config.scenario.step_s));
    if (j.value("horizon_s", 0.0) != config.scenario.horizon_s)
      mismatch("horizon", tuners::format_double(j.value("horizon_s", 0.0)),
               tuners::format_double(config.scenario.horizon_s));
    if (j.value("scenario", std::string()) != config.scenario.name)
      mismatch("scenario", j.value("scenario", std::string()), config.scenario.name);
    return RunState::kFinished;
  }
  if (std::filesystem::exists(dir / "failed.json")) return RunState::kFailed;
  return RunState::kPending;
}

void write_failed(const CompareConfig& config, const RunSpec& run, const std::string& message) {
  nlohmann::json j;
  j["controller"] = family_name(run.family);
  j["tuner"] = run.tuner;
  j["seed"] = run.seed;
  j["budget"] = config.budget;
  j["message"] = message;
  write_file_atomically(run_dir(config, run) / "failed.json", j.dump(2) + "\n");
}

bool execute_run(const CompareConfig& config, const RunSpec& run) {
  if (!config.crash_run.empty() && config.crash_run == run.id()) std::abort();  // test hook
  try {
    if (!config.fail_run.empty() && config.fail_run == run.id())
      throw std::runtime_error("injected failure (--fail-run " + run.id() + ")");
    const TuningRequest request = request_of(config, run);
    const tuners::Summary s = run_tuning(request);
    std::vector<int> eval;
    std::vector<double> time_s, value, best;
    for (const tuners::TraceRow& row : s.trace) {
      eval.push_back(row.eval);
      time_s.push_back(row.wall_time_s);
      value.push_back(row.value);
      best.push_back(row.best_so_far);
    }
    const std::filesystem::path dir = run_dir(config, run);
    write_file_atomically(dir / "best_so_far.csv", best_so_far_csv(eval, time_s, value, best));
    write_tuning_outputs(dir, s, request);  // trace.csv, then summary.json (the "finished" mark)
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
  r.found_cost = j.at("best_cost").get<double>();
  r.evaluations_used = j.at("evaluations_used").get<int>();
  r.wall_time_s = j.at("wall_time_s").get<double>();
  r.best_theta = j.at("best_theta").get<std::vector<double>>();
  r.message = j.value("termination_reason", std::string());
  if (j.contains("validated")) {
    r.validated_mean = j["validated"].at("mean").get<double>();
    r.validated_stddev = j["validated"].at("stddev").get<double>();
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
