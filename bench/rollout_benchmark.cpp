// Rollout throughput. One item = one RK4 step of one rollout, so items/s reads
// as steps/s; `rollouts_per_s` counts whole rollouts.
//
//   BM_RolloutDouble/<ctrl>        one nominal 40 s rollout, double (what simulate() runs)
//   BM_RolloutJet/<ctrl>           the same in ceres::Jet: Jet<double,6> SMC, 9 STA, 18 FSMC
//                                  (value + full gradient: the cost of a gradient)
//   BM_RolloutStraightforward/<ctrl> bench/straightforward_rollout.hpp: the baseline, the
//                                  same rollout written plainly (std::array, libm sin/cos,
//                                  only ITAE); its objective agrees with simulate()'s to 1e-9
//   BM_BatchChunk/<ctrl>/lanes:N   one chunk of N lockstep rollouts, 40 s (lane-width study;
//                                  lanes:16 is the AVX-512 path, skipped on other CPUs)
//   BM_Population/<ctrl>/threads:T 64 rollouts of a 10 s horizon per iteration through
//                                  AuvObjective::evaluate_batch (lanes + OpenMP), real time
//   BM_PopulationScalarLoop/...    the same population through the scalar OpenMP loop
//                                  (tuners::Objective::evaluate_batch: the "before")
//   BM_PopulationLanes/smc/lanes:W the SMC population, 1 thread, widest chunk W = 4 or 16
//
// The population benchmarks use a 10 s horizon (10 000 steps) to keep the run short;
// per-step throughput (items/s) is what scripts/bench_summary.py compares across horizons.
// θ: SMC = paper-smc (Table 3), STA = paper-sta-pso (Table 3), FSMC = a fixed θ inside the
// universes; the population is drawn uniformly in the paper's PSO bounds (fixed seed).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "objectives/jet_scalar.hpp"
#include "bench/bench_parameters.hpp"
#include "bench/straightforward_rollout.hpp"
#include "closed_loop/controller_family.hpp"
#include "closed_loop/registered_laws.hpp"
#include "objectives/auv_objective.hpp"
#include "closed_loop/batch_rollout.hpp"

namespace {

using namespace auvtune;

using bench::family_of;
Eigen::VectorXd theta_of(ControllerFamily family) { return bench::representative_theta(family); }

void set_rates(benchmark::State& state, double rollouts, long steps_per_rollout) {
  state.SetItemsProcessed(static_cast<int64_t>(rollouts * static_cast<double>(steps_per_rollout)));
  state.counters["rollouts_per_s"] = benchmark::Counter(rollouts, benchmark::Counter::kIsRate);
}

template <template <typename> class C>
void BM_RolloutDouble(benchmark::State& state) {
  const Scenario s;  // nominal, 40 s
  const Eigen::VectorXd theta = theta_of(family_of<C>());
  double objective = 0;
  for (auto _ : state) {
    const Indices<double> r = rollout<double, C>(s, theta.data());
    // DoNotOptimize on the const result (an "m" input): the read-write "+m,r" form on a
    // local double was miscompiled here by g++ 12 (the counter read a garbage value).
    benchmark::DoNotOptimize(r);
    objective = r.objective;
  }
  set_rates(state, static_cast<double>(state.iterations()), s.steps());
  state.counters["objective"] = objective;
}
BENCHMARK_TEMPLATE(BM_RolloutDouble, Smc)->Name("BM_RolloutDouble/smc")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutDouble, SuperTwisting)->Name("BM_RolloutDouble/sta")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutDouble, Fsmc)->Name("BM_RolloutDouble/fsmc")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutDouble, Pid)->Name("BM_RolloutDouble/pid")->Unit(benchmark::kMillisecond);

template <template <typename> class C, int kN>
void BM_RolloutJet(benchmark::State& state) {
  using J = ceres::Jet<double, kN>;
  const Scenario s;
  const Eigen::VectorXd theta = theta_of(family_of<C>());
  J theta_jet[kN];
  for (int i = 0; i < kN; ++i) theta_jet[i] = J(theta[i], i);
  for (auto _ : state) {
    const Indices<J> r = rollout<J, C>(s, theta_jet);
    benchmark::DoNotOptimize(r.objective.a);
  }
  set_rates(state, static_cast<double>(state.iterations()), s.steps());
}
BENCHMARK_TEMPLATE(BM_RolloutJet, Smc, 6)->Name("BM_RolloutJet/smc")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutJet, SuperTwisting, 9)->Name("BM_RolloutJet/sta")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutJet, Fsmc, 18)->Name("BM_RolloutJet/fsmc")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_RolloutJet, Pid, 9)->Name("BM_RolloutJet/pid")->Unit(benchmark::kMillisecond);

template <typename Law>
void BM_RolloutStraightforward(benchmark::State& state, ControllerFamily family) {
  const Scenario s;  // nominal, 40 s: the scenario the baseline hard-codes
  const Eigen::VectorXd theta = theta_of(family);
  const Law law(theta.data());
  double objective = 0;
  for (auto _ : state) {
    const straightforward::Result r = straightforward::rollout(law, s.horizon_s, s.step_s);
    benchmark::DoNotOptimize(r);
    objective = r.objective;
  }
  set_rates(state, static_cast<double>(state.iterations()), s.steps());
  // Same equations in the same order, libm's sin/cos (tests/straightforward_rollout_test.cpp).
  const double reference = simulate(family, s, theta).objective;
  state.counters["objective"] = objective;
  state.counters["rel_diff_vs_simulate"] = std::abs(objective - reference) / reference;
}
void BM_RolloutStraightforwardSmc(benchmark::State& state) {
  BM_RolloutStraightforward<straightforward::Smc>(state, parse_family("smc"));
}
void BM_RolloutStraightforwardSta(benchmark::State& state) {
  BM_RolloutStraightforward<straightforward::Sta>(state, parse_family("sta"));
}
BENCHMARK(BM_RolloutStraightforwardSmc)->Name("BM_RolloutStraightforward/smc")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RolloutStraightforwardSta)->Name("BM_RolloutStraightforward/sta")->Unit(benchmark::kMillisecond);

std::vector<Eigen::VectorXd> population(ControllerFamily family, const Scenario& s, int size) {
  const ParameterSpec spec = parameter_spec(family, s);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> out;
  for (int m = 0; m < size; ++m) {
    Eigen::VectorXd theta(spec.dimension());
    for (int i = 0; i < spec.dimension(); ++i) theta[i] = spec.lower[i] + unit(rng) * (spec.upper[i] - spec.lower[i]);
    out.push_back(theta);
  }
  return out;
}

// One chunk of kN lanes as simulate_batch runs it in the sample scope: kN = kWideBatchLanes is
// the AVX-512 kernel (skipped on other CPUs), any other width rollout_lanes<kN>.
template <template <typename> class C, int kN>
void run_chunk(const Scenario& s, const double* const* thetas, Indices<double>* out) {
  if constexpr (kN == kWideBatchLanes) {
#if AUVTUNE_WIDE_LANES
    rollout_lanes_wide<C>(s, thetas, kN, out);
#endif
  } else {
    rollout_lanes<kN, C>(s, thetas, kN, out);
  }
}

template <template <typename> class C, int kN>
void BM_BatchChunk(benchmark::State& state) {
  if (kN == kWideBatchLanes && !wide_lanes_supported()) {
    state.SkipWithError("this CPU has no AVX-512");
    return;
  }
  const Scenario s;  // 40 s
  const Eigen::VectorXd theta = theta_of(family_of<C>());
  const double* thetas[kN];
  for (int l = 0; l < kN; ++l) thetas[l] = theta.data();
  Indices<double> out[kN];
  for (auto _ : state) {
    run_chunk<C, kN>(s, thetas, out);
    benchmark::DoNotOptimize(out[0].objective);
  }
  set_rates(state, static_cast<double>(state.iterations()) * kN, s.steps());
}
BENCHMARK_TEMPLATE(BM_BatchChunk, Smc, 4)->Name("BM_BatchChunk/smc/lanes:4")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BatchChunk, Smc, 8)->Name("BM_BatchChunk/smc/lanes:8")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BatchChunk, SuperTwisting, 4)->Name("BM_BatchChunk/sta/lanes:4")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BatchChunk, SuperTwisting, 8)->Name("BM_BatchChunk/sta/lanes:8")->Unit(benchmark::kMillisecond);
#if AUVTUNE_WIDE_LANES
// The AVX-512 path: two zmm registers per value.
BENCHMARK_TEMPLATE(BM_BatchChunk, Smc, kWideBatchLanes)->Name("BM_BatchChunk/smc/lanes:16")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BatchChunk, SuperTwisting, kWideBatchLanes)
    ->Name("BM_BatchChunk/sta/lanes:16")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_BatchChunk, Fsmc, kWideBatchLanes)->Name("BM_BatchChunk/fsmc/lanes:16")->Unit(benchmark::kMillisecond);
#endif

constexpr int kPopulation = 64;
constexpr double kPopulationHorizonS = 10.0;

void BM_Population(benchmark::State& state, ControllerFamily family, bool batched) {
  Scenario s;
  s.horizon_s = kPopulationHorizonS;
  const AuvObjective objective(family, s);
  const std::vector<Eigen::VectorXd> pop = population(family, s, kPopulation);
  const int threads = static_cast<int>(state.range(0));
  std::vector<double> values;
  for (auto _ : state) {
    if (batched) objective.evaluate_batch(pop, &values, threads);
    else objective.tuners::Objective::evaluate_batch(pop, &values, threads);
    benchmark::DoNotOptimize(values.data());
  }
  set_rates(state, static_cast<double>(state.iterations()) * kPopulation, s.steps());
}
BENCHMARK_CAPTURE(BM_Population, smc, parse_family("smc"), true)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Population, sta, parse_family("sta"), true)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Population, fsmc, parse_family("fsmc"), true)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Population, pid, parse_family("pid"), true)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Population, smc_scalar_loop, parse_family("smc"), false)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same SMC population on one thread through simulate_batch with a given widest chunk:
// 4 lanes (every x86-64-v3 CPU) against 16 (AVX-512), side by side in one run.
void BM_PopulationLanes(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  if (width == kWideBatchLanes && !wide_lanes_supported()) {
    state.SkipWithError("this CPU has no AVX-512");
    return;
  }
  Scenario s;
  s.horizon_s = kPopulationHorizonS;
  const std::vector<Eigen::VectorXd> pop = population(parse_family("smc"), s, kPopulation);
  for (auto _ : state) {
    const std::vector<Indices<double>> r =
        simulate_batch(parse_family("smc"), s, pop, 1, IndexScope::kSamples, nullptr, width);
    benchmark::DoNotOptimize(r.data());
  }
  set_rates(state, static_cast<double>(state.iterations()) * kPopulation, s.steps());
}
BENCHMARK(BM_PopulationLanes)->Name("BM_PopulationLanes/smc")->ArgName("lanes")->Arg(kBatchLanes)
    ->Arg(kWideBatchLanes)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
