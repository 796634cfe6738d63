// The straightforward scalar baseline of the in-process A/B comparison
// (scripts/bench_ab_inprocess.sh), in a translation unit of its own as each version's rollout
// is (bench/ab_variant.cpp), one function per law: compiled inside the driver's large main,
// GCC left the baseline's derivative out of line and the baseline ran up to 1.6x slower, a
// strawman. θ as the driver's.
#include "bench/straightforward_rollout.hpp"

namespace {
[[gnu::noinline]] double smc_objective(const double* theta) {
  return straightforward::rollout(straightforward::Smc(theta)).objective;
}
[[gnu::noinline]] double sta_objective(const double* theta) {
  return straightforward::rollout(straightforward::Sta(theta)).objective;
}
}  // namespace

// controller: 0 = SMC, 1 = STA (the baseline has no FSMC).
double ab_baseline(int controller, const double* theta) {
  return controller == 0 ? smc_objective(theta) : sta_objective(theta);
}
