// Per-step disturbance noise n(t_n) ~ N(0, I₃), held over the step (docs/model.md).
// Counter-based: n depends only on (seed, step, channel), so any rollout — scalar or
// batched, any thread — sees the same noise without sharing generator state.
#pragma once

#include <cmath>
#include <cstdint>

#include "plant/auv_model.hpp"

namespace auvtune {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in (0, 1): 53 random bits, offset by half an ulp so log() never sees 0.
inline double unit_open(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

// Standard-normal triple for step n, by Box–Muller on counter-hashed uniforms.
inline Vec3<double> step_noise(std::uint64_t seed, long step) {
  Vec3<double> out;
  const std::uint64_t base = splitmix64(seed ^ 0x5bd1e9955bd1e995ULL) + 4ULL * static_cast<std::uint64_t>(step);
  for (int c = 0; c < 3; ++c) {
    const std::uint64_t key = splitmix64(base + static_cast<std::uint64_t>(c));
    const double u1 = unit_open(key);
    const double u2 = unit_open(splitmix64(key));
    out[c] = std::sqrt(-2.0 * std::log(u1)) * cos_of(6.283185307179586 * u2);
  }
  return out;
}

}  // namespace auvtune
