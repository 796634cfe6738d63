// O(θ) = ITAE_x + ITAE_y + ITAE_ψ of one nominal closed-loop rollout (docs/indices.md), for one
// controller family, as the generic tuners::Objective every tuner minimises.
#pragma once

#include <memory>

#include "closed_loop/controller_family.hpp"
#include "tuners/objective.hpp"

namespace auvtune {

struct AuvObjectiveOptions {
  // Boundary layer φ of the smoothed switching law used ONLY for the gradient of
  // evaluate_with_gradient (docs/model.md; 0 = differentiate the exact law, whose sign() has a
  // zero derivative almost everywhere). The value returned is always the exact O(θ).
  double gradient_boundary_layer = 0.0;
  // Initial-state perturbations of the validated cost (docs/indices.md): each of x(0), y(0), ψ(0)
  // shifted by ±1e-9 and ±1e-6 (m or rad), plus the unperturbed rollout: 13 values.
  std::vector<double> validation_deltas = {-1e-6, -1e-9, 1e-9, 1e-6};
};

class AuvObjective : public tuners::Objective {
 public:
  // Bounds are the paper's (ParameterSpec) unless `bounds` is given.
  AuvObjective(ControllerFamily family, Scenario scenario, AuvObjectiveOptions options = {});

  ControllerFamily family() const { return family_; }
  const Scenario& scenario() const { return scenario_; }

  int dimension() const override { return spec_.dimension(); }
  tuners::Bounds bounds() const override { return {spec_.lower, spec_.upper}; }
  std::vector<std::string> names() const override { return spec_.names; }

  double evaluate(const Eigen::VectorXd& theta) const override;
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override;

  bool has_gradient() const override { return true; }
  // Exact O(θ), and the gradient by forward-mode autodiff (ceres::Jet) through the same
  // templated rollout, of the law smoothed by options.gradient_boundary_layer.
  double evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const override;

  tuners::ValidatedCost validate(const Eigen::VectorXd& theta) const override;

 private:
  ControllerFamily family_;
  Scenario scenario_;
  Scenario gradient_scenario_;
  AuvObjectiveOptions options_;
  ParameterSpec spec_;
};

// Gradient of O(θ) on `scenario` by Jets; returns O. Defined in auv_gradient.cpp.
double objective_gradient(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                          Eigen::VectorXd* gradient);

}  // namespace auvtune
