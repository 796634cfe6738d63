// Suites, problems and instances (problems/problem.hpp, suites/*.toml).
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "closed_loop/batch_rollout.hpp"
#include "problems/problem.hpp"

namespace auvtune {
namespace {

Eigen::VectorXd centre(const Problem& p) { return 0.5 * (p.parameters.lower + p.parameters.upper); }

TEST(Problems, SuitesAreFoundAndListEveryFamily) {
  const std::vector<std::string> names = suite_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "paper"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "realistic"), names.end());
  for (const std::string& name : names) {
    const std::vector<Problem> ps = suite_problems(name);
    ASSERT_EQ(ps.size(), controller_families().size()) << name;
    for (const Problem& p : ps) {
      EXPECT_EQ(p.id, name + "/" + p.family->name);
      EXPECT_EQ(p.dimension(), p.family->dimension);
      EXPECT_FALSE(p.description.empty());
    }
  }
}

TEST(Problems, PaperInstanceOneIsTheNominalScenarioBitForBit) {
  for (ControllerFamily f : controller_families()) {
    const Problem p = make_problem("paper/" + f->name, 1);
    const Scenario nominal;
    const Eigen::VectorXd theta = centre(p);
    EXPECT_EQ(simulate(f, p.scenario, theta).objective, simulate(f, nominal, theta).objective) << f->name;
  }
  // And the committed paper set keeps its value.
  const Problem smc = make_problem("paper/smc", 1);
  EXPECT_EQ(simulate(smc.family, smc.scenario, named_parameters(smc.family, "paper-smc")).objective,
            simulate(smc.family, Scenario{}, named_parameters(smc.family, "paper-smc")).objective);
}

TEST(Problems, InstancesDifferAndAreReproducible) {
  for (const std::string suite : {"paper", "realistic"}) {
    std::set<double> costs;
    for (int k = 1; k <= 4; ++k) {
      Problem p = make_problem(suite + "/smc", k, {"horizon=5"});
      const double a = simulate(p.family, p.scenario, centre(p)).objective;
      const Problem again = make_problem(suite + "/smc", k, {"horizon=5"});
      EXPECT_EQ(a, simulate(again.family, again.scenario, centre(again)).objective) << suite << " " << k;
      costs.insert(a);
    }
    EXPECT_EQ(costs.size(), 4u) << suite << ": four instances, four different costs";
  }
}

TEST(Problems, SameBitsOnAnyThreadCount) {
  const Problem p = make_problem("realistic/fsmc", 3, {"horizon=3"});
  std::vector<Eigen::VectorXd> population;
  for (int m = 0; m < 7; ++m) population.push_back(p.parameters.lower + (p.parameters.upper - p.parameters.lower) * (0.1 + 0.1 * m));
  const std::vector<Indices<double>> one = simulate_batch(p.family, p.scenario, population, 1);
  const std::vector<Indices<double>> two = simulate_batch(p.family, p.scenario, population, 2);
  for (int m = 0; m < 7; ++m) {
    EXPECT_EQ(one[m].objective, two[m].objective) << m;
    EXPECT_EQ(one[m].objective, simulate(p.family, p.scenario, population[m]).objective) << m;
  }
}

TEST(Problems, RealisticAppliedThrustStaysInTheEnvelope) {
  for (ControllerFamily f : controller_families()) {
    const Problem p = make_problem("realistic/" + f->name, 2, {"horizon=5"});
    Trace trace;
    simulate(p.family, p.scenario, p.parameters.upper, &trace, 1);  // the most aggressive gains
    const Vec3<double> limit = p.scenario.disturbance.tau_max;
    ASSERT_GT(limit.minCoeff(), 0.0);
    for (const TraceRow& row : trace)
      for (int c = 0; c < 3; ++c) ASSERT_LE(std::abs(row.tau[c]), limit[c]) << f->name << " t=" << row.t_s;
  }
}

TEST(Problems, BadIdsAndInstancesAreErrorsNamingThem) {
  auto message = [](const std::string& id, int instance) {
    try {
      make_problem(id, instance);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("nosuch/smc", 1).find("unknown suite 'nosuch'"), std::string::npos);
  EXPECT_NE(message("paper/lqr", 1).find("unknown controller 'lqr'"), std::string::npos);
  EXPECT_NE(message("paper", 1).find("must be <suite>/<controller>"), std::string::npos);
  EXPECT_NE(message("paper/smc", 0).find("instance must be in [1, 15], got 0"), std::string::npos);
  EXPECT_NE(message("paper/smc", 16).find("got 16"), std::string::npos);
}

}  // namespace
}  // namespace auvtune
