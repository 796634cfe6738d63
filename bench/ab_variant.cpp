// One side of the in-process A/B comparison (scripts/bench_ab_inprocess.sh): the scalar, the
// 4-lane and the 16-lane (AVX-512) rollout of one version of the project's headers. The
// script compiles this file twice, against the base's and the candidate's headers, each time
// with AB_NAMESPACE replacing the namespace `auvtune` (the headers are all templates and
// inline functions, so the two versions then share no symbol) and AB_SCALAR / AB_CHUNK naming
// the entry points; bench/ab_driver.cpp links both and times them in turn.
#if !defined(AB_NAMESPACE) || !defined(AB_SCALAR) || !defined(AB_CHUNK)
#error "compile with -DAB_NAMESPACE=... -DAB_SCALAR=... -DAB_CHUNK=... (scripts/bench_ab_inprocess.sh)"
#endif
#define auvtune AB_NAMESPACE
#include <cstdlib>

#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/registered_laws.hpp"
#include "closed_loop/rollout.hpp"

namespace auvtune {
namespace {

// controller: 0 = SMC, 1 = STA, 2 = FSMC (bench/ab_driver.cpp's order).
template <template <typename> class C>
double scalar_objective(const double* theta) {
  static const Scenario scenario;  // nominal, 40 s
  return rollout<double, C>(scenario, theta).objective;
}
// One chunk of kN lanes as simulate_batch runs it: kN = kWideBatchLanes is the AVX-512 kernel
// (the caller checks the CPU), 4 rollout_lanes<4>, as bench/rollout_benchmark.cpp's run_chunk.
template <int kN, template <typename> class C>
void chunk_objectives(const double* theta, double* objectives) {
  static const Scenario scenario;
  const double* thetas[kN];
  for (int l = 0; l < kN; ++l) thetas[l] = theta;
  Indices<double> out[kN];
  if constexpr (kN == kWideBatchLanes) {
#if AUVTUNE_WIDE_LANES
    rollout_lanes_wide<C>(scenario, thetas, kN, out);
#endif
  } else {
    rollout_lanes<kN, C>(scenario, thetas, kN, out);
  }
  for (int l = 0; l < kN; ++l) objectives[l] = out[l].objective;
}

}  // namespace
}  // namespace auvtune

// Only what the comparison runs is compiled (a side takes about two minutes with all three
// controllers on both paths): AB_CONTROLLERS is a bit set (1 SMC, 2 STA, 4 FSMC), AB_WITH_LANES
// and AB_WITH_WIDE 0 or 1. The driver never calls what is left out.
#ifndef AB_CONTROLLERS
#define AB_CONTROLLERS 7
#endif
#ifndef AB_WITH_LANES
#define AB_WITH_LANES 1
#endif
#ifndef AB_WITH_WIDE
#define AB_WITH_WIDE 0
#endif
#if AB_WITH_WIDE && !AUVTUNE_WIDE_LANES
#error "this compiler or target has no 16-lane path (closed_loop/batch_rollout.hpp)"
#endif

namespace auvtune {
namespace {
// run.template operator()<C>() for the controller of the driver's number, among those compiled.
template <typename Run>
void for_controller(int controller, Run&& run) {
#if AB_CONTROLLERS & 1
  if (controller == 0) return run.template operator()<Smc>();
#endif
#if AB_CONTROLLERS & 2
  if (controller == 1) return run.template operator()<SuperTwisting>();
#endif
#if AB_CONTROLLERS & 4
  if (controller == 2) return run.template operator()<Fsmc>();
#endif
  std::abort();
}
}  // namespace
}  // namespace auvtune

double AB_SCALAR(int controller, const double* theta) {
  double objective = 0.0;
  auvtune::for_controller(controller, [&]<template <typename> class C>() {
    objective = auvtune::scalar_objective<C>(theta);
  });
  return objective;
}

// One chunk of `lanes` (4, or kWideBatchLanes) rollouts of the same θ.
void AB_CHUNK(int controller, int lanes, const double* theta, double* objectives) {
  auvtune::for_controller(controller, [&]<template <typename> class C>() {
#if AB_WITH_LANES
    if (lanes == 4) return auvtune::chunk_objectives<4, C>(theta, objectives);
#endif
#if AB_WITH_WIDE
    constexpr int kWide = auvtune::kWideBatchLanes;
    if (lanes == kWide) return auvtune::chunk_objectives<kWide, C>(theta, objectives);
#endif
    std::abort();
  });
}
