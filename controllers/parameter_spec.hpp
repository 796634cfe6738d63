// A controller family's parameter vector θ: names and box bounds, decided by the family's
// law (controllers/<law>.hpp, static parameters()); nobody else hard-codes its length.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace auvtune {

struct ParameterSpec {
  std::vector<std::string> names;
  Eigen::VectorXd lower, upper;
  int dimension() const { return static_cast<int>(names.size()); }

  // Appends one name with its bounds.
  void add(const std::string& name, double lo, double hi) {
    const Eigen::Index n = lower.size();
    names.push_back(name);
    lower.conservativeResize(n + 1);
    upper.conservativeResize(n + 1);
    lower[n] = lo;
    upper[n] = hi;
  }
  // Appends `<group>_x`, `<group>_y`, `<group>_psi`, all in [lo, hi].
  void add_channels(const std::string& group, double lo, double hi) {
    for (const char* c : {"x", "y", "psi"}) add(group + "_" + c, lo, hi);
  }
};

}  // namespace auvtune
