// The FSMC gain scheduler on lane packs (plant/lanes.hpp), found by ADL from Fsmc<S>::
// begin_step's unqualified fsmc_schedule() call when S = Lanes<N> (controllers/fsmc.hpp).
// Exact centroid: the same schedule_channels() template on lanes (its comparisons are
// select()s), so lane l computes the scalar bits; a pack takes the lower-half path
// (controllers/fuzzy_scheduler.hpp) when every lane's inputs are there, which gives each
// lane the bits of either path. Sampled centroid (a reference mode with loops and
// branches): lane by lane through the scalar fsmc_schedule<double>.
//
// closed_loop/registered_laws.hpp includes this header, so every batched FSMC rollout (and
// the controller-step benchmark) takes this overload; tests/batch_rollout_test.cpp checks
// its lanes against the scalar rollout bit for bit.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "controllers/fsmc.hpp"
#include "plant/lanes.hpp"

namespace auvtune {

// The lane form of inputs_in_lower_half (controllers/fuzzy_scheduler.hpp), found by ADL:
// true when every lane's a and b lie in [+0, ½]. Integer arithmetic on the bits, as
// is_finite in plant/lanes.hpp (GCC 12 turns a 512-bit comparison kept as a mask into one
// scalar compare per lane): with x = bits & 0x7ff…f, a lane is outside iff its sign bit is
// set or ½'s bits − x is negative; neither subtraction can overflow.
template <int N>
inline bool inputs_in_lower_half(const Lanes<N>& a, const Lanes<N>& b) {
  LaneMask<N> outside;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) {
      outside.c[k] = inputs_in_lower_half(a.c[k], b.c[k]) ? 0 : -1;
    } else {
      using I = typename LaneMask<N>::Chunk;
      const std::int64_t half = std::bit_cast<std::int64_t>(0.5);
      const I magnitude = I{} + 0x7fffffffffffffffLL;
      const I bits_a = reinterpret_cast<I>(a.c[k]), bits_b = reinterpret_cast<I>(b.c[k]);
      outside.c[k] = ((half - (bits_a & magnitude)) | bits_a | (half - (bits_b & magnitude)) | bits_b) >> 63;
    }
  }
  return !any_lane(outside);
}

// Lane l of a prepared output on lanes: the prepared output of lane l's peaks, the same bits.
template <int N>
inline PreparedOutput<double> lane_of(const PreparedOutput<Lanes<N>>& out, int l) {
  PreparedOutput<double> r;
  for (int i = 0; i < 5; ++i) r.point[i] = out.point[i][l];
  for (int i = 0; i < 4; ++i) r.width[i] = out.width[i][l];
  r.midpoint = out.midpoint[l];
  return r;
}

template <int N>
inline PerChannel<ChannelSchedule<Lanes<N>>> fsmc_schedule(const PerChannel<Lanes<N>>& a,
                                                           const PerChannel<Lanes<N>>& b,
                                                           const OutputsPerChannel<Lanes<N>>& lambda,
                                                           const OutputsPerChannel<Lanes<N>>& k,
                                                           const FuzzySettings& fz) {
  using L = Lanes<N>;
  if (fz.centroid == CentroidKind::kExact) return schedule_channels(a, b, lambda, k);
  PerChannel<ChannelSchedule<L>> out;
  for (int l = 0; l < N; ++l) {
    PerChannel<double> al, bl;
    OutputsPerChannel<double> lo, ko;
    for (int c = 0; c < 3; ++c) {
      al[c] = a[c][l];
      bl[c] = b[c][l];
      lo[c] = lane_of(lambda[c], l);
      ko[c] = lane_of(k[c], l);
    }
    const PerChannel<ChannelSchedule<double>> g = fsmc_schedule<double>(al, bl, lo, ko, fz);
    for (int c = 0; c < 3; ++c) {
      out[c].lambda.set(l, g[c].lambda);
      out[c].k.set(l, g[c].k);
    }
  }
  return out;
}

}  // namespace auvtune
