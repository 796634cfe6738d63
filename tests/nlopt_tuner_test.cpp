// NLopt algorithms as tuners (docs/tuners.md): convergence, budget as a status, the exception
// barrier, gradient requirements, and the seed mutex.
#include "tuners/nlopt_tuner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "tuners/analytic_objectives.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

AnalyticObjective Sphere4(bool gradient = true) {
  return AnalyticObjective(Kind::kSphere, Eigen::Vector4d(1.0, -2.0, 3.5, 0.25), -5.0, 5.0,
                           gradient);
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 1) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  return run;
}

NloptOptions Algorithm(const std::string& name) {
  NloptOptions o;
  o.algorithm = name;
  return o;
}

std::string InvalidArgument(const Objective& f, const NloptOptions& o) {
  try {
    run_nlopt(f, RunWith(100), o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

class GradientAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(GradientAlgorithm, ConvergesOnTheSphere) {
  const AnalyticObjective f = Sphere4();
  const Summary s = run_nlopt(f, RunWith(500), Algorithm(GetParam()));
  EXPECT_LT(s.best_cost, 1e-6) << s.BriefReport();
  EXPECT_LT((s.best_theta - f.optimum()).norm(), 1e-3);
  EXPECT_EQ(s.gradient_evaluations, s.evaluations_used);
  EXPECT_EQ(s.termination_reason, TerminationReason::kConverged) << s.message;
}

INSTANTIATE_TEST_SUITE_P(nlopt_tuner, GradientAlgorithm, ::testing::Values("LD_LBFGS", "LD_MMA"));

TEST(nlopt_tuner, DerivativeFreeLocalConvergesOnTheSphere) {
  const Summary s = run_nlopt(Sphere4(false), RunWith(2000), Algorithm("LN_BOBYQA"));
  EXPECT_LT(s.best_cost, 1e-6) << s.BriefReport();
  EXPECT_EQ(s.gradient_evaluations, 0);
}

TEST(nlopt_tuner, StartsAtTheBoxCentre) {
  const Summary s = run_nlopt(Sphere4(false), RunWith(50), Algorithm("LN_SBPLX"));
  EXPECT_EQ(s.trace.front().theta, Eigen::Vector4d::Zero());
  EXPECT_EQ(s.initial_cost, s.trace.front().value);
}

TEST(nlopt_tuner, BudgetIsAHardLimitAndAStatus) {
  const AnalyticObjective rastrigin(Kind::kRastrigin, Eigen::Vector4d(0.3, -0.2, 0.1, 1.1), -5.12,
                                    5.12);
  for (const char* name : {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "GN_MLSL_LDS"}) {
    const Summary s = run_nlopt(rastrigin, RunWith(100), Algorithm(name));
    EXPECT_EQ(s.evaluations_used, 100) << name;
    EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted)
        << name << ": " << s.message;
  }
}

TEST(nlopt_tuner, ObjectiveExceptionPropagatesThroughTheCallback) {
  for (const char* name : {"LN_BOBYQA", "LD_LBFGS", "GN_CRS2_LM", "GN_MLSL_LDS"}) {
    const ThrowingAnalyticObjective<std::domain_error> f(Kind::kRosenbrock, Eigen::Vector3d(0.5, 0.5, 0.5), -2.0,
                                                         2.0, 12, "rollout blew up at call 12");
    try {
      run_nlopt(f, RunWith(1000), Algorithm(name));
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::domain_error& e) {
      EXPECT_STREQ(e.what(), "rollout blew up at call 12") << name;
    }
  }
  // The mutex was released: the next run works.
  const Summary s = run_nlopt(Sphere4(), RunWith(100), Algorithm("LD_LBFGS"));
  EXPECT_LT(s.best_cost, 1e-6);
}

TEST(nlopt_tuner, GradientAlgorithmsRefuseAnObjectiveWithoutGradient) {
  EXPECT_THAT(InvalidArgument(Sphere4(false), Algorithm("LD_MMA")),
              HasSubstr("tuner 'nlopt:LD_MMA' needs a gradient, but the objective has none"));
  NloptOptions mlsl = Algorithm("GN_MLSL_LDS");
  mlsl.local_algorithm = "LD_LBFGS";
  EXPECT_THAT(InvalidArgument(Sphere4(false), mlsl), HasSubstr("needs a gradient"));
}

TEST(nlopt_tuner, MlslLocalOptimiserIsConfigurable) {
  NloptOptions mlsl = Algorithm("GN_MLSL_LDS");
  mlsl.local_algorithm = "LD_LBFGS";
  const Summary s = run_nlopt(Sphere4(), RunWith(300), mlsl);
  EXPECT_LT(s.best_cost, 1e-8);
  EXPECT_EQ(s.gradient_evaluations, s.evaluations_used);
  EXPECT_THAT(s.message, HasSubstr("local LD_LBFGS"));
  mlsl.local_algorithm = "GN_ESCH";
  EXPECT_THAT(
      InvalidArgument(Sphere4(), mlsl),
      HasSubstr("local_algorithm must be a local (LN_/LD_) algorithm of the table, got 'GN_ESCH'"));
}

TEST(nlopt_tuner, RejectsUnknownAlgorithmsAndBadTolerances) {
  EXPECT_THAT(InvalidArgument(Sphere4(), Algorithm("LN_PRAXIS_FOO")),
              HasSubstr("unknown NLopt algorithm 'LN_PRAXIS_FOO'; supported: GN_DIRECT_L"));
  NloptOptions o;
  o.xtol_rel = -1.0;
  EXPECT_THAT(InvalidArgument(Sphere4(), o), HasSubstr("xtol_rel must be finite and >= 0, got -1"));
  o = {};
  o.population = -2;
  EXPECT_THAT(InvalidArgument(Sphere4(), o), HasSubstr("population must be >= 0, got -2"));
}

TEST(nlopt_tuner, SeedSelectsTheRandomStream) {
  const AnalyticObjective f = Sphere4();
  const Summary a = run_nlopt(f, RunWith(200, 1), Algorithm("GN_CRS2_LM"));
  const Summary b = run_nlopt(f, RunWith(200, 2), Algorithm("GN_CRS2_LM"));
  const Summary c = run_nlopt(f, RunWith(200, 1), Algorithm("GN_CRS2_LM"));
  bool differ = false;
  for (size_t i = 0; i < std::min(a.trace.size(), b.trace.size()); ++i)
    differ = differ || a.trace[i].theta != b.trace[i].theta;
  EXPECT_TRUE(differ);
  ASSERT_EQ(a.trace.size(), c.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) EXPECT_EQ(a.trace[i].theta, c.trace[i].theta);
}

TEST(nlopt_tuner, ConcurrentRunsDoNotInterleaveTheirRandomStreams) {
  const AnalyticObjective f = Sphere4();
  const Summary ref1 = run_nlopt(f, RunWith(300, 1), Algorithm("GN_ISRES"));
  const Summary ref2 = run_nlopt(f, RunWith(300, 2), Algorithm("GN_ESCH"));
  Summary got1, got2;
  std::thread t1([&] { got1 = run_nlopt(f, RunWith(300, 1), Algorithm("GN_ISRES")); });
  std::thread t2([&] { got2 = run_nlopt(f, RunWith(300, 2), Algorithm("GN_ESCH")); });
  t1.join();
  t2.join();
  ASSERT_EQ(got1.trace.size(), ref1.trace.size());
  ASSERT_EQ(got2.trace.size(), ref2.trace.size());
  for (size_t i = 0; i < ref1.trace.size(); ++i)
    ASSERT_EQ(got1.trace[i].value, ref1.trace[i].value);
  for (size_t i = 0; i < ref2.trace.size(); ++i)
    ASSERT_EQ(got2.trace[i].value, ref2.trace[i].value);
}

}  // namespace
}  // namespace auvtune::tuners
