// pagmo algorithms as tuners: population and generations from the budget, the batch path,
// seeds, settings and pagmo's own checks, start points, IPOP restarts, and a CMA-ES run on
// the AUV objective whose best point re-simulates to the reported cost.
// (The contract every tuner meets is in tuners_registry_test.cpp.)
#include "tuners/pagmo_tuner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_objective.hpp"
#include "tuners/analytic_objectives.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

AnalyticObjective Rosenbrock4() {
  return AnalyticObjective(Kind::kRosenbrock, Eigen::Vector4d(0.5, -0.5, 0.25, 0.1), -2.0, 2.0);
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 1, int threads = 1) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  run.threads = threads;
  return run;
}

std::string InvalidArgument(const std::string& tuner, const OptionMap& options, int budget = 100) {
  try {
    run_tuner(tuner, Rosenbrock4(), RunWith(budget), options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

void ExpectSameTrace(const Summary& a, const Summary& b) {
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].theta, b.trace[i].theta) << "eval " << i + 1;
    EXPECT_EQ(a.trace[i].value, b.trace[i].value) << "eval " << i + 1;
  }
}

TEST(PagmoTuner, EveryGenerationalAlgorithmSpendsTheWholeBudgetUnlessItConverges) {
  const AnalyticObjective f(Kind::kRastrigin, Eigen::Vector4d(0.3, -0.2, 0.1, 0.4), -5.12, 5.12);
  for (const PagmoAlgorithmInfo& a : pagmo_algorithms()) {
    const Summary s = run_tuner("pagmo:" + a.name, f, RunWith(500));
    EXPECT_LE(s.evaluations_used, 500) << a.name;
    if (s.termination_reason == TerminationReason::kBudgetExhausted) {
      EXPECT_EQ(s.evaluations_used, 500) << s.BriefReport();
    } else {
      EXPECT_EQ(s.termination_reason, TerminationReason::kConverged) << s.BriefReport();
    }
  }
}

TEST(PagmoTuner, PopulationAndGenerationsComeFromTheBudgetUnlessGiven) {
  // CMA-ES in 4-D: λ = 4 + ⌊3 ln 4⌋ = 8; DE: 5n = 20, but at most budget/20.
  Summary s = run_tuner("pagmo:cmaes", Rosenbrock4(), RunWith(400));
  EXPECT_THAT(s.message, HasSubstr("population 8, 49 of 49 generations"));
  EXPECT_EQ(s.evaluations_used, 400);
  EXPECT_EQ(s.iteration_best_cost.size(), 50u);  // the initial population + 49 generations
  s = run_tuner("pagmo:de", Rosenbrock4(), RunWith(200));
  EXPECT_THAT(s.message, HasSubstr("population 10, 19 of 19 generations"));
  EXPECT_EQ(s.evaluations_used, 200);

  s = run_tuner("pagmo:de", Rosenbrock4(), RunWith(1000), {{"population", "12"}, {"generations", "3"}});
  EXPECT_EQ(s.termination_reason, TerminationReason::kIterationLimit) << s.BriefReport();
  EXPECT_EQ(s.evaluations_used, 12 + 3 * 12);
  ASSERT_EQ(s.iteration_best_cost.size(), 4u);
  EXPECT_EQ(s.initial_cost, s.iteration_best_cost.front());
  EXPECT_EQ(s.best_cost, s.iteration_best_cost.back());
  // The bee colony spends two evaluations per food source and generation.
  s = run_tuner("pagmo:bee_colony", Rosenbrock4(), RunWith(1000), {{"population", "6"}, {"generations", "4"}});
  EXPECT_EQ(s.evaluations_used, 6 + 4 * 12);
}

TEST(PagmoTuner, ABudgetSmallerThanThePopulationEndsInIt) {
  const Summary s = run_tuner("pagmo:sga", Rosenbrock4(), RunWith(30), {{"population", "50"}});
  EXPECT_EQ(s.evaluations_used, 30);
  EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted);
  EXPECT_THAT(s.message, HasSubstr("within the initial population of 50"));
}

TEST(PagmoTuner, ThreadsDoNotChangeTheRun) {
  // pso_gen evaluates its swarm through the batch evaluator; the others one point at a time.
  for (const std::string tuner : {"pagmo:pso_gen", "pagmo:cmaes", "pagmo:ipop_cmaes", "pagmo:de"}) {
    const Summary one = run_tuner(tuner, Rosenbrock4(), RunWith(300, 5, 1));
    const Summary three = run_tuner(tuner, Rosenbrock4(), RunWith(300, 5, 3));
    ExpectSameTrace(one, three);
  }
}

TEST(PagmoTuner, TheSeedChangesStochasticRunsButNotCompassSearch) {
  for (const PagmoAlgorithmInfo& a : pagmo_algorithms()) {
    const Summary s1 = run_tuner("pagmo:" + a.name, Rosenbrock4(), RunWith(120, 1));
    const Summary s2 = run_tuner("pagmo:" + a.name, Rosenbrock4(), RunWith(120, 2));
    EXPECT_EQ(tuner_info("pagmo:" + a.name).stochastic, a.stochastic);
    bool same = s1.trace.size() == s2.trace.size();
    for (std::size_t i = 0; same && i < s1.trace.size(); ++i) same = s1.trace[i].theta == s2.trace[i].theta;
    EXPECT_EQ(same, !a.stochastic) << a.name;
  }
}

TEST(PagmoTuner, LocalMethodsStartAtX0OrTheCentre) {
  TunerRunOptions run = RunWith(100);
  Summary s = run_tuner("pagmo:compass_search", Rosenbrock4(), run);
  EXPECT_EQ(s.trace.front().theta, Eigen::VectorXd::Zero(4));
  const Eigen::Vector4d x0(1.5, -1.0, 0.25, 2.0);  // on a bound too
  run.x0 = x0;
  for (const std::string tuner : {"pagmo:compass_search", "pagmo:simulated_annealing"}) {
    s = run_tuner(tuner, Rosenbrock4(), run);
    EXPECT_EQ(s.trace.front().theta, Eigen::VectorXd(x0)) << tuner;
    EXPECT_EQ(s.initial_cost, s.trace.front().value) << tuner;
  }
  run.x0 = Eigen::Vector4d(1.5, -1.0, 2.5, 0.0);
  EXPECT_THROW(
      try { run_tuner("pagmo:compass_search", Rosenbrock4(), run); } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "x0[2] = 2.5 is outside the bounds [-2, 2]");
        throw;
      },
      std::invalid_argument);
}

TEST(PagmoTuner, CompassSearchConvergesOnItsStopRange) {
  const AnalyticObjective sphere(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
  const Summary s = run_tuner("pagmo:compass_search", sphere, RunWith(5000));
  EXPECT_EQ(s.termination_reason, TerminationReason::kConverged) << s.BriefReport();
  EXPECT_LT(s.evaluations_used, 5000);
  EXPECT_LT(s.best_cost, 0.01);
}

TEST(PagmoTuner, CmaesConvergesOnASphereAndIpopRestartsWithDoubledPopulations) {
  const AnalyticObjective sphere(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
  const Summary cmaes = run_tuner("pagmo:cmaes", sphere, RunWith(5000));
  EXPECT_EQ(cmaes.termination_reason, TerminationReason::kConverged) << cmaes.BriefReport();
  EXPECT_LT(cmaes.best_cost, 1e-6);
  const Summary ipop = run_tuner("pagmo:ipop_cmaes", sphere, RunWith(5000));
  EXPECT_EQ(ipop.evaluations_used, 5000);
  EXPECT_THAT(ipop.message, HasSubstr("lambda 7, 14, 28"));
  EXPECT_GE(ipop.iteration_best_cost.size(), 3u);  // one entry per CMA-ES run
  EXPECT_LT(ipop.best_cost, 1e-6);
}

TEST(PagmoTuner, SimulatedAnnealingSizesItsScheduleToTheBudget) {
  const Summary s = run_tuner("pagmo:simulated_annealing", Rosenbrock4(), RunWith(1001));
  // n_T_adj · n_range_adj · n = 40 evaluations per bin: 25 bins fill 1000 after the start point.
  EXPECT_THAT(s.message, HasSubstr("1 schedule(s) of 1000 evaluations (bin_size 25)"));
  EXPECT_EQ(s.evaluations_used, 1001);
}

TEST(PagmoTuner, SettingsArePassedToPagmoAndCheckedLikePagmoDoes) {
  const AnalyticObjective sphere(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
  // A larger initial step of CMA-ES changes the run.
  const Summary a = run_tuner("pagmo:cmaes", sphere, RunWith(200));
  const Summary b = run_tuner("pagmo:cmaes", sphere, RunWith(200), {{"sigma0", "0.1"}});
  EXPECT_NE(a.trace.back().theta, b.trace.back().theta);
  EXPECT_THAT(InvalidArgument("pagmo:de", {{"variant", "11"}}), HasSubstr("11"));
  EXPECT_THAT(InvalidArgument("pagmo:de", {{"CR", "1.5"}}), HasSubstr("CR parameters must be in the [0,1] range"));
  EXPECT_THAT(InvalidArgument("pagmo:cmaes", {{"cc", "2"}}), HasSubstr("cc must be in [0,1]"));
  EXPECT_THAT(InvalidArgument("pagmo:sga", {{"crossover", "twopoint"}}), HasSubstr("twopoint"));
  EXPECT_THAT(InvalidArgument("pagmo:de1220", {{"allowed_variants", "2,x"}}),
              HasSubstr("allowed_variants must be a comma-separated list of integers, got '2,x'"));
  EXPECT_THAT(InvalidArgument("pagmo:sade", {{"variant_adptv", "-1"}}), HasSubstr("variant_adptv must be >= 0, got -1"));
  EXPECT_THAT(InvalidArgument("pagmo:sade", {{"population", "5"}}),
              HasSubstr("tuner pagmo:sade: population must be >= 7, got 5"));
  EXPECT_THAT(InvalidArgument("pagmo:sade", {{"sigma0", "1"}}), HasSubstr("unknown option 'sigma0'"));
  EXPECT_THAT(InvalidArgument("pagmo:compass_search", {{"population", "3"}}), HasSubstr("unknown option 'population'"));
  // Every algorithm's keys are accepted.
  for (const auto& [tuner, key, value] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"pagmo:xnes", "eta_mu", "0.9"},          {"pagmo:de1220", "allowed_variants", "2,7"},
           {"pagmo:pso_gen", "neighb_type", "1"},    {"pagmo:sga", "selection", "truncated"},
           {"pagmo:bee_colony", "limit", "5"},       {"pagmo:simulated_annealing", "Ts", "5"},
           {"pagmo:compass_search", "stop_range", "0.05"}, {"pagmo:ihs", "phmcr", "0.5"},
           {"pagmo:ipop_cmaes", "sigma0", "0.3"}}) {
    const Summary s = run_tuner(tuner, sphere, RunWith(150), {{key, value}});
    EXPECT_GT(s.evaluations_used, 0) << tuner;
  }
}

TEST(PagmoTuner, CmaesBestPointReSimulatesToTheReportedCostOnTheAuvObjective) {
  Scenario scenario;
  scenario.horizon_s = 1.0;
  const AuvObjective objective(parse_family("smc"), scenario);
  for (const std::string tuner : {"pagmo:cmaes", "pagmo:pso_gen"}) {
    const Summary s = run_tuner(tuner, objective, RunWith(60, 3, 2));
    EXPECT_EQ(s.evaluations_used, 60) << tuner;
    EXPECT_EQ(objective.evaluate(s.best_theta), s.best_cost) << tuner;
    EXPECT_EQ(s.validated.values.size(), 13u) << tuner;
  }
}

}  // namespace
}  // namespace auvtune::tuners
