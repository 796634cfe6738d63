// Uniform random search: the baseline every tuner must beat (docs/tuners.md budget rules).
//
// Points are drawn uniformly in the bounds, `batch_size` at a time, from one
// UniformRng(seed) in a fixed order (point-major), and each batch is evaluated in parallel
// through EvaluationBudget::evaluate_batch; the trace is identical for any thread count.
// The run always spends the whole budget (the last batch is truncated to it), so it ends
// with "budget exhausted".
#pragma once

#include <string>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

struct RandomSearchOptions {
  int batch_size = 50;  // points per parallel batch; does not change the result

  bool IsValid(std::string* why) const;
};

// Summary::initial_cost is the best of the first batch; iteration_best_cost has the best
// so far after every batch.
Summary run_random_search(const Objective& objective, const TunerRunOptions& run,
                          const RandomSearchOptions& options = {});

}  // namespace auvtune::tuners
