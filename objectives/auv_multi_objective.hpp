// The vehicle's bi-objective tuning problems (docs/indices.md section 8): for one controller
// family, θ ↦ (ITAE sum, control index) where both values come from the SAME closed-loop
// rollout of θ (or, for a scenario set of K scenarios, from the same K rollouts, each value
// the mean over them):
//
//   "itae,effort"      (O(θ) (I8),  effort_stages (I14), N²·s)                           (I17)
//   "itae,chattering"  (O(θ) (I8),  chattering_stages (I15), N)                          (I18)
//
// The control indices are the per-stage ones: they count the force at every evaluation of
// the law (each RK4 stage), i.e. what the plant receives; the sample-only chattering (I10)
// misses the sign() switching inside a step by orders of magnitude (docs/indices.md
// section 4), and the effort is taken the same way for consistency. The rollouts run with
// IndexScope::kStages, which leaves O(θ) bit for bit what the single-objective tuners see.
//
// A rollout whose state or objective went non-finite scores O = kNonFinitePenalty (10¹⁰,
// as everywhere) and kNonFiniteControlPenalty (10³⁰) as its control index, as does a finite
// rollout whose control index overflowed; so such a point is dominated by every rollout
// that stayed finite (whose effort, in N²·s, is far below 10³⁰ here).
#pragma once

#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/indices.hpp"
#include "closed_loop/scenario.hpp"
#include "tuners/multi_objective.hpp"

namespace auvtune {

inline constexpr double kNonFiniteControlPenalty = 1.0e30;

struct ObjectivePair {
  std::string name;                          // "itae,effort", as --objectives takes it
  std::vector<std::string> columns;          // CSV/JSON names: "itae_sum", "effort_stages_N2s"
  std::vector<std::string> axis_labels;      // for plots, with units
  std::string description;                   // one line
  double Indices<double>::*control = nullptr;  // the second value: a stage control index
};

// The registry, in display order: itae,effort and itae,chattering.
const std::vector<ObjectivePair>& objective_pairs();
// Throws std::invalid_argument naming `name` and listing the known pairs.
const ObjectivePair& objective_pair(const std::string& name);

// The pair's two values of one rollout's indices (computed with IndexScope::kStages), with
// the penalties above.
Eigen::Vector2d pair_values(const ObjectivePair& pair, const Indices<double>& indices);

class AuvMultiObjective : public tuners::MultiObjective {
 public:
  // `scenarios`: the K >= 1 scenarios averaged (one: the usual single rollout); every one must
  // give the family the same parameter box. Throws std::invalid_argument for an unknown pair,
  // an empty set or differing boxes.
  AuvMultiObjective(ControllerFamily family, std::vector<Scenario> scenarios, const std::string& pair);

  ControllerFamily family() const { return family_; }
  const ObjectivePair& pair() const { return *pair_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }

  int dimension() const override { return spec_.dimension(); }
  int objective_count() const override { return 2; }
  tuners::Bounds bounds() const override { return {spec_.lower, spec_.upper}; }
  std::vector<std::string> names() const override { return spec_.names; }
  std::vector<std::string> objective_names() const override { return pair_->columns; }

  // The scalar rollout(s) (simulate()).
  Eigen::VectorXd evaluate(const Eigen::VectorXd& theta) const override;
  // The batched SIMD-lane rollout (simulate_batch), bit-identical per member to evaluate().
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<Eigen::VectorXd>* values,
                      int threads) const override;

 private:
  Eigen::VectorXd mean_of(const std::vector<Eigen::Vector2d>& per_scenario) const;

  ControllerFamily family_;
  std::vector<Scenario> scenarios_;
  const ObjectivePair* pair_;
  ParameterSpec spec_;
};

}  // namespace auvtune
