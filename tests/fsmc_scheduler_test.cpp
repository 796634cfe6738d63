// FSMC scheduler variants (docs/model.md, "Scheduler variants") and the limit-cycle
// statistics of closed_loop/limit_cycle.hpp: each variant runs identically on the scalar,
// lanes and Jet paths, the rate limits hold, the scenario keys parse and refuse bad values,
// the statistics give known answers on synthetic traces, and on the FSMC-PSO parameters
// tuned with it the paper's `difference` scheduler shows the step-to-step limit cycle while
// the variants (the default low-pass among them) do not, nor does the default on the
// committed parameters tuned with it.
#include <gtest/gtest.h>

#include "tests/bit_pattern.hpp"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/controller_family.hpp"
#include "closed_loop/limit_cycle.hpp"
#include "closed_loop/scenario_file.hpp"
#include "controllers/fsmc.hpp"
#include "experiments/reproduce_run.hpp"
#include "objectives/jet_scalar.hpp"
#include "support/atomic_file.hpp"

namespace auvtune {
namespace {

using testing::bits;

Eigen::VectorXd some_theta() {
  Eigen::VectorXd t(18);
  t << 1, 3, 6, 1, 3, 6, 1, 2, 4, 5, 20, 60, 10, 40, 140, 1, 5, 20;
  return t;
}

// FSMC-PSO parameters of the committed reproduction. The difference-tuned set is the PSO
// run of its scheduler study with the paper's difference ṡ (tuning/fsmc-pso-difference);
// the committed fsmc-pso set was tuned with the default low-pass ṡ.
Eigen::VectorXd params_from(const std::string& relative, const char* key) {
  const auto j = nlohmann::json::parse(read_file(std::string(AUVTUNE_TEST_SOURCE_DIR) + "/results/reproduction/" + relative));
  const std::vector<double> p = j.at(key).get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<int>(p.size()));
}
Eigen::VectorXd committed_fsmc_pso() { return params_from("tuning/fsmc-pso-difference/summary.json", "params"); }
Eigen::VectorXd committed_default_fsmc_pso() { return params_from("params/fsmc-pso.json", "params"); }

// The variants of the reproduction's scheduler study (experiments/reproduce_run.hpp).
using Variant = SchedulerVariant;
const std::vector<SchedulerVariant>& variants() { return scheduler_variants(); }

Scenario with(const std::vector<std::string>& overrides, double horizon_s) {
  Scenario s = load_scenario("", overrides);
  s.horizon_s = horizon_s;
  return s;
}

// ---------------------------------------------------------------------------------------
// The scenario keys

TEST(FsmcScheduler, DefaultIsTheLowpassWithoutRateLimits) {
  const Scenario s = load_scenario("");
  EXPECT_EQ(s.fuzzy.sdot, SdotKind::kLowpass);
  EXPECT_EQ(s.fuzzy.sdot_tau_s, 0.05);
  EXPECT_EQ(s.fuzzy.lambda_rate_max, 0.0);
  EXPECT_EQ(s.fuzzy.k_rate_max, 0.0);
  EXPECT_TRUE(s.fuzzy.is_default_scheduler());
  // The committed paper.toml states the same defaults.
  const Scenario file = load_scenario(std::string(AUVTUNE_TEST_SOURCE_DIR) + "/scenarios/paper.toml");
  EXPECT_TRUE(file.fuzzy.is_default_scheduler());
}

TEST(FsmcScheduler, KeysParseAndRoundTrip) {
  const Scenario s = load_scenario("", {"sdot=lowpass", "sdot_tau=0.005", "lambda_rate_max=20", "k_rate_max=300"});
  EXPECT_EQ(s.fuzzy.sdot, SdotKind::kLowpass);
  EXPECT_EQ(s.fuzzy.sdot_tau_s, 0.005);
  EXPECT_EQ(s.fuzzy.lambda_rate_max, 20.0);
  EXPECT_EQ(s.fuzzy.k_rate_max, 300.0);
  const Scenario back = load_scenario("", scenario_assignments(s));
  EXPECT_EQ(back.fuzzy.sdot, SdotKind::kLowpass);
  EXPECT_EQ(back.fuzzy.sdot_tau_s, 0.005);
  EXPECT_EQ(load_scenario("", {"fuzzy.sdot=fixed_lambda"}).fuzzy.sdot, SdotKind::kFixedLambda);
}

TEST(FsmcScheduler, BadValuesAreRefusedNamingKeyAndValue) {
  struct Case {
    std::string assignment, mention;
  };
  const Case cases[] = {
      {"fuzzy.sdot=filtered", "'filtered'"},
      {"fuzzy.sdot_tau=0", "fuzzy.sdot_tau must be > 0, got 0"},
      {"fuzzy.sdot_tau=-0.01", "fuzzy.sdot_tau must be > 0, got -0.01"},
      {"fuzzy.lambda_rate_max=-1", "fuzzy.lambda_rate_max must be >= 0, got -1"},
      {"fuzzy.k_rate_max=-2", "fuzzy.k_rate_max must be >= 0, got -2"},
      {"fuzzy.k_rate_max=inf", "fuzzy.k_rate_max"},
  };
  for (const Case& c : cases) {
    try {
      load_scenario("", {c.assignment});
      ADD_FAILURE() << c.assignment << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.mention), std::string::npos) << c.assignment << ": " << e.what();
    }
  }
}

// ---------------------------------------------------------------------------------------
// The variants on every scalar path

TEST(FsmcScheduler, EveryVariantIsBitIdenticalOnTheLanesPath) {
  for (ControllerMode mode : {ControllerMode::kContinuous, ControllerMode::kSampled})
    for (const Variant& v : variants()) {
      Scenario s = with(v.overrides, 0.5);
      s.mode = mode;
      s.disturbance.level = 40.0;
      const ControllerFamily f = parse_family("fsmc");
      const ParameterSpec spec = parameter_spec(f, s);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      std::vector<Eigen::VectorXd> population;
      for (int m = 0; m < kBatchLanes + 2; ++m) {
        Eigen::VectorXd theta(spec.dimension());
        for (int i = 0; i < spec.dimension(); ++i) theta[i] = spec.lower[i] + unit(rng) * (spec.upper[i] - spec.lower[i]);
        population.push_back(theta);
      }
      const std::vector<Indices<double>> batched = simulate_batch(f, s, population, 2);
      for (std::size_t m = 0; m < population.size(); ++m) {
        const Indices<double> scalar = simulate(f, s, population[m]);
        SCOPED_TRACE(v.id + (mode == ControllerMode::kSampled ? " sampled" : " continuous") +
                     " member " + std::to_string(m));
        EXPECT_EQ(bits(scalar.objective), bits(batched[m].objective));
        EXPECT_EQ(bits(scalar.chattering_samples), bits(batched[m].chattering_samples));
        EXPECT_EQ(bits(scalar.control_effort_samples), bits(batched[m].control_effort_samples));
        EXPECT_EQ(bits(scalar.chattering_stages), bits(batched[m].chattering_stages));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(scalar.channel[c].ise), bits(batched[m].channel[c].ise));
      }
    }
}

TEST(FsmcScheduler, EveryVariantsJetRolloutMatchesDouble) {
  const Eigen::VectorXd theta = some_theta();
  using J = ceres::Jet<double, 18>;
  J tj[18];
  for (int i = 0; i < 18; ++i) tj[i] = J(theta[i], i);
  for (const Variant& v : variants()) {
    const Scenario s = with(v.overrides, 0.5);
    const Indices<J> jet = rollout<J, Fsmc>(s, tj);
    EXPECT_EQ(bits(jet.objective.a), bits(simulate(parse_family("fsmc"), s, theta).objective)) << v.id;
    EXPECT_TRUE(jet.objective.v.allFinite()) << v.id;
  }
}

TEST(FsmcScheduler, VariantsChangeTheRolloutAndTauOnlyMattersForLowpass) {
  const Eigen::VectorXd theta = committed_fsmc_pso();
  const ControllerFamily f = parse_family("fsmc");
  const double base = simulate(f, with({"sdot=difference"}, 1.0), theta).objective;
  // sdot_tau is read only by the lowpass.
  EXPECT_EQ(bits(simulate(f, with({"sdot=difference", "sdot_tau=0.3"}, 1.0), theta).objective), bits(base));
  // The default is the lowpass variant, bit for bit.
  EXPECT_EQ(bits(simulate(f, with({}, 1.0), theta).objective),
            bits(simulate(f, with({"sdot=lowpass", "sdot_tau=0.05"}, 1.0), theta).objective));
  for (const Variant& v : variants()) {
    if (v.id == "difference") {
      EXPECT_EQ(bits(simulate(f, with(v.overrides, 1.0), theta).objective), bits(base));
      continue;
    }
    EXPECT_NE(simulate(f, with(v.overrides, 1.0), theta).objective, base) << v.id;
  }
  EXPECT_NE(simulate(f, with({"sdot=lowpass", "sdot_tau=0.002"}, 1.0), theta).objective,
            simulate(f, with({"sdot=lowpass", "sdot_tau=0.02"}, 1.0), theta).objective);
}

TEST(FsmcScheduler, FixedLambdaEqualsDifferenceWhenLambdaCannotMove) {
  // A λ rate limit of 1e-300 /s² allows steps of 1e-303, which vanish when added to a λ of
  // order 1 (its ulp is ~1e-16): the λ in force stays bit for bit the middle peak, so the
  // surface in force and the fixed-λ surface are the same numbers and so are both ṡ.
  const Eigen::VectorXd theta = committed_fsmc_pso();
  const ControllerFamily f = parse_family("fsmc");
  Trace a, b;
  const Indices<double> ra = simulate(f, with({"sdot=difference", "lambda_rate_max=1e-300"}, 1.0), theta, &a);
  const Indices<double> rb = simulate(f, with({"sdot=fixed_lambda", "lambda_rate_max=1e-300"}, 1.0), theta, &b);
  EXPECT_EQ(bits(ra.objective), bits(rb.objective));
  const double middle_peak_y = 4.922387061043886;  // sorted {4.01, 5.76, 4.92}: the middle one
  for (const TraceRow& row : a) EXPECT_EQ(row.lambda[1], middle_peak_y);
  // Without the limit, λ moves and the two estimators differ.
  EXPECT_NE(simulate(f, with({"sdot=difference"}, 1.0), theta).objective,
            simulate(f, with({"sdot=fixed_lambda"}, 1.0), theta).objective);
}

TEST(FsmcScheduler, RateLimitsBoundEveryGainStep) {
  const double h = 1e-3, r_lambda = 20.0, r_k = 300.0;
  Trace trace;
  simulate(parse_family("fsmc"), with({"sdot=difference", "lambda_rate_max=20", "k_rate_max=300"}, 2.0), committed_fsmc_pso(), &trace);
  ASSERT_GT(trace.size(), 1000u);
  double max_dl = 0, max_dk = 0;
  for (std::size_t n = 1; n < trace.size(); ++n)
    for (int c = 0; c < 3; ++c) {
      max_dl = std::max(max_dl, std::abs(trace[n].lambda[c] - trace[n - 1].lambda[c]));
      max_dk = std::max(max_dk, std::abs(trace[n].k[c] - trace[n - 1].k[c]));
    }
  EXPECT_LE(max_dl, r_lambda * h * (1 + 1e-12));
  EXPECT_LE(max_dk, r_k * h * (1 + 1e-12));
  EXPECT_GT(max_dl, 0.5 * r_lambda * h);  // the limit is reached: the scheduler wants to move faster
}

// ---------------------------------------------------------------------------------------
// limit_cycle_stats on synthetic traces

Trace synthetic(int rows, double h, const std::function<void(int, TraceRow&)>& fill) {
  Trace t;
  for (int n = 0; n < rows; ++n) {
    TraceRow r{};
    r.t_s = n * h;
    r.surface = r.lambda = r.k = r.tau = Vec3<double>::Zero();
    fill(n, r);
    t.push_back(r);
  }
  return t;
}

TEST(LimitCycleStats, ZigZagGivesAFlipAndAnAlternationEveryStep) {
  // 1 s at 1 ms: s_y = ±1 alternating, λ_y = 5, 4, 5, 4, …, k_y = 10, 30, 10, …
  const Trace t = synthetic(1001, 1e-3, [](int n, TraceRow& r) {
    r.surface[1] = n % 2 ? -1.0 : 1.0;
    r.lambda[1] = n % 2 ? 4.0 : 5.0;
    r.k[1] = n % 2 ? 30.0 : 10.0;
    r.surface[0] = 1.0;  // x: no flips
    r.lambda[0] = 1.0 + 1e-3 * n;  // x: monotone λ
  });
  const LimitCycleStats st = limit_cycle_stats(t);
  EXPECT_NEAR(st.duration_s, 1.0, 1e-12);
  EXPECT_NEAR(st.channel[1].surface_sign_flips_per_s, 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(st.channel[1].lambda_step_mean, 1.0);
  EXPECT_DOUBLE_EQ(st.channel[1].lambda_step_max, 1.0);
  EXPECT_DOUBLE_EQ(st.channel[1].lambda_step_alternation, 1.0);
  EXPECT_DOUBLE_EQ(st.channel[1].k_step_mean, 20.0);
  EXPECT_DOUBLE_EQ(st.channel[1].k_step_max, 20.0);
  EXPECT_EQ(st.channel[0].surface_sign_flips_per_s, 0.0);
  EXPECT_EQ(st.channel[0].lambda_step_alternation, 0.0);
  EXPECT_NEAR(st.channel[0].lambda_step_mean, 1e-3, 1e-12);
  EXPECT_EQ(st.channel[2].lambda_step_max, 0.0);
}

TEST(LimitCycleStats, ChatteringSplitsAtTheEarlyTime) {
  // τ_x jumps by 3 N at every step up to t = 2 s, τ_y by 1 N at every step after; 4 s at 10 ms.
  const Trace t = synthetic(401, 1e-2, [](int n, TraceRow& r) {
    const double time = n * 1e-2;
    r.tau[0] = time <= 2.0 + 1e-9 ? 3.0 * (n % 2) : 0.0;
    r.tau[1] = time > 2.0 + 1e-9 ? 1.0 * (n % 2) : 0.0;
  });
  const LimitCycleStats st = limit_cycle_stats(t, 2.0 + 1e-9);
  // Up to 2 s: 200 steps of 3 N; after: the step 2.00 → 2.01 has τ_x 0 → 0 (n = 200 even)
  // and τ_y 0 → 1, then 199 more steps of 1 N: 200 N.
  EXPECT_DOUBLE_EQ(st.chattering_early_N, 600.0);
  EXPECT_DOUBLE_EQ(st.chattering_N, 800.0);
  EXPECT_DOUBLE_EQ(st.chattering_early_fraction, 0.75);
  // The whole trace early: fraction 1; no chattering at all: fraction 0.
  EXPECT_DOUBLE_EQ(limit_cycle_stats(t, 10.0).chattering_early_fraction, 1.0);
  EXPECT_EQ(limit_cycle_stats(synthetic(5, 1e-3, [](int, TraceRow&) {})).chattering_early_fraction, 0.0);
}

TEST(LimitCycleStats, ChatteringEqualsTheRolloutIndexOnAFullTrace) {
  // An independent accumulation (the rollout's IndexAccumulator) of the same quantity.
  Trace trace;
  const Indices<double> r = simulate(parse_family("fsmc"), with({}, 0.5), some_theta(), &trace, 1);
  const LimitCycleStats st = limit_cycle_stats(trace);
  EXPECT_NEAR(st.chattering_N, r.chattering_samples, 1e-9 * r.chattering_samples);
}

TEST(LimitCycleStats, RefusesShortOrUnorderedTraces) {
  EXPECT_THROW(limit_cycle_stats(synthetic(1, 1e-3, [](int, TraceRow&) {})), std::invalid_argument);
  Trace t = synthetic(3, 1e-3, [](int, TraceRow&) {});
  t[2].t_s = t[1].t_s;
  EXPECT_THROW(limit_cycle_stats(t), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// The limit cycle itself, on the difference-tuned FSMC-PSO parameters over 2 s

// The statistics of [0.6, 0.8] s, where the cycle was first observed.
LimitCycleStats window_stats(const std::vector<std::string>& overrides, const Eigen::VectorXd& theta = committed_fsmc_pso()) {
  Trace trace;
  simulate(parse_family("fsmc"), with(overrides, 2.0), theta, &trace, 1);
  Trace window;
  for (const TraceRow& row : trace)
    if (row.t_s >= 0.6 - 1e-12 && row.t_s <= 0.8 + 1e-12) window.push_back(row);
  return limit_cycle_stats(window);
}

TEST(FsmcScheduler, DifferenceShowsTheLimitCycleOnTheCommittedParameters) {
  const LimitCycleStats st = window_stats({"sdot=difference"});
  // A cycle of the gains: λ_y reverses its move at most steps with steps of the order of a
  // unit (the λ universe is [0.1, 10]), and s_y changes sign at most steps (1000/s = every
  // step at h = 1 ms).
  EXPECT_GT(st.channel[1].lambda_step_alternation, 0.5);
  EXPECT_GT(st.channel[1].lambda_step_max, 1.0);
  EXPECT_GT(st.channel[1].lambda_step_mean, 0.1);
  EXPECT_GT(st.channel[1].surface_sign_flips_per_s, 500.0);
}

TEST(FsmcScheduler, TheVariantsHaveNoLimitCycleOnTheSameParameters) {
  // No λ_y step above 0.05 (0.5 % of the universe) in the window: the gains move smoothly.
  // (s_y may still change sign at most steps: that is the sliding mode's own sign()
  // switching on s ≈ 0, which every SMC shows, not a cycle of the scheduler.)
  for (const Variant& v : variants()) {
    if (v.id == "difference") continue;
    SCOPED_TRACE(v.id);
    const LimitCycleStats st = window_stats(v.overrides);
    EXPECT_LT(st.channel[1].lambda_step_max, 0.05);
  }
}

TEST(FsmcScheduler, TheDefaultHasNoLimitCycleOnItsOwnTunedParameters) {
  // The committed fsmc-pso set was tuned with the default (low-pass) scheduler; its gains
  // move smoothly in the same window.
  const LimitCycleStats st = window_stats({}, committed_default_fsmc_pso());
  EXPECT_LT(st.channel[1].lambda_step_max, 0.05);
  EXPECT_LT(st.channel[1].lambda_step_alternation, 0.5);
}

}  // namespace
}  // namespace auvtune
