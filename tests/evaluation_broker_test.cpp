// The evaluation broker: concurrent members get exactly the values they get alone, their
// points share batches, an exception reaches only the member whose point threw, members
// that leave or pause stall no one, one that never asks delays the others by max_wait;
// tuning runs made through one broker (the runs of a compare worker) equal the same runs
// made alone, on the AUV objective too.
#include "tuners/evaluation_broker.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_objective.hpp"
#include "tuners/analytic_objectives.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune::tuners {
namespace {

using Kind = AnalyticObjective::Kind;
using std::chrono::microseconds;

// Counts the batched calls and their sizes; throws for any point whose first coordinate
// is exactly `poison`.
class CountingObjective : public AnalyticObjective {
 public:
  explicit CountingObjective(double poison = 1e300)
      : AnalyticObjective(Kind::kRosenbrock, Eigen::Vector3d(0.1, 0.2, 0.3), -2.0, 2.0), poison_(poison) {}
  double evaluate(const Eigen::VectorXd& theta) const override {
    if (theta[0] == poison_) throw std::runtime_error("poisoned point");
    return AnalyticObjective::evaluate(theta);
  }
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override {
    ++batches_;
    largest_ = std::max<long>(largest_.load(), static_cast<long>(population.size()));
    Objective::evaluate_batch(population, values, threads);
  }
  long batches() const { return batches_.load(); }
  long largest() const { return largest_.load(); }

 private:
  double poison_;
  mutable std::atomic<long> batches_{0}, largest_{0};
};

Eigen::VectorXd point(int client, int k) {
  return Eigen::Vector3d(-1.0 + 0.01 * client + 0.001 * k, 0.5 - 0.002 * k, 0.25 * client - 0.5);
}

TEST(EvaluationBroker, ConcurrentClientsGetTheirOwnValuesInSharedBatches) {
  const CountingObjective f;
  constexpr int kClients = 6, kEach = 40;
  // A long wait: a batch goes out only when every client has a point pending.
  EvaluationBroker broker(kClients, microseconds(10'000'000));
  std::vector<std::vector<double>> got(kClients);
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c)
    threads.emplace_back([&, c] {
      EvaluationBroker::Member member(&broker);
      const BrokeredObjective mine(f, &member);
      for (int k = 0; k < kEach; ++k) got[c].push_back(mine.evaluate(point(c, k)));
    });
  for (std::thread& t : threads) t.join();
  for (int c = 0; c < kClients; ++c)
    for (int k = 0; k < kEach; ++k) EXPECT_EQ(got[c][k], f.evaluate(point(c, k))) << c << " " << k;
  // Every client in every batch: kEach batches of kClients points.
  EXPECT_EQ(f.batches(), kEach);
  EXPECT_EQ(f.largest(), kClients);
  const EvaluationBroker::Statistics s = broker.statistics();
  EXPECT_EQ(s.batches, kEach);
  EXPECT_EQ(s.points, kClients * kEach);
  EXPECT_EQ(s.timed_out, 0);
}

TEST(EvaluationBroker, MembersThatLeaveEarlyPauseOrAskForWholeBatchesStallNoOne) {
  const CountingObjective f;
  constexpr int kClients = 4;
  EvaluationBroker broker(kClients, microseconds(10'000'000));
  std::vector<std::vector<double>> got(kClients);
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c)
    threads.emplace_back([&, c] {
      EvaluationBroker::Member member(&broker);
      const BrokeredObjective mine(f, &member);
      for (int k = 0; k < 5 * (c + 1); ++k) {  // members finish one after another
        if (c == 1 && k == 3) {  // validation outside the broker: the others go on without it
          member.pause();
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        if (c == 2) {  // a population tuner: whole batches
          std::vector<Eigen::VectorXd> population = {point(c, k), point(c, k + 100), point(c, k + 200)};
          std::vector<double> values;
          mine.evaluate_batch(population, &values, 2);
          ASSERT_EQ(values.size(), 3u);
          for (double v : values) got[c].push_back(v);
        } else {
          got[c].push_back(mine.evaluate(point(c, k)));
        }
      }
    });
  for (std::thread& t : threads) t.join();
  for (int c = 0; c < kClients; ++c) {
    std::size_t i = 0;
    for (int k = 0; k < 5 * (c + 1); ++k) {
      if (c == 2) {
        for (int off : {0, 100, 200}) EXPECT_EQ(got[c][i++], f.evaluate(point(c, k + off)));
      } else {
        EXPECT_EQ(got[c][i++], f.evaluate(point(c, k)));
      }
    }
  }
  EXPECT_EQ(broker.statistics().timed_out, 0);
}

TEST(EvaluationBroker, AMemberThatNeverAsksDelaysTheOthersByAtMostTheWait) {
  const CountingObjective f;
  EvaluationBroker broker(2, microseconds(200));
  std::atomic<bool> release{false};
  std::thread idle([&] {  // in the group, never asks, never pauses: the other one must still progress
    EvaluationBroker::Member member(&broker);
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  EvaluationBroker::Member member(&broker);
  const BrokeredObjective mine(f, &member);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(mine.evaluate(point(0, k)), f.evaluate(point(0, k)));
  release = true;
  idle.join();
  EXPECT_EQ(broker.statistics().timed_out, 20);
}

TEST(EvaluationBroker, AnExceptionReachesOnlyTheMemberWhosePointThrew) {
  const CountingObjective f(/*poison=*/-1.0 + 0.01 * 1);  // point(1, 0)
  EvaluationBroker broker(3, microseconds(10'000'000));
  std::vector<std::string> outcome(3);
  std::vector<double> value(3, 0.0);
  std::vector<std::thread> threads;
  for (int c = 0; c < 3; ++c)
    threads.emplace_back([&, c] {
      EvaluationBroker::Member member(&broker);
      const BrokeredObjective mine(f, &member);
      try {
        value[c] = mine.evaluate(point(c, 0));
        outcome[c] = "value";
      } catch (const std::runtime_error& e) {
        outcome[c] = e.what();
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(outcome[0], "value");
  EXPECT_EQ(outcome[1], "poisoned point");
  EXPECT_EQ(outcome[2], "value");
  EXPECT_EQ(value[0], f.evaluate(point(0, 0)));
  EXPECT_EQ(value[2], f.evaluate(point(2, 0)));
}

TEST(EvaluationBroker, RefusesAGroupOfNoMembers) {
  EXPECT_THROW(EvaluationBroker(0), std::invalid_argument);
}

// Runs of several tuners in threads through one broker, each equal to the same run alone
// (every evaluated point and value, the best point, the validated cost).
void ExpectBrokeredRunsEqualLoneRuns(const Objective& objective, const std::vector<std::string>& tuners, int budget) {
  auto options = [&](std::uint64_t seed) {
    TunerRunOptions run;
    run.budget = budget;
    run.seed = seed;
    return run;
  };
  std::vector<Summary> alone, grouped(tuners.size());
  for (std::size_t i = 0; i < tuners.size(); ++i) alone.push_back(run_tuner(tuners[i], objective, options(i + 1)));
  // A long safety net: a batch goes out only when every member that is not paused asks.
  EvaluationBroker broker(static_cast<int>(tuners.size()), microseconds(10'000'000));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < tuners.size(); ++i)
    threads.emplace_back([&, i] {
      EvaluationBroker::Member member(&broker);
      const BrokeredObjective brokered(objective, &member);
      grouped[i] = run_tuner(tuners[i], brokered, options(i + 1));
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < tuners.size(); ++i) {
    const Summary &a = alone[i], &g = grouped[i];
    ASSERT_EQ(a.trace.size(), g.trace.size()) << tuners[i];
    for (std::size_t k = 0; k < a.trace.size(); ++k) {
      ASSERT_EQ(a.trace[k].theta, g.trace[k].theta) << tuners[i] << " evaluation " << k;
      ASSERT_EQ(a.trace[k].value, g.trace[k].value) << tuners[i] << " evaluation " << k;
    }
    EXPECT_EQ(a.best_theta, g.best_theta) << tuners[i];
    EXPECT_EQ(a.best_cost, g.best_cost) << tuners[i];
    EXPECT_EQ(a.validated.values, g.validated.values) << tuners[i];
  }
  EXPECT_LT(broker.statistics().batches, broker.statistics().points) << "no two points ever shared a batch";
  EXPECT_EQ(broker.statistics().timed_out, 0) << "a member was waited for while it worked outside the broker";
}

TEST(EvaluationBroker, TuningRunsThroughOneBrokerEqualTheSameRunsAlone) {
  const CountingObjective f;
  ExpectBrokeredRunsEqualLoneRuns(f,
                                  {"pagmo:cmaes", "restart:nlopt:LN_NELDERMEAD", "pso", "nlopt:GN_CRS2_LM",
                                   "pagmo:de", "restart:nlopt:LN_BOBYQA", "nlopt:GN_CRS2_LM"},
                                  300);
}

TEST(EvaluationBroker, AuvTuningRunsThroughOneBrokerEqualTheSameRunsAlone) {
  // The batched rollout in SIMD lanes against the scalar rollout of a run alone.
  for (const std::string family : {"smc", "fsmc"}) {
    Scenario scenario;
    scenario.horizon_s = 0.5;
    const AuvObjective objective(parse_family(family), scenario);
    ExpectBrokeredRunsEqualLoneRuns(objective, {"pagmo:cmaes", "restart:nlopt:LN_NELDERMEAD", "pagmo:sade"}, 40);
  }
}

}  // namespace
}  // namespace auvtune::tuners
