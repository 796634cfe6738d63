// The batched rollout (closed_loop/batch_rollout.hpp) is bit-identical to simulate() for every
// member of a population: every index, the objective, the non-finite flag and
// steps_completed, the per-stage control indices (IndexScope::kStages, the default; and
// kSamples, what tuning runs), for each controller family and both controller modes, with a
// disturbance, ragged population sizes (tails of every chunk width) and diverging θ; the
// 16-lane AVX-512 path where the CPU has it (skipped, and said so, where it does not).
// Doubles are compared by their bit patterns (EXPECT_EQ on the uint64), which is
// EXPECT_EQ on the value but also well-defined for an index that overflowed to NaN.
#include <gtest/gtest.h>

#include "tests/bit_pattern.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_objective.hpp"
#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/registered_laws.hpp"

namespace auvtune {
namespace {

using testing::bits;

// The stage indices of a rollout that went non-finite can be NaN (∞ − ∞ between two
// stages of the last step); which NaN (its sign bit) the scalar and the SIMD instruction
// produce differs, and a NaN has no value to compare. Bits otherwise.
std::uint64_t stage_bits(double x) { return std::isnan(x) ? 0x7ff8000000000000ULL : bits(x); }

void expect_identical(const Indices<double>& scalar, const Indices<double>& batched, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(bits(scalar.objective), bits(batched.objective));
  for (int c = 0; c < 3; ++c) {
    SCOPED_TRACE(std::string("channel ") + channel_name(c));
    EXPECT_EQ(bits(scalar.channel[c].iae), bits(batched.channel[c].iae));
    EXPECT_EQ(bits(scalar.channel[c].itae), bits(batched.channel[c].itae));
    EXPECT_EQ(bits(scalar.channel[c].ise), bits(batched.channel[c].ise));
    EXPECT_EQ(bits(scalar.channel[c].itse), bits(batched.channel[c].itse));
    EXPECT_EQ(bits(scalar.channel[c].rmse), bits(batched.channel[c].rmse));
  }
  EXPECT_EQ(bits(scalar.control_effort_samples), bits(batched.control_effort_samples));
  EXPECT_EQ(bits(scalar.chattering_samples), bits(batched.chattering_samples));
  EXPECT_EQ(scalar.stage_indices, batched.stage_indices);
  EXPECT_EQ(stage_bits(scalar.control_effort_stages), stage_bits(batched.control_effort_stages));
  EXPECT_EQ(stage_bits(scalar.chattering_stages), stage_bits(batched.chattering_stages));
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(stage_bits(scalar.peak_abs_tau[c]), stage_bits(batched.peak_abs_tau[c])) << c;
  EXPECT_EQ(scalar.nonfinite, batched.nonfinite);
  EXPECT_EQ(scalar.steps_completed, batched.steps_completed);
}

// A θ whose closed loop is unstable under RK4 at h = 1 ms: λ h ≫ 2.8 on every channel.
// FSMC has none: its scheduler clamps every peak into the output universes (λ ≤ 10).
bool can_diverge(ControllerFamily family) { return family != parse_family("fsmc"); }
Eigen::VectorXd diverging_theta(ControllerFamily family, const Scenario& scenario) {
  const ParameterSpec spec = parameter_spec(family, scenario);
  Eigen::VectorXd theta = spec.upper;
  for (int i = 0; i < spec.dimension(); ++i)
    if (spec.names[i].rfind("lambda", 0) == 0) theta[i] = 1.0e4;
  return theta;
}

std::vector<Eigen::VectorXd> random_population(ControllerFamily family, const Scenario& scenario, int size,
                                               std::uint64_t seed) {
  const ParameterSpec spec = parameter_spec(family, scenario);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> population;
  for (int m = 0; m < size; ++m) {
    Eigen::VectorXd theta(spec.dimension());
    for (int i = 0; i < spec.dimension(); ++i)
      theta[i] = spec.lower[i] + unit(rng) * (spec.upper[i] - spec.lower[i]);
    population.push_back(theta);
  }
  return population;
}

Scenario short_disturbed(ControllerMode mode) {
  Scenario s;
  s.horizon_s = 2.0;
  s.mode = mode;
  s.disturbance.level = 40.0;
  s.disturbance.seed = 7;
  return s;
}

class BatchRollout : public ::testing::TestWithParam<std::tuple<ControllerFamily, ControllerMode>> {};

TEST_P(BatchRollout, MatchesSimulateBitForBitForEveryMember) {
  const auto [family, mode] = GetParam();
  const Scenario s = short_disturbed(mode);
  // 2 full chunks + a tail of 3 (a 4-lane chunk with one padded lane); a diverging θ in
  // the middle of the first chunk.
  std::vector<Eigen::VectorXd> population = random_population(family, s, 2 * kBatchLanes + 3, 11);
  population[3] = diverging_theta(family, s);
  const std::vector<Indices<double>> batched = simulate_batch(family, s, population, 2);
  ASSERT_EQ(batched.size(), population.size());
  for (size_t m = 0; m < population.size(); ++m)
    expect_identical(simulate(family, s, population[m]), batched[m], "member " + std::to_string(m));
  if (can_diverge(family)) {
    EXPECT_TRUE(batched[3].nonfinite);
    EXPECT_EQ(batched[3].objective, kNonFinitePenalty);
    EXPECT_LT(batched[3].steps_completed, s.steps());
  }
}

TEST_P(BatchRollout, SampleScopeMatchesSimulateAndSkipsTheStageIndices) {
  const auto [family, mode] = GetParam();
  const Scenario s = short_disturbed(mode);
  std::vector<Eigen::VectorXd> population = random_population(family, s, kBatchLanes + 3, 13);
  population[1] = diverging_theta(family, s);
  const std::vector<Indices<double>> lean = simulate_batch(family, s, population, 2, IndexScope::kSamples);
  const std::vector<Indices<double>> all = simulate_batch(family, s, population, 2, IndexScope::kStages);
  for (size_t m = 0; m < population.size(); ++m) {
    expect_identical(simulate(family, s, population[m], nullptr, 1, IndexScope::kSamples), lean[m],
                     "member " + std::to_string(m));
    EXPECT_FALSE(lean[m].stage_indices);
    EXPECT_TRUE(all[m].stage_indices);
    EXPECT_EQ(bits(lean[m].objective), bits(all[m].objective)) << "member " << m;
  }
}

TEST_P(BatchRollout, EveryTailWidthAndAnAllDivergingChunkMatch) {
  const auto [family, mode] = GetParam();
  Scenario s = short_disturbed(mode);
  s.horizon_s = 0.5;
  for (int size : {1, 2, 3, 5, kBatchLanes + 1}) {
    std::vector<Eigen::VectorXd> population = random_population(family, s, size, 100 + size);
    if (size == 5)
      for (Eigen::VectorXd& theta : population) theta = diverging_theta(family, s);  // all lanes die
    const std::vector<Indices<double>> batched = simulate_batch(family, s, population, 1);
    for (int m = 0; m < size; ++m)
      expect_identical(simulate(family, s, population[m]), batched[m],
                       "size " + std::to_string(size) + " member " + std::to_string(m));
  }
}

TEST_P(BatchRollout, ObjectiveBatchEqualsEvaluateAndIgnoresThreadCount) {
  const auto [family, mode] = GetParam();
  const Scenario s = short_disturbed(mode);
  const AuvObjective objective(family, s);
  std::vector<Eigen::VectorXd> population = random_population(family, s, kBatchLanes + 5, 23);
  population.back() = diverging_theta(family, s);
  std::vector<double> one_thread, two_threads;
  objective.evaluate_batch(population, &one_thread, 1);
  objective.evaluate_batch(population, &two_threads, 2);
  ASSERT_EQ(one_thread.size(), population.size());
  for (size_t m = 0; m < population.size(); ++m) {
    EXPECT_EQ(bits(one_thread[m]), bits(objective.evaluate(population[m]))) << "member " << m;
    EXPECT_EQ(bits(one_thread[m]), bits(two_threads[m])) << "member " << m;
  }
  if (can_diverge(family)) {
    EXPECT_EQ(one_thread.back(), kNonFinitePenalty);
  }
}

// The AVX-512 path (16 lanes, sample scope): a full wide chunk, a partly filled one (11
// members), diverging θ in both, against simulate() and against the 4-lane path.
TEST_P(BatchRollout, WideLanesMatchSimulateAndTheFourLanePath) {
  if (!wide_lanes_supported()) {
    GTEST_SKIP() << "this CPU has no AVX-512: the wide path is not taken here";
  }
  const auto [family, mode] = GetParam();
  const Scenario s = short_disturbed(mode);
  std::vector<Eigen::VectorXd> population = random_population(family, s, kWideBatchLanes + 11, 29);
  population[5] = diverging_theta(family, s);
  population[kWideBatchLanes + 7] = diverging_theta(family, s);
  // One thread: the plan is two 16-lane chunks (ChunkPlan test below).
  const std::vector<Indices<double>> wide =
      simulate_batch(family, s, population, 1, IndexScope::kSamples, nullptr, kWideBatchLanes);
  const std::vector<Indices<double>> narrow =
      simulate_batch(family, s, population, 2, IndexScope::kSamples, nullptr, kBatchLanes);
  ASSERT_EQ(wide.size(), population.size());
  for (size_t m = 0; m < population.size(); ++m) {
    expect_identical(simulate(family, s, population[m], nullptr, 1, IndexScope::kSamples), wide[m],
                     "wide, member " + std::to_string(m));
    expect_identical(narrow[m], wide[m], "wide vs 4 lanes, member " + std::to_string(m));
  }
  if (can_diverge(family)) {
    EXPECT_TRUE(wide[5].nonfinite && wide[kWideBatchLanes + 7].nonfinite);
  }
}

// Members with their own start (simulate_batch's pose0, what validation's shifted starts
// use): each equals simulate() on the scenario with that pose0, on the 16-lane path where
// there is one, the 4-lane path, the stage scope, and every tail width down to a lone
// member (the scalar rollout); a mismatched count is refused.
TEST_P(BatchRollout, MembersWithTheirOwnStartMatchSimulateFromThatStart) {
  const auto [family, mode] = GetParam();
  Scenario s = short_disturbed(mode);
  s.horizon_s = 0.5;
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  std::vector<int> widths = {kBatchLanes};
  if (wide_lanes_supported()) widths.push_back(kWideBatchLanes);
  for (int size : {1, 2, 3, kWideBatchLanes + 3}) {
    std::vector<Eigen::VectorXd> population = random_population(family, s, size, 200 + size);
    if (size > 2) population[1] = population[0];  // one θ from two starts
    std::vector<Vec3<double>> starts;
    for (int m = 0; m < size; ++m)
      starts.push_back(s.pose0 + Vec3<double>(shift(rng), shift(rng), shift(rng)));
    for (const int width : widths)
      for (const IndexScope scope : {IndexScope::kSamples, IndexScope::kStages}) {
        const std::vector<Indices<double>> batched =
            simulate_batch(family, s, population, 2, scope, nullptr, width, &starts);
        ASSERT_EQ(batched.size(), population.size());
        for (int m = 0; m < size; ++m) {
          Scenario started = s;
          started.pose0 = starts[static_cast<size_t>(m)];
          expect_identical(simulate(family, started, population[m], nullptr, 1, scope), batched[m],
                           "size " + std::to_string(size) + " width " + std::to_string(width) + " member " +
                               std::to_string(m));
        }
      }
  }
  const std::vector<Eigen::VectorXd> two = random_population(family, s, 2, 7);
  const std::vector<Vec3<double>> one_start = {s.pose0};
  EXPECT_THROW(simulate_batch(family, s, two, 1, IndexScope::kSamples, nullptr, 0, &one_start), std::invalid_argument);
}

std::string param_name(const ::testing::TestParamInfo<BatchRollout::ParamType>& info) {
  return family_name(std::get<0>(info.param)) +
         (std::get<1>(info.param) == ControllerMode::kContinuous ? "_continuous" : "_sampled");
}

INSTANTIATE_TEST_SUITE_P(FamiliesAndModes, BatchRollout,
                         ::testing::Combine(::testing::Values(parse_family("smc"), parse_family("sta"),
                                                              parse_family("fsmc")),
                                            ::testing::Values(ControllerMode::kContinuous,
                                                              ControllerMode::kSampled)),
                         param_name);

TEST(BatchRollout, SaturationCurrentAndBoundaryLayerPathsMatch) {
  // The select()-based actuator clamp, the ocean current and the smoothed switching law.
  Scenario s = short_disturbed(ControllerMode::kContinuous);
  s.disturbance.tau_max = Vec3<double>(150.0, 200.0, 40.0);
  s.disturbance.current_speed_mps = 0.3;
  s.disturbance.current_direction_rad = 1.0;
  s.boundary_layer = 0.05;
  for (ControllerFamily family : {parse_family("smc"), parse_family("sta")}) {
    const std::vector<Eigen::VectorXd> population = random_population(family, s, kBatchLanes, 5);
    const std::vector<Indices<double>> batched = simulate_batch(family, s, population, 1);
    for (int m = 0; m < kBatchLanes; ++m)
      expect_identical(simulate(family, s, population[m]), batched[m],
                       family_name(family) + " member " + std::to_string(m));
  }
}

// Both wide kernels: without the loop's extras, and with them (a 20 ms control period and
// measurement noise, as the realistic suite has), with saturation, a current and a boundary layer.
TEST(BatchRollout, WideLanesMatchOnTheRealisticPathsForEveryFamily) {
  if (!wide_lanes_supported()) {
    GTEST_SKIP() << "this CPU has no AVX-512: the wide path is not taken here";
  }
  for (const bool extras : {false, true}) {
    Scenario s = short_disturbed(ControllerMode::kSampled);
    s.disturbance.tau_max = Vec3<double>(150.0, 200.0, 40.0);
    s.disturbance.current_speed_mps = 0.3;
    s.disturbance.current_direction_rad = 1.0;
    s.boundary_layer = 0.05;
    if (extras) {
      s.control_period_s = 0.02;
      s.measurement.pose_std = Vec3<double>(0.01, 0.01, 0.002);
      s.measurement.nu_std = Vec3<double>(0.005, 0.005, 0.001);
    }
    ASSERT_EQ(uses_loop_extras(s), extras);
    for (ControllerFamily family : controller_families()) {
      if (!has_lanes_path(family)) continue;
      const std::vector<Eigen::VectorXd> population = random_population(family, s, kWideBatchLanes, 31);
      const std::vector<Indices<double>> wide =
          simulate_batch(family, s, population, 1, IndexScope::kSamples, nullptr, kWideBatchLanes);
      for (int m = 0; m < kWideBatchLanes; ++m)
        expect_identical(simulate(family, s, population[m], nullptr, 1, IndexScope::kSamples), wide[m],
                         family_name(family) + (extras ? " with extras" : "") + " member " + std::to_string(m));
    }
  }
}

// SMC's ∫e does not move on the proportional surface, so the wide kernel holds it instead of
// integrating it; on the integral surface it integrates it. Both against simulate(), which
// always integrates it; the other families never hold their states.
TEST(BatchRollout, WideLanesHoldSmcStatesOnlyOnTheProportionalSurface) {
  const ControllerFamily smc = parse_family("smc");
  Scenario s = short_disturbed(ControllerMode::kContinuous);
  EXPECT_TRUE(controller_states_constant<Smc>(s));
  EXPECT_FALSE(controller_states_constant<SuperTwisting>(s));
  EXPECT_FALSE(controller_states_constant<Pid>(s));
  EXPECT_FALSE(controller_states_constant<Fsmc>(s));  // no states at all
  s.surface = SurfaceKind::kIntegral;
  EXPECT_FALSE(controller_states_constant<Smc>(s));
  if (!wide_lanes_supported()) {
    GTEST_SKIP() << "this CPU has no AVX-512: the wide path is not taken here";
  }
  for (const SurfaceKind surface : {SurfaceKind::kProportional, SurfaceKind::kIntegral}) {
    s.surface = surface;
    std::vector<Eigen::VectorXd> population = random_population(smc, s, kWideBatchLanes, 37);
    population[9] = diverging_theta(smc, s);
    const std::vector<Indices<double>> wide =
        simulate_batch(smc, s, population, 1, IndexScope::kSamples, nullptr, kWideBatchLanes);
    const std::string name = surface == SurfaceKind::kIntegral ? "integral" : "proportional";
    for (int m = 0; m < kWideBatchLanes; ++m)
      expect_identical(simulate(smc, s, population[m], nullptr, 1, IndexScope::kSamples), wide[m],
                       name + " member " + std::to_string(m));
    if (surface == SurfaceKind::kProportional) {
      EXPECT_TRUE(wide[9].nonfinite);  // on ∫e it stays finite for 2 s
    }
  }
}

// The chunk plan (known answers of the cost model: a 16-lane chunk ≈ 1.9 four-lane chunks,
// a 2-lane chunk or a scalar rollout 1), and that every plan covers every member once.
std::string plan_text(const std::vector<BatchChunk>& plan) {
  std::string out;
  for (const BatchChunk& c : plan) out += (out.empty() ? "" : " ") + std::to_string(c.count) + "/" + std::to_string(c.width);
  return out;
}
TEST(BatchRollout, ChunkPlanPicksTheWidthThatFinishesFirst) {
  EXPECT_EQ(plan_text(plan_batch_chunks(16, 1, kWideBatchLanes, 1)), "16/16");
  EXPECT_EQ(plan_text(plan_batch_chunks(16, 2, kWideBatchLanes, 1)), "16/16");  // 1.9 units, not 2
  EXPECT_EQ(plan_text(plan_batch_chunks(27, 1, kWideBatchLanes, 1)), "16/16 11/16");
  EXPECT_EQ(plan_text(plan_batch_chunks(50, 2, kWideBatchLanes, 1)), "16/16 16/16 16/16 2/2");  // the paper's PSO
  EXPECT_EQ(plan_text(plan_batch_chunks(8, 1, kWideBatchLanes, 1)), "8/16");  // 1.9, not 2
  EXPECT_EQ(plan_text(plan_batch_chunks(4, 1, kWideBatchLanes, 1)), "4/4");
  EXPECT_EQ(plan_text(plan_batch_chunks(7, 2, kWideBatchLanes, 1)), "4/4 3/4");  // 1 unit, not 1.9
  EXPECT_EQ(plan_text(plan_batch_chunks(9, 1, kWideBatchLanes, 1)), "9/16");
  EXPECT_EQ(plan_text(plan_batch_chunks(1, 1, kWideBatchLanes, 2)), "1/2");  // a lone member stays on lanes
  EXPECT_EQ(plan_text(plan_batch_chunks(9, 2, kWideBatchLanes, 1)), "9/16");  // 1.9 units, not 2
  EXPECT_EQ(plan_text(plan_batch_chunks(5, 2, kWideBatchLanes, 1)), "4/4 1/1");  // 1 unit, not 1.9
  EXPECT_EQ(plan_text(plan_batch_chunks(34, 2, kWideBatchLanes, 1)), "16/16 16/16 2/2");
  EXPECT_EQ(plan_text(plan_batch_chunks(48, 3, kWideBatchLanes, 1)), "16/16 16/16 16/16");
  EXPECT_EQ(plan_text(plan_batch_chunks(24, 3, kWideBatchLanes, 1)), "16/16 8/16");  // 1.9, not 2; less work than 16+4+4
  EXPECT_EQ(plan_text(plan_batch_chunks(11, 2, kBatchLanes, 1)), "4/4 4/4 3/4");
  EXPECT_EQ(plan_text(plan_batch_chunks(5, 1, kBatchLanes, 1)), "4/4 1/1");
  for (int members = 0; members <= 70; ++members)
    for (int threads : {1, 2, 3})
      for (int width : {kBatchLanes, kWideBatchLanes})
        for (int min_width : {1, 2}) {
          int next = 0;
          for (const BatchChunk& c : plan_batch_chunks(members, threads, width, min_width)) {
            EXPECT_EQ(c.begin, next);
            EXPECT_GE(c.count, 1);
            EXPECT_LE(c.count, c.width);
            EXPECT_LE(c.width, width);
            EXPECT_GE(c.width, min_width);
            EXPECT_TRUE(c.width == 1 || c.width == 2 || c.width == kBatchLanes || c.width == kWideBatchLanes);
            if (c.width <= kBatchLanes) {
              EXPECT_TRUE(c.width == min_width || c.count > c.width / 2) << "not the narrowest";
            }
            next += c.count;
          }
          EXPECT_EQ(next, members) << members << " members, " << threads << " threads, width " << width;
        }
}

TEST(BatchRollout, LaneWidthsOtherThanTheAvailableOnesAreRejected) {
  const Scenario s = short_disturbed(ControllerMode::kContinuous);
  const std::vector<Eigen::VectorXd> population = random_population(parse_family("smc"), s, 2, 3);
  try {
    simulate_batch(parse_family("smc"), s, population, 1, IndexScope::kSamples, nullptr, 8);
    ADD_FAILURE() << "lane width 8 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lane width 8"), std::string::npos) << e.what();
  }
  if (!wide_lanes_supported()) {
    EXPECT_THROW(simulate_batch(parse_family("smc"), s, population, 1, IndexScope::kSamples, nullptr, 16),
                 std::invalid_argument);
  }
  // The environment's choice: 4 is always there; anything else but 16 is named in the error.
  const char* before = std::getenv("AUVTUNE_LANES");
  const std::string saved = before != nullptr ? before : "";
  setenv("AUVTUNE_LANES", "4", 1);
  EXPECT_EQ(batch_lane_width(), kBatchLanes);
  setenv("AUVTUNE_LANES", "eight", 1);
  try {
    batch_lane_width();
    ADD_FAILURE() << "AUVTUNE_LANES=eight was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'eight'"), std::string::npos) << e.what();
  }
  unsetenv("AUVTUNE_LANES");
  EXPECT_EQ(batch_lane_width(), wide_lanes_supported() ? kWideBatchLanes : kBatchLanes);
  if (before != nullptr) setenv("AUVTUNE_LANES", saved.c_str(), 1);
}

TEST(BatchRollout, FsmcSampledCentroidReferenceModeMatches) {
  Scenario s = short_disturbed(ControllerMode::kContinuous);
  s.horizon_s = 0.5;
  s.fuzzy.centroid = CentroidKind::kSampled;
  const std::vector<Eigen::VectorXd> population = random_population(parse_family("fsmc"), s, kBatchLanes + 1, 9);
  const std::vector<Indices<double>> batched = simulate_batch(parse_family("fsmc"), s, population, 2);
  for (size_t m = 0; m < population.size(); ++m)
    expect_identical(simulate(parse_family("fsmc"), s, population[m]), batched[m], "member " + std::to_string(m));
}

TEST(BatchRollout, RejectsTheLowestIndexedInvalidThetaBeforeRunning) {
  const Scenario s = short_disturbed(ControllerMode::kContinuous);
  std::vector<Eigen::VectorXd> population = random_population(parse_family("smc"), s, 4, 1);
  population[2] = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(simulate_batch(parse_family("smc"), s, population, 2), std::invalid_argument);
}

}  // namespace
}  // namespace auvtune
