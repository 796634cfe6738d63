#include "objectives/auv_objective.hpp"

#include <cmath>

#include "closed_loop/batch_rollout.hpp"

namespace auvtune {

AuvObjective::AuvObjective(ControllerFamily family, Scenario scenario, AuvObjectiveOptions options)
    : family_(family),
      scenario_(std::move(scenario)),
      gradient_scenario_(scenario_),
      options_(std::move(options)),
      spec_(parameter_spec(family_, scenario_)) {
  gradient_scenario_.boundary_layer = options_.gradient_boundary_layer;
}

double AuvObjective::evaluate(const Eigen::VectorXd& theta) const {
  return simulate(family_, scenario_, theta, nullptr, 1, IndexScope::kSamples).objective;
}

// The population in chunks of kBatchLanes SIMD lanes spread over `threads` OpenMP threads
// (closed_loop/batch_rollout.hpp): each value is bit-identical to evaluate(population[i]), so
// the result depends neither on `threads` nor on how the population is chunked.
void AuvObjective::evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                                  int threads) const {
  const std::vector<Indices<double>> indices = simulate_batch(family_, scenario_, population, threads, IndexScope::kSamples);
  values->resize(indices.size());
  for (size_t i = 0; i < indices.size(); ++i) (*values)[i] = indices[i].objective;
}

double AuvObjective::evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const {
  const double surrogate = objective_gradient(family_, gradient_scenario_, theta, gradient);
  if (gradient_scenario_.boundary_layer == scenario_.boundary_layer) return surrogate;
  return evaluate(theta);
}

tuners::ValidatedCost AuvObjective::validate(const Eigen::VectorXd& theta) const {
  tuners::ValidatedCost v;
  v.values.push_back(evaluate(theta));
  for (int component = 0; component < 3; ++component) {
    for (double delta : options_.validation_deltas) {
      Scenario s = scenario_;
      s.pose0[component] += delta;
      v.values.push_back(simulate(family_, s, theta, nullptr, 1, IndexScope::kSamples).objective);
    }
  }
  double sum = 0, lo = v.values[0], hi = v.values[0];
  for (double x : v.values) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  v.mean = sum / v.values.size();
  double ss = 0;
  for (double x : v.values) ss += (x - v.mean) * (x - v.mean);
  v.stddev = v.values.size() > 1 ? std::sqrt(ss / (v.values.size() - 1)) : 0.0;
  v.min = lo;
  v.max = hi;
  return v;
}

}  // namespace auvtune
