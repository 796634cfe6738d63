// Closed-loop rollouts: convergence of SMC, the printed integral surface's failure,
// determinism, the non-finite penalty, disturbances.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/bit_pattern.hpp"
#include "closed_loop/controller_family.hpp"
#include "closed_loop/registered_laws.hpp"
#include "closed_loop/scenario_file.hpp"

namespace auvtune {
namespace {

using testing::bits;

TEST(Smc, DrivesTheNominalErrorsIntoASmallBand) {
  const Scenario s;  // the paper's nominal scenario
  Trace trace;
  const Indices<double> r = simulate(parse_family("smc"), s, named_parameters(parse_family("smc"), "paper-smc"), &trace);
  ASSERT_FALSE(r.nonfinite);
  ASSERT_EQ(trace.size(), static_cast<size_t>(s.steps() + 1));
  // Over the last 10 s every |e| stays within a few cm / mrad (the chattering band).
  for (size_t n = trace.size() - 10000; n < trace.size(); ++n) {
    EXPECT_LT(std::abs(trace[n].pose[0] - trace[n].pose_ref[0]), 0.02);
    EXPECT_LT(std::abs(trace[n].pose[1] - trace[n].pose_ref[1]), 0.02);
    EXPECT_LT(std::abs(trace[n].pose[2] - trace[n].pose_ref[2]), 0.01);
  }
  // The initial y error is 9 m; the sum of ITAE is a few units, far below an unconverged run.
  EXPECT_GT(r.objective, 1.0);
  EXPECT_LT(r.objective, 10.0);
}

TEST(Smc, PrintedIntegralSurfaceDoesNotConvergeInY) {
  Scenario s = load_scenario("", {"surface=integral"});
  Trace trace;
  const Indices<double> r = simulate(parse_family("smc"), s, named_parameters(parse_family("smc"), "paper-smc"), &trace);
  ASSERT_FALSE(r.nonfinite);
  // On ë + Λe = 0 the y error oscillates undamped with its initial 8 m amplitude
  // (docs/model.md): over the last 10 s it still swings by metres.
  double max_abs_ey_last_10s = 0;
  for (size_t n = trace.size() - 10000; n < trace.size(); ++n)
    max_abs_ey_last_10s = std::max(max_abs_ey_last_10s, std::abs(trace[n].pose[1] - trace[n].pose_ref[1]));
  EXPECT_GT(max_abs_ey_last_10s, 5.0);
  EXPECT_GT(r.channel[1].rmse, 3.0);
}

TEST(Rollout, IsDeterministic) {
  Scenario s;
  s.horizon_s = 5.0;
  s.disturbance.level = 60.0;
  const Eigen::VectorXd theta = named_parameters(parse_family("sta"), "paper-sta-pso");
  const Indices<double> a = simulate(parse_family("sta"), s, theta);
  const Indices<double> b = simulate(parse_family("sta"), s, theta);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.control_effort_samples, b.control_effort_samples);
  EXPECT_EQ(a.chattering_samples, b.chattering_samples);
}

TEST(Rollout, DisturbanceSeedChangesTheRunAndLevelZeroIsNominal) {
  Scenario s;
  s.horizon_s = 5.0;
  const Eigen::VectorXd theta = named_parameters(parse_family("smc"), "paper-smc");
  const double nominal = simulate(parse_family("smc"), s, theta).objective;
  s.disturbance.level = 60.0;
  s.disturbance.seed = 1;
  const double d1 = simulate(parse_family("smc"), s, theta).objective;
  s.disturbance.seed = 2;
  const double d2 = simulate(parse_family("smc"), s, theta).objective;
  EXPECT_NE(d1, d2);
  EXPECT_NE(d1, nominal);
  s.disturbance.level = 0.0;
  EXPECT_EQ(simulate(parse_family("smc"), s, theta).objective, nominal);
}

TEST(Rollout, NonFiniteStateGivesAFinitePenalty) {
  Scenario s;
  s.horizon_s = 5.0;
  Eigen::VectorXd theta(6);
  theta << 3, 3, 2, 5, 40, 3;
  theta[0] = 1e200;  // λ so large that the control blows up to inf
  const Indices<double> r = simulate(parse_family("smc"), s, theta);
  EXPECT_TRUE(r.nonfinite);
  EXPECT_TRUE(std::isfinite(r.objective));
  EXPECT_EQ(r.objective, kNonFinitePenalty);
  EXPECT_LT(r.steps_completed, s.steps());
}

TEST(Rollout, SampledModeDiffersFromContinuousButConverges) {
  Scenario s = load_scenario("", {"mode=sampled", "horizon=10"});
  const Eigen::VectorXd theta = named_parameters(parse_family("smc"), "paper-smc");
  const Indices<double> sampled = simulate(parse_family("smc"), s, theta);
  s.mode = ControllerMode::kContinuous;
  const Indices<double> continuous = simulate(parse_family("smc"), s, theta);
  EXPECT_NE(sampled.objective, continuous.objective);
  EXPECT_NEAR(sampled.channel[0].iae, continuous.channel[0].iae, 0.1 * continuous.channel[0].iae);
}

TEST(Rollout, IndicesFollowTheirDefinitionsOnTheTrace) {
  Scenario s;
  s.horizon_s = 3.0;
  Trace trace;
  const Indices<double> r = simulate(parse_family("smc"), s, named_parameters(parse_family("smc"), "paper-smc"), &trace);
  // Recompute ITAE_y and RMSE_x from the trace, independently (docs/indices.md).
  double itae_y = 0, sum_sq_x = 0;
  const double h = s.step_s;
  for (size_t n = 0; n < trace.size(); ++n) {
    const double w = (n == 0 || n + 1 == trace.size()) ? 0.5 * h : h;
    itae_y += w * trace[n].t_s * std::abs(trace[n].pose[1] - trace[n].pose_ref[1]);
    sum_sq_x += std::pow(trace[n].pose[0] - trace[n].pose_ref[0], 2);
  }
  EXPECT_NEAR(r.channel[1].itae, itae_y, 1e-9 * itae_y);
  EXPECT_NEAR(r.channel[0].rmse, std::sqrt(sum_sq_x / trace.size()), 1e-12);
}

// The loop that holds SMC's ∫e instead of integrating it (what the 16-lane kernel runs on the
// proportional surface) against the loop that integrates it, step by step in double: the
// integrated states never leave their initial values, so the trajectories are the same bits.
TEST(Rollout, HoldingConstantControllerStatesGivesTheIntegratedTrajectory) {
  Scenario s;
  s.horizon_s = 3.0;
  s.disturbance.level = 40.0;  // a non-trivial trajectory
  s.disturbance.seed = 3;
  ASSERT_TRUE(controller_states_constant<Smc>(s));
  const Eigen::VectorXd theta = named_parameters(parse_family("smc"), "paper-smc");
  ClosedLoop<double, Smc, false, true> integrating(s, theta.data());
  ClosedLoop<double, Smc, false, false> holding(s, theta.data());
  static_assert(decltype(integrating)::kDim == 9 && decltype(holding)::kDim == 6);
  IndexAccumulator<double> acc_a(s.step_s, s.steps()), acc_b(s.step_s, s.steps());
  auto xa = integrating.initial_state();
  auto xb = holding.initial_state();
  for (long n = 0; n < s.steps(); ++n) {
    const auto at_a = integrating.sample(n, xa, &acc_a);
    const auto at_b = holding.sample(n, xb, &acc_b);
    xa = integrating.advance(n, xa, at_a);
    xb = holding.advance(n, xb, at_b);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(bits(xa[i]), bits(xb[i])) << "step " << n << " component " << i;
    for (int i = 6; i < 9; ++i) ASSERT_EQ(bits(xa[i]), bits(0.0)) << "step " << n << " state " << i;
  }
  EXPECT_GT(std::abs(xa[1]), 0.1);  // the vehicle moved
  // On the integral surface ∫e moves, so there the states are not constant.
  s.surface = SurfaceKind::kIntegral;
  EXPECT_FALSE(controller_states_constant<Smc>(s));
}

}  // namespace
}  // namespace auvtune
