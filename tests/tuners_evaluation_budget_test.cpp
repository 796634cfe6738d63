// EvaluationBudget: the one place that counts, clamps and traces (docs/tuners.md), and the
// trace CSV writers.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <thread>

#include "tuners/analytic_objectives.hpp"
#include "tuners/evaluation_budget.hpp"
#include "tuners/trace.hpp"

namespace auvtune::tuners {
namespace {

AnalyticObjective Sphere2(bool gradient = true) {
  return AnalyticObjective(AnalyticObjective::Kind::kSphere, Eigen::Vector2d(1.0, -2.0), -5.0, 5.0,
                           gradient);
}

std::string InvalidArgumentMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument>";
}

TEST(tuners_evaluation_budget, CountsAndRefusesBeyondTheBudget) {
  const AnalyticObjective sphere = Sphere2();
  EvaluationBudget budget(sphere, 3);
  EXPECT_TRUE(budget.evaluate(Eigen::Vector2d(0, 0)).has_value());
  EXPECT_TRUE(budget.evaluate(Eigen::Vector2d(1, 0)).has_value());
  EXPECT_FALSE(budget.refused());
  EXPECT_TRUE(budget.evaluate(Eigen::Vector2d(1, -2)).has_value());
  EXPECT_TRUE(budget.exhausted());
  EXPECT_FALSE(budget.refused());
  EXPECT_FALSE(budget.evaluate(Eigen::Vector2d(0, 0)).has_value());
  EXPECT_TRUE(budget.refused());
  EXPECT_EQ(budget.evaluations_used(), 3);
  EXPECT_EQ(sphere.calls(), 3);
  ASSERT_EQ(budget.trace().size(), 3u);
  EXPECT_EQ(budget.trace()[0].eval, 1);
  EXPECT_EQ(budget.trace()[2].eval, 3);
  EXPECT_DOUBLE_EQ(budget.trace()[0].value, 5.0);
  EXPECT_DOUBLE_EQ(budget.trace()[1].best_so_far, 4.0);
  EXPECT_DOUBLE_EQ(budget.trace()[2].best_so_far, 0.0);
  EXPECT_DOUBLE_EQ(budget.best_value(), 0.0);
  EXPECT_EQ(budget.best_theta(), Eigen::Vector2d(1, -2));
}

TEST(tuners_evaluation_budget, ClampsToTheBoundsAndRecordsTheClampedPoint) {
  const AnalyticObjective sphere = Sphere2();
  EvaluationBudget budget(sphere, 10);
  const std::optional<double> v = budget.evaluate(Eigen::Vector2d(7.0, -100.0));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(budget.trace()[0].theta, Eigen::Vector2d(5.0, -5.0));
  EXPECT_DOUBLE_EQ(*v, 16.0 + 9.0);
  budget.evaluate(Eigen::Vector2d(std::nan(""), 2.0));
  EXPECT_EQ(budget.trace()[1].theta, Eigen::Vector2d(0.0, 2.0));  // NaN -> interval centre
}

TEST(tuners_evaluation_budget, GradientEvaluationCountsOnceAndSeparately) {
  const AnalyticObjective sphere = Sphere2();
  EvaluationBudget budget(sphere, 2);
  Eigen::VectorXd g;
  const std::optional<double> v = budget.evaluate_with_gradient(Eigen::Vector2d(0, 0), &g);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(g, Eigen::Vector2d(-2.0, 4.0));
  EXPECT_EQ(budget.evaluations_used(), 1);
  EXPECT_EQ(budget.gradient_evaluations(), 1);
  EXPECT_TRUE(budget.trace()[0].gradient);
  budget.evaluate(Eigen::Vector2d(0, 0));
  EXPECT_FALSE(budget.evaluate_with_gradient(Eigen::Vector2d(0, 0), &g).has_value());
  EXPECT_EQ(budget.gradient_evaluations(), 1);
}

TEST(tuners_evaluation_budget, GradientOfAnObjectiveWithoutOneIsALogicError) {
  const AnalyticObjective sphere = Sphere2(/*gradient=*/false);
  EvaluationBudget budget(sphere, 2);
  Eigen::VectorXd g;
  EXPECT_THROW(budget.evaluate_with_gradient(Eigen::Vector2d(0, 0), &g), std::logic_error);
}

TEST(tuners_evaluation_budget, BatchIsTruncatedToTheRemainingBudgetInPopulationOrder) {
  const AnalyticObjective sphere = Sphere2();
  EvaluationBudget budget(sphere, 5, /*threads=*/2);
  std::vector<Eigen::VectorXd> population;
  for (int i = 0; i < 4; ++i) population.push_back(Eigen::Vector2d(i, 0));
  std::vector<double> values;
  EXPECT_EQ(budget.evaluate_batch(population, &values), 4);
  EXPECT_FALSE(budget.refused());
  EXPECT_EQ(budget.evaluate_batch(population, &values), 1);
  EXPECT_TRUE(budget.refused());
  ASSERT_EQ(values.size(), 1u);
  EXPECT_DOUBLE_EQ(values[0], 5.0);
  ASSERT_EQ(budget.trace().size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(budget.trace()[i].theta[0], i);
  EXPECT_EQ(budget.evaluate_batch(population, &values), 0);
  EXPECT_EQ(sphere.calls(), 5);
}

TEST(tuners_evaluation_budget, RejectsBadBudgetThreadsAndBounds) {
  const AnalyticObjective sphere = Sphere2();
  EXPECT_EQ(InvalidArgumentMessage([&] { EvaluationBudget b(sphere, 0); }),
            "budget must be > 0, got 0");
  EXPECT_EQ(InvalidArgumentMessage([&] { EvaluationBudget b(sphere, 5, 0); }),
            "threads must be >= 1, got 0");
  Bounds bounds{Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(1, 1, 1)};
  EXPECT_EQ(InvalidArgumentMessage([&] { check_bounds(bounds, 3); }), "bound 2: lower 5 > upper 1");
  bounds.lower[2] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(InvalidArgumentMessage([&] { check_bounds(bounds, 3); }),
            "bound 2: lower -inf is not finite");
  EXPECT_EQ(InvalidArgumentMessage([&] { check_bounds(bounds, 2); }),
            "bounds have 3 lower and 3 upper values for dimension 2");
}

TEST(tuners_evaluation_budget, ProgressIsThrottledAndEndsWithAFinishedCall) {
  const AnalyticObjective sphere = Sphere2();
  std::vector<Progress> calls;
  EvaluationBudget budget(sphere, 1000, 1, [&](const Progress& p) { calls.push_back(p); });
  for (int i = 0; i < 1000; ++i) budget.evaluate(Eigen::Vector2d(0, 0));
  // At most one intermediate call per started 0.1 s (normally none: 1000 sphere
  // evaluations take microseconds).
  const double elapsed_s = budget.elapsed_s();
  EXPECT_LE(static_cast<double>(calls.size()), elapsed_s / EvaluationBudget::kProgressInterval_s);
  const size_t intermediate = calls.size();
  budget.finish();
  budget.finish();
  ASSERT_EQ(calls.size(), intermediate + 1);
  EXPECT_TRUE(calls.back().finished);
  EXPECT_EQ(calls.back().evaluations, 1000);
  EXPECT_EQ(calls.back().budget, 1000);
  EXPECT_DOUBLE_EQ(calls.back().best_so_far, 5.0);
}

TEST(tuners_evaluation_budget, ProgressReportsAfterTheInterval) {
  const AnalyticObjective sphere = Sphere2();
  std::vector<Progress> calls;
  EvaluationBudget budget(sphere, 10, 1, [&](const Progress& p) { calls.push_back(p); });
  budget.evaluate(Eigen::Vector2d(0, 0));
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  budget.evaluate(Eigen::Vector2d(1, 0));
  ASSERT_FALSE(calls.empty());
  EXPECT_LE(calls.size(), 2u);  // 2 only if the first evaluation was itself delayed > 0.1 s
  EXPECT_FALSE(calls.back().finished);
  EXPECT_EQ(calls.back().evaluations, 2);
  EXPECT_GT(calls.back().evaluations_per_s, 0.0);
  EXPECT_GT(calls.back().remaining_s, 0.0);
}

TEST(tuners_trace_csv, WritesHeaderAndRoundTripNumbers) {
  TraceRow row;
  row.eval = 1;
  row.wall_time_s = 0.5;
  row.value = 0.1;
  row.best_so_far = 0.1;
  row.theta = Eigen::Vector2d(1.0 / 3.0, -2.0);
  std::ostringstream out;
  write_trace_csv(out, {row});
  EXPECT_EQ(out.str(),
            "eval,wall_time_s,value,best_so_far,theta_0,theta_1\n"
            "1,0.5,0.1,0.1,0.3333333333333333,-2\n");
  std::ostringstream best;
  write_best_theta_csv(best, Eigen::Vector2d(1.5, 2.0), {"k_x", "k_y"});
  EXPECT_EQ(best.str(), "name,value\nk_x,1.5\nk_y,2\n");
  EXPECT_THROW(write_best_theta_csv(best, Eigen::Vector2d(1.5, 2.0), {"k_x"}),
               std::invalid_argument);
}

}  // namespace
}  // namespace auvtune::tuners
