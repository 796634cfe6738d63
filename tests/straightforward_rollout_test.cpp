// The benchmarks' straightforward baseline (bench/straightforward_rollout.hpp) solves the same
// problem as simulate(): on the paper's nominal scenario its ITAE objective agrees with
// simulate()'s to relative 1e-9 with libm's sin/cos, and bit for bit with the project's
// sin/cos plugged in — so its speed is a fair denominator.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/straightforward_rollout.hpp"
#include "closed_loop/controller_family.hpp"

namespace auvtune {
namespace {

struct ProjectTrig {
  static void sin_cos(double x, double* s, double* c) { auvtune::sin_cos(x, s, c); }
};

Eigen::VectorXd sta_theta() {  // a converging STA set inside the paper's box
  Eigen::VectorXd t(9);
  t << 3, 3, 2, 5, 40, 3, 2, 10, 3;
  return t;
}

template <typename Law>
void expect_same_objective(const std::string& family_name, const Eigen::VectorXd& theta, int horizon_s) {
  Scenario s;
  s.horizon_s = horizon_s;
  const Indices<double> reference = simulate(parse_family(family_name), s, theta);
  ASSERT_FALSE(reference.nonfinite);
  const Law law(theta.data());
  const straightforward::Result libm = straightforward::rollout(law, s.horizon_s, s.step_s);
  const straightforward::Result same_trig =
      straightforward::rollout<Law, ProjectTrig>(law, s.horizon_s, s.step_s);
  ASSERT_FALSE(libm.nonfinite);
  EXPECT_NEAR(libm.objective, reference.objective, 1e-9 * reference.objective) << family_name;
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(libm.itae[c], reference.channel[c].itae, 1e-9 * reference.objective) << family_name << " " << c;
  EXPECT_EQ(same_trig.objective, reference.objective) << family_name;
  for (int c = 0; c < 3; ++c) EXPECT_EQ(same_trig.itae[c], reference.channel[c].itae) << family_name << " " << c;
}

TEST(StraightforwardRollout, SmcComputesSimulatesObjective) {
  expect_same_objective<straightforward::Smc>("smc", named_parameters(parse_family("smc"), "paper-smc"), 40);
  expect_same_objective<straightforward::Smc>("smc", named_parameters(parse_family("smc"), "paper-smc-pso"), 40);
}

TEST(StraightforwardRollout, StaComputesSimulatesObjective) {
  expect_same_objective<straightforward::Sta>("sta", named_parameters(parse_family("sta"), "paper-sta-pso"), 40);
  expect_same_objective<straightforward::Sta>("sta", sta_theta(), 40);
}

}  // namespace
}  // namespace auvtune
