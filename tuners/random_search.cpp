#include "tuners/random_search.hpp"
#include "tuners/tuner_entry.hpp"

#include <algorithm>
#include <vector>

#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {

bool RandomSearchOptions::IsValid(std::string* why) const {
  if (batch_size < 1) {
    *why = "batch_size must be >= 1, got " + std::to_string(batch_size);
    return false;
  }
  if (points_per_call < 1) {
    *why = "points_per_call must be >= 1, got " + std::to_string(points_per_call);
    return false;
  }
  return true;
}

Summary run_random_search(const Objective& objective, const TunerRunOptions& run,
                          const RandomSearchOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "random search options");
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);

  const int n = budget.dimension();
  const Eigen::VectorXd& lb = budget.bounds().lower;
  const Eigen::VectorXd& ub = budget.bounds().upper;
  UniformRng rng(run.seed);

  // The best after every batch, kept by the budget in evaluation order, wherever the calls
  // begin and end (a budget below one batch is one truncated batch).
  budget.set_best_checkpoints(std::min(options.batch_size, budget.budget()), options.batch_size);
  std::vector<Eigen::VectorXd> points;
  std::vector<double> values, thresholds;
  while (!budget.exhausted()) {
    // Draw only what will be evaluated: the stream is point-major, so a smaller budget or
    // another batch size gives a prefix of the same sequence of points.
    const int k = std::min(options.points_per_call, budget.remaining());
    points.assign(static_cast<size_t>(k), Eigen::VectorXd(n));
    for (Eigen::VectorXd& point : points)
      for (int d = 0; d < n; ++d) point[d] = rng.uniform(lb[d], ub[d]);
    // Early abandoning: a point only matters if it is below the best so far (+inf before
    // the first call), the threshold of every point of the call.
    if (run.early_abandoning) thresholds.assign(points.size(), budget.best_value());
    budget.evaluate_batch(points, &values, run.early_abandoning ? &thresholds : nullptr);
  }
  std::vector<double> iteration_best = budget.checkpoint_bests();
  const double initial_cost = iteration_best.front();
  const std::string message = std::to_string(iteration_best.size()) + " batches of up to " +
                              std::to_string(options.batch_size);
  return detail::finish_summary(budget, run, "random_search", TerminationReason::kBudgetExhausted,
                                message, initial_cost, std::move(iteration_best));
}

}  // namespace auvtune::tuners

namespace auvtune::tuners {
namespace {
RandomSearchOptions random_search_options(const OptionMap& map) {
  RandomSearchOptions o;
  OptionReader r("random_search", map);
  r.read("batch_size", &o.batch_size);
  r.read("points_per_call", &o.points_per_call);
  r.finish();
  detail::require_valid(o, "random search options");
  return o;
}
}  // namespace

std::vector<TunerEntry> random_search_tuner_entries() {
  return {{{"random_search", "uniform random points in the box, 256 to a parallel call (--opt points_per_call), iterations of 50 (--opt batch_size)",
            false, true, false, false},
           [](const OptionMap& m) { random_search_options(m); },
           [](const Objective& f, const TunerRunOptions& run, const OptionMap& m) {
             return run_random_search(f, run, random_search_options(m));
           }}};
}

}  // namespace auvtune::tuners
