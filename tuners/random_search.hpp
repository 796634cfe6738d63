// Uniform random search: the baseline every tuner must beat (docs/tuners.md budget rules).
//
// Points are drawn uniformly in the bounds from one UniformRng(seed) in a fixed order
// (point-major) and evaluated in parallel through EvaluationBudget::evaluate_batch,
// `points_per_call` to a call; `batch_size` points make one iteration of the result
// (initial_cost, iteration_best_cost), whatever the calls. The trace is identical for any
// thread count, batch size or call size. The run always spends the whole budget (the last
// call is truncated to it), so it ends with "budget exhausted".
//
// Why 256 points a call by default: the points do not depend on any value, so a call can
// hold any number of them, and the batched rollout runs chunks of 16 lanes (4 without
// AVX-512). 256 is a multiple of 64, so the chunks are full and shared equally on 1, 2 or
// 4 threads. A call of one batch of 50 is three chunks of 16 and one of 2, so on 2 threads
// one thread runs two full chunks while the other runs one (README "Benchmarks", the
// harness row).
#pragma once

#include <string>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

struct RandomSearchOptions {
  int batch_size = 50;        // points per iteration: the unit of iteration_best_cost
  int points_per_call = 256;  // points per parallel evaluation call; changes only the time
                              // (with early abandoning also which rows are lower bounds:
                              // every point of a call has the best before the call as its
                              // threshold)

  bool IsValid(std::string* why) const;
};

// Summary::initial_cost is the best of the first batch; iteration_best_cost has the best
// so far after every batch (the last one possibly truncated by the budget).
Summary run_random_search(const Objective& objective, const TunerRunOptions& run,
                          const RandomSearchOptions& options = {});

}  // namespace auvtune::tuners
