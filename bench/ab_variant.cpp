// One side of the in-process A/B comparison (scripts/bench_ab_inprocess.sh): the scalar, the
// 4-lane and the 16-lane (AVX-512) rollout of one version of the project's headers. The
// script compiles this file twice, against the base's and the candidate's headers, each time
// with AB_NAMESPACE replacing the namespace `auvtune` (the headers are all templates and
// inline functions, so the two versions then share no symbol) and AB_SCALAR / AB_LANES /
// AB_WIDE naming the entry points; bench/ab_driver.cpp links both and times them in turn.
#if !defined(AB_NAMESPACE) || !defined(AB_SCALAR) || !defined(AB_LANES) || !defined(AB_WIDE)
#error "compile with -DAB_NAMESPACE=... -DAB_SCALAR=... -DAB_LANES=... -DAB_WIDE=... (scripts/bench_ab_inprocess.sh)"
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
template <template <typename> class C>
void lanes_objectives(const double* theta, double* objectives) {
  static const Scenario scenario;
  const double* thetas[4] = {theta, theta, theta, theta};
  Indices<double> out[4];
  rollout_lanes<4, C>(scenario, thetas, 4, out);
  for (int l = 0; l < 4; ++l) objectives[l] = out[l].objective;
}
#if AUVTUNE_WIDE_LANES
// One 16-lane chunk as simulate_batch runs it on a CPU with AVX-512 (the caller checks).
template <template <typename> class C>
void wide_objectives(const double* theta, double* objectives) {
  static const Scenario scenario;
  const double* thetas[kWideBatchLanes];
  for (int l = 0; l < kWideBatchLanes; ++l) thetas[l] = theta;
  Indices<double> out[kWideBatchLanes];
  rollout_lanes_wide<C>(scenario, thetas, kWideBatchLanes, out);
  for (int l = 0; l < kWideBatchLanes; ++l) objectives[l] = out[l].objective;
}
#endif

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

void AB_LANES(int controller, const double* theta, double* objectives) {
#if AB_WITH_LANES
  auvtune::for_controller(controller, [&]<template <typename> class C>() {
    auvtune::lanes_objectives<C>(theta, objectives);
  });
#else
  std::abort();
#endif
}

void AB_WIDE(int controller, const double* theta, double* objectives) {
#if AB_WITH_WIDE
  auvtune::for_controller(controller, [&]<template <typename> class C>() {
    auvtune::wide_objectives<C>(theta, objectives);
  });
#else
  std::abort();
#endif
}
