// The vehicle's bi-objective problems: both values from one rollout, equal to the indices
// simulate() reports, the batched (SIMD-lane) path bit-identical to the scalar one for every
// family, scenario sets averaged, penalties for diverged rollouts, unknown pairs refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_multi_objective.hpp"

namespace auvtune {
namespace {

using ::testing::HasSubstr;

Scenario Short(double horizon_s = 2.0) {
  Scenario s;
  s.horizon_s = horizon_s;
  return s;
}

std::vector<Eigen::VectorXd> RandomPoints(const AuvMultiObjective& f, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const tuners::Bounds b = f.bounds();
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd x(f.dimension());
    for (int i = 0; i < x.size(); ++i) x[i] = b.lower[i] + (b.upper[i] - b.lower[i]) * u(rng);
    out.push_back(x);
  }
  return out;
}

TEST(AuvMultiObjective, BothValuesAreTheIndicesOfOneRolloutAsSimulateReportsThem) {
  const Scenario s = Short();
  const ControllerFamily smc = parse_family("smc");
  const Eigen::VectorXd theta = named_parameters(smc, "paper-smc");
  const Indices<double> r = simulate(smc, s, theta);  // every index (IndexScope::kStages)
  ASSERT_TRUE(r.stage_indices);
  const Eigen::VectorXd effort = AuvMultiObjective(smc, {s}, "itae,effort").evaluate(theta);
  const Eigen::VectorXd chattering = AuvMultiObjective(smc, {s}, "itae,chattering").evaluate(theta);
  EXPECT_EQ(effort[0], r.objective);
  EXPECT_EQ(effort[1], r.control_effort_stages);
  EXPECT_EQ(chattering[0], r.objective);
  EXPECT_EQ(chattering[1], r.chattering_stages);
  // The ITAE sum is the single-objective O(θ) of the sample-only rollout, bit for bit.
  EXPECT_EQ(effort[0], simulate(smc, s, theta, nullptr, 1, IndexScope::kSamples).objective);
  EXPECT_NE(chattering[1], r.chattering_samples);  // the per-stage index, not the sample one
}

TEST(AuvMultiObjective, TheBatchedPathIsBitIdenticalToTheScalarOneForEveryFamily) {
  for (const ControllerFamily family : controller_families()) {
    for (const std::string pair : {"itae,effort", "itae,chattering"}) {
      const AuvMultiObjective f(family, {Short(1.0)}, pair);
      const std::vector<Eigen::VectorXd> points = RandomPoints(f, 7, 3);  // 4 + 2 + 1 lanes
      std::vector<Eigen::VectorXd> one, two;
      f.evaluate_batch(points, &one, 1);
      f.evaluate_batch(points, &two, 2);
      ASSERT_EQ(one.size(), points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::VectorXd scalar = f.evaluate(points[i]);
        EXPECT_EQ(one[i], scalar) << family_name(family) << " " << pair << " point " << i;
        EXPECT_EQ(two[i], scalar) << family_name(family) << " " << pair << " point " << i;
      }
    }
  }
}

TEST(AuvMultiObjective, AScenarioSetAveragesBothValuesOverTheSameRollouts) {
  Scenario a = Short(), b = Short();
  b.pose0[1] = 7.0;
  b.name = "other";
  const ControllerFamily sta = parse_family("sta");
  const Eigen::VectorXd theta = named_parameters(sta, "paper-sta-pso");
  const Eigen::VectorXd va = AuvMultiObjective(sta, {a}, "itae,effort").evaluate(theta);
  const Eigen::VectorXd vb = AuvMultiObjective(sta, {b}, "itae,effort").evaluate(theta);
  const AuvMultiObjective both(sta, {a, b}, "itae,effort");
  EXPECT_EQ(both.evaluate(theta), ((va + vb) / 2.0).eval());
  std::vector<Eigen::VectorXd> batch;
  both.evaluate_batch({theta, theta}, &batch, 2);
  EXPECT_EQ(batch[0], both.evaluate(theta));
}

TEST(AuvMultiObjective, ADivergedRolloutScoresBothPenalties) {
  Scenario s = Short();
  s.pose0[0] = 1e308;  // ITAE overflows: the rollout is scored non-finite (docs/indices.md)
  const ControllerFamily smc = parse_family("smc");
  const Eigen::VectorXd v = AuvMultiObjective(smc, {s}, "itae,effort").evaluate(named_parameters(smc, "paper-smc"));
  EXPECT_EQ(v[0], kNonFinitePenalty);
  EXPECT_EQ(v[1], kNonFiniteControlPenalty);
}

TEST(AuvMultiObjective, UnknownPairsAndEmptySetsAreRefused) {
  try {
    AuvMultiObjective(parse_family("smc"), {Short()}, "itae,rmse");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'itae,rmse'"));
    EXPECT_THAT(e.what(), HasSubstr("itae,effort, itae,chattering"));
  }
  EXPECT_THROW(AuvMultiObjective(parse_family("smc"), {}, "itae,effort"), std::invalid_argument);
  const AuvMultiObjective f(parse_family("pid"), {Short()}, "itae,chattering");
  EXPECT_EQ(f.objective_names(), (std::vector<std::string>{"itae_sum", "chattering_stages_N"}));
  EXPECT_EQ(f.dimension(), 9);
}

}  // namespace
}  // namespace auvtune
