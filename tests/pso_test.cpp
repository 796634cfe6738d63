// PSO as the paper's tuner (docs/tuners.md): defaults, the update rule step by step, budget
// semantics, and independence from the thread count.
#include "tuners/pso.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "tuners/analytic_objectives.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

AnalyticObjective Rastrigin4() {
  return AnalyticObjective(Kind::kRastrigin, Eigen::Vector4d(0.3, -0.2, 0.1, 1.1), -5.12, 5.12);
}

TunerRunOptions RunWith(int budget, std::uint64_t seed = 11, int threads = 1) {
  TunerRunOptions run;
  run.budget = budget;
  run.seed = seed;
  run.threads = threads;
  return run;
}

void ExpectSameTrace(const Summary& a, const Summary& b) {
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(a.trace[i].value, b.trace[i].value) << "eval " << i + 1;
    ASSERT_EQ(a.trace[i].theta, b.trace[i].theta) << "eval " << i + 1;
  }
}

TEST(pso, DefaultsAreThePapers) {
  const PsoOptions o;
  EXPECT_EQ(o.swarm_size, 50);
  EXPECT_EQ(o.iterations, 100);
  EXPECT_DOUBLE_EQ(o.inertia, 0.72);
  EXPECT_DOUBLE_EQ(o.cognitive, 1.5);
  EXPECT_DOUBLE_EQ(o.social, 1.5);
  EXPECT_DOUBLE_EQ(o.velocity_clamp_fraction, 0.2);
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
}

TEST(pso, SpendsFiveThousandEvaluationsIncludingTheInitialSwarm) {
  const Summary s = run_pso(Rastrigin4(), RunWith(100000));
  EXPECT_EQ(s.evaluations_used, 5000);
  EXPECT_EQ(s.termination_reason, TerminationReason::kIterationLimit);
  ASSERT_EQ(s.iteration_best_cost.size(), 100u);
  EXPECT_EQ(s.iteration_best_cost.front(), s.initial_cost);
  EXPECT_EQ(s.iteration_best_cost.back(), s.best_cost);
  EXPECT_TRUE(std::is_sorted(s.iteration_best_cost.rbegin(), s.iteration_best_cost.rend()));
  // The initial cost is the best of the initial swarm (the first 50 evaluations).
  EXPECT_EQ(s.initial_cost, s.trace[49].best_so_far);
}

TEST(pso, ResultDoesNotDependOnTheThreadCount) {
  const AnalyticObjective f = Rastrigin4();
  const Summary one = run_pso(f, RunWith(1000, 3, 1));
  const Summary two = run_pso(f, RunWith(1000, 3, 2));
  const Summary four = run_pso(f, RunWith(1000, 3, 4));
  ExpectSameTrace(one, two);
  ExpectSameTrace(one, four);
  EXPECT_EQ(one.best_theta, two.best_theta);
}

TEST(pso, SmallBudgetIsAPrefixOfALargerRunAndEndsAsBudgetExhausted) {
  const AnalyticObjective f = Rastrigin4();
  const Summary small = run_pso(f, RunWith(137));
  const Summary large = run_pso(f, RunWith(1000));
  ASSERT_EQ(small.evaluations_used, 137);
  EXPECT_EQ(small.termination_reason, TerminationReason::kBudgetExhausted);
  EXPECT_EQ(small.iteration_best_cost.size(), 3u);  // 50 + 50 + a truncated 37
  for (size_t i = 0; i < small.trace.size(); ++i) {
    ASSERT_EQ(small.trace[i].value, large.trace[i].value) << "eval " << i + 1;
    ASSERT_EQ(small.trace[i].theta, large.trace[i].theta) << "eval " << i + 1;
  }
  // A budget smaller than the swarm evaluates part of the initial swarm.
  const Summary tiny = run_pso(f, RunWith(20));
  EXPECT_EQ(tiny.evaluations_used, 20);
  EXPECT_EQ(tiny.termination_reason, TerminationReason::kBudgetExhausted);
}

TEST(pso, DifferentSeedsGiveDifferentSwarms) {
  const AnalyticObjective f = Rastrigin4();
  EXPECT_NE(run_pso(f, RunWith(50, 1)).trace[0].theta, run_pso(f, RunWith(50, 2)).trace[0].theta);
}

// Replays eqs. 18–21 by hand for a 2-particle, 1-D swarm and compares the positions.
TEST(pso, FollowsTheUpdateRuleExactly) {
  const AnalyticObjective f(Kind::kSphere, Eigen::VectorXd::Constant(1, 0.7), -2.0, 3.0);
  PsoOptions options;
  options.swarm_size = 2;
  options.iterations = 3;
  const std::uint64_t seed = 5;
  const Summary s = run_pso(f, RunWith(100, seed), options);
  ASSERT_EQ(s.evaluations_used, 6);

  UniformRng rng(seed);
  const double lo = -2.0, hi = 3.0, v_max = 0.2 * (hi - lo);
  double x[2], v[2] = {0.0, 0.0}, pbest[2], pcost[2];
  for (double& xi : x) xi = lo + (hi - lo) * rng.uniform();
  auto cost = [](double t) { return (t - 0.7) * (t - 0.7); };
  double gbest = 0.0, gcost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    pbest[i] = x[i];
    pcost[i] = cost(x[i]);
    if (pcost[i] < gcost) {
      gcost = pcost[i];
      gbest = x[i];
    }
  }
  for (int it = 1; it < 3; ++it) {
    for (int i = 0; i < 2; ++i) {
      const double r1 = rng.uniform(), r2 = rng.uniform();
      v[i] = std::clamp(0.72 * v[i] + 1.5 * r1 * (pbest[i] - x[i]) + 1.5 * r2 * (gbest - x[i]),
                        -v_max, v_max);
      x[i] = std::clamp(x[i] + v[i], lo, hi);
    }
    for (int i = 0; i < 2; ++i) {
      EXPECT_DOUBLE_EQ(s.trace[static_cast<size_t>(2 * it + i)].theta[0], x[i]) << "it " << it;
      const double c = cost(x[i]);
      if (c < pcost[i]) {
        pcost[i] = c;
        pbest[i] = x[i];
      }
      if (c < gcost) {
        gcost = c;
        gbest = x[i];
      }
    }
  }
  EXPECT_DOUBLE_EQ(s.best_cost, gcost);
}

TEST(pso, ClampsVelocityAndPosition) {
  const AnalyticObjective f(Kind::kSphere, Eigen::Vector2d(10.0, -10.0), -1.0,
                            1.0);  // optimum outside
  PsoOptions options;
  options.cognitive = options.social = 4.0;  // would overshoot without the clamp
  const Summary s = run_pso(f, RunWith(500), options);
  const int swarm = options.swarm_size;
  for (size_t k = static_cast<size_t>(swarm); k < s.trace.size(); ++k) {
    const Eigen::VectorXd step = s.trace[k].theta - s.trace[k - static_cast<size_t>(swarm)].theta;
    EXPECT_LE(step.cwiseAbs().maxCoeff(), 0.2 * 2.0 + 1e-12) << "eval " << k + 1;
    EXPECT_LE(s.trace[k].theta.cwiseAbs().maxCoeff(), 1.0);
  }
  EXPECT_NEAR(s.best_theta[0], 1.0, 1e-9);
  EXPECT_NEAR(s.best_theta[1], -1.0, 1e-9);
}

TEST(pso, ConvergesOnTheSphere) {
  const AnalyticObjective f(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
  const Summary s = run_pso(f, RunWith(5000));
  EXPECT_LT(s.best_cost, 1e-6) << s.BriefReport();
}

TEST(pso, RejectsInvalidOptionsNamingTheValue) {
  const AnalyticObjective f = Rastrigin4();
  auto message = [&](PsoOptions o) -> std::string {
    try {
      run_pso(f, RunWith(100), o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "<no exception>";
  };
  PsoOptions o;
  o.swarm_size = 0;
  EXPECT_THAT(message(o), HasSubstr("swarm_size must be >= 1, got 0"));
  o = {};
  o.iterations = -3;
  EXPECT_THAT(message(o), HasSubstr("iterations must be >= 1, got -3"));
  o = {};
  o.inertia = 1.7;
  EXPECT_THAT(message(o), HasSubstr("inertia must be in [0, 1], got 1.7"));
  o = {};
  o.social = -1.0;
  EXPECT_THAT(message(o), HasSubstr("social (c2) must be finite and >= 0, got -1"));
  o = {};
  o.velocity_clamp_fraction = 0.0;
  EXPECT_THAT(message(o), HasSubstr("velocity_clamp_fraction must be finite and > 0, got 0"));
}

}  // namespace
}  // namespace auvtune::tuners
