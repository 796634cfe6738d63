// Restarts as a tuner combinator: "restart:<local tuner>" (restart:nlopt:LN_BOBYQA,
// restart:pagmo:compass_search, ...) runs a local tuner again and again from new start
// points until the budget is spent, and reports the best over all runs.
//
// - Which tuners: every registered tuner whose TunerInfo::local is true (a local search from
//   TunerRunOptions::x0): NLopt's LN_/LD_ methods, the Ceres tuners, pagmo:compass_search.
// - Start points (restart_start_points()): the first run starts at TunerRunOptions::x0,
//   default the centre of the box; every later run at a point uniform in the box, drawn from
//   UniformRng(derive_seed(seed, 0)). This is the independent-restart scheme of COCO's
//   example experiment. A deterministic local tuner therefore gives the same first run for
//   every seed and different runs from the second one on; restart:* is stochastic.
// - One budget, one trace: the whole run has ONE EvaluationBudget. Each local run evaluates
//   through it (an Objective that forwards every call, batch and gradient call to it) with
//   the rest of the budget as its own budget, so the trace is numbered across the runs with
//   one best-so-far and one wall clock, no run can overspend, and the last run is the one
//   the budget cuts: the whole budget is spent.
// - Seeds: local run k (0-based) gets seed derive_seed(seed, k + 1), for stochastic local
//   tuners. Threads and the gradient are passed through; the local runs do not validate.
// - Summary: best over all runs (the trace's minimum), validated once at the end;
//   initial_cost = the first run's (its start point's value); iteration_best_cost = the
//   best so far after each run; the message counts the runs and quotes the last one's.
// - Options: every --opt goes to the local tuner (an unknown key is an error naming both).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_entry.hpp"

namespace auvtune::tuners {

// The first `count` start points of a restart run with this seed: x0 (default the centre of
// `bounds`), then uniform points in the box.
std::vector<Eigen::VectorXd> restart_start_points(const Bounds& bounds, std::uint64_t seed, int count,
                                                  const std::optional<Eigen::VectorXd>& x0 = std::nullopt);

// Runs `local` (the run function of the tuner `local_name`) from restart_start_points()
// until the budget is spent. Throws std::invalid_argument for invalid run options, bounds or
// x0; whatever a local run throws propagates.
Summary run_restarts(const Objective& objective, const TunerRunOptions& run, const std::string& local_name,
                     const TunerRunFunction& local, const OptionMap& options);

// "restart:<name>" for each of `tuners` with TunerInfo::local (tuner_registry.cpp passes
// every other registered tuner).
std::vector<TunerEntry> restart_tuner_entries(const std::vector<TunerEntry>& tuners);

}  // namespace auvtune::tuners
