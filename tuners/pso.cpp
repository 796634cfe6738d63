#include "tuners/pso.hpp"
#include "tuners/tuner_entry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {

namespace {

bool finite_at_least(double x, double lo) { return std::isfinite(x) && x >= lo; }

}  // namespace

bool PsoOptions::IsValid(std::string* why) const {
  if (swarm_size < 1) {
    *why = "swarm_size must be >= 1, got " + std::to_string(swarm_size);
    return false;
  }
  if (iterations < 1) {
    *why = "iterations must be >= 1, got " + std::to_string(iterations);
    return false;
  }
  if (!(inertia >= 0.0 && inertia <= 1.0)) {
    *why = "inertia must be in [0, 1], got " + format_double(inertia);
    return false;
  }
  if (!finite_at_least(cognitive, 0.0)) {
    *why = "cognitive (c1) must be finite and >= 0, got " + format_double(cognitive);
    return false;
  }
  if (!finite_at_least(social, 0.0)) {
    *why = "social (c2) must be finite and >= 0, got " + format_double(social);
    return false;
  }
  if (!(std::isfinite(velocity_clamp_fraction) && velocity_clamp_fraction > 0.0)) {
    *why = "velocity_clamp_fraction must be finite and > 0, got " +
           format_double(velocity_clamp_fraction);
    return false;
  }
  return true;
}

Summary run_pso(const Objective& objective, const TunerRunOptions& run, const PsoOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "pso options");
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);

  const int n = budget.dimension();
  const int swarm = options.swarm_size;
  const Eigen::VectorXd& lb = budget.bounds().lower;
  const Eigen::VectorXd& ub = budget.bounds().upper;
  const Eigen::VectorXd v_max = options.velocity_clamp_fraction * (ub - lb);
  const double inf = std::numeric_limits<double>::infinity();

  UniformRng rng(run.seed);
  std::vector<Eigen::VectorXd> x(static_cast<size_t>(swarm), Eigen::VectorXd(n));
  std::vector<Eigen::VectorXd> v(static_cast<size_t>(swarm), Eigen::VectorXd::Zero(n));
  for (Eigen::VectorXd& xi : x)
    for (int d = 0; d < n; ++d) xi[d] = rng.uniform(lb[d], ub[d]);

  std::vector<Eigen::VectorXd> pbest = x;
  std::vector<double> pbest_cost(static_cast<size_t>(swarm), inf);
  Eigen::VectorXd gbest = x.front();
  double gbest_cost = inf;
  double initial_cost = inf;
  std::vector<double> iteration_best;
  std::vector<double> values;

  TerminationReason reason = TerminationReason::kIterationLimit;
  for (int it = 0; it < options.iterations; ++it) {
    if (it > 0) {
      // Eqs. 18–19: velocity and position update with the previous iteration's bests.
      for (size_t i = 0; i < x.size(); ++i) {
        for (int d = 0; d < n; ++d) {
          const double r1 = rng.uniform();
          const double r2 = rng.uniform();
          double vd = options.inertia * v[i][d] + options.cognitive * r1 * (pbest[i][d] - x[i][d]) +
                      options.social * r2 * (gbest[d] - x[i][d]);
          vd = std::clamp(vd, -v_max[d], v_max[d]);
          v[i][d] = vd;
          x[i][d] = std::clamp(x[i][d] + vd, lb[d], ub[d]);
        }
      }
    }
    if (budget.exhausted()) {
      reason = TerminationReason::kBudgetExhausted;
      break;
    }
    // Early abandoning: a particle's value only matters if it is below its personal best
    // (which is never below the global best), so the personal best is its threshold.
    const int evaluated = budget.evaluate_batch(x, &values, run.early_abandoning ? &pbest_cost : nullptr);
    // Eqs. 20–21: personal and global bests, in particle order.
    for (int i = 0; i < evaluated; ++i) {
      const double f = values[static_cast<size_t>(i)];
      if (f < pbest_cost[static_cast<size_t>(i)]) {
        pbest_cost[static_cast<size_t>(i)] = f;
        pbest[static_cast<size_t>(i)] = x[static_cast<size_t>(i)];  // already inside the bounds
      }
      if (f < gbest_cost) {
        gbest_cost = f;
        gbest = pbest[static_cast<size_t>(i)];
      }
    }
    if (it == 0) initial_cost = gbest_cost;
    iteration_best.push_back(gbest_cost);
    if (evaluated < swarm) {
      reason = TerminationReason::kBudgetExhausted;
      break;
    }
  }
  const std::string message = std::to_string(iteration_best.size()) + " of " +
                              std::to_string(options.iterations) + " iterations, swarm " +
                              std::to_string(swarm);
  return detail::finish_summary(budget, run, "pso", reason, message, initial_cost,
                                std::move(iteration_best));
}

}  // namespace auvtune::tuners

namespace auvtune::tuners {
namespace {
PsoOptions pso_options(const OptionMap& map) {
  PsoOptions o;
  OptionReader r("pso", map);
  r.read("swarm_size", &o.swarm_size);
  r.read("iterations", &o.iterations);
  r.read("inertia", &o.inertia);
  r.read("cognitive", &o.cognitive);
  r.read("social", &o.social);
  r.read("velocity_clamp_fraction", &o.velocity_clamp_fraction);
  r.finish();
  detail::require_valid(o, "pso options");
  return o;
}
}  // namespace

std::vector<TunerEntry> pso_tuner_entries() {
  return {{{"pso",
            "particle swarm as in the paper: swarm 50, 100 iterations, w=0.72, c1=c2=1.5 (--opt swarm_size, "
            "iterations, inertia, cognitive, social, velocity_clamp_fraction)",
            false, true, false, false},
           [](const OptionMap& m) { pso_options(m); },
           [](const Objective& f, const TunerRunOptions& run, const OptionMap& m) {
             return run_pso(f, run, pso_options(m));
           }}};
}

}  // namespace auvtune::tuners
