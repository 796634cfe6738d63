// The FSMC gain scheduler on lane packs (plant/lanes.hpp), found by ADL from Fsmc<S>::
// begin_step's unqualified fsmc_schedule() call when S = Lanes<N> (controllers/fsmc.hpp).
// Exact centroid: the same schedule() template on lanes (its comparisons are select()s),
// so lane l computes the scalar bits. Sampled centroid (a reference mode with loops and
// branches): lane by lane through the scalar fsmc_schedule<double>.
//
// closed_loop/registered_laws.hpp includes this header, so every batched FSMC rollout (and
// the controller-step benchmark) takes this overload; tests/batch_rollout_test.cpp checks
// its lanes against the scalar rollout bit for bit.
#pragma once

#include <array>

#include "controllers/fsmc.hpp"
#include "plant/lanes.hpp"

namespace auvtune {

template <int N>
inline ChannelSchedule<Lanes<N>> fsmc_schedule(const Lanes<N>& a, const Lanes<N>& b,
                                               const std::array<Lanes<N>, 3>& lambda_peaks,
                                               const std::array<Lanes<N>, 3>& k_peaks, const FuzzySettings& fz) {
  using L = Lanes<N>;
  if (fz.centroid == CentroidKind::kExact) {
    const Universe<L> lu{L(fz.lambda_lo), L(fz.lambda_hi)};
    const Universe<L> ku{L(fz.k_lo), L(fz.k_hi)};
    return schedule_prepared(a, b, lambda_peaks, k_peaks, lu, ku);
  }
  ChannelSchedule<L> out{L(0.0), L(0.0)};
  for (int l = 0; l < N; ++l) {
    const std::array<double, 3> lp{lambda_peaks[0][l], lambda_peaks[1][l], lambda_peaks[2][l]};
    const std::array<double, 3> kp{k_peaks[0][l], k_peaks[1][l], k_peaks[2][l]};
    const ChannelSchedule<double> g = fsmc_schedule<double>(a[l], b[l], lp, kp, fz);
    out.lambda.set(l, g.lambda);
    out.k.set(l, g.k);
  }
  return out;
}

}  // namespace auvtune
