#include "objectives/auv_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "closed_loop/batch_rollout.hpp"

namespace auvtune {

AuvObjective::AuvObjective(ControllerFamily family, Scenario scenario, AuvObjectiveOptions options)
    : AuvObjective(family, std::move(scenario), std::move(options), ObjectiveSpec{}) {}

AuvObjective::AuvObjective(ControllerFamily family, Scenario scenario, AuvObjectiveOptions options,
                           ObjectiveSpec spec)
    : family_(family),
      scenario_(std::move(scenario)),
      options_(std::move(options)),
      objective_(std::move(spec)),
      spec_(parameter_spec(family_, scenario_)) {
  validate_objective_spec(objective_);
  uses_effort_ = objective_kind(objective_.kind).uses_effort;
  scenarios_ = objective_.scenario_set.empty() ? std::vector<Scenario>{scenario_} : objective_.scenario_set;
  for (const Scenario& s : scenarios_) {
    const ParameterSpec other = parameter_spec(family_, s);
    if (other.lower != spec_.lower || other.upper != spec_.upper)
      throw std::invalid_argument("objective: scenario '" + s.name + "' of the set gives controller " + family_->name +
                                  " other parameter bounds than '" + scenario_.name + "'");
  }
  gradient_scenarios_ = scenarios_;
  for (Scenario& s : gradient_scenarios_) s.boundary_layer = options_.gradient_boundary_layer;
}

double AuvObjective::mean_of(const std::vector<double>& parts) {
  if (parts.size() == 1) return parts[0];
  double sum = 0.0;
  for (double p : parts) sum += p;  // fixed order: deterministic
  return sum / static_cast<double>(parts.size());
}

double AuvObjective::value_on(const Scenario& s, const Eigen::VectorXd& theta) const {
  const Indices<double> r = simulate(family_, s, theta, nullptr, 1, IndexScope::kSamples);
  if (!uses_effort_) return r.objective;  // exactly the paper's objective
  return scenario_value(objective_, r);
}

double AuvObjective::evaluate(const Eigen::VectorXd& theta) const {
  if (scenarios_.size() == 1) return value_on(scenarios_[0], theta);
  std::vector<double> parts;
  return evaluate_parts(theta, &parts);
}

double AuvObjective::evaluate_parts(const Eigen::VectorXd& theta, std::vector<double>* parts) const {
  parts->clear();
  for (const Scenario& s : scenarios_) parts->push_back(value_on(s, theta));
  return mean_of(*parts);
}

// The population in chunks of kBatchLanes SIMD lanes spread over `threads` OpenMP threads
// (closed_loop/batch_rollout.hpp): each value is bit-identical to evaluate(population[i]), so
// the result depends neither on `threads` nor on how the population is chunked.
void AuvObjective::evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                                  int threads) const {
  std::vector<std::vector<double>> parts;
  evaluate_batch_parts(population, values, &parts, threads);
}

void AuvObjective::evaluate_batch_parts(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                                        std::vector<std::vector<double>>* parts, int threads) const {
  parts->assign(population.size(), {});
  for (const Scenario& s : scenarios_) {
    const std::vector<Indices<double>> indices = simulate_batch(family_, s, population, threads, IndexScope::kSamples);
    for (size_t i = 0; i < indices.size(); ++i)
      (*parts)[i].push_back(uses_effort_ ? scenario_value(objective_, indices[i]) : indices[i].objective);
  }
  values->resize(population.size());
  for (size_t i = 0; i < population.size(); ++i) (*values)[i] = mean_of((*parts)[i]);
  if (objective_.scenario_set.empty()) parts->assign(population.size(), {});  // no parts without a set
}

void AuvObjective::evaluate_batch_bounded(const std::vector<Eigen::VectorXd>& population,
                                          const std::vector<double>& abandon_above, std::vector<double>* values,
                                          std::vector<char>* abandoned, int threads) const {
  std::vector<std::vector<double>> parts;
  evaluate_batch_parts_bounded(population, abandon_above, values, &parts, abandoned, threads);
}

void AuvObjective::evaluate_batch_parts_bounded(const std::vector<Eigen::VectorXd>& population,
                                                const std::vector<double>& abandon_above, std::vector<double>* values,
                                                std::vector<std::vector<double>>* parts, std::vector<char>* abandoned,
                                                int threads) const {
  if (abandon_above.size() != population.size())
    throw std::invalid_argument("AuvObjective::evaluate_batch_bounded: " + std::to_string(abandon_above.size()) +
                                " thresholds for " + std::to_string(population.size()) + " points");
  const size_t n = population.size();
  const int k = static_cast<int>(scenarios_.size());
  const double kd = static_cast<double>(k);
  values->assign(n, 0.0);
  parts->assign(n, {});
  abandoned->assign(n, 0);
  std::vector<double> exact_sum(n, 0.0);  // the sum of a member's exact parts, in mean_of's order
  const auto part_value = [&](const Indices<double>& r) { return uses_effort_ ? scenario_value(objective_, r) : r.objective; };
  const auto bound_of = [&](double sum) { return k == 1 ? sum : sum / kd; };
  // A member's exact part: kept, and added to its sum (0.0 + f is f: the order of mean_of).
  const auto take_exact = [&](size_t i, const Indices<double>& r, std::vector<size_t>* next) {
    const double f = part_value(r);
    (*parts)[i].push_back(f);
    exact_sum[i] += f;
    next->push_back(i);
  };
  std::vector<size_t> running(n);
  for (size_t i = 0; i < n; ++i) running[i] = i;
  for (int j = 0; j < k && !running.empty(); ++j) {
    const Scenario& scenario = scenarios_[static_cast<size_t>(j)];
    std::vector<Eigen::VectorXd> subset;  // the members still running, unless that is all of them
    std::vector<double> thresholds;
    for (size_t i : running) {
      if (running.size() < n) subset.push_back(population[i]);
      thresholds.push_back(k == 1 ? abandon_above[i] : abandon_above[i] * kd - exact_sum[i]);
    }
    const std::vector<Indices<double>> r = simulate_batch(family_, scenario, running.size() < n ? subset : population,
                                                          threads, IndexScope::kSamples, &thresholds);
    std::vector<size_t> next, again;  // again: a stop whose bound rounding left not above t
    for (size_t m = 0; m < running.size(); ++m) {
      const size_t i = running[m];
      if (!r[m].abandoned) {
        take_exact(i, r[m], &next);
        continue;
      }
      const double bound = bound_of(exact_sum[i] + r[m].objective);
      if (bound > abandon_above[i]) {
        (*parts)[i].push_back(r[m].objective);
        (*values)[i] = bound;
        (*abandoned)[i] = 1;
      } else {
        again.push_back(i);
      }
    }
    if (!again.empty()) {
      std::vector<Eigen::VectorXd> full;
      for (size_t i : again) full.push_back(population[i]);
      const std::vector<Indices<double>> e = simulate_batch(family_, scenario, full, threads, IndexScope::kSamples);
      for (size_t m = 0; m < again.size(); ++m) take_exact(again[m], e[m], &next);
      std::sort(next.begin(), next.end());
    }
    running.clear();
    for (size_t i : next) {
      // Exact parts alone past K·t (a value the checks every few samples did not see
      // pass, or a blown-up rollout's penalty): the remaining scenarios cannot lower it.
      const double bound = bound_of(exact_sum[i]);
      if (j + 1 < k && bound > abandon_above[i]) {
        (*values)[i] = bound;
        (*abandoned)[i] = 1;
      } else {
        running.push_back(i);
      }
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (!(*abandoned)[i]) (*values)[i] = mean_of((*parts)[i]);
  if (objective_.scenario_set.empty()) parts->assign(n, {});  // no parts without a set
}

std::vector<std::string> AuvObjective::part_names() const { return auvtune::part_names(objective_); }

double AuvObjective::evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const {
  if (!objective_kind(objective_.kind).has_gradient)
    throw std::invalid_argument("objective '" + objective_.kind + "' has no gradient");
  double value = 0.0;
  gradient->setZero(theta.size());
  for (const Scenario& s : gradient_scenarios_) {
    Eigen::VectorXd g;
    value += objective_gradient(family_, s, objective_, theta, &g);
    *gradient += g;
  }
  const double k = static_cast<double>(gradient_scenarios_.size());
  if (gradient_scenarios_.size() > 1) {
    value /= k;
    *gradient /= k;
  }
  if (options_.gradient_boundary_layer == scenario_.boundary_layer) return value;
  return evaluate(theta);
}

tuners::ValidatedCost AuvObjective::validate(const Eigen::VectorXd& theta, int threads) const {
  tuners::ValidatedCost v;
  // The value at θ, then one per (component, delta), component-major, every scenario of the
  // set shifted alike. Per scenario, all of them run as one batch of θ from their own starts
  // (simulate_batch's pose0): each value is bit-identical to its own rollout, so the values
  // depend neither on `threads` nor on how the batch is cut.
  const std::vector<double>& deltas = options_.validation_deltas;
  const std::size_t count = 1 + 3 * deltas.size();
  std::vector<std::vector<double>> parts(count);
  for (const Scenario& s : scenarios_) {
    std::vector<Vec3<double>> starts(count, s.pose0);
    for (std::size_t j = 1; j < count; ++j)
      starts[j][static_cast<Eigen::Index>((j - 1) / deltas.size())] += deltas[(j - 1) % deltas.size()];
    const std::vector<Eigen::VectorXd> same(count, theta);
    const std::vector<Indices<double>> r =
        simulate_batch(family_, s, same, threads, IndexScope::kSamples, nullptr, 0, &starts);
    for (std::size_t j = 0; j < count; ++j)
      parts[j].push_back(uses_effort_ ? scenario_value(objective_, r[j]) : r[j].objective);
  }
  v.values.resize(count);
  for (std::size_t j = 0; j < count; ++j) v.values[j] = mean_of(parts[j]);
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
