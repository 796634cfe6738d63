// Every tuner by name, for the CLI and the tests: the entries the tuner files export
// (tuners/tuner_entry.hpp), in one explicit list (tuner_registry.cpp).
//
// Names: "pso", "random_search", "nlopt:<ALGORITHM>" for the algorithms of
// nlopt_algorithms(), "ceres:trust_region", "ceres:trust_region_numeric", "ceres:lbfgs",
// "ceres:lbfgs_numeric".
#pragma once

#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_entry.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

// All supported tuners, in a fixed order (population methods, NLopt, Ceres).
const std::vector<TunerInfo>& tuner_catalog();
// Their names, same order.
std::vector<std::string> tuner_names();
// The entry for `name`; throws std::invalid_argument("unknown tuner 'foo'; known: ...").
const TunerInfo& tuner_info(const std::string& name);

// Runs the named tuner with its options read from `options` (`--opt key=value`). Throws
// std::invalid_argument for an unknown name, an unknown option key or a bad value, invalid
// options, bad bounds, or a gradient tuner on an objective without gradient.
// Summary::tuner == name.
Summary run_tuner(const std::string& name, const Objective& objective, const TunerRunOptions& run,
                  const OptionMap& options = {});

// Checks `options` for the named tuner (keys and values) without running it.
void check_tuner_options(const std::string& name, const OptionMap& options);

}  // namespace auvtune::tuners
