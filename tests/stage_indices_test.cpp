// The control indices over every evaluation point of the law (docs/indices.md (I14)–(I16))
// and the shared-disturbance option (docs/model.md (M13)). Invariants and known answers:
// per-stage chattering can only exceed the t_n one (a path through more points has at least
// the total variation of its sub-sequence) and equals it in sampled mode; in continuous
// mode SMC's sign() switching between stages makes it much larger; a saturated force has a
// known effort and peak; the stage indices never change the objective.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/registered_laws.hpp"
#include "closed_loop/rollout.hpp"
#include "closed_loop/scenario_file.hpp"

namespace auvtune {
namespace {

const Eigen::VectorXd& paper_smc() {
  static const Eigen::VectorXd theta = named_parameters(parse_family("smc"), "paper-smc");
  return theta;
}

Eigen::VectorXd centre(ControllerFamily family, const Scenario& s) {
  const ParameterSpec spec = parameter_spec(family, s);
  return 0.5 * (spec.lower + spec.upper);
}

TEST(StageIndices, SmcSwitchingBetweenStagesIsSeenOnlyByThePerStageIndexInContinuousMode) {
  const Scenario s;  // the paper scenario: continuous mode, 40 s
  const Indices<double> r = simulate(parse_family("smc"), s, paper_smc());
  ASSERT_TRUE(r.stage_indices);
  ASSERT_FALSE(r.nonfinite);
  // Every sample is an evaluation point, so the per-stage sum bounds the t_n one from above;
  // with sign() flipping inside the steps it is larger by orders of magnitude.
  EXPECT_GT(r.chattering_stages, 100.0 * r.chattering_samples);
}

TEST(StageIndices, PerStageAndSampleChatteringAgreeInSampledMode) {
  const Scenario s = load_scenario("", {"mode=sampled"});  // the paper scenario, τ held per step
  for (ControllerFamily family : controller_families()) {
    SCOPED_TRACE(family_name(family));
    const Eigen::VectorXd theta = centre(family, s);
    const Indices<double> r = simulate(family, s, family == parse_family("smc") ? paper_smc() : theta);
    ASSERT_FALSE(r.nonfinite);
    EXPECT_EQ(r.chattering_stages, r.chattering_samples);  // bit for bit: the differences inside a step are 0
    EXPECT_GT(r.chattering_samples, 0.0);
  }
}

TEST(StageIndices, SampledModeIndicesFollowTheirDefinitionsOnTheTrace) {
  const Scenario s = load_scenario("", {"mode=sampled", "horizon=3"});
  Trace trace;
  const Indices<double> r = simulate(parse_family("smc"), s, paper_smc(), &trace);
  ASSERT_EQ(trace.size(), static_cast<std::size_t>(s.steps() + 1));
  // Held τ: ∫‖τ‖² dt = Σ_{n<N} h ‖τ_n‖², peak = max over the samples, recomputed here.
  double effort = 0.0;
  Vec3<double> peak = Vec3<double>::Zero();
  for (std::size_t n = 0; n < trace.size(); ++n) {
    if (n + 1 < trace.size()) effort += s.step_s * trace[n].tau.squaredNorm();
    peak = peak.cwiseMax(trace[n].tau.cwiseAbs());
  }
  EXPECT_NEAR(r.control_effort_stages, effort, 1e-9 * effort);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(r.peak_abs_tau[c], peak[c]) << channel_name(c);
}

TEST(StageIndices, StagesContainTheSamplesInContinuousMode) {
  Scenario s;
  s.horizon_s = 5.0;
  for (ControllerFamily family : controller_families()) {
    SCOPED_TRACE(family_name(family));
    Trace trace;
    const Indices<double> r = simulate(family, s, centre(family, s), &trace);
    ASSERT_FALSE(r.nonfinite);
    EXPECT_GE(r.chattering_stages, r.chattering_samples);
    for (int c = 0; c < 3; ++c) {
      double peak_at_samples = 0.0;
      for (const TraceRow& row : trace) peak_at_samples = std::max(peak_at_samples, std::abs(row.tau[c]));
      EXPECT_GE(r.peak_abs_tau[c], peak_at_samples) << channel_name(c);
    }
  }
}

TEST(StageIndices, SaturatedForceHasItsKnownEffortAndPeak) {
  // Limits far below what the law asks for: τ sits at ±τ_max on every channel at every
  // stage, so ‖τ‖² = Σ τ_max,i² throughout and ∫‖τ‖² dt = T Σ τ_max,i².
  Scenario s;
  s.horizon_s = 2.0;
  s.disturbance.tau_max = Vec3<double>(1e-3, 2e-3, 3e-3);
  const double expected = s.horizon_s * s.disturbance.tau_max.squaredNorm();
  for (ControllerMode mode : {ControllerMode::kContinuous, ControllerMode::kSampled}) {
    s.mode = mode;
    const Indices<double> r = simulate(parse_family("sta"), s, named_parameters(parse_family("sta"), "paper-sta-pso"));
    EXPECT_NEAR(r.control_effort_stages, expected, 1e-9 * expected);
    EXPECT_NEAR(r.control_effort_samples, expected, 1e-9 * expected);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.peak_abs_tau[c], s.disturbance.tau_max[c]) << channel_name(c);
  }
}

TEST(StageIndices, ScopeLeavesTheObjectiveAndSampleIndicesBitForBit) {
  Scenario s;
  s.horizon_s = 3.0;
  s.disturbance.level = 40.0;
  for (ControllerFamily family : controller_families()) {
    SCOPED_TRACE(family_name(family));
    const Eigen::VectorXd theta = centre(family, s);
    const Indices<double> all = simulate(family, s, theta, nullptr, 1, IndexScope::kStages);
    const Indices<double> lean = simulate(family, s, theta, nullptr, 1, IndexScope::kSamples);
    EXPECT_TRUE(all.stage_indices);
    EXPECT_FALSE(lean.stage_indices);
    EXPECT_EQ(all.objective, lean.objective);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(all.channel[c].iae, lean.channel[c].iae);
    EXPECT_EQ(all.control_effort_samples, lean.control_effort_samples);
    EXPECT_EQ(all.chattering_samples, lean.chattering_samples);
    EXPECT_EQ(lean.chattering_stages, 0.0);
  }
}

// ---- disturbance.shared

TEST(SharedDisturbance, OneDrawForAllThreeChannelsAndTheDefaultIsPerChannel) {
  Scenario s;
  s.disturbance.level = 60.0;
  s.disturbance.seed = 5;
  const ClosedLoop<double, Smc> per_channel(s, paper_smc().data());
  Scenario shared_s = s;
  shared_s.disturbance.shared = true;
  const ClosedLoop<double, Smc> shared(shared_s, paper_smc().data());
  for (long n : {0L, 1L, 17L, 39999L}) {
    const Vec3<double> draw = step_noise(s.disturbance.seed, n);
    const Vec3<double> e = per_channel.disturbance_at(n);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(e[c], 60.0 * draw[c]) << "step " << n;  // as before the option
    EXPECT_NE(e[0], e[1]);
    const Vec3<double> d = shared.disturbance_at(n);
    EXPECT_EQ(d[0], 60.0 * draw[0]);
    EXPECT_EQ(d[1], d[0]);
    EXPECT_EQ(d[2], d[0]);
  }
}

TEST(SharedDisturbance, KeyParsesAsABooleanAndChangesTheRun) {
  EXPECT_FALSE(load_scenario("").disturbance.shared);
  EXPECT_TRUE(load_scenario("", {"disturbance.shared=true"}).disturbance.shared);
  EXPECT_FALSE(load_scenario("", {"shared=true", "shared=false"}).disturbance.shared);
  try {
    load_scenario("", {"shared=yes"});
    FAIL() << "shared=yes was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disturbance.shared"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("yes"), std::string::npos) << e.what();
  }
  Scenario s = load_scenario("", {"level=60", "horizon=3"});
  const double per_channel = simulate(parse_family("smc"), s, paper_smc()).objective;
  s.disturbance.shared = true;
  const double shared = simulate(parse_family("smc"), s, paper_smc()).objective;
  EXPECT_NE(per_channel, shared);
  // The explicit default is the built-in default, bit for bit.
  EXPECT_EQ(simulate(parse_family("smc"), load_scenario("", {"level=60", "horizon=3", "shared=false"}), paper_smc())
                .objective,
            per_channel);
}

}  // namespace
}  // namespace auvtune
