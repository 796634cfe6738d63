// A fixed, short workload for the instruction-count regression check:
// scripts/callgrind_check.sh runs this under `valgrind --tool=callgrind` and counts the
// instructions (Ir) executed inside callgrind_workload() only (--toggle-collect), so
// process start-up, the dynamic loader and the OpenMP runtime do not enter the count.
//
// Workload (nominal scenario, 2 s = 2 000 RK4 steps, continuous mode):
//   1. one scalar SMC rollout with the paper-smc gains (what an objective evaluation runs:
//      IndexScope::kSamples);
//   2. a batch of 8 SMC rollouts through simulate_batch on 1 thread (2 chunks of 4 lanes),
//      as the objective's evaluate_batch runs it.
// Prints the objectives so the work cannot be optimised away and a changed result shows.
#include <cstdio>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/batch_rollout.hpp"

namespace {
double g_sink = 0.0;
}

// The paper's parameter set, read from paper/table3.csv before the measured region (file
// reading is not what this check is about).
Eigen::VectorXd g_theta;

extern "C" __attribute__((noinline)) void callgrind_workload() {
  using namespace auvtune;
  Scenario s;
  s.horizon_s = 2.0;
  const Eigen::VectorXd theta = g_theta;
  const Indices<double> scalar = simulate(parse_family("smc"), s, theta, nullptr, 1, IndexScope::kSamples);
  std::vector<Eigen::VectorXd> population;
  for (int m = 0; m < 8; ++m) {
    Eigen::VectorXd t = theta;
    t[3] += 0.5 * m;  // k_x = 5, 5.5, ..., 8.5
    population.push_back(t);
  }
  const std::vector<Indices<double>> batch = simulate_batch(parse_family("smc"), s, population, 1, IndexScope::kSamples,
                                                               nullptr, kBatchLanes);  // valgrind has no AVX-512
  g_sink = scalar.objective;
  for (const Indices<double>& r : batch) g_sink += r.objective;
}

int main() {
  g_theta = auvtune::named_parameters(auvtune::parse_family("smc"), "paper-smc");
  callgrind_workload();
  std::printf("callgrind_rollout: objective sum %.17g\n", g_sink);
  return 0;
}
