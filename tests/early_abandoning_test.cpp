// Early abandoning: a rollout given a threshold stops only once its partial ITAE sum is past
// it, and then reports a lower bound of its value (never above the full value, always above
// the threshold); rollouts that do not stop are bit-identical to the full ones; PSO and
// random search make the same run, point for point, with and without it, on one scenario
// and on a scenario set (bounded scenario by scenario); other tuners evaluate exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "closed_loop/batch_rollout.hpp"
#include "objectives/auv_objective.hpp"
#include "problems/problem.hpp"
#include "support/csv.hpp"
#include "tuners/evaluation_broker.hpp"
#include "tuners/tuner_registry.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

Scenario short_scenario(double horizon_s) {
  Scenario s;
  s.horizon_s = horizon_s;
  return s;
}

std::vector<Eigen::VectorXd> random_points(ControllerFamily family, const Scenario& s, int count, std::uint64_t seed) {
  const ParameterSpec spec = parameter_spec(family, s);
  tuners::UniformRng rng(seed);
  std::vector<Eigen::VectorXd> out(static_cast<size_t>(count), Eigen::VectorXd(spec.dimension()));
  for (Eigen::VectorXd& p : out)
    for (int d = 0; d < spec.dimension(); ++d) p[d] = rng.uniform(spec.lower[d], spec.upper[d]);
  return out;
}

TEST(EarlyAbandoning, RolloutsStopOnlyPastTheirThresholdAndReportALowerBound) {
  for (const std::string name : {"smc", "sta", "fsmc", "pid"}) {
    const ControllerFamily family = parse_family(name);
    const Scenario s = short_scenario(3.0);
    // 3 chunks of 4, a tail of 3: the 4-lane path, whatever the CPU (the 16-lane one is below).
    const std::vector<Eigen::VectorXd> points = random_points(family, s, 15, 7);
    const std::vector<Indices<double>> exact = simulate_batch(family, s, points, 1, IndexScope::kSamples);
    // Per member: half its value (should stop), its value itself (a partial sum never
    // exceeds it: must not stop), +inf and the penalty (never), in turn.
    std::vector<double> thresholds;
    for (size_t i = 0; i < points.size(); ++i) {
      const double f = exact[i].objective;
      const double choices[4] = {0.5 * f, f, kInf, kNonFinitePenalty};
      thresholds.push_back(choices[i % 4]);
    }
    for (int threads : {1, 2}) {
      const std::vector<Indices<double>> bounded =
          simulate_batch(family, s, points, threads, IndexScope::kSamples, &thresholds, kBatchLanes);
      int stopped = 0;
      for (size_t i = 0; i < points.size(); ++i) {
        SCOPED_TRACE(name + " member " + std::to_string(i) + " threads " + std::to_string(threads));
        if (bounded[i].abandoned) {
          ++stopped;
          EXPECT_EQ(i % 4, 0u) << "only the half-value thresholds can be passed";
          EXPECT_GT(bounded[i].objective, thresholds[i]);
          EXPECT_LE(bounded[i].objective, exact[i].objective);
          EXPECT_LT(bounded[i].steps_completed, s.steps());
        } else {
          EXPECT_EQ(bounded[i].objective, exact[i].objective);
          for (int c = 0; c < 3; ++c) EXPECT_EQ(bounded[i].channel[c].itae, exact[i].channel[c].itae);
          EXPECT_EQ(bounded[i].steps_completed, exact[i].steps_completed);
        }
      }
      // Members 0, 4 and 8 sit in full chunks of 4 lanes (member 12 in the 4-wide tail).
      EXPECT_GE(stopped, 3) << name;
    }
  }
}

// The 16-lane AVX-512 path stops the same members at the same partial sums as 4 lanes do.
TEST(EarlyAbandoning, TheWidePathStopsTheSameMembersWithTheSameBounds) {
  if (!wide_lanes_supported()) {
    GTEST_SKIP() << "this CPU has no AVX-512: the wide path is not taken here";
  }
  for (const std::string name : {"smc", "fsmc"}) {
    const ControllerFamily family = parse_family(name);
    const Scenario s = short_scenario(3.0);
    const std::vector<Eigen::VectorXd> points = random_points(family, s, kWideBatchLanes + 11, 17);
    const std::vector<Indices<double>> exact = simulate_batch(family, s, points, 1, IndexScope::kSamples);
    std::vector<double> thresholds;
    for (size_t i = 0; i < points.size(); ++i) thresholds.push_back(i % 3 == 0 ? 0.5 * exact[i].objective : kInf);
    // One thread: two 16-lane chunks (tests/batch_rollout_test.cpp ChunkPlan).
    const std::vector<Indices<double>> wide =
        simulate_batch(family, s, points, 1, IndexScope::kSamples, &thresholds, kWideBatchLanes);
    const std::vector<Indices<double>> narrow =
        simulate_batch(family, s, points, 2, IndexScope::kSamples, &thresholds, kBatchLanes);
    int stopped = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      SCOPED_TRACE(name + " member " + std::to_string(i));
      EXPECT_EQ(wide[i].abandoned, narrow[i].abandoned);
      EXPECT_EQ(wide[i].objective, narrow[i].objective);
      EXPECT_EQ(wide[i].steps_completed, narrow[i].steps_completed);
      stopped += wide[i].abandoned ? 1 : 0;
    }
    EXPECT_GE(stopped, 5) << name;
  }
}

TEST(EarlyAbandoning, ALoneMemberAndAThresholdSizeMismatch) {
  const ControllerFamily family = parse_family("smc");
  const Scenario s = short_scenario(2.0);
  const std::vector<Eigen::VectorXd> one = random_points(family, s, 1, 3);
  const double f = simulate(family, s, one[0], nullptr, 1, IndexScope::kSamples).objective;
  const std::vector<double> low = {0.1 * f};
  // A lone member stops as it would inside a chunk of 4 (it runs on 2 lanes, not the scalar
  // rollout), so where a point sits in a batch does not decide whether it stops.
  const std::vector<Indices<double>> r = simulate_batch(family, s, one, 1, IndexScope::kSamples, &low);
  std::vector<Eigen::VectorXd> four = random_points(family, s, 4, 9);
  four[2] = one[0];
  const std::vector<double> low4(4, low[0]);
  const std::vector<Indices<double>> in_chunk = simulate_batch(family, s, four, 1, IndexScope::kSamples, &low4);
  EXPECT_TRUE(r[0].abandoned);
  EXPECT_EQ(r[0].objective, in_chunk[2].objective);
  EXPECT_EQ(r[0].steps_completed, in_chunk[2].steps_completed);
  EXPECT_LE(r[0].objective, f);
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_THROW(simulate_batch(family, s, one, 1, IndexScope::kSamples, &two), std::invalid_argument);
}

// The run with early abandoning against the run without: the same points in the same
// order, the same bests; values equal except where marked, and a marked value is a lower
// bound of the exact one. Random search takes the best before each parallel call as every
// point's threshold; with one batch a call (`options`) its thresholds are tighter.
void ExpectSameRun(const std::string& tuner, const tuners::Objective& objective, int budget,
                   const tuners::OptionMap& options = {}) {
  SCOPED_TRACE(tuner + (options.empty() ? "" : " with options"));
  tuners::TunerRunOptions run;
  run.budget = budget;
  run.seed = 5;
  run.threads = 2;
  const tuners::Summary plain = tuners::run_tuner(tuner, objective, run, options);
  run.early_abandoning = true;
  const tuners::Summary bounded = tuners::run_tuner(tuner, objective, run, options);
  ASSERT_EQ(plain.trace.size(), bounded.trace.size());
  EXPECT_EQ(plain.best_theta, bounded.best_theta);
  EXPECT_EQ(plain.best_cost, bounded.best_cost);
  EXPECT_EQ(plain.initial_cost, bounded.initial_cost);
  EXPECT_EQ(plain.iteration_best_cost, bounded.iteration_best_cost);
  EXPECT_EQ(plain.validated.values, bounded.validated.values);
  EXPECT_EQ(plain.abandoned_evaluations, 0);
  int marked = 0;
  for (size_t i = 0; i < plain.trace.size(); ++i) {
    const tuners::TraceRow& a = plain.trace[i];
    const tuners::TraceRow& b = bounded.trace[i];
    ASSERT_EQ(a.theta, b.theta) << "evaluation " << i + 1;
    EXPECT_EQ(a.best_so_far, b.best_so_far) << "evaluation " << i + 1;
    EXPECT_FALSE(a.lower_bound);
    if (b.lower_bound) {
      ++marked;
      EXPECT_LE(b.value, a.value) << "evaluation " << i + 1;
      EXPECT_GT(b.value, b.best_so_far) << "evaluation " << i + 1;
      EXPECT_LE(b.parts.size(), a.parts.size()) << "evaluation " << i + 1;
    } else {
      EXPECT_EQ(a.value, b.value) << "evaluation " << i + 1;
      EXPECT_EQ(a.parts, b.parts) << "evaluation " << i + 1;
    }
  }
  EXPECT_EQ(marked, bounded.abandoned_evaluations);
  EXPECT_GT(marked, budget / 10) << "few rollouts stopped: the test no longer exercises the bounds";
}

TEST(EarlyAbandoning, PsoAndRandomSearchMakeTheSameRun) {
  for (const std::string name : {"smc", "fsmc"}) {
    const AuvObjective objective(parse_family(name), short_scenario(3.0));
    ExpectSameRun("pso", objective, 400);
    ExpectSameRun("random_search", objective, 300, {{"points_per_call", "50"}});
    ExpectSameRun("random_search", objective, 700);  // the default: 256 points a call
  }
}

TEST(EarlyAbandoning, ThroughABrokerTheRunsAreThoseMadeAlone) {
  // A compare worker: PSO and random search with early abandoning share batches with a
  // CMA-ES run, whose points get no threshold; each run equals the run made alone.
  const AuvObjective objective(parse_family("smc"), short_scenario(2.0));
  const std::vector<std::string> names = {"pso", "pagmo:cmaes", "random_search"};
  tuners::TunerRunOptions run;
  run.budget = 250;
  run.seed = 4;
  run.early_abandoning = true;
  std::vector<tuners::Summary> alone, shared(names.size());
  for (const std::string& t : names) alone.push_back(tuners::run_tuner(t, objective, run, {}));
  tuners::EvaluationBroker broker(static_cast<int>(names.size()));
  std::vector<std::thread> threads;
  for (size_t i = 0; i < names.size(); ++i)
    threads.emplace_back([&, i] {
      tuners::EvaluationBroker::Member member(&broker);
      const tuners::BrokeredObjective brokered(objective, &member);
      shared[i] = tuners::run_tuner(names[i], brokered, run, {});
    });
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(shared[i].best_theta, alone[i].best_theta);
    EXPECT_EQ(shared[i].abandoned_evaluations, alone[i].abandoned_evaluations);
    ASSERT_EQ(shared[i].trace.size(), alone[i].trace.size());
    for (size_t k = 0; k < alone[i].trace.size(); ++k) {
      EXPECT_EQ(shared[i].trace[k].value, alone[i].trace[k].value) << "evaluation " << k + 1;
      EXPECT_EQ(shared[i].trace[k].lower_bound, alone[i].trace[k].lower_bound) << "evaluation " << k + 1;
    }
  }
  EXPECT_GT(alone[0].abandoned_evaluations, 0);
  EXPECT_EQ(alone[1].abandoned_evaluations, 0);
}

TEST(EarlyAbandoning, OtherTunersEvaluateExactly) {
  const AuvObjective objective(parse_family("sta"), short_scenario(2.0));
  tuners::TunerRunOptions run;
  run.budget = 60;
  run.early_abandoning = true;
  EXPECT_EQ(tuners::run_tuner("nlopt:LN_NELDERMEAD", objective, run, {}).abandoned_evaluations, 0);
}

// A scenario set (robust: the mean over K = 4 scenarios) is bounded scenario by scenario: a
// member stopped in scenario j gets (exact parts + partial sum) / K, above its threshold and
// not above its mean, and its parts are the exact ones before j plus at most one partial
// value; a member never stopped gets the exact mean and parts.
TEST(EarlyAbandoning, ScenarioSetsStopBetweenAndWithinScenarios) {
  const Problem robust = make_problem("robust/smc", 1, {"horizon=2"});
  const AuvObjective set(robust.family, robust.scenario, {}, robust.objective);
  const std::vector<Eigen::VectorXd> points = random_points(robust.family, robust.scenario, 13, 11);
  std::vector<double> exact;
  std::vector<std::vector<double>> exact_parts;
  set.evaluate_batch_parts(points, &exact, &exact_parts, 2);
  // Per member: below the mean (should stop), the mean itself (must not), +inf (never).
  std::vector<double> thresholds;
  for (size_t i = 0; i < points.size(); ++i) {
    const double choices[3] = {0.3 * exact[i], exact[i], kInf};
    thresholds.push_back(choices[i % 3]);
  }
  for (int threads : {1, 2}) {
    std::vector<double> values;
    std::vector<std::vector<double>> parts;
    std::vector<char> abandoned;
    set.evaluate_batch_parts_bounded(points, thresholds, &values, &parts, &abandoned, threads);
    int stopped = 0, stopped_early = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      SCOPED_TRACE("member " + std::to_string(i));
      if (i % 3 != 0) {
        EXPECT_FALSE(abandoned[i]);
      }
      if (!abandoned[i]) {
        EXPECT_EQ(values[i], exact[i]);
        EXPECT_EQ(parts[i], exact_parts[i]);
        continue;
      }
      ++stopped;
      EXPECT_GT(values[i], thresholds[i]);
      EXPECT_LE(values[i], exact[i]);
      ASSERT_LE(parts[i].size(), exact_parts[i].size());
      ASSERT_GE(parts[i].size(), 1u);
      stopped_early += parts[i].size() < exact_parts[i].size() ? 1 : 0;
      for (size_t j = 0; j + 1 < parts[i].size(); ++j) EXPECT_EQ(parts[i][j], exact_parts[i][j]);
      EXPECT_LE(parts[i].back(), exact_parts[i][parts[i].size() - 1]);
    }
    EXPECT_GT(stopped, 0);
    EXPECT_GT(stopped_early, 0) << "no member skipped a scenario: the test no longer exercises the set path";
    // Without parts, the same values.
    std::vector<double> plain;
    std::vector<char> plain_abandoned;
    set.evaluate_batch_bounded(points, thresholds, &plain, &plain_abandoned, threads);
    EXPECT_EQ(plain, values);
    EXPECT_EQ(plain_abandoned, abandoned);
  }
  std::vector<double> values;
  std::vector<char> abandoned;
  EXPECT_THROW(set.evaluate_batch_bounded(points, {1.0}, &values, &abandoned, 1), std::invalid_argument);
}

// PSO and random search on the set problem: the same run with and without, as on one
// scenario; the trace keeps the parts of every exact evaluation.
TEST(EarlyAbandoning, PsoAndRandomSearchMakeTheSameRunOnAScenarioSet) {
  const Problem robust = make_problem("robust/pid", 1, {"horizon=2"});
  const AuvObjective set(robust.family, robust.scenario, {}, robust.objective);
  ExpectSameRun("pso", set, 300);
  ExpectSameRun("random_search", set, 200, {{"points_per_call", "50"}});
}

TEST(EarlyAbandoning, TuneMarksTheBoundsInItsTraceAndSummary) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "auvtune_early_abandoning_tune";
  std::filesystem::remove_all(dir);
  const testing::CliRun r = testing::run("tune --controller smc --tuner pso --budget 200 --seed 2 --set horizon=2 "
                                         "--early-abandoning --quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = CsvTable::read(dir / "trace.csv");
  ASSERT_EQ(t.size(), 200u);
  int marked = 0;
  for (std::size_t row = 0; row < t.size(); ++row) marked += t.number(row, "lower_bound") == 1.0 ? 1 : 0;
  std::ifstream in(dir / "summary.json");
  std::stringstream summary;
  summary << in.rdbuf();
  EXPECT_NE(summary.str().find("\"abandoned_evaluations\": " + std::to_string(marked)), std::string::npos)
      << summary.str();
  EXPECT_GT(marked, 0);
}

}  // namespace
}  // namespace auvtune
