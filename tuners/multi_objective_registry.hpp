// Every multi-objective tuner by name, for the CLI and the tests: the entries the tuner
// files export, in one explicit list (multi_objective_registry.cpp), as
// tuners/tuner_registry.hpp does for the single-objective tuners.
//
// Names: "nsga2", "moead", "nspso" (tuners/pagmo_multi_objective.hpp).
#pragma once

#include <string>
#include <vector>

#include "tuners/multi_objective.hpp"
#include "tuners/multi_objective_tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

// The exports of each multi-objective tuner file (listed once in multi_objective_registry.cpp).
std::vector<MultiObjectiveTunerEntry> pagmo_multi_objective_tuner_entries();

// All of them, in a fixed order.
const std::vector<MultiObjectiveTunerInfo>& multi_objective_tuner_catalog();
std::vector<std::string> multi_objective_tuner_names();
// Throws std::invalid_argument("unknown multi-objective tuner 'foo'; known: nsga2, moead, nspso").
const MultiObjectiveTunerInfo& multi_objective_tuner_info(const std::string& name);

// Runs the named tuner with its options read from `options`; throws std::invalid_argument for
// an unknown name, key or value, or invalid run options. MultiObjectiveSummary::tuner == name.
MultiObjectiveSummary run_multi_objective_tuner(const std::string& name, const MultiObjective& objective,
                                                const MultiObjectiveRunOptions& run, const OptionMap& options = {});

// Checks `options` for the named tuner without running it.
void check_multi_objective_tuner_options(const std::string& name, const OptionMap& options);

}  // namespace auvtune::tuners
