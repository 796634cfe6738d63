// Ceres Solver as a tuner (docs/tuners.md): four variants, all starting at
// TunerRunOptions::x0, default the centre of the box.
//
// ceres:trust_region — ceres::Problem with ONE residual r = sqrt(2·(O(θ) − c)), c =
//   objective_lower_bound (default 0), so ½r² = O − c: the least-squares cost is the
//   objective up to a constant. This assumes O ≥ c (true for ITAE sums and every test
//   function); a value below c is treated as c (r = 0, zero Jacobian: the solver sees a
//   global minimum there, which is what O < c means under the assumption) and counted in
//   the Summary message. The parameter block is the unit box u ∈ [0, 1]ⁿ, θ = lo + (hi −
//   lo)·u, bounded by SetParameterLowerBound/UpperBound (Ceres projects its steps), so
//   every coordinate has the same scale. Jacobian dr/du = (hi − lo)·∇O / r (0 where r = 0)
//   from Objective::evaluate_with_gradient, through a ceres::CostFunction subclass.
//   Levenberg–Marquardt with Levenberg's identity regulariser (no Jacobi scaling,
//   min/max_lm_diagonal = 1): with a rank-one Jacobian, Ceres' default Marquardt scaling
//   D = diag(JᵀJ) would step ∝ 1/J_i, hugely along flat coordinates; with D = I the step is
//   the minimum-norm Gauss–Newton step, along the gradient, of the length that zeroes the
//   linearised residual. It is exact in one step for a round bowl with minimum 0, and a
//   (scaled) steepest descent in curved valleys (Rosenbrock), so expect it to be slow there.
// ceres:lbfgs — ceres::GradientProblem, LBFGS directions with a Wolfe line search.
//   The bounds enter through the smooth change of variables
//     θ = lo + (hi − lo)·(1 + sin φ)/2,   dθ/dφ = (hi − lo)·cos φ / 2,
//   φ unconstrained, φ = 0 at the box centre. The sine (rather than a logistic) reaches the
//   bounds exactly and keeps the gradient O(1) at the centre; its price is that dθ/dφ = 0
//   on the bounds, so an optimum on a bound is approached slowly.
// ceres:trust_region_numeric, ceres:lbfgs_numeric — the same, with the gradient of O by
//   finite differences instead of evaluate_with_gradient. Ceres 2.1 has
//   NumericDiffFirstOrderFunction, but only with the dimension fixed at compile time, and
//   its numeric-diff cost functions do not know the bounds (a probe outside the box would
//   be clamped by the EvaluationBudget and silently halve the derivative on an active
//   bound). So the differences are taken here, through the EvaluationBudget, each probe
//   one budgeted evaluation: central differences in the solver's variables (u for the
//   trust region, φ for LBFGS) with step h_i = relative_step·max(|y_i|, 1), one-sided where
//   a central probe would leave the unit box. 2n evaluations per gradient.
//
// Gradient variants call evaluate_with_gradient for EVERY point (also where Ceres wants
// only a value) so value and gradient belong to the same, possibly smoothed, function;
// a one-point cache serves Ceres' habit of re-evaluating an accepted point with Jacobians,
// so that costs no second evaluation. Numeric variants use Objective::evaluate only.
//
// Budget: when the EvaluationBudget refuses an evaluation the cost function returns false
// (Ceres treats the step as invalid), and an IterationCallback returns
// SOLVER_TERMINATE_SUCCESSFULLY once the budget is spent; either way the Summary says
// "budget exhausted". Exceptions of the objective are caught in the cost function
// (exception barrier), the solver is aborted, and the exception is rethrown after Solve.
// Ceres runs silently (logging_type = SILENT, minimizer_progress_to_stdout = false) and
// single-threaded.
#pragma once

#include <string>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

enum class CeresMethod { kTrustRegion, kLbfgs };

struct CeresOptions {
  CeresMethod method = CeresMethod::kTrustRegion;
  bool numeric_derivatives = false;   // the *_numeric variants
  int max_iterations = 100000;        // solver iterations; the budget normally stops first
  double function_tolerance = 1e-10;  // Ceres' |Δcost| / cost
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-10;
  double numeric_relative_step = 1e-6;  // finite-difference step, see above
  double objective_lower_bound = 0.0;   // c of the trust-region residual

  bool IsValid(std::string* why) const;
  // "ceres:trust_region", "ceres:lbfgs", "ceres:trust_region_numeric", "ceres:lbfgs_numeric"
  std::string tuner_name() const;
};

// Throws std::invalid_argument for invalid options/run options/bounds, or an analytic
// variant on an objective without a gradient; rethrows the objective's exceptions.
// Summary::iteration_best_cost has the best-so-far after each Ceres iteration (index 0:
// the start point).
Summary run_ceres(const Objective& objective, const TunerRunOptions& run,
                  const CeresOptions& options = {});

}  // namespace auvtune::tuners
