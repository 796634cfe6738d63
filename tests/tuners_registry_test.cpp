// Every registered tuner against the same contract (docs/tuners.md): never more evaluations than
// the budget, every evaluated θ inside the bounds, same seed → same trace, improvement on
// the start, clean errors, exceptions of the objective propagated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>

#include "tuners/analytic_objectives.hpp"
#include "tuners/pso.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

enum class TestFunction { kSphere, kSphereOutsideBox, kRosenbrock, kRastrigin };

std::string Name(TestFunction f) {
  switch (f) {
    case TestFunction::kSphere:
      return "Sphere";
    case TestFunction::kSphereOutsideBox:
      return "SphereOutsideBox";
    case TestFunction::kRosenbrock:
      return "Rosenbrock";
    case TestFunction::kRastrigin:
      return "Rastrigin";
  }
  return "?";
}

// Small (3-D) shifted functions; the optimum is off the box centre so that the local
// tuners have to move, and outside the box for kSphereOutsideBox so that bounds are active.
AnalyticObjective Make(TestFunction f) {
  switch (f) {
    case TestFunction::kSphere:
      return AnalyticObjective(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
    case TestFunction::kSphereOutsideBox:
      return AnalyticObjective(Kind::kSphere, Eigen::Vector3d(7.0, -2.0, -9.0), -5.0, 5.0);
    case TestFunction::kRosenbrock:
      return AnalyticObjective(Kind::kRosenbrock, Eigen::Vector3d(0.5, -0.5, 0.25), -2.0, 2.0);
    case TestFunction::kRastrigin:
      return AnalyticObjective(Kind::kRastrigin, Eigen::Vector3d(0.3, -0.2, 0.1), -5.12, 5.12);
  }
  throw std::logic_error("unreachable");
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 7) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  return run;
}

class EveryTuner : public ::testing::TestWithParam<std::tuple<std::string, TestFunction>> {
 protected:
  const std::string& tuner() const { return std::get<0>(GetParam()); }
  TestFunction function() const { return std::get<1>(GetParam()); }
};

TEST_P(EveryTuner, RespectsBudgetAndBoundsAndIsDeterministic) {
  const AnalyticObjective objective = Make(function());
  const int budget = 150;
  const Summary a = run_tuner(tuner(), objective, RunWith(budget));
  const Summary b = run_tuner(tuner(), objective, RunWith(budget));

  EXPECT_EQ(a.tuner, tuner());
  ASSERT_FALSE(a.trace.empty());
  EXPECT_LE(static_cast<int>(a.trace.size()), budget);
  EXPECT_EQ(a.evaluations_used, static_cast<int>(a.trace.size()));
  // Nothing bypassed the wrapper: two runs, plus one (unbudgeted) validation call each.
  EXPECT_EQ(objective.calls(), 2 * a.evaluations_used + 2);
  EXPECT_EQ(a.trace.back().eval, a.evaluations_used);
  int gradient_rows = 0;
  const Bounds bounds = objective.bounds();
  for (const TraceRow& row : a.trace) {
    gradient_rows += row.gradient;
    ASSERT_EQ(row.theta.size(), 3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(row.theta[i], bounds.lower[i]) << "eval " << row.eval;
      EXPECT_LE(row.theta[i], bounds.upper[i]) << "eval " << row.eval;
    }
  }
  EXPECT_EQ(gradient_rows, a.gradient_evaluations);
  EXPECT_EQ(a.gradient_evaluations > 0, tuner_info(tuner()).uses_gradient);

  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].value, b.trace[i].value) << "eval " << i + 1;
    EXPECT_EQ(a.trace[i].theta, b.trace[i].theta) << "eval " << i + 1;
  }
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_EQ(a.termination_reason, b.termination_reason);

  // The best is the trace's minimum, validated (default objective validate: same value).
  double min_value = a.trace.front().value;
  for (const TraceRow& row : a.trace) min_value = std::min(min_value, row.value);
  EXPECT_EQ(a.best_cost, min_value);
  EXPECT_EQ(a.trace.back().best_so_far, min_value);
  EXPECT_TRUE(a.has_validated);
  EXPECT_DOUBLE_EQ(a.validated.mean, objective.evaluate(a.best_theta));
  EXPECT_FALSE(a.BriefReport().empty());
}

TEST_P(EveryTuner, ImprovesOnItsStart) {
  const AnalyticObjective objective = Make(function());
  const Summary s = run_tuner(tuner(), objective, RunWith(300));
  EXPECT_LT(s.best_cost, s.trace.front().value);
  EXPECT_LE(s.best_cost, s.initial_cost);
  if (function() == TestFunction::kSphere && tuner() != "random_search") {
    EXPECT_LT(s.best_cost, s.initial_cost) << s.BriefReport();
  }
}

TEST_P(EveryTuner, StopsExactlyAtATinyBudget) {
  const AnalyticObjective objective = Make(function());
  const Summary s = run_tuner(tuner(), objective, RunWith(7));
  EXPECT_LE(s.evaluations_used, 7);
  // Gradient methods may solve the sphere in fewer evaluations; otherwise the budget ends
  // the run, and then all of it is spent.
  if (s.termination_reason != TerminationReason::kBudgetExhausted) {
    EXPECT_EQ(s.termination_reason, TerminationReason::kConverged) << s.BriefReport();
    EXPECT_LT(s.evaluations_used, 7);
  } else {
    EXPECT_EQ(s.evaluations_used, 7);
  }
}

TEST_P(EveryTuner, RejectsZeroBudgetNamingTheValue) {
  const AnalyticObjective objective = Make(function());
  try {
    run_tuner(tuner(), objective, RunWith(0));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("budget must be > 0, got 0"));
  }
}

INSTANTIATE_TEST_SUITE_P(
    tuners_registry, EveryTuner,
    ::testing::Combine(::testing::ValuesIn(tuner_names()),
                       ::testing::Values(TestFunction::kSphere, TestFunction::kSphereOutsideBox,
                                         TestFunction::kRosenbrock, TestFunction::kRastrigin)),
    [](const auto& info) {
      std::string name = std::get<0>(info.param) + "_" + Name(std::get<1>(info.param));
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

// Bounds with lower > upper in coordinate 1.
class BadBoundsObjective : public Objective {
 public:
  int dimension() const override { return 2; }
  Bounds bounds() const override { return {Eigen::Vector2d(0.0, 5.0), Eigen::Vector2d(1.0, 1.0)}; }
  double evaluate(const Eigen::VectorXd& theta) const override { return theta.squaredNorm(); }
  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* g) const override {
    *g = 2.0 * theta;
    return theta.squaredNorm();
  }
};

class EveryTunerErrors : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTunerErrors, RejectsLowerAboveUpperNamingTheBound) {
  try {
    run_tuner(GetParam(), BadBoundsObjective(), RunWith(100));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bound 1: lower 5 > upper 1");
  }
}

TEST_P(EveryTunerErrors, PropagatesTheObjectivesException) {
  TunerRunOptions run = RunWith(100);
  run.threads = 2;
  try {
    // A Rosenbrock function (no tuner solves it in 4 calls) that throws on its 5th call.
    const ThrowingAnalyticObjective<std::runtime_error> throwing(Kind::kRosenbrock, Eigen::Vector2d(1.0, 0.5), -2.0,
                                                                 2.0, 5, "objective failed on purpose");
    run_tuner(GetParam(), throwing, run);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "objective failed on purpose");
  }
}

TEST_P(EveryTunerErrors, GradientTunersRefuseAnObjectiveWithoutGradient) {
  const AnalyticObjective no_gradient(Kind::kSphere, Eigen::Vector2d(1.0, 2.0), -5.0, 5.0,
                                      /*with_gradient=*/false);
  if (tuner_info(GetParam()).uses_gradient) {
    try {
      run_tuner(GetParam(), no_gradient, RunWith(100));
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("needs a gradient, but the objective has none"));
    }
  } else {
    const Summary s = run_tuner(GetParam(), no_gradient, RunWith(100));
    EXPECT_EQ(s.gradient_evaluations, 0);
  }
}

// The tuners that start from a point start from TunerRunOptions::x0 (the Ceres tuners up to
// the rounding of their maps into the box), and refuse one outside the bounds; the others
// ignore it.
TEST_P(EveryTunerErrors, StartsAtX0IfItStartsFromAPoint) {
  const AnalyticObjective objective = Make(TestFunction::kSphere);
  TunerRunOptions run = RunWith(100);
  const Eigen::Vector3d x0(2.0, -1.0, 5.0);  // on a bound too
  run.x0 = x0;
  const Summary s = run_tuner(GetParam(), objective, run);
  if (!tuner_info(GetParam()).uses_start_point) {
    const Summary without = run_tuner(GetParam(), objective, RunWith(100));
    ASSERT_EQ(s.trace.size(), without.trace.size());
    for (std::size_t i = 0; i < s.trace.size(); ++i) EXPECT_EQ(s.trace[i].theta, without.trace[i].theta) << i;
    return;
  }
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(s.trace.front().theta[d], x0[d], 1e-12) << d;
  EXPECT_EQ(s.initial_cost, s.trace.front().value);
  run.x0 = Eigen::VectorXd(3);
  *run.x0 << 2.0, -1.0, 5.5;  // (not = Vector3d(...): g++ 12 warns falsely, -Warray-bounds)
  try {
    run_tuner(GetParam(), objective, run);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "x0[2] = 5.5 is outside the bounds [-5, 5]");
  }
}

INSTANTIATE_TEST_SUITE_P(tuners_registry, EveryTunerErrors, ::testing::ValuesIn(tuner_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(tuners_registry, UnknownNameListsTheKnownOnes) {
  const AnalyticObjective objective = Make(TestFunction::kSphere);
  try {
    run_tuner("foo", objective, RunWith(10));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown tuner 'foo'; known: pso, random_search, nlopt:"));
    EXPECT_THAT(e.what(), HasSubstr("ceres:lbfgs_numeric"));
  }
  EXPECT_THROW(run_tuner("nlopt:GN_FOO", objective, RunWith(10)), std::invalid_argument);
}

TEST(tuners_registry, ListsEveryRequiredTunerWithADescription) {
  const std::vector<std::string> required = {"pso",
                                             "random_search",
                                             "nlopt:GN_DIRECT_L",
                                             "nlopt:GN_CRS2_LM",
                                             "nlopt:GN_ISRES",
                                             "nlopt:GN_ESCH",
                                             "nlopt:GN_MLSL_LDS",
                                             "nlopt:LN_BOBYQA",
                                             "nlopt:LN_NELDERMEAD",
                                             "nlopt:LN_SBPLX",
                                             "nlopt:LN_COBYLA",
                                             "nlopt:LD_LBFGS",
                                             "nlopt:LD_MMA",
                                             "ceres:trust_region",
                                             "ceres:trust_region_numeric",
                                             "ceres:lbfgs",
                                             "ceres:lbfgs_numeric",
                                             "pagmo:cmaes",
                                             "pagmo:xnes",
                                             "pagmo:de",
                                             "pagmo:sade",
                                             "pagmo:de1220",
                                             "pagmo:pso_gen",
                                             "pagmo:sga",
                                             "pagmo:bee_colony",
                                             "pagmo:gwo",
                                             "pagmo:sea",
                                             "pagmo:simulated_annealing",
                                             "pagmo:compass_search",
                                             "pagmo:ihs",
                                             "pagmo:ipop_cmaes",
                                             "restart:nlopt:LN_BOBYQA",
                                             "restart:nlopt:LN_NELDERMEAD",
                                             "restart:nlopt:LN_SBPLX",
                                             "restart:nlopt:LN_COBYLA",
                                             "restart:nlopt:LD_LBFGS",
                                             "restart:nlopt:LD_MMA",
                                             "restart:ceres:trust_region",
                                             "restart:ceres:trust_region_numeric",
                                             "restart:ceres:lbfgs",
                                             "restart:ceres:lbfgs_numeric",
                                             "restart:pagmo:compass_search"};
  EXPECT_EQ(tuner_names(), required);
  for (const TunerInfo& info : tuner_catalog()) EXPECT_FALSE(info.description.empty()) << info.name;
}

TEST(tuners_registry, PassesPerTunerOptionsThrough) {
  const AnalyticObjective objective = Make(TestFunction::kSphere);
  OptionMap options = parse_option_list({"swarm_size=10", "iterations=3"});
  const Summary s = run_tuner("pso", objective, RunWith(1000), options);
  EXPECT_EQ(s.evaluations_used, 30);
  EXPECT_EQ(s.termination_reason, TerminationReason::kIterationLimit);
  options["inertia"] = "1.7";
  try {
    run_tuner("pso", objective, RunWith(1000), options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("inertia must be in [0, 1], got 1.7"));
  }
}

TEST(tuners_registry, UnknownOptionKeyIsAnErrorNamingIt) {
  const AnalyticObjective objective = Make(TestFunction::kSphere);
  for (const std::string& name : tuner_names()) {
    try {
      check_tuner_options(name, {{"no_such_option", "1"}});
      FAIL() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("unknown option 'no_such_option'")) << name;
      EXPECT_THAT(e.what(), HasSubstr("tuner " + name)) << name;
    }
  }
  try {
    run_tuner("random_search", objective, RunWith(100), {{"batch_size", "ten"}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("batch_size must be an integer, got 'ten'"));
  }
  EXPECT_THROW(parse_option_list({"swarm_size=10", "swarm_size=20"}), std::invalid_argument);
  EXPECT_THROW(parse_option_list({"swarm_size"}), std::invalid_argument);
}

TEST(tuners_registry, OptionsChangeTheRunAsTheTypedOptionsDo) {
  const AnalyticObjective objective = Make(TestFunction::kSphere);
  PsoOptions typed;
  typed.swarm_size = 7;
  typed.inertia = 0.5;
  const Summary a = run_pso(objective, RunWith(70), typed);
  const Summary b = run_tuner("pso", objective, RunWith(70), {{"swarm_size", "7"}, {"inertia", "0.5"}});
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) EXPECT_EQ(a.trace[i].value, b.trace[i].value) << i;
}

}  // namespace
}  // namespace auvtune::tuners
