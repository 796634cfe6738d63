#include "tuners/ceres_tuner.hpp"
#include "tuners/tuner_entry.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace auvtune::tuners {

namespace {

// f(y) = O(θ(y)) and its gradient, through the EvaluationBudget, for one of the two
// variable maps (the affine map of the unit box u, or the sine map of φ). Captures
// exceptions (the barrier) and caches the last point. Ceres' callbacks are const; the state
// is mutable because Ceres runs single-threaded here.
class BudgetedFunction {
 public:
  enum class Map {
    kUnitBox,  // θ = lo + (hi − lo)·u, u ∈ [0, 1]
    kSine,     // θ = lo + (hi − lo)·(1 + sin φ)/2, φ ∈ R
  };

  BudgetedFunction(EvaluationBudget* budget, Map map, bool numeric, double relative_step)
      : budget_(budget),
        map_(map),
        numeric_(numeric),
        relative_step_(relative_step),
        lo_(budget->bounds().lower),
        hi_(budget->bounds().upper),
        n_(budget->dimension()) {}

  int dimension() const { return n_; }

  // θ(y).
  Eigen::VectorXd theta(const double* y) const {
    Eigen::VectorXd t(n_);
    for (int i = 0; i < n_; ++i) {
      const double unit = map_ == Map::kUnitBox ? y[i] : 0.5 * (1.0 + std::sin(y[i]));
      t[i] = lo_[i] + (hi_[i] - lo_[i]) * unit;
    }
    return t;
  }

  // Value and (if gradient != nullptr) gradient w.r.t. y. False if the budget refused an
  // evaluation or the objective threw (error() is then set).
  bool Evaluate(const double* y, double* value, double* gradient) const {
    if (error_) return false;  // keep the first exception; the callback aborts the solve
    try {
      return EvaluateOrRefuse(y, value, gradient);
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  const std::exception_ptr& error() const { return error_; }

 private:
  bool EvaluateOrRefuse(const double* y, double* value, double* gradient) const {
    const bool cached = cache_valid_ && std::memcmp(y, cache_y_.data(), sizeof(double) * n_) == 0;
    if (!cached) {
      cache_valid_ = false;
      cache_has_gradient_ = false;
      cache_y_.assign(y, y + n_);
      if (!numeric_) {
        // Always with gradient, see the header.
        Eigen::VectorXd grad_theta;
        const std::optional<double> v = budget_->evaluate_with_gradient(theta(y), &grad_theta);
        if (!v) return false;
        cache_value_ = *v;
        cache_gradient_ = chain_rule(y, grad_theta);
        cache_has_gradient_ = true;
      } else {
        const std::optional<double> v = budget_->evaluate(theta(y));
        if (!v) return false;
        cache_value_ = *v;
      }
      cache_valid_ = true;
    }
    *value = cache_value_;
    if (!gradient) return true;
    if (!cache_has_gradient_) {
      if (!finite_difference_gradient(y)) return false;
      cache_has_gradient_ = true;
    }
    for (int i = 0; i < n_; ++i) gradient[i] = cache_gradient_[i];
    return true;
  }

  // ∂f/∂y = ∂O/∂θ · dθ/dy.
  Eigen::VectorXd chain_rule(const double* y, const Eigen::VectorXd& grad_theta) const {
    Eigen::VectorXd g(n_);
    for (int i = 0; i < n_; ++i) {
      const double dunit = map_ == Map::kUnitBox ? 1.0 : 0.5 * std::cos(y[i]);
      g[i] = grad_theta[i] * (hi_[i] - lo_[i]) * dunit;
    }
    return g;
  }

  // Bound-aware central differences of f around y (f(y) = cache_value_), in y-space. All
  // probes go to the objective as one batch (in coordinate order, + before −), so a batched
  // objective evaluates them in SIMD lanes and an evaluation broker packs them with other
  // runs' points; the values, the trace and the budget are those of probing one by one.
  bool finite_difference_gradient(const double* y) const {
    cache_gradient_.setZero(n_);
    struct Probe {
      double plus, minus;
      int plus_index = -1, minus_index = -1;  // into the batch; -1: f(y) is used
    };
    std::vector<Probe> plan(static_cast<size_t>(n_));
    std::vector<Eigen::VectorXd> batch;
    std::vector<double> point(y, y + n_);
    auto add = [&](int i, double yi) {
      point[static_cast<size_t>(i)] = yi;
      batch.push_back(theta(point.data()));
      point[static_cast<size_t>(i)] = y[i];
      return static_cast<int>(batch.size()) - 1;
    };
    for (int i = 0; i < n_; ++i) {
      if (hi_[i] == lo_[i]) continue;  // a fixed coordinate: gradient 0
      Probe& p = plan[static_cast<size_t>(i)];
      const bool boxed = map_ == Map::kUnitBox;
      const double h = relative_step_ * std::max(std::abs(y[i]), 1.0);
      const double lo = boxed ? 0.0 : -std::numeric_limits<double>::infinity();
      const double hi = boxed ? 1.0 : std::numeric_limits<double>::infinity();
      p.plus = y[i] + h;
      p.minus = y[i] - h;
      const bool plus_ok = p.plus <= hi, minus_ok = p.minus >= lo;
      if (!plus_ok && !minus_ok) {  // the interval is narrower than 2h: use its ends
        p.plus = hi;
        p.minus = lo;
      }
      if (plus_ok || !minus_ok) p.plus_index = add(i, p.plus);
      if (minus_ok || !plus_ok) p.minus_index = add(i, p.minus);
    }
    std::vector<double> values;
    if (budget_->evaluate_batch(batch, &values) < static_cast<int>(batch.size())) return false;
    for (int i = 0; i < n_; ++i) {
      if (hi_[i] == lo_[i]) continue;
      const Probe& p = plan[static_cast<size_t>(i)];
      const double f_hi = p.plus_index >= 0 ? values[static_cast<size_t>(p.plus_index)] : cache_value_;
      const double f_lo = p.minus_index >= 0 ? values[static_cast<size_t>(p.minus_index)] : cache_value_;
      const double y_hi = p.plus_index >= 0 ? p.plus : y[i];
      const double y_lo = p.minus_index >= 0 ? p.minus : y[i];
      cache_gradient_[i] = (f_hi - f_lo) / (y_hi - y_lo);
    }
    return true;
  }

  EvaluationBudget* budget_;
  const Map map_;
  const bool numeric_;
  const double relative_step_;
  const Eigen::VectorXd lo_, hi_;
  const int n_;

  mutable std::exception_ptr error_;
  mutable bool cache_valid_ = false;
  mutable bool cache_has_gradient_ = false;
  mutable std::vector<double> cache_y_;
  mutable double cache_value_ = 0.0;
  mutable Eigen::VectorXd cache_gradient_;
};

// r(u) = sqrt(2·(O(θ(u)) − c)), dr/du = ∇_u O / r.
class SqrtObjectiveCost final : public ceres::CostFunction {
 public:
  SqrtObjectiveCost(const BudgetedFunction* f, double lower_bound, int* below_lower_bound)
      : f_(f), lower_bound_(lower_bound), below_lower_bound_(below_lower_bound) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(f->dimension());
    gradient_.resize(static_cast<size_t>(f->dimension()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    double value = 0.0;
    if (!f_->Evaluate(parameters[0], &value, want_jacobian ? gradient_.data() : nullptr))
      return false;
    double shifted = value - lower_bound_;
    if (!(shifted >= 0.0)) {
      ++*below_lower_bound_;
      shifted = 0.0;
    }
    const double r = std::sqrt(2.0 * shifted);
    residuals[0] = r;
    if (want_jacobian)
      for (int i = 0; i < f_->dimension(); ++i)
        jacobians[0][i] = r > 0.0 ? gradient_[static_cast<size_t>(i)] / r : 0.0;
    return true;
  }

 private:
  const BudgetedFunction* f_;
  const double lower_bound_;
  int* below_lower_bound_;
  mutable std::vector<double> gradient_;
};

class BudgetedFirstOrderFunction final : public ceres::FirstOrderFunction {
 public:
  explicit BudgetedFirstOrderFunction(const BudgetedFunction* f) : f_(f) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    return f_->Evaluate(parameters, cost, gradient);
  }
  int NumParameters() const override { return f_->dimension(); }

 private:
  const BudgetedFunction* f_;
};

// Records the per-iteration best and stops on an exception or a spent budget.
class BudgetCallback final : public ceres::IterationCallback {
 public:
  BudgetCallback(const EvaluationBudget* budget, const BudgetedFunction* f,
                 std::vector<double>* iteration_best)
      : budget_(budget), f_(f), iteration_best_(iteration_best) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    iteration_best_->push_back(budget_->best_value());
    if (f_->error()) return ceres::SOLVER_ABORT;
    if (budget_->exhausted()) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const EvaluationBudget* budget_;
  const BudgetedFunction* f_;
  std::vector<double>* iteration_best_;
};

TerminationReason to_reason(ceres::TerminationType type, const EvaluationBudget& budget) {
  if (budget.refused() || type == ceres::USER_SUCCESS) return TerminationReason::kBudgetExhausted;
  switch (type) {
    case ceres::CONVERGENCE:
      return TerminationReason::kConverged;
    case ceres::NO_CONVERGENCE:
      return TerminationReason::kIterationLimit;
    default:
      return TerminationReason::kSolverFailure;
  }
}

}  // namespace

bool CeresOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be >= 1, got " + std::to_string(max_iterations);
    return false;
  }
  const std::pair<const char*, double> tolerances[] = {
      {"function_tolerance", function_tolerance},
      {"gradient_tolerance", gradient_tolerance},
      {"parameter_tolerance", parameter_tolerance}};
  for (const auto& [name, value] : tolerances) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      *why = std::string(name) + " must be finite and >= 0, got " + format_double(value);
      return false;
    }
  }
  if (!(std::isfinite(numeric_relative_step) && numeric_relative_step > 0.0)) {
    *why =
        "numeric_relative_step must be finite and > 0, got " + format_double(numeric_relative_step);
    return false;
  }
  if (!std::isfinite(objective_lower_bound)) {
    *why = "objective_lower_bound must be finite, got " + format_double(objective_lower_bound);
    return false;
  }
  return true;
}

std::string CeresOptions::tuner_name() const {
  return std::string("ceres:") + (method == CeresMethod::kTrustRegion ? "trust_region" : "lbfgs") +
         (numeric_derivatives ? "_numeric" : "");
}

namespace {

// u_i of the start point: exactly 1/2 (the centre of the box) without TunerRunOptions::x0,
// else (x0_i − lo_i) / (hi_i − lo_i) in [0, 1] (1/2 on a degenerate interval). Mapped back,
// θ may differ from x0 in the last bits (the maps round).
double unit_coordinate(const std::optional<Eigen::VectorXd>& x0, const Bounds& bounds, int i) {
  if (!x0) return 0.5;
  const Eigen::VectorXd& theta = *x0;
  const double width = bounds.upper[i] - bounds.lower[i];
  if (!(width > 0.0)) return 0.5;
  return std::clamp((theta[i] - bounds.lower[i]) / width, 0.0, 1.0);
}

}  // namespace

Summary run_ceres(const Objective& objective, const TunerRunOptions& run,
                  const CeresOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "ceres options");
  const std::string tuner = options.tuner_name();
  if (!options.numeric_derivatives && !objective.has_gradient())
    throw std::invalid_argument("tuner '" + tuner +
                                "' needs a gradient, but the objective has none (use '" + tuner +
                                "_numeric')");
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);
  const int n = budget.dimension();
  detail::start_point(budget, run);  // checks x0
  std::vector<double> iteration_best;
  std::string message;
  ceres::TerminationType termination = ceres::FAILURE;

  if (options.method == CeresMethod::kTrustRegion) {
    BudgetedFunction f(&budget, BudgetedFunction::Map::kUnitBox, options.numeric_derivatives,
                       options.numeric_relative_step);
    BudgetCallback callback(&budget, &f, &iteration_best);
    int below_lower_bound = 0;
    // u of the start point (x0, default the centre of the box: u = 1/2).
    std::vector<double> u(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) u[static_cast<size_t>(i)] = unit_coordinate(run.x0, budget.bounds(), i);

    ceres::Problem problem;
    problem.AddResidualBlock(
        new SqrtObjectiveCost(&f, options.objective_lower_bound, &below_lower_bound), nullptr,
        u.data());
    for (int i = 0; i < n; ++i) {
      problem.SetParameterLowerBound(u.data(), i, 0.0);
      problem.SetParameterUpperBound(u.data(), i, 1.0);
    }
    ceres::Solver::Options solver_options;
    solver_options.minimizer_type = ceres::TRUST_REGION;
    solver_options.linear_solver_type = ceres::DENSE_QR;
    // One residual: the Gauss–Newton system is rank one, and which of its solutions the step
    // takes is set by the regularisation metric. Ceres' defaults (Jacobi scaling, Marquardt's
    // D = diag(JᵀJ)) give δ_i ∝ 1/J_i, huge steps along the flattest coordinates. Identity
    // scaling in the unit box (Levenberg's D = I) gives the minimum-norm step, along the
    // gradient, with the length that zeroes the linearised residual.
    solver_options.jacobi_scaling = false;
    solver_options.min_lm_diagonal = 1.0;
    solver_options.max_lm_diagonal = 1.0;
    solver_options.max_num_iterations = options.max_iterations;
    solver_options.function_tolerance = options.function_tolerance;
    solver_options.gradient_tolerance = options.gradient_tolerance;
    solver_options.parameter_tolerance = options.parameter_tolerance;
    solver_options.num_threads = 1;
    solver_options.logging_type = ceres::SILENT;
    solver_options.minimizer_progress_to_stdout = false;
    solver_options.callbacks.push_back(&callback);
    ceres::Solver::Summary ceres_summary;
    ceres::Solve(solver_options, &problem, &ceres_summary);
    if (f.error()) std::rethrow_exception(f.error());
    termination = ceres_summary.termination_type;
    message = "Ceres: " + ceres_summary.message + " (" +
              std::to_string(ceres_summary.iterations.size()) + " iterations)";
    if (below_lower_bound > 0)
      message += "; " + std::to_string(below_lower_bound) +
                 " cost-function call(s) saw O < objective_lower_bound " +
                 format_double(options.objective_lower_bound) + " (treated as equal)";
  } else {
    BudgetedFunction f(&budget, BudgetedFunction::Map::kSine, options.numeric_derivatives,
                       options.numeric_relative_step);
    BudgetCallback callback(&budget, &f, &iteration_best);
    // φ of the start point: sin φ = 2u − 1 (the centre of the box: φ = 0).
    std::vector<double> phi(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      phi[static_cast<size_t>(i)] = std::asin(2.0 * unit_coordinate(run.x0, budget.bounds(), i) - 1.0);

    ceres::GradientProblem problem(new BudgetedFirstOrderFunction(&f));
    ceres::GradientProblemSolver::Options solver_options;
    solver_options.line_search_direction_type = ceres::LBFGS;
    solver_options.max_num_iterations = options.max_iterations;
    solver_options.function_tolerance = options.function_tolerance;
    solver_options.gradient_tolerance = options.gradient_tolerance;
    solver_options.parameter_tolerance = options.parameter_tolerance;
    solver_options.logging_type = ceres::SILENT;
    solver_options.minimizer_progress_to_stdout = false;
    solver_options.callbacks.push_back(&callback);
    ceres::GradientProblemSolver::Summary ceres_summary;
    ceres::Solve(solver_options, problem, phi.data(), &ceres_summary);
    if (f.error()) std::rethrow_exception(f.error());
    termination = ceres_summary.termination_type;
    message = "Ceres: " + ceres_summary.message + " (" +
              std::to_string(ceres_summary.iterations.size()) + " iterations)";
  }

  const double initial_cost = budget.first_value();
  return detail::finish_summary(budget, run, tuner, to_reason(termination, budget), message,
                                initial_cost, std::move(iteration_best));
}

}  // namespace auvtune::tuners

namespace auvtune::tuners {
namespace {
CeresOptions ceres_options(const std::string& name, CeresMethod method, bool numeric, const OptionMap& map) {
  CeresOptions o;
  o.method = method;
  o.numeric_derivatives = numeric;
  OptionReader r(name, map);
  r.read("max_iterations", &o.max_iterations);
  r.read("function_tolerance", &o.function_tolerance);
  r.read("gradient_tolerance", &o.gradient_tolerance);
  r.read("parameter_tolerance", &o.parameter_tolerance);
  r.read("numeric_relative_step", &o.numeric_relative_step);
  r.read("objective_lower_bound", &o.objective_lower_bound);
  r.finish();
  detail::require_valid(o, "ceres options");
  return o;
}

TunerEntry ceres_entry(const std::string& name, const std::string& description, CeresMethod method, bool numeric) {
  return {{name, description + " (--opt max_iterations, *_tolerance, numeric_relative_step)", !numeric, false, true, true},
          [=](const OptionMap& m) { ceres_options(name, method, numeric, m); },
          [=](const Objective& f, const TunerRunOptions& run, const OptionMap& m) {
            return run_ceres(f, run, ceres_options(name, method, numeric, m));
          }};
}
}  // namespace

std::vector<TunerEntry> ceres_tuner_entries() {
  return {ceres_entry("ceres:trust_region",
                      "Ceres trust region (Levenberg-Marquardt) on r = sqrt(2 O), box bounds, analytic gradient, from x0 (default "
                      "the box centre); "
                      "needs a gradient",
                      CeresMethod::kTrustRegion, false),
          ceres_entry("ceres:trust_region_numeric",
                      "Ceres trust region on r = sqrt(2 O), gradient by bound-aware central differences",
                      CeresMethod::kTrustRegion, true),
          ceres_entry("ceres:lbfgs",
                      "Ceres LBFGS line search, bounds by theta = lo + (hi-lo)(1+sin phi)/2, analytic gradient, from x0 "
                      "(default the box centre); "
                      "needs a gradient",
                      CeresMethod::kLbfgs, false),
          ceres_entry("ceres:lbfgs_numeric", "Ceres LBFGS line search in phi (sine map), gradient by central differences",
                      CeresMethod::kLbfgs, true)};
}

}  // namespace auvtune::tuners
