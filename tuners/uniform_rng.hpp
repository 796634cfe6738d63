// The one random-number source of the stochastic tuners (PSO, random search).
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but the
// std::uniform_real_distribution that usually sits on top of it is not (libstdc++ and
// libc++ differ, and libstdc++ changed it once). So uniforms are made here from the raw
// 64-bit words: u = (x >> 11) · 2⁻⁵³, the 53 top bits as a double in [0, 1). A seed then
// gives the same stream on every platform and library version (docs/tuners.md: deterministic
// given a seed).
#pragma once

#include <cstdint>
#include <random>

namespace auvtune::tuners {

// An independent 64-bit seed for sub-stream `stream` of a run seeded with `seed` (SplitMix64
// of seed + golden-ratio steps): e.g. one for an algorithm's generator, one for its initial
// population, one per restart. Fixed arithmetic, the same everywhere.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + (stream + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class UniformRng {
 public:
  explicit UniformRng(std::uint64_t seed) : engine_(seed) {}

  // U[0, 1): exactly representable, never 1.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // U[lower, upper) up to rounding (the result can round to upper, never beyond).
  double uniform(double lower, double upper) { return lower + (upper - lower) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace auvtune::tuners
