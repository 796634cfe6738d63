// The θ each benchmark runs a family with: the paper's first Table 3 set where it prints
// one (smc: paper-smc, sta: paper-sta-pso), for FSMC a fixed θ inside the universes (the
// one the committed benchmark results used), otherwise the centre of the family's box.
#pragma once

#include <Eigen/Core>

#include "closed_loop/controller_family.hpp"

namespace auvtune::bench {

inline Eigen::VectorXd representative_theta(ControllerFamily family) {
  const std::vector<std::string> sets = named_parameter_sets(family);
  if (!sets.empty()) return named_parameters(family, sets.front());
  if (family->name == "fsmc") {
    Eigen::VectorXd t(18);
    t << 1, 3, 6, 1, 3, 6, 1, 2, 4, 5, 20, 60, 10, 40, 140, 1, 5, 20;
    return t;
  }
  const ParameterSpec spec = parameter_spec(family, Scenario{});
  return 0.5 * (spec.lower + spec.upper);
}

// The family of a registered law.
template <template <typename> class Law>
ControllerFamily family_of() {
  return parse_family(Law<double>::kName);
}

}  // namespace auvtune::bench
