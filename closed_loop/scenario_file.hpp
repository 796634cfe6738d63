// The one place that parses and validates scenario configuration: a TOML file
// (scenarios/paper.toml holds every default with comments) plus `--set key=value`
// overrides. Everything below this takes the typed Scenario.
#pragma once

#include <string>
#include <vector>

#include "closed_loop/scenario.hpp"

namespace auvtune {

// Loads `path` (empty: the built-in defaults, identical to scenarios/paper.toml) and
// applies the overrides in order. `key` is a dotted key ("simulation.step") or a leaf
// name that is unique across sections ("surface").
// Throws std::invalid_argument naming the file, key and value for: a missing file or a
// directory, malformed TOML, unknown keys, wrong types, non-finite numbers, non-positive
// step or horizon, a horizon shorter than one step or not a whole number of steps, and
// every other out-of-range setting.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Applies `key=value` overrides (as --set) to an existing scenario, then validates it.
void apply_scenario_overrides(Scenario* scenario, const std::vector<std::string>& overrides);

// Every key with its value in `scenario` as "key=value", values in the shortest
// round-trip form: load_scenario("", scenario_assignments(s)) rebuilds s bit for bit
// (the resolved scenario a compare hands to its worker processes). The plant's keys set
// the controller's model too, so a scenario whose controller_model differs from its
// plant is not representable (load_scenario never makes one).
std::vector<std::string> scenario_assignments(const Scenario& scenario);

// The full dotted name of `key` (a dotted key or a unique leaf such as "horizon");
// throws std::invalid_argument for an unknown or ambiguous key.
std::string resolve_scenario_key(const std::string& key);

// Every key a scenario file may hold, with its one-line description.
std::vector<std::pair<std::string, std::string>> scenario_keys();

// Throws std::invalid_argument if the scenario is not runnable (see load_scenario).
void validate_scenario(const Scenario& scenario);

}  // namespace auvtune
