// What a tuner file exports to the registry (tuners/tuner_registry.hpp): one entry per
// name it answers to, with its metadata and a function that reads its Options from
// `--opt key=value` pairs (tuners/tuner_options.hpp) and runs it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

struct TunerInfo {
  std::string name;
  std::string description;  // one line
  bool uses_gradient;       // needs Objective::has_gradient()
  bool stochastic;          // may depend on the seed
  bool uses_start_point;    // starts from TunerRunOptions::x0 (the box centre without it)
  bool local;               // a local search from that point: restart:<name> is registered for it
};

using TunerRunFunction = std::function<Summary(const Objective&, const TunerRunOptions&, const OptionMap&)>;

struct TunerEntry {
  TunerInfo info;
  // Reads and validates the tuner's Options from the pairs; throws std::invalid_argument
  // naming an unknown key or a bad value.
  std::function<void(const OptionMap&)> check_options;
  TunerRunFunction run;
};

// The exports of each tuner file (defined beside the tuner, listed once in tuner_registry.cpp).
std::vector<TunerEntry> pso_tuner_entries();
std::vector<TunerEntry> random_search_tuner_entries();
std::vector<TunerEntry> nlopt_tuner_entries();
std::vector<TunerEntry> ceres_tuner_entries();
std::vector<TunerEntry> pagmo_tuner_entries();

}  // namespace auvtune::tuners
