#include "objectives/auv_multi_objective.hpp"

#include <cmath>
#include <stdexcept>

#include "closed_loop/batch_rollout.hpp"

namespace auvtune {

const std::vector<ObjectivePair>& objective_pairs() {
  static const std::vector<ObjectivePair> pairs = {
      {"itae,effort",
       {"itae_sum", "effort_stages_N2s"},
       {"ITAE_x + ITAE_y + ITAE_ψ (m·s², rad·s²)", "control effort ∫‖τ‖² dt over the RK4 stages (N²·s)"},
       "the ITAE sum and the control effort (I14) of the same rollout", &Indices<double>::control_effort_stages},
      {"itae,chattering",
       {"itae_sum", "chattering_stages_N"},
       {"ITAE_x + ITAE_y + ITAE_ψ (m·s², rad·s²)", "chattering Σ‖τ_k − τ_(k−1)‖₁ over every evaluation of the law (N)"},
       "the ITAE sum and the chattering (I15) of the same rollout", &Indices<double>::chattering_stages},
  };
  return pairs;
}

const ObjectivePair& objective_pair(const std::string& name) {
  std::string known;
  for (const ObjectivePair& p : objective_pairs()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown objective pair '" + name + "'; known: " + known);
}

Eigen::Vector2d pair_values(const ObjectivePair& pair, const Indices<double>& r) {
  const double control = r.*pair.control;
  if (r.nonfinite) return {r.objective, kNonFiniteControlPenalty};  // r.objective is the penalty
  return {r.objective, std::isfinite(control) ? control : kNonFiniteControlPenalty};
}

AuvMultiObjective::AuvMultiObjective(ControllerFamily family, std::vector<Scenario> scenarios, const std::string& pair)
    : family_(family), scenarios_(std::move(scenarios)), pair_(&objective_pair(pair)) {
  if (scenarios_.empty()) throw std::invalid_argument("a multi-objective problem needs at least one scenario");
  spec_ = parameter_spec(family_, scenarios_.front());
  for (const Scenario& s : scenarios_) {
    const ParameterSpec other = parameter_spec(family_, s);
    if (other.lower != spec_.lower || other.upper != spec_.upper)
      throw std::invalid_argument("objective: scenario '" + s.name + "' of the set gives controller " + family_->name +
                                  " other parameter bounds than '" + scenarios_.front().name + "'");
  }
}

Eigen::VectorXd AuvMultiObjective::mean_of(const std::vector<Eigen::Vector2d>& per_scenario) const {
  if (per_scenario.size() == 1) return per_scenario[0];
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : per_scenario) sum += v;  // fixed order: deterministic
  return sum / static_cast<double>(per_scenario.size());
}

Eigen::VectorXd AuvMultiObjective::evaluate(const Eigen::VectorXd& theta) const {
  std::vector<Eigen::Vector2d> per_scenario;
  for (const Scenario& s : scenarios_)
    per_scenario.push_back(pair_values(*pair_, simulate(family_, s, theta, nullptr, 1, IndexScope::kStages)));
  return mean_of(per_scenario);
}

void AuvMultiObjective::evaluate_batch(const std::vector<Eigen::VectorXd>& population,
                                       std::vector<Eigen::VectorXd>* values, int threads) const {
  std::vector<std::vector<Eigen::Vector2d>> per_member(population.size());
  for (const Scenario& s : scenarios_) {
    const std::vector<Indices<double>> indices = simulate_batch(family_, s, population, threads, IndexScope::kStages);
    for (std::size_t i = 0; i < indices.size(); ++i) per_member[i].push_back(pair_values(*pair_, indices[i]));
  }
  values->resize(population.size());
  for (std::size_t i = 0; i < population.size(); ++i) (*values)[i] = mean_of(per_member[i]);
}

}  // namespace auvtune
