// restart:<local tuner>: the whole budget is used, one combined trace, start points from the
// seed (first x0 or the centre), options passed to the local tuner.
// (The contract every tuner meets is in tuners_registry_test.cpp.)
#include "tuners/restart_tuner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tuners/analytic_objectives.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

// Several basins: a local method stops early in one of them.
AnalyticObjective Rastrigin3() {
  return AnalyticObjective(Kind::kRastrigin, Eigen::Vector3d(0.3, -0.2, 0.1), -5.12, 5.12);
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 1) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  return run;
}

bool TraceHas(const Summary& s, const Eigen::VectorXd& theta) {
  return std::any_of(s.trace.begin(), s.trace.end(), [&](const TraceRow& row) { return row.theta == theta; });
}

TEST(RestartTuner, IsRegisteredForEveryLocalTunerAndOnlyThose) {
  std::vector<std::string> restarted;
  for (const TunerInfo& info : tuner_catalog()) {
    if (info.local) restarted.push_back("restart:" + info.name);
    if (info.name.rfind("restart:", 0) == 0) {
      EXPECT_TRUE(info.stochastic) << info.name;
      EXPECT_TRUE(info.uses_start_point) << info.name;
      EXPECT_FALSE(info.local) << info.name;
      EXPECT_EQ(info.uses_gradient, tuner_info(info.name.substr(8)).uses_gradient) << info.name;
    }
  }
  for (const std::string& name : restarted) EXPECT_NO_THROW(tuner_info(name)) << name;
  for (const std::string name : {"restart:nlopt:LN_NELDERMEAD", "restart:nlopt:LN_BOBYQA",
                                 "restart:pagmo:compass_search", "restart:ceres:lbfgs"})
    EXPECT_NE(std::find(restarted.begin(), restarted.end(), name), restarted.end()) << name;
  for (const std::string name : {"pso", "nlopt:GN_DIRECT_L", "pagmo:cmaes", "pagmo:simulated_annealing"})
    EXPECT_FALSE(tuner_info(name).local) << name;
}

TEST(RestartTuner, ALocalTunerRestartedUsesTheWholeBudget) {
  const AnalyticObjective f = Rastrigin3();
  for (const std::string local : {"nlopt:LN_NELDERMEAD", "nlopt:LN_BOBYQA", "pagmo:compass_search",
                                  "ceres:lbfgs_numeric"}) {
    const Summary once = run_tuner(local, f, RunWith(2000));
    EXPECT_LT(once.evaluations_used, 0.95 * 2000) << local << " alone: " << once.BriefReport();
    const Summary s = run_tuner("restart:" + local, f, RunWith(2000));
    EXPECT_GE(s.evaluations_used, 0.95 * 2000) << s.BriefReport();
    EXPECT_EQ(s.evaluations_used, 2000) << s.BriefReport();
    EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted);
    EXPECT_GT(s.iteration_best_cost.size(), 2u) << s.message;  // one entry per local run
    EXPECT_THAT(s.message, HasSubstr(" run(s) of " + local));
    // One trace: numbered through, best so far over all runs, never worse than one run.
    for (std::size_t i = 0; i < s.trace.size(); ++i) EXPECT_EQ(s.trace[i].eval, static_cast<int>(i) + 1);
    EXPECT_LE(s.best_cost, once.best_cost) << local;
    EXPECT_EQ(s.best_cost, s.iteration_best_cost.back());
  }
}

TEST(RestartTuner, DifferentSeedsGiveDifferentStartPointsAfterTheFirst) {
  const Bounds bounds = Rastrigin3().bounds();
  const std::vector<Eigen::VectorXd> a = restart_start_points(bounds, 1, 4);
  const std::vector<Eigen::VectorXd> b = restart_start_points(bounds, 2, 4);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0], Eigen::VectorXd::Zero(3));  // the centre of the box, for every seed
  EXPECT_EQ(b[0], a[0]);
  for (int i = 1; i < 4; ++i) {
    EXPECT_NE(a[i], b[i]) << i;
    EXPECT_NE(a[i], a[i - 1]) << i;
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(a[i][d], bounds.lower[d]);
      EXPECT_LE(a[i][d], bounds.upper[d]);
    }
  }
  EXPECT_EQ(restart_start_points(bounds, 1, 4), a);  // a function of the seed

  // The runs start there: a deterministic local tuner gives different runs per seed.
  const Summary s1 = run_tuner("restart:nlopt:LN_NELDERMEAD", Rastrigin3(), RunWith(600, 1));
  const Summary s2 = run_tuner("restart:nlopt:LN_NELDERMEAD", Rastrigin3(), RunWith(600, 2));
  EXPECT_EQ(s1.trace.front().theta, a[0]);
  EXPECT_TRUE(TraceHas(s1, a[1]));
  EXPECT_TRUE(TraceHas(s2, b[1]));
  EXPECT_FALSE(TraceHas(s1, b[1]));
  ASSERT_EQ(s1.trace.size(), s2.trace.size());
  bool differ = false;
  for (std::size_t i = 0; i < s1.trace.size(); ++i) differ = differ || s1.trace[i].theta != s2.trace[i].theta;
  EXPECT_TRUE(differ);
}

TEST(RestartTuner, TheFirstRunStartsAtX0) {
  TunerRunOptions run = RunWith(500);
  run.x0 = Eigen::Vector3d(1.0, 2.0, -3.0);
  const Summary s = run_tuner("restart:nlopt:LN_BOBYQA", Rastrigin3(), run);
  EXPECT_EQ(s.trace.front().theta, *run.x0);
  EXPECT_EQ(s.initial_cost, s.trace.front().value);
  EXPECT_EQ(restart_start_points(Rastrigin3().bounds(), 1, 2, run.x0)[0], *run.x0);
  run.x0 = Eigen::VectorXd(2);
  *run.x0 << 1.0, 2.0;  // (not = Vector2d(...): g++ 12 warns falsely, -Warray-bounds)
  try {
    run_tuner("restart:nlopt:LN_BOBYQA", Rastrigin3(), run);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "x0 has 2 coordinates, the objective 3");
  }
}

TEST(RestartTuner, OptionsGoToTheLocalTuner) {
  const AnalyticObjective f = Rastrigin3();
  // Looser tolerances stop each local run sooner: more runs in the same budget.
  const Summary tight = run_tuner("restart:nlopt:LN_NELDERMEAD", f, RunWith(1000));
  const Summary loose = run_tuner("restart:nlopt:LN_NELDERMEAD", f, RunWith(1000), {{"xtol_rel", "0.01"}});
  EXPECT_GT(loose.iteration_best_cost.size(), tight.iteration_best_cost.size());
  try {
    run_tuner("restart:pagmo:compass_search", f, RunWith(100), {{"xtol_rel", "0.01"}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("tuner restart:pagmo:compass_search (its options are pagmo:compass_search's)"));
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'xtol_rel'; known: reduction_coeff, start_range, stop_range"));
  }
}

TEST(RestartTuner, GradientEvaluationsAreCountedAcrossRuns) {
  const AnalyticObjective f = Rastrigin3();
  const Summary s = run_tuner("restart:nlopt:LD_LBFGS", f, RunWith(400));
  EXPECT_EQ(s.evaluations_used, 400);
  EXPECT_EQ(s.gradient_evaluations, 400);
}

}  // namespace
}  // namespace auvtune::tuners
