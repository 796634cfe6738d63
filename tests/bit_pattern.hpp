// The bit pattern of a double, for tests that compare results bit for bit (EXPECT_EQ on
// doubles treats -0.0 == 0.0 and fails on NaN == NaN; the patterns do neither).
#pragma once

#include <cstdint>
#include <cstring>

namespace auvtune::testing {

inline std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace auvtune::testing
