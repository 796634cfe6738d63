#include "python/python_problem.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

#include "support/format.hpp"

namespace auvtune::python {

namespace {

std::string problem_label(const std::string& id, int instance) {
  return "auvtune.Problem('" + id + "', instance=" + std::to_string(instance) + ")";
}

Problem make_checked(const std::string& id, int instance, const std::vector<std::string>& overrides) {
  try {
    return make_problem(id, instance, overrides);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(problem_label(id, instance) + ": " + e.what());
  }
}

}  // namespace

PythonProblem::PythonProblem(const std::string& id, int instance, const std::vector<std::string>& overrides)
    : problem_(make_checked(id, instance, overrides)),
      overrides_(overrides),
      objective_(std::make_unique<AuvObjective>(problem_.family, problem_.scenario, AuvObjectiveOptions{},
                                                problem_.objective)) {}

std::string PythonProblem::label() const { return problem_label(problem_.id, problem_.instance); }

void PythonProblem::check_point(const double* x, Eigen::Index size, const std::string& what) const {
  const ParameterSpec& p = problem_.parameters;
  if (size != p.dimension()) {
    std::string names;
    for (const std::string& n : p.names) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument(label() + ": " + what + " has " + std::to_string(size) + " values, expected " +
                                std::to_string(p.dimension()) + " (" + names + ")");
  }
  for (Eigen::Index i = 0; i < size; ++i) {
    const std::string name = what + "[" + std::to_string(i) + "] (" + p.names[static_cast<std::size_t>(i)] + ")";
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(label() + ": " + name + " = " + format_double(x[i]) + " is not a finite number");
    if (!(x[i] >= p.lower[i] && x[i] <= p.upper[i]))
      throw std::invalid_argument(label() + ": " + name + " = " + format_double(x[i]) + " is outside its bounds [" +
                                  format_double(p.lower[i]) + ", " + format_double(p.upper[i]) + "]");
  }
}

double PythonProblem::evaluate(const Eigen::VectorXd& x) const {
  check_point(x.data(), x.size(), "x");
  return objective_->evaluate(x);
}

std::vector<double> PythonProblem::evaluate_batch(const std::vector<Eigen::VectorXd>& rows, int threads) const {
  check_threads(threads, label() + ": evaluate_batch threads");
  for (std::size_t i = 0; i < rows.size(); ++i)
    check_point(rows[i].data(), rows[i].size(), "X[" + std::to_string(i) + "]");
  std::vector<double> values;
  objective_->evaluate_batch(rows, &values, threads);
  return values;
}

tuners::ValidatedCost PythonProblem::validate(const Eigen::VectorXd& x) const {
  check_point(x.data(), x.size(), "x");
  return objective_->validate(x, 1);
}

Indices<double> PythonProblem::simulate(const Eigen::VectorXd& x, Trace* trace, int trace_every) const {
  check_point(x.data(), x.size(), "x");
  if (trace_every < 1)
    throw std::invalid_argument(label() + ": simulate trace_every = " + std::to_string(trace_every) + " must be >= 1");
  return auvtune::simulate(problem_.family, problem_.scenario, x, trace, trace_every);
}

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void check_threads(int threads, const std::string& what) {
  if (threads < 1 || threads > 1024)
    throw std::invalid_argument(what + " = " + std::to_string(threads) + " must be in 1..1024");
}

}  // namespace auvtune::python
