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
