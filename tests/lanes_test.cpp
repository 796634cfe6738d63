// plant/lanes.hpp: every lane of every Lanes<N> operation equals the double operation
// bit for bit, including the edge values the rollout can meet (±0, subnormals, ±inf,
// NaN), for each chunk layout (N = 1, 2, 4, 8, 16, 3).
#include <gtest/gtest.h>

#include "tests/bit_pattern.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "plant/lanes.hpp"

namespace auvtune {
namespace {

using testing::bits;

const std::vector<double>& values() {
  static const std::vector<double> v = {
      0.0, -0.0, 1.0, -1.0, 0.5, -2.5, 1e-310, -1e-310, 3.0e300, -7.1e-5,
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), 1.0 / 3.0, 6755399441055744.0, 12.75};
  return v;
}

template <int N>
Lanes<N> pack(size_t offset) {
  Lanes<N> x(0.0);
  for (int l = 0; l < N; ++l) x.set(l, values()[(offset + l) % values().size()]);
  return x;
}

template <int N>
void check_all() {
  const size_t n = values().size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      const Lanes<N> a = pack<N>(i), b = pack<N>(j);
      const Lanes<N> sum = a + b, diff = a - b, prod = a * b, quot = a / b, neg = -a;
      const Lanes<N> sg = sign(a), sat = saturate_unit(a), ab = abs_of(a), sq = sqrt_of(a);
      const Lanes<N> sel = select(a < b, a, b);
      const LaneMask<N> lt = a < b, le = a <= b, gt = a > b, ge = a >= b, eq = a == b, ne = a != b;
      const LaneMask<N> fin = is_finite(a);
      Lanes<N> acc = a;
      acc += b;
      acc *= a;
      acc -= b;
      acc /= a;
      for (int l = 0; l < N; ++l) {
        const double x = a[l], y = b[l];
        SCOPED_TRACE(::testing::Message() << "N=" << N << " lane " << l << " x=" << x << " y=" << y);
        EXPECT_EQ(bits(sum[l]), bits(x + y));
        EXPECT_EQ(bits(diff[l]), bits(x - y));
        EXPECT_EQ(bits(prod[l]), bits(x * y));
        EXPECT_EQ(bits(quot[l]), bits(x / y));
        EXPECT_EQ(bits(neg[l]), bits(-x));
        EXPECT_EQ(bits(sg[l]), bits(sign(x)));
        EXPECT_EQ(bits(sat[l]), bits(saturate_unit(x)));
        EXPECT_EQ(bits(ab[l]), bits(abs_of(x)));
        EXPECT_EQ(bits(sq[l]), bits(sqrt_of(x)));
        EXPECT_EQ(bits(sel[l]), bits(select(x < y, x, y)));
        EXPECT_EQ(lt[l], x < y);
        EXPECT_EQ(le[l], x <= y);
        EXPECT_EQ(gt[l], x > y);
        EXPECT_EQ(ge[l], x >= y);
        EXPECT_EQ(eq[l], x == y);
        EXPECT_EQ(ne[l], x != y);
        EXPECT_EQ(fin[l], is_finite(x));
        EXPECT_EQ(bits(acc[l]), bits((((x + y) * x) - y) / x));
      }
      EXPECT_EQ(any_lane(lt), [&] { bool r = false; for (int l = 0; l < N; ++l) r = r || lt[l]; return r; }());
      EXPECT_EQ(all_lanes(lt), [&] { bool r = true; for (int l = 0; l < N; ++l) r = r && lt[l]; return r; }());
      const LaneMask<N> both = lt & fin, either = lt | fin, nlt = !lt;
      for (int l = 0; l < N; ++l) {
        EXPECT_EQ(both[l], lt[l] && fin[l]);
        EXPECT_EQ(either[l], lt[l] || fin[l]);
        EXPECT_EQ(nlt[l], !lt[l]);
      }
    }
  }
}

TEST(Lanes, EveryOperationMatchesDoubleBitForBit) {
  check_all<1>();
  check_all<2>();
  check_all<3>();
  check_all<4>();
  check_all<8>();
  check_all<16>();  // chunks of 8 (the wide kernel's layout; built here for x86-64-v3)
}

TEST(Lanes, SinCosKernelMatchesTheScalarKernelPerLane) {
  for (int k = 0; k < 2000; ++k) {
    Lanes<4> x(0.0);
    for (int l = 0; l < 4; ++l) x.set(l, -50.0 + 0.0123456789 * (4 * k + l));
    Lanes<4> s, c;
    sin_cos(x, &s, &c);
    for (int l = 0; l < 4; ++l) {
      double ss, cc;
      sin_cos(x[l], &ss, &cc);
      EXPECT_EQ(bits(s[l]), bits(ss)) << x[l];
      EXPECT_EQ(bits(c[l]), bits(cc)) << x[l];
    }
  }
}

// sin_cos_kernel skips the reduction for a pack only when every lane is below the bound:
// all-below packs (with ±0, subnormals and the largest value below), packs with one lane at or
// just above the bound, or non-finite (±NaN, ±inf, the largest double) in any position, give
// each lane the scalar kernel's bits.
template <int N>
void check_reduction_edges() {
  const double bound = kSinCosNoReductionBound;
  const double below = std::nextafter(bound, 0.0), above = std::nextafter(bound, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> inside = {-0.0, 0.0, below, -below, 0.3, -0.3, 1e-310, -1e-310,
                                      0.77, -0.5, 0.1, 0.2, -0.7, 0.6, 0.05, -0.05};
  const std::vector<double> outside = {bound, -bound, above, -above, inf, -inf, nan, -nan,
                                       std::numeric_limits<double>::max(), 2.0, -20.0};
  std::vector<std::vector<double>> packs = {inside};
  for (const double odd : outside)
    for (const int lane : {0, N / 2, N - 1}) {  // the first, a middle and the last lane (chunk)
      std::vector<double> pack = inside;
      pack[static_cast<size_t>(lane)] = odd;
      packs.push_back(pack);
    }
  for (const std::vector<double>& values : packs) {
    Lanes<N> x(0.0);
    for (int l = 0; l < N; ++l) x.set(l, values[static_cast<size_t>(l)]);
    bool every_lane_below = true;
    for (int l = 0; l < N; ++l) every_lane_below = every_lane_below && std::abs(x[l]) < bound;
    EXPECT_EQ(below_reduction_bound(x), every_lane_below) << "N=" << N << " first lane " << x[0];
    Lanes<N> s, c;
    sin_cos(x, &s, &c);
    for (int l = 0; l < N; ++l) {
      double ss, cc;
      sin_cos(x[l], &ss, &cc);
      EXPECT_EQ(bits(s[l]), bits(ss)) << "N=" << N << " lane " << l << " x=" << x[l];
      EXPECT_EQ(bits(c[l]), bits(cc)) << "N=" << N << " lane " << l << " x=" << x[l];
    }
  }
}

TEST(Lanes, SinCosSkipsTheReductionOnlyWhenEveryLaneIsBelowTheBound) {
  check_reduction_edges<1>();
  check_reduction_edges<2>();
  check_reduction_edges<4>();
  check_reduction_edges<8>();
  check_reduction_edges<16>();
}

// any_lane and all_lanes against a lane-by-lane reduction, for every pattern of true lanes
// of every chunk layout: one lane, 2, 3 (odd: scalar chunks), 4, 8 (two chunks of 4) and 16
// (two chunks of 8, joined and then folded to 4 lanes before the test).
template <int N>
void check_every_mask_pattern() {
  for (std::uint32_t pattern = 0; pattern < (1u << N); ++pattern) {
    LaneMask<N> m = LaneMask<N>::all(false);
    bool any = false, all = true;
    for (int l = 0; l < N; ++l) {
      const bool lane = ((pattern >> l) & 1u) != 0;
      m.set(l, lane);
      any = any || lane;
      all = all && lane;
    }
    ASSERT_EQ(any_lane(m), any) << "N=" << N << " pattern " << pattern;
    ASSERT_EQ(all_lanes(m), all) << "N=" << N << " pattern " << pattern;
  }
}

TEST(Lanes, AnyAndAllLanesForEveryPattern) {
  check_every_mask_pattern<1>();
  check_every_mask_pattern<2>();
  check_every_mask_pattern<3>();
  check_every_mask_pattern<4>();
  check_every_mask_pattern<8>();
  check_every_mask_pattern<16>();
}

TEST(Lanes, MaskHelpers) {
  const LaneMask<4> m = LaneMask<4>::first(3);
  EXPECT_TRUE(m[0] && m[1] && m[2]);
  EXPECT_FALSE(m[3]);
  EXPECT_TRUE(all_lanes(LaneMask<4>::all(true)));
  EXPECT_FALSE(any_lane(LaneMask<4>::all(false)));
}

}  // namespace
}  // namespace auvtune
