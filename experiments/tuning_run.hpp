// One tuning run of one controller family by one tuner: what `tune` runs, and what
// `compare` and `reproduce` run many times. Also the run's on-disk form
// (summary.json + trace.csv), written atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "experiments/trace_recorder.hpp"
#include "objectives/objective_spec.hpp"
#include "tuners/evaluation_broker.hpp"
#include "tuners/tuner_options.hpp"
#include "tuners/tuner.hpp"

namespace auvtune {

struct BoundOverride {
  std::string name;  // parameter name, e.g. "lambda_psi"
  double lower, upper;
};

struct TuningRequest {
  ControllerFamily family = parse_family("smc");
  Scenario scenario;
  std::string problem;  // suite problem id, if the run is one (summary.json records it)
  int instance = 0;
  // What is minimised (objectives/objective_spec.hpp): the problem's; default the ITAE sum
  // of `scenario` alone. A scenario set makes every evaluation K rollouts.
  ObjectiveSpec objective;
  std::string tuner = "pso";
  tuners::OptionMap tuner_options;  // `--opt key=value`, read by the tuner's entry
  int budget = 5000;
  std::uint64_t seed = 1;
  int threads = 1;
  bool validate = true;
  // φ of the smoothed switching law used only for gradients (0: exact law; docs/model.md).
  double gradient_boundary_layer = 0.0;
  std::vector<BoundOverride> bounds;  // on top of the paper's bounds
  // Start point (`--x0`), one value per parameter, inside the bounds; empty: the tuner's own
  // (the box centre). Only for tuners that start from a point (TunerInfo::uses_start_point).
  std::vector<double> x0;
  // Early abandoning (`--early-abandoning`, docs/tuners.md): the tuners that only compare a
  // value against a threshold let a rollout stop once it is past it. Same result bit for bit;
  // the trace marks the abandoned evaluations' values as lower bounds.
  bool early_abandoning = false;
};

// Parses "name=lo:hi"; throws std::invalid_argument naming the text.
BoundOverride parse_bound_override(const std::string& text);

// Runs it; throws std::invalid_argument for bad requests (unknown tuner, budget <= 0,
// lo > hi, unknown parameter name, an x0 of the wrong length or outside the bounds, an x0
// for a tuner that does not start from a point).
// With a `recorder`, the trace goes to it row by row and Summary::trace stays empty.
// Through a `broker` member, the run's evaluations are batched with those of the other runs
// of the broker's group (tuners/evaluation_broker.hpp): the same result, bit for bit.
tuners::Summary run_tuning(const TuningRequest& request, tuners::ProgressCallback progress = {},
                           TraceRecorder* recorder = nullptr, tuners::EvaluationBroker::Member* broker = nullptr);

// `nonfinite_rollouts`: counted by the run's TraceRecorder; without it, from summary.trace.
nlohmann::json summary_to_json(const tuners::Summary& summary, const TuningRequest& request,
                               std::optional<int> nonfinite_rollouts = std::nullopt);

// The objective as summary.json records it: kind, effort terms if used, part names if a set.
nlohmann::json objective_json(const ObjectiveSpec& objective);

// DIR/summary.json and DIR/trace.csv, each complete or absent.
void write_tuning_outputs(const std::filesystem::path& dir, const tuners::Summary& summary,
                          const TuningRequest& request);

}  // namespace auvtune
