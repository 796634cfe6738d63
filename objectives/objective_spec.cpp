#include "objectives/objective_spec.hpp"

#include <stdexcept>

#include "support/format.hpp"

namespace auvtune {

const std::vector<ObjectiveKind>& objective_kinds() {
  static const std::vector<ObjectiveKind> kinds = {
      {"itae", "ITAE_x + ITAE_y + ITAE_psi of each rollout (the paper's objective)", false, true},
      {"itae_effort", "ITAE sum + effort_weight * integral |tau|^2 dt / effort_reference of each rollout", true, true},
  };
  return kinds;
}

const ObjectiveKind& objective_kind(const std::string& name) {
  std::string known;
  for (const ObjectiveKind& k : objective_kinds()) {
    if (k.name == name) return k;
    known += (known.empty() ? "" : ", ") + k.name;
  }
  throw std::invalid_argument("unknown objective '" + name + "'; known: " + known);
}

void validate_objective_spec(const ObjectiveSpec& spec) {
  const ObjectiveKind& kind = objective_kind(spec.kind);
  if (!(spec.effort_weight >= 0.0) || !std::isfinite(spec.effort_weight))
    throw std::invalid_argument("effort_weight must be finite and >= 0, got " + format_double(spec.effort_weight));
  if (!(spec.effort_reference_n2s > 0.0) || !std::isfinite(spec.effort_reference_n2s))
    throw std::invalid_argument("effort_reference must be finite and > 0, got " +
                                format_double(spec.effort_reference_n2s));
  if (!kind.uses_effort && spec.effort_weight != 0.0)
    throw std::invalid_argument("objective '" + spec.kind + "' takes no effort_weight (got " +
                                format_double(spec.effort_weight) + ")");
  if (!spec.part_labels.empty() && spec.part_labels.size() != spec.scenario_set.size())
    throw std::invalid_argument("objective: " + std::to_string(spec.part_labels.size()) + " labels for " +
                                std::to_string(spec.scenario_set.size()) + " scenarios");
}

}  // namespace auvtune
