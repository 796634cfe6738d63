#include "tuners/tuner.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace auvtune::tuners {

bool TunerRunOptions::IsValid(std::string* why) const {
  if (budget <= 0) {
    *why = "budget must be > 0, got " + std::to_string(budget);
    return false;
  }
  if (threads < 1) {
    *why = "threads must be >= 1, got " + std::to_string(threads);
    return false;
  }
  if (x0) {
    for (Eigen::Index i = 0; i < x0->size(); ++i) {
      if (!std::isfinite((*x0)[i])) {
        *why = "x0[" + std::to_string(i) + "] must be finite, got " + format_double((*x0)[i]);
        return false;
      }
    }
  }
  return true;
}

const char* to_string(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::kConverged:
      return "converged";
    case TerminationReason::kIterationLimit:
      return "iteration limit";
    case TerminationReason::kBudgetExhausted:
      return "budget exhausted";
    case TerminationReason::kSolverFailure:
      return "solver failure";
  }
  return "unknown";
}

std::string Summary::BriefReport() const {
  std::ostringstream out;
  out << tuner << ": " << to_string(termination_reason) << ", best " << format_double(best_cost)
      << " (initial " << format_double(initial_cost) << "), " << evaluations_used << " evals ("
      << gradient_evaluations << " gradient";
  if (abandoned_evaluations > 0) out << ", " << abandoned_evaluations << " abandoned";
  out << "), " << wall_time_s << " s";
  if (has_validated)
    out << ", validated " << validated.mean << " ± " << validated.stddev
        << " (n=" << validated.values.size() << ")";
  return out.str();
}

namespace detail {

Eigen::VectorXd start_point(const EvaluationBudget& budget, const TunerRunOptions& run) {
  if (!run.x0) return budget.centre();
  const Eigen::VectorXd& x0 = *run.x0;
  if (x0.size() != budget.dimension())
    throw std::invalid_argument("x0 has " + std::to_string(x0.size()) + " coordinates, the objective " +
                                std::to_string(budget.dimension()));
  const Bounds& b = budget.bounds();
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    if (!(x0[i] >= b.lower[i] && x0[i] <= b.upper[i]))
      throw std::invalid_argument("x0[" + std::to_string(i) + "] = " + format_double(x0[i]) +
                                  " is outside the bounds [" + format_double(b.lower[i]) + ", " +
                                  format_double(b.upper[i]) + "]");
  }
  return x0;
}

Summary finish_summary(EvaluationBudget& budget, const TunerRunOptions& run, std::string tuner,
                       TerminationReason reason, std::string message, double initial_cost,
                       std::vector<double> iteration_best_cost) {
  Summary s;
  s.tuner = std::move(tuner);
  s.termination_reason = reason;
  s.message = std::move(message);
  s.wall_time_s = budget.elapsed_s();
  s.best_cost = budget.best_value();
  s.best_theta = budget.has_best() ? budget.best_theta() : budget.centre();
  s.initial_cost = initial_cost;
  s.evaluations_used = budget.evaluations_used();
  s.gradient_evaluations = budget.gradient_evaluations();
  s.abandoned_evaluations = budget.abandoned();
  s.iteration_best_cost = std::move(iteration_best_cost);
  s.trace = budget.take_trace();
  budget.finish();
  if (run.validate && budget.has_best()) {
    s.validated = budget.objective().validate(s.best_theta, run.threads);
    s.has_validated = true;
  }
  return s;
}

}  // namespace detail

}  // namespace auvtune::tuners
