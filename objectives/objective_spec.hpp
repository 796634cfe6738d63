// What a problem minimises, beyond "one rollout's ITAE sum" (docs/problems.md):
//
//   per scenario s:  f_s(θ) = ITAE_x + ITAE_y + ITAE_ψ                      (kind "itae")
//                    f_s(θ) = ITAE sum + w · ∫‖τ‖² dt / E_ref               (kind "itae_effort")
//   over the set:    O(θ)   = (1/K) Σ_{s=1..K} f_s(θ)                       (K = 1: O = f_1)
//
// A non-finite rollout scores kNonFinitePenalty (closed_loop/indices.hpp) as f_s, so the
// mean of a set with one blown-up scenario is at least the penalty / K. The kinds are a
// registry (objective_kinds()); "itae" with one scenario is exactly today's objective, bit
// for bit.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "closed_loop/indices.hpp"
#include "closed_loop/scenario.hpp"

namespace auvtune {

struct ObjectiveKind {
  std::string name;         // "itae", "itae_effort"
  std::string description;  // one line, for `auvtune problems` and the docs
  bool uses_effort = false;  // adds w · ∫‖τ‖² dt / E_ref
  bool has_gradient = true;  // the Jet rollout can differentiate it
};

// The registry, in display order.
const std::vector<ObjectiveKind>& objective_kinds();
// Throws std::invalid_argument naming `name` and listing the known kinds.
const ObjectiveKind& objective_kind(const std::string& name);

struct ObjectiveSpec {
  std::string kind = "itae";
  double effort_weight = 0.0;            // w (dimensionless), only for kinds that use effort
  double effort_reference_n2s = 1.0;     // E_ref (N²·s), > 0
  // The scenarios averaged besides the tuning scenario's own: empty means K = 1 (the
  // objective's scenario alone); otherwise the set IS these scenarios (the objective's own
  // scenario is then only its name holder) and `part_labels` names each, e.g. "instance_2".
  std::vector<Scenario> scenario_set;
  std::vector<std::string> part_labels;

  bool is_default() const { return kind == "itae" && scenario_set.empty(); }
};

// The trace's part names: empty without a set, else part_labels (or scenario_1..K).
inline std::vector<std::string> part_names(const ObjectiveSpec& spec) {
  if (spec.scenario_set.empty()) return {};
  if (!spec.part_labels.empty()) return spec.part_labels;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < spec.scenario_set.size(); ++i) out.push_back("scenario_" + std::to_string(i + 1));
  return out;
}

// Throws std::invalid_argument for an unknown kind, a negative or non-finite weight, a
// non-positive reference, or labels that do not match the set.
void validate_objective_spec(const ObjectiveSpec& spec);

// f_s of one rollout's indices; the penalty if the rollout or the value went non-finite.
template <typename S>
S scenario_value(const ObjectiveSpec& spec, bool uses_effort, const Indices<S>& r) {
  if (!uses_effort) return r.objective;
  if (r.nonfinite) return r.objective;  // already the penalty
  return r.objective + S(spec.effort_weight / spec.effort_reference_n2s) * r.control_effort_samples;
}
inline double scenario_value(const ObjectiveSpec& spec, const Indices<double>& r) {
  const bool effort = objective_kind(spec.kind).uses_effort;
  const double v = scenario_value<double>(spec, effort, r);
  return std::isfinite(v) ? v : kNonFinitePenalty;
}

}  // namespace auvtune
