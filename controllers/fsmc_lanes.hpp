// The FSMC gain scheduler on lane packs (plant/lanes.hpp), found by ADL from Fsmc<S>::
// begin_step's unqualified fsmc_schedule() call when S = Lanes<N> (controllers/fsmc.hpp).
// Exact centroid: the same schedule() template on lanes (its comparisons are select()s),
// so lane l computes the scalar bits. Sampled centroid (a reference mode with loops and
// branches): lane by lane through the scalar fsmc_schedule<double>.
//
// NOT YET INCLUDED by closed_loop/batch_rollout.cpp: Fsmc<Lanes<N>> compiles only once
// controllers/fuzzy_scheduler.hpp branches through select() (fuzzy_detail::min_, max_,
// clamp_, sort3_ as compare-exchange, the t* choice in segment_shape_moments and the
// "no rule fired" midpoint in centroid_from_moments) — selection only, so the double and
// Jet bits do not change. With that, batch_rollout.cpp includes this header and returns
// true from has_lanes_path(kFsmc) (tests/batch_rollout_test.cpp covers FSMC already).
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
