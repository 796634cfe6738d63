// Uniform random search: the baseline (docs/tuners.md).
#include "tuners/random_search.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "tuners/analytic_objectives.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {
namespace {

using Kind = AnalyticObjective::Kind;

AnalyticObjective Sphere3() {
  return AnalyticObjective(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 21, int threads = 1) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  run.threads = threads;
  return run;
}

TEST(random_search, SpendsExactlyTheBudgetInBatches) {
  const Summary s = run_random_search(Sphere3(), RunWith(123));
  EXPECT_EQ(s.evaluations_used, 123);
  EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted);
  EXPECT_EQ(s.iteration_best_cost.size(), 3u);  // 50 + 50 + 23
  EXPECT_EQ(s.initial_cost, s.trace[49].best_so_far);
}

TEST(random_search, DrawsUniformPointsFromTheSeed) {
  const Summary s = run_random_search(Sphere3(), RunWith(10, 4));
  UniformRng rng(4);
  for (const TraceRow& row : s.trace)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(row.theta[d], -5.0 + 10.0 * rng.uniform());
}

TEST(random_search, ResultDoesNotDependOnThreadsOrBatchSize) {
  const AnalyticObjective f = Sphere3();
  const Summary a = run_random_search(f, RunWith(200, 9, 1));
  const Summary b = run_random_search(f, RunWith(200, 9, 2));
  RandomSearchOptions small_batches;
  small_batches.batch_size = 7;
  const Summary c = run_random_search(f, RunWith(200, 9, 2), small_batches);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  ASSERT_EQ(a.trace.size(), c.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].value, b.trace[i].value);
    EXPECT_EQ(a.trace[i].value, c.trace[i].value);
  }
}

// The points per parallel call (the default is 256) change only the grouping of the
// evaluations: every row, the per-batch curve, the initial cost and the message are those of
// one batch a call. The curve is checked against the trace itself, batch by batch.
TEST(random_search, PointsPerCallChangeNothingButTheGrouping) {
  const AnalyticObjective f = Sphere3();
  for (const int budget : {30, 100, 123, 250}) {
    RandomSearchOptions one;
    one.points_per_call = 50;
    const Summary a = run_random_search(f, RunWith(budget, 5, 2), one);
    const size_t batches = static_cast<size_t>((budget + 49) / 50);
    ASSERT_EQ(a.iteration_best_cost.size(), batches) << "budget " << budget;
    for (size_t i = 0; i < batches; ++i) {
      const size_t last_row = std::min<size_t>(50 * (i + 1), static_cast<size_t>(budget)) - 1;
      EXPECT_EQ(a.iteration_best_cost[i], a.trace[last_row].best_so_far) << "budget " << budget << " batch " << i;
    }
    EXPECT_EQ(a.initial_cost, a.iteration_best_cost.front());
    for (const int per_call : {1, 7, 64, 100, 256}) {  // calls inside a batch, across two, of whole ones
      RandomSearchOptions several;
      several.points_per_call = per_call;
      const Summary b = run_random_search(f, RunWith(budget, 5, 2), several);
      ASSERT_EQ(a.trace.size(), b.trace.size());
      for (size_t i = 0; i < a.trace.size(); ++i) {
        EXPECT_EQ(a.trace[i].value, b.trace[i].value);
        EXPECT_EQ(a.trace[i].best_so_far, b.trace[i].best_so_far);
        EXPECT_EQ(a.trace[i].theta, b.trace[i].theta);
      }
      EXPECT_EQ(a.iteration_best_cost, b.iteration_best_cost) << "budget " << budget << ", " << per_call << " points a call";
      EXPECT_EQ(a.initial_cost, b.initial_cost);
      EXPECT_EQ(a.best_cost, b.best_cost);
      EXPECT_EQ(a.best_theta, b.best_theta);
      EXPECT_EQ(a.message, b.message);
    }
  }
}

TEST(random_search, BestIsTheTraceMinimum) {
  const Summary s = run_random_search(Sphere3(), RunWith(500));
  double best = s.trace.front().value;
  for (const TraceRow& row : s.trace) best = std::min(best, row.value);
  EXPECT_EQ(s.best_cost, best);
  EXPECT_LT(s.best_cost, s.trace.front().value);
}

TEST(random_search, RejectsBadBatchSize) {
  RandomSearchOptions o;
  o.batch_size = 0;
  try {
    run_random_search(Sphere3(), RunWith(10), o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("batch_size must be >= 1, got 0"));
  }
  RandomSearchOptions p;
  p.points_per_call = 0;
  try {
    run_random_search(Sphere3(), RunWith(10), p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("points_per_call must be >= 1, got 0"));
  }
}

}  // namespace
}  // namespace auvtune::tuners
