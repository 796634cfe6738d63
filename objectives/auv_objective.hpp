// O(θ) = ITAE_x + ITAE_y + ITAE_ψ of one nominal closed-loop rollout (docs/indices.md), for one
// controller family, as the generic tuners::Objective every tuner minimises — or, with an
// ObjectiveSpec (objectives/objective_spec.hpp), the ITAE sum plus weighted effort and/or
// the mean over a set of K scenarios (one evaluation = one θ = K rollouts).
#pragma once

#include <memory>

#include "closed_loop/controller_family.hpp"
#include "objectives/objective_spec.hpp"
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
  // With `spec` (validated; std::invalid_argument for a bad one). The bounds are those of
  // `scenario` (every scenario of a set must share its family's parameter box).
  AuvObjective(ControllerFamily family, Scenario scenario, AuvObjectiveOptions options, ObjectiveSpec spec);

  ControllerFamily family() const { return family_; }
  const Scenario& scenario() const { return scenario_; }
  const ObjectiveSpec& spec() const { return objective_; }
  // Rollouts per evaluation: K (1 without a scenario set).
  int rollouts_per_evaluation() const { return static_cast<int>(scenarios_.size()); }

  int dimension() const override { return spec_.dimension(); }
  tuners::Bounds bounds() const override { return {spec_.lower, spec_.upper}; }
  std::vector<std::string> names() const override { return spec_.names; }

  double evaluate(const Eigen::VectorXd& theta) const override;
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override;

  // The partial ITAE sum of a rollout is a lower bound of its f_s for both kinds (the effort
  // term is ≥ 0). Without a set (K = 1) it is what an abandoned member gets. With a set the K
  // scenarios run one after the other: scenario j's rollouts get the threshold K·t − (sum of
  // the member's exact f_s so far), and a member that stops, or whose exact parts alone are
  // already past K·t, is abandoned with the bound (exact parts + partial sum) / K — every
  // remaining f_s is ≥ 0, and rounded sums of non-negative terms are monotone — and runs no
  // further scenario. A bound that rounding leaves not above t is not used: that scenario
  // runs again in full.
  void evaluate_batch_bounded(const std::vector<Eigen::VectorXd>& population,
                              const std::vector<double>& abandon_above, std::vector<double>* values,
                              std::vector<char>* abandoned, int threads) const override;

  bool has_gradient() const override { return objective_kind(objective_.kind).has_gradient; }
  // Exact O(θ), and the gradient by forward-mode autodiff (ceres::Jet) through the same
  // templated rollout, of the law smoothed by options.gradient_boundary_layer.
  double evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const override;

  tuners::ValidatedCost validate(const Eigen::VectorXd& theta, int threads) const override;

  // With a scenario set: one part per scenario (its f_s), named by spec().part_labels.
  std::vector<std::string> part_names() const override;
  double evaluate_parts(const Eigen::VectorXd& theta, std::vector<double>* parts) const override;
  void evaluate_batch_parts(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                            std::vector<std::vector<double>>* parts, int threads) const override;
  void evaluate_batch_parts_bounded(const std::vector<Eigen::VectorXd>& population,
                                    const std::vector<double>& abandon_above, std::vector<double>* values,
                                    std::vector<std::vector<double>>* parts, std::vector<char>* abandoned,
                                    int threads) const override;

 private:
  // The mean of `parts` (exactly parts[0] for K = 1).
  static double mean_of(const std::vector<double>& parts);
  double value_on(const Scenario& s, const Eigen::VectorXd& theta) const;

  ControllerFamily family_;
  Scenario scenario_;
  AuvObjectiveOptions options_;
  ObjectiveSpec objective_;
  bool uses_effort_ = false;
  std::vector<Scenario> scenarios_;           // the K scenarios averaged (scenario_ alone for K = 1)
  std::vector<Scenario> gradient_scenarios_;  // the same with the gradient's boundary layer
  ParameterSpec spec_;
};

// Gradient of O(θ) on `scenario` by Jets; returns O. Defined in auv_gradient.cpp.
double objective_gradient(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                          Eigen::VectorXd* gradient);
// The same for f_s of `spec`'s kind (the ITAE sum, or plus weighted effort) on `scenario`.
double objective_gradient(ControllerFamily family, const Scenario& scenario, const ObjectiveSpec& spec,
                          const Eigen::VectorXd& theta, Eigen::VectorXd* gradient);

}  // namespace auvtune
