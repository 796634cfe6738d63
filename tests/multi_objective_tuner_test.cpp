// The multi-objective tuners on analytic problems: dominance and the non-dominated set
// against brute force, the hypervolume against hand-computed areas and an independent 2-D
// sweep, the budget (exact, never over), bounds, determinism over seeds and threads, the
// batch path, ZDT1's known front, and bad options.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "tuners/analytic_multi_objectives.hpp"
#include "tuners/hypervolume.hpp"
#include "tuners/multi_objective_registry.hpp"
#include "tuners/non_dominated_set.hpp"
#include "tuners/pagmo_multi_objective.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;

HypervolumeReference UnitReference() { return {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, 1.0)}; }

MultiObjectiveRunOptions RunWith(int budget, std::uint64_t seed = 1, int threads = 1) {
  MultiObjectiveRunOptions run;
  run.budget = budget;
  run.seed = seed;
  run.threads = threads;
  run.reference = UnitReference();
  return run;
}

// A reference point far enough out that the first random points of ZDT1 (f2 up to ~10) count.
MultiObjectiveRunOptions WideRunWith(int budget, std::uint64_t seed = 1, int threads = 1) {
  MultiObjectiveRunOptions run = RunWith(budget, seed, threads);
  run.reference.point[1] = 10.0;  // (1, 10)
  return run;
}

// An independent 2-D hypervolume: the staircase area below the reference, by sorting the
// points that strictly dominate it by f1 and adding rectangles (no pagmo).
double SweepArea(std::vector<Eigen::Vector2d> points, Eigen::Vector2d scale, Eigen::Vector2d r) {
  std::vector<Eigen::Vector2d> in;
  for (const auto& p : points) {
    const Eigen::Vector2d q = p.cwiseQuotient(scale);
    if (q[0] < r[0] && q[1] < r[1]) in.push_back(q);
  }
  std::sort(in.begin(), in.end(), [](const auto& a, const auto& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  double area = 0.0, level = r[1];
  for (const auto& q : in) {
    if (q[1] >= level) continue;
    area += (r[0] - q[0]) * (level - q[1]);
    level = q[1];
  }
  return area;
}

std::vector<Eigen::Vector2d> As2d(const std::vector<Eigen::VectorXd>& v) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& x : v) out.emplace_back(x[0], x[1]);
  return out;
}

TEST(Dominance, FollowsTheDefinition) {
  EXPECT_TRUE(dominates(Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 3)));
  EXPECT_TRUE(dominates(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));
  EXPECT_FALSE(dominates(Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 2)));  // equal: neither
  EXPECT_FALSE(dominates(Eigen::Vector2d(0, 3), Eigen::Vector2d(1, 2)));  // a trade-off
  EXPECT_FALSE(dominates(Eigen::Vector2d(1, 3), Eigen::Vector2d(1, 2)));
  EXPECT_THROW(dominates(Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)), std::invalid_argument);
}

TEST(NonDominatedSet, IncrementalInsertionEqualsTheBruteForceFilter) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coarse(0, 12);  // coarse values: many ties and duplicates
  std::vector<Eigen::VectorXd> values;
  NonDominatedSet set;
  for (int i = 0; i < 400; ++i) {
    values.push_back(Eigen::Vector2d(coarse(rng), coarse(rng)));
    set.insert(i + 1, Eigen::VectorXd::Constant(1, i), values.back());
  }
  const std::vector<std::size_t> expected = non_dominated_indices(values);
  std::vector<int> got;
  for (const FrontPoint& p : set.members()) got.push_back(p.eval - 1);
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(got[i]), expected[i]);
  // Sorted: ascending in f1, descending in f2, no duplicates.
  const std::vector<FrontPoint> sorted = set.sorted();
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    EXPECT_LT(sorted[i - 1].values[0], sorted[i].values[0]);
    EXPECT_GT(sorted[i - 1].values[1], sorted[i].values[1]);
  }
  EXPECT_FALSE(set.insert(999, Eigen::VectorXd::Zero(1), Eigen::Vector2d(-1, std::numeric_limits<double>::infinity())));
}

TEST(Hypervolume, HandComputedAreas) {
  // {(0,1), (0.5,0.5), (1,0)} against (2,2): 0.5·1 + 0.5·1.5 + 1·2 = 3.25.
  const HypervolumeReference r{Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)};
  const std::vector<Eigen::VectorXd> p = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1, 0)};
  EXPECT_DOUBLE_EQ(hypervolume(p, r), 3.25);
  // A dominated point and a point outside the reference box change nothing.
  std::vector<Eigen::VectorXd> more = p;
  more.push_back(Eigen::Vector2d(1.5, 1.5));
  more.push_back(Eigen::Vector2d(-1, 3));
  EXPECT_DOUBLE_EQ(hypervolume(more, r), 3.25);
  // Scales: the same points in units 10× and 1000× larger, area unchanged.
  std::vector<Eigen::VectorXd> scaled;
  for (const auto& x : p) scaled.push_back(x.cwiseProduct(Eigen::Vector2d(10, 1000)));
  EXPECT_DOUBLE_EQ(hypervolume(scaled, {Eigen::Vector2d(10, 1000), Eigen::Vector2d(2, 2)}), 3.25);
  // One point: a rectangle. None inside: zero.
  EXPECT_DOUBLE_EQ(hypervolume({Eigen::Vector2d(0.25, 0.5)}, UnitReference()), 0.75 * 0.5);
  EXPECT_EQ(hypervolume({Eigen::Vector2d(1.0, 0.5)}, UnitReference()), 0.0);  // on the reference: nothing
  EXPECT_EQ(hypervolume({}, UnitReference()), 0.0);
  std::string why;
  EXPECT_FALSE((HypervolumeReference{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)}.IsValid(&why)));
  EXPECT_THAT(why, HasSubstr("scale 1"));
  EXPECT_THROW(hypervolume(p, {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, std::nan(""))}), std::invalid_argument);
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, SpendsExactlyTheBudgetInBoundsAndReportsTheNonDominatedSetOfItsTrace) {
  const Zdt1 f(4);
  const int budget = 403;  // not a multiple of any population: the last generation is cut
  const MultiObjectiveSummary s = run_multi_objective_tuner(GetParam(), f, RunWith(budget));
  EXPECT_EQ(s.tuner, GetParam());
  EXPECT_EQ(s.evaluations_used, budget) << s.BriefReport();
  EXPECT_EQ(f.calls(), budget);  // the objective itself: every call counted, none beyond
  EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted);
  ASSERT_EQ(s.trace.size(), static_cast<std::size_t>(budget));
  std::vector<Eigen::VectorXd> values;
  for (std::size_t i = 0; i < s.trace.size(); ++i) {
    const MultiObjectiveTraceRow& row = s.trace[i];
    EXPECT_EQ(row.eval, static_cast<int>(i) + 1);
    EXPECT_TRUE((row.theta.array() >= 0.0).all() && (row.theta.array() <= 1.0).all()) << "eval " << row.eval;
    EXPECT_EQ(row.values, f.evaluate(row.theta)) << "eval " << row.eval;  // the value of the point traced
    values.push_back(row.values);
  }
  // The front is the non-dominated subset of the trace, none dominating another.
  const std::vector<std::size_t> expected = non_dominated_indices(values);
  ASSERT_EQ(s.front.size(), expected.size());
  std::vector<std::size_t> got;
  for (const FrontPoint& p : s.front) {
    got.push_back(static_cast<std::size_t>(p.eval - 1));
    EXPECT_EQ(p.values, s.trace[static_cast<std::size_t>(p.eval - 1)].values);
    EXPECT_EQ(p.theta, s.trace[static_cast<std::size_t>(p.eval - 1)].theta);
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  for (const FrontPoint& a : s.front)
    for (const FrontPoint& b : s.front) EXPECT_FALSE(dominates(a.values, b.values));
  // Every point of ZDT1 lies on or above its known front f2 = 1 − √f1.
  for (const FrontPoint& p : s.front) EXPECT_GE(p.values[1], 1.0 - std::sqrt(p.values[0]) - 1e-12);
  // The hypervolume: an independent sweep, never above the known front's 2/3.
  std::vector<Eigen::VectorXd> front_values;
  for (const FrontPoint& p : s.front) front_values.push_back(p.values);
  EXPECT_NEAR(s.hypervolume, SweepArea(As2d(front_values), {1, 1}, {1, 1}), 1e-12);
  EXPECT_GT(s.hypervolume, 0.0);
  EXPECT_LE(s.hypervolume, Zdt1::kFrontHypervolume);
}

TEST_P(EveryAlgorithm, TheHypervolumeCurveIsPerGenerationNonDecreasingAndMatchesTheTracePrefixes) {
  const Zdt1 f(3);
  const MultiObjectiveSummary s = run_multi_objective_tuner(GetParam(), f, WideRunWith(250), {{"population", "24"}});
  EXPECT_EQ(s.population, 24);
  // After the initial population (24) and each generation (24 more), plus the cut one (250).
  ASSERT_EQ(s.hypervolume_curve.size(), 11u);
  for (std::size_t k = 0; k + 1 < s.hypervolume_curve.size(); ++k)
    EXPECT_EQ(s.hypervolume_curve[k].evaluations, 24 * static_cast<int>(k + 1));
  EXPECT_EQ(s.hypervolume_curve.back().evaluations, 250);
  EXPECT_EQ(s.hypervolume_curve.back().hypervolume, s.hypervolume);
  for (std::size_t k = 1; k < s.hypervolume_curve.size(); ++k)
    EXPECT_GE(s.hypervolume_curve[k].hypervolume, s.hypervolume_curve[k - 1].hypervolume);
  for (std::size_t i = 1; i < s.trace.size(); ++i) EXPECT_GE(s.trace[i].hypervolume, s.trace[i - 1].hypervolume);
  // Each sample is the hypervolume of the non-dominated set of the trace up to it.
  for (const HypervolumeSample& sample : s.hypervolume_curve) {
    std::vector<Eigen::VectorXd> prefix;
    for (int i = 0; i < sample.evaluations; ++i) prefix.push_back(s.trace[static_cast<std::size_t>(i)].values);
    std::vector<Eigen::VectorXd> nd;
    for (std::size_t i : non_dominated_indices(prefix)) nd.push_back(prefix[i]);
    EXPECT_NEAR(sample.hypervolume, SweepArea(As2d(nd), {1, 1}, {1, 10}), 1e-12) << sample.evaluations;
    EXPECT_EQ(sample.front_size, static_cast<int>(nd.size())) << sample.evaluations;
  }
  EXPECT_GT(s.hypervolume_curve.front().hypervolume, 0.0);
  EXPECT_GT(s.hypervolume_curve.back().hypervolume, s.hypervolume_curve.front().hypervolume);  // it did improve
  EXPECT_EQ(s.hypervolume_rounding_holds, 0);
}

TEST_P(EveryAlgorithm, OneSeedOneRunAnotherSeedAnother) {
  const Zdt1 f(4);
  const MultiObjectiveSummary a = run_multi_objective_tuner(GetParam(), f, WideRunWith(300, 5));
  const MultiObjectiveSummary b = run_multi_objective_tuner(GetParam(), f, WideRunWith(300, 5));
  const MultiObjectiveSummary c = run_multi_objective_tuner(GetParam(), f, WideRunWith(300, 6));
  ASSERT_EQ(a.front.size(), b.front.size());
  for (std::size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].theta, b.front[i].theta);
    EXPECT_EQ(a.front[i].values, b.front[i].values);
  }
  ASSERT_EQ(a.hypervolume_curve.size(), b.hypervolume_curve.size());
  for (std::size_t i = 0; i < a.hypervolume_curve.size(); ++i)
    EXPECT_EQ(a.hypervolume_curve[i].hypervolume, b.hypervolume_curve[i].hypervolume);
  EXPECT_NE(a.trace[0].theta, c.trace[0].theta);
  EXPECT_NE(a.hypervolume, c.hypervolume);
}

TEST_P(EveryAlgorithm, ABudgetInsideTheInitialPopulationStopsThere) {
  const Zdt1 f(4);
  const MultiObjectiveSummary s = run_multi_objective_tuner(GetParam(), f, RunWith(30), {{"population", "40"}});
  EXPECT_EQ(s.evaluations_used, 30);
  EXPECT_EQ(f.calls(), 30);
  EXPECT_THAT(s.message, HasSubstr("within the initial population of 40"));
  ASSERT_EQ(s.hypervolume_curve.size(), 1u);
  EXPECT_EQ(s.hypervolume_curve[0].evaluations, 30);
}

TEST_P(EveryAlgorithm, GivenGenerationsEndTheRunWithBudgetLeft) {
  const Zdt1 f(3);
  const MultiObjectiveSummary s =
      run_multi_objective_tuner(GetParam(), f, RunWith(1000), {{"population", "24"}, {"generations", "3"}});
  EXPECT_EQ(s.termination_reason, TerminationReason::kIterationLimit) << s.BriefReport();
  EXPECT_EQ(s.evaluations_used, 24 + 3 * 24);
  EXPECT_EQ(s.hypervolume_curve.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(Pagmo, EveryAlgorithm, ::testing::Values("nsga2", "moead", "nspso"),
                         [](const auto& info) { return info.param; });

TEST(MultiObjectiveTuners, TheRegistryListsTheThreeAndWhichUseBatches) {
  EXPECT_EQ(multi_objective_tuner_names(), (std::vector<std::string>{"nsga2", "moead", "nspso"}));
  EXPECT_TRUE(multi_objective_tuner_info("nsga2").batch);
  EXPECT_FALSE(multi_objective_tuner_info("moead").batch);
  EXPECT_TRUE(multi_objective_tuner_info("nspso").batch);
  try {
    multi_objective_tuner_info("nsga3");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'nsga3'"));
    EXPECT_THAT(e.what(), HasSubstr("nsga2, moead, nspso"));
  }
}

TEST(MultiObjectiveTuners, BatchAlgorithmsEvaluateGenerationsAsBatchesAndMoeadPointByPoint) {
  for (const std::string name : {"nsga2", "moead", "nspso"}) {
    const Zdt1 f(3);
    const MultiObjectiveSummary s = run_multi_objective_tuner(name, f, RunWith(240), {{"population", "24"}});
    // The initial population is one batch; then one per generation (9) for the batch algorithms.
    EXPECT_EQ(f.batch_calls(), multi_objective_tuner_info(name).batch ? 10 : 1) << name;
  }
}

TEST(MultiObjectiveTuners, OneAndTwoThreadsGiveTheSameRun) {
  for (const std::string name : {"nsga2", "nspso", "moead"}) {
    const Zdt1 f(5);
    const MultiObjectiveSummary a = run_multi_objective_tuner(name, f, RunWith(310, 3, 1));
    const MultiObjectiveSummary b = run_multi_objective_tuner(name, f, RunWith(310, 3, 2));
    ASSERT_EQ(a.trace.size(), b.trace.size()) << name;
    for (std::size_t i = 0; i < a.trace.size(); ++i) {
      EXPECT_EQ(a.trace[i].theta, b.trace[i].theta) << name << " eval " << i + 1;
      EXPECT_EQ(a.trace[i].values, b.trace[i].values) << name << " eval " << i + 1;
    }
    EXPECT_EQ(a.hypervolume, b.hypervolume) << name;
  }
}

TEST(MultiObjectiveTuners, Nsga2ApproachesTheKnownFrontOfZdt1) {
  // ZDT1's front has hypervolume 2/3 against (1, 1); a random sample of the 5-D box is far
  // below (its points have g ≈ 1 + 9·mean ≈ 5.5). NSGA-II with 60 individuals × 80
  // generations gets within 5 % of the front.
  const Zdt1 f(5);
  const MultiObjectiveSummary s = run_multi_objective_tuner("nsga2", f, RunWith(4860), {{"population", "60"}});
  EXPECT_GT(s.hypervolume, 0.95 * Zdt1::kFrontHypervolume) << s.BriefReport();
  EXPECT_LE(s.hypervolume, Zdt1::kFrontHypervolume);
  EXPECT_LT(s.hypervolume_curve.front().hypervolume, 0.5 * Zdt1::kFrontHypervolume);
}

std::string InvalidArgument(const std::string& tuner, const OptionMap& options, MultiObjectiveRunOptions run = RunWith(100)) {
  try {
    run_multi_objective_tuner(tuner, Zdt1(3), run, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(MultiObjectiveTuners, BadOptionsAreRejectedNamingTheValue) {
  EXPECT_THAT(InvalidArgument("nsga2", {{"colour", "red"}}), HasSubstr("unknown option 'colour'"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"cr", "1"}}), HasSubstr("crossover probability"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"cr", "nan"}}), HasSubstr("a finite number, got 'nan'"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"eta_m", "0.5"}}), HasSubstr("distribution index for mutation"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"population", "10"}}), HasSubstr("population must be a multiple of 4, got 10"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"population", "4"}}), HasSubstr("population must be >= 8, got 4"));
  EXPECT_THAT(InvalidArgument("nsga2", {{"population", "-8"}}), HasSubstr("population must be >= 0, got -8"));
  EXPECT_THAT(InvalidArgument("moead", {{"population", "20"}}), HasSubstr("population must be >= 21, got 20"));
  EXPECT_THAT(InvalidArgument("moead", {{"decomposition", "chebyshev"}}), HasSubstr("chebyshev"));
  EXPECT_THAT(InvalidArgument("moead", {{"neighbours", "1"}}), HasSubstr("neighborhood"));
  EXPECT_THAT(InvalidArgument("moead", {{"F", "2"}}), HasSubstr("F"));
  EXPECT_THAT(InvalidArgument("nspso", {{"leader_selection_range", "101"}}), HasSubstr("leader selection range"));
  EXPECT_THAT(InvalidArgument("nspso", {{"diversity_mechanism", "random"}}), HasSubstr("diversity mechanism"));
  EXPECT_THAT(InvalidArgument("nspso", {{"omega", "1.5"}}), HasSubstr("inertia"));
  EXPECT_THAT(InvalidArgument("nspso", {{"memory", "maybe"}}), HasSubstr("true or false"));
  EXPECT_THAT(InvalidArgument("spea2", {}), HasSubstr("unknown multi-objective tuner 'spea2'"));
  EXPECT_THAT(InvalidArgument("nsga2", {}, RunWith(0)), HasSubstr("budget must be > 0, got 0"));
  MultiObjectiveRunOptions three_values = RunWith(100);
  three_values.reference = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1)};
  EXPECT_THAT(InvalidArgument("nsga2", {}, three_values), HasSubstr("3 values, the problem 2 objectives"));
  EXPECT_NO_THROW(check_multi_objective_tuner_options("moead", {{"weight_generation", "low discrepancy"}}));
}

TEST(MultiObjectiveTuners, TheObjectivesExceptionsComeOutOfPagmo) {
  class Failing : public Zdt1 {
   public:
    Failing() : Zdt1(3) {}
    Eigen::VectorXd evaluate(const Eigen::VectorXd& theta) const override {
      if (++count_ == 150) throw std::runtime_error("the simulator broke");
      return Zdt1::evaluate(theta);
    }

   private:
    mutable std::atomic<int> count_{0};
  };
  for (const std::string name : {"nsga2", "moead", "nspso"}) {
    const Failing f;
    try {
      run_multi_objective_tuner(name, f, RunWith(400));
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "the simulator broke") << name;
    }
  }
}

}  // namespace
}  // namespace auvtune::tuners
