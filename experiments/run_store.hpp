// What decides a tuning run's result, written into the run's own files so that a run on
// disk can be recognised (reused by --resume) or refused (made with other settings).
//
// The run key is a JSON object of everything the result depends on: the fully resolved
// scenario (every field of the Scenario struct), the controller, the tuner and its
// options, budget, seed, bound overrides, the gradient boundary layer, and the code
// version (project version and kRunFormat). Its fingerprint is a hash of the key's
// canonical text. summary.json and failed.json carry both ("run_key", "fingerprint").
// Thread counts are not part of the key: results do not depend on them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "closed_loop/scenario.hpp"
#include "experiments/tuning_run.hpp"

namespace auvtune {

// Version of the on-disk run format; raise it when a run's files or results change
// meaning, so that --resume refuses runs made before.
inline constexpr int kRunFormat = 1;

// "auvtune <project version>".
std::string project_version();

// Every field of the Scenario struct, nested by struct (also the "scenario" of
// reproduce's run.json).
nlohmann::json scenario_to_json(const Scenario& scenario);

// The run key of `request` (see above).
nlohmann::json run_key(const TuningRequest& request);

// 16 hex digits (FNV-1a, 64 bit) of key.dump(): equal keys, equal fingerprints.
std::string fingerprint(const nlohmann::json& key);

// The first field in which two keys differ, as "scenario.disturbance.level: 0 on disk,
// 50 now"; "" when they are equal. `on_disk` and `now` name the two sides.
std::string first_difference(const nlohmann::json& on_disk, const nlohmann::json& now);

}  // namespace auvtune
