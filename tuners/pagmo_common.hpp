// Small pieces the single-objective (pagmo_tuner.cpp) and multi-objective
// (pagmo_multi_objective.cpp) pagmo wrappers share: seeds for pagmo's 32-bit generators,
// pagmo's error text without its location lines, and the seeded uniform initial population.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners::pagmo_common {

inline unsigned ceil_div(long long a, long long b) { return static_cast<unsigned>((a + b - 1) / b); }

// A 32-bit seed for one of pagmo's generators, from the run's seed and a stream number.
inline unsigned pagmo_seed(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<unsigned>(derive_seed(seed, stream) >> 32);
}

// pagmo's messages are "\nfunction: ...\nwhere: ...\nwhat: <reason>\n": keep the reason.
inline std::string pagmo_reason(const std::exception& e) {
  std::string what = e.what();
  const std::size_t at = what.find("what: ");
  if (at != std::string::npos) what = what.substr(at + 6);
  while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
  return what;
}

// `count` points uniform in the box, from a generator seeded with `seed`.
inline std::vector<Eigen::VectorXd> uniform_points(const Bounds& b, int count, std::uint64_t seed) {
  UniformRng rng(seed);
  std::vector<Eigen::VectorXd> out(static_cast<std::size_t>(count), Eigen::VectorXd(b.lower.size()));
  for (Eigen::VectorXd& x : out)
    for (Eigen::Index d = 0; d < x.size(); ++d) x[d] = rng.uniform(b.lower[d], b.upper[d]);
  return out;
}

}  // namespace auvtune::tuners::pagmo_common
