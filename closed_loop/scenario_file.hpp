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
// Throws std::invalid_argument naming the file, key and value for: malformed TOML,
// unknown keys, wrong types, non-finite numbers, non-positive step or horizon, a horizon
// that is not a whole number of steps, and every other out-of-range setting.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Applies `key=value` overrides (as --set) to an existing scenario, then validates it.
void apply_scenario_overrides(Scenario* scenario, const std::vector<std::string>& overrides);

// Every key a scenario file may hold, with its one-line description.
std::vector<std::pair<std::string, std::string>> scenario_keys();

// Throws std::invalid_argument if the scenario is not runnable (see load_scenario).
void validate_scenario(const Scenario& scenario);

}  // namespace auvtune
