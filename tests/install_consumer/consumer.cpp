// Runs one nominal rollout of every registered family through the installed headers and
// library, and prints "<family> <ITAE sum>" per line (the test compares with `simulate`).
#include <cstdio>

#include "closed_loop/controller_family.hpp"

int main() {
  using namespace auvtune;
  Scenario scenario;
  scenario.horizon_s = 2.0;
  for (ControllerFamily family : controller_families()) {
    const ParameterSpec spec = parameter_spec(family, scenario);
    const Eigen::VectorXd theta = 0.5 * (spec.lower + spec.upper);
    std::printf("%s %.17g\n", family->name.c_str(), simulate(family, scenario, theta).objective);
  }
  return 0;
}
