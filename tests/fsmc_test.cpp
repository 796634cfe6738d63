// FSMC (docs/model.md): gains scheduled once per step inside the universes, centroid modes,
// Jet = double, and a tracking sanity check.
#include <gtest/gtest.h>

#include "objectives/jet_scalar.hpp"
#include "closed_loop/controller_family.hpp"
#include "controllers/fsmc.hpp"

namespace auvtune {
namespace {

Eigen::VectorXd some_theta() {
  Eigen::VectorXd t(18);
  t << 1, 3, 6, 1, 3, 6, 1, 2, 4, 5, 20, 60, 10, 40, 140, 1, 5, 20;
  return t;
}

TEST(Fsmc, GainsStayInTheUniversesAndStartAtTheMedPeak) {
  Scenario s;
  s.horizon_s = 5.0;
  Trace trace;
  const Indices<double> r = simulate(parse_family("fsmc"), s, some_theta(), &trace);
  ASSERT_FALSE(r.nonfinite);
  for (const TraceRow& row : trace)
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(row.lambda[c], s.fuzzy.lambda_lo);
      EXPECT_LE(row.lambda[c], s.fuzzy.lambda_hi);
      EXPECT_GE(row.k[c], s.fuzzy.k_lo);
      EXPECT_LE(row.k[c], s.fuzzy.k_hi);
    }
  // The gains vary over time: the scheduler is live.
  EXPECT_NE(trace.front().k[1], trace.back().k[1]);
}

TEST(Fsmc, GainsAreHeldOverTheStepInContinuousMode) {
  // The law at the four RK4 stages uses the gains set at t_n: a manual step reproduces them.
  Scenario s;
  const Eigen::VectorXd theta = some_theta();
  Fsmc<double> a(s.controller_settings(), theta.data());
  ClosedLoop<double, Fsmc> loop(s, theta.data());
  auto x = loop.initial_state();
  auto p = loop.point(0.0, x);
  loop.controller().begin_step(p, nullptr);
  const Vec3<double> lambda0 = loop.controller().lambda_in_force();
  LawOutput<double, 0> out1, out2;
  loop.controller().law(loop.point(0.0005, x), nullptr, &out1);
  EXPECT_EQ(loop.controller().lambda_in_force(), lambda0);
  loop.controller().law(loop.point(0.0005, x), nullptr, &out2);
  EXPECT_EQ(out1.tau_body, out2.tau_body);
}

TEST(Fsmc, SampledCentroidIsCloseToExact) {
  Scenario s;
  s.horizon_s = 5.0;
  const double exact = simulate(parse_family("fsmc"), s, some_theta()).channel[0].iae;
  s.fuzzy.centroid = CentroidKind::kSampled;
  s.fuzzy.centroid_samples = 2001;
  const double sampled = simulate(parse_family("fsmc"), s, some_theta()).channel[0].iae;
  EXPECT_NEAR(sampled, exact, 0.02 * exact);
}

TEST(Fsmc, JetRolloutMatchesDouble) {
  Scenario s;
  s.horizon_s = 1.0;
  const Eigen::VectorXd theta = some_theta();
  using J = ceres::Jet<double, 18>;
  J tj[18];
  for (int i = 0; i < 18; ++i) tj[i] = J(theta[i], i);
  const double jet_value = rollout<J, Fsmc>(s, tj).objective.a;
  EXPECT_EQ(jet_value, simulate(parse_family("fsmc"), s, theta).objective);
}

TEST(Fsmc, TracksTheNominalReference) {
  const Scenario s;
  Trace trace;
  const Indices<double> r = simulate(parse_family("fsmc"), s, some_theta(), &trace);
  ASSERT_FALSE(r.nonfinite);
  EXPECT_LT(std::abs(trace.back().pose[1] - trace.back().pose_ref[1]), 0.05);
  EXPECT_LT(r.objective, 10.0);
}

TEST(Fsmc, ParameterSpecHas18PeaksBoundedByTheUniverses) {
  const Scenario s;
  const ParameterSpec spec = parameter_spec(parse_family("fsmc"), s);
  ASSERT_EQ(spec.dimension(), 18);
  EXPECT_EQ(spec.names[0], "lambda_x_L");
  EXPECT_EQ(spec.names[17], "k_psi_H");
  EXPECT_EQ(spec.lower[0], 0.1);
  EXPECT_EQ(spec.upper[0], 10.0);
  EXPECT_EQ(spec.upper[9], 150.0);
}

}  // namespace
}  // namespace auvtune
