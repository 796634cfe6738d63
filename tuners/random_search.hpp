// Uniform random search: the baseline every tuner must beat (docs/tuners.md budget rules).
//
// Points are drawn uniformly in the bounds from one UniformRng(seed) in a fixed order
// (point-major), `batch_size` to a batch, and evaluated in parallel through
// EvaluationBudget::evaluate_batch, `batches_per_call` batches to a call; the trace is
// identical for any thread count, batch size or batches per call. The run always spends
// the whole budget (the last call is truncated to it), so it ends with "budget exhausted".
//
// Why four batches a call by default: the points do not depend on any value, so a call can
// hold more than one batch, and the batched rollout packs 200 points into its 16-lane
// chunks better than 50: on 2 threads 50 points are three chunks of 16 and one of 2, so
// one thread runs two full chunks while the other runs one (README "Benchmarks", the
// harness row); 200 are twelve chunks of 16 and two of 4, six and one per thread.
// The batch stays the unit of the result (initial_cost, iteration_best_cost).
#pragma once

#include <string>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

struct RandomSearchOptions {
  int batch_size = 50;        // points per batch: the unit of iteration_best_cost
  int batches_per_call = 4;   // batches per parallel evaluation call; changes only the time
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
