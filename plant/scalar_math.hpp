// Elementary functions shared by every scalar type the plant and controllers run on:
// double (simulate, tuners), ceres::Jet (gradients) and the SIMD lane pack of the batched
// rollout. The objective is rugged (docs/indices.md: a 1e-16 change in ψ(0) moves ITAE by 2 %), so
// the scalar and batched rollouts must produce the same bits. That is why sin/cos are
// implemented here once, with +, −, × only (no libm call whose vector and scalar versions
// could round differently), and why the build disables FMA contraction.
#pragma once

#include <cmath>
#include <type_traits>

namespace auvtune {

// Dual numbers (value `a`, derivative vector `v`, constructor S(a, v)) are the one scalar
// kind whose elementary functions differ from the double-like ones below. The model knows
// no dual-number library: a header of a higher layer specialises this trait for its type
// (objectives/jet_scalar.hpp does it for ceres::Jet) before instantiating anything with it.
template <typename T>
struct IsJet : std::false_type {};

// True for a type that looks like a dual number; used to catch a missing IsJet
// specialisation at compile time instead of silently taking the double-like branch.
template <typename S>
concept DualLike = requires(const S& x) {
  x.a;
  x.v;
};

// Round to the nearest integer (ties to even) for |y| < 2^51, by the 1.5·2^52 trick:
// pure IEEE additions, identical on every lane and in scalar code.
template <typename S>
inline S round_nearest_small(const S& y) {
  const double kMagic = 6755399441055744.0;  // 1.5 * 2^52
  return (y + S(kMagic)) - S(kMagic);
}

// fdlibm's minimax polynomials (__kernel_sin / __kernel_cos) on the reduced argument
// r ∈ [−π/4, π/4].
template <typename S>
inline void sin_cos_polynomials(const S& r, S* sin_r, S* cos_r) {
  const S z = r * r;
  *sin_r =
      r + r * z *
              (S(-1.66666666666666324348e-01) +
               z * (S(8.33333333332248946124e-03) +
                    z * (S(-1.98412698298579493134e-04) +
                         z * (S(2.75573137070700676789e-06) +
                              z * (S(-2.50507602534068634195e-08) + z * S(1.58969099521155010221e-10))))));
  *cos_r =
      S(1.0) - S(0.5) * z +
      z * z *
          (S(4.16666666666666019037e-02) +
           z * (S(-1.38888888888741095749e-03) +
                z * (S(2.48015872894767294178e-05) +
                     z * (S(-2.75573143513906633035e-07) +
                          z * (S(2.08757232129817482790e-09) + z * S(-1.13596475577881948265e-11))))));
}

// Below this |x| the reduction by π/2 is the identity: k = round(x·2/π) = 0, so r = x, the
// quadrant is 0 and the result is the polynomials of x, bit for bit ((1 − 0)·p + 0·q = p for
// finite p, q and p ≠ −0; the sine polynomial never returns −0, since it maps ±0 to +0).
// sin_cos_kernel branches on it to skip the reduction's dependent chain (ψ stays near
// 0.3 rad in the nominal scenario, so nearly every ψ evaluation takes it): a double when it
// is below, a lane pack when every lane is (plant/lanes.hpp overloads below_reduction_bound).
// A pack with some lane beyond it takes the full reduction, whose bits on the other lanes are
// the polynomials' all the same.
inline constexpr double kSinCosNoReductionBound = 0.78;  // < π/4 and x·2/π < 0.5
inline bool below_reduction_bound(double x) { return std::abs(x) < kSinCosNoReductionBound; }

// sin and cos of x for double-like S. Cody–Waite reduction by π/2 (fdlibm's three-part
// constant), then fdlibm's minimax polynomials on [−π/4, π/4]. Accurate to about 1 ulp
// for |x| < 1e5 rad, finite (but meaningless) beyond; non-finite in, non-finite out.
template <typename S>
inline void sin_cos_reduced(const S& x, S* sin_x, S* cos_x) {
  const double kTwoOverPi = 6.36619772367581382433e-01;
  const double kPio2_1 = 1.57079632673412561417e+00;   // first 33 bits of π/2
  const double kPio2_2 = 6.07710050630396597660e-11;   // next 33 bits
  const double kPio2_2t = 2.02226624879595063154e-21;  // π/2 − (kPio2_1 + kPio2_2)
  const S k = round_nearest_small(x * S(kTwoOverPi));
  const S r = ((x - k * S(kPio2_1)) - k * S(kPio2_2)) - k * S(kPio2_2t);
  S sin_r, cos_r;
  sin_cos_polynomials(r, &sin_r, &cos_r);
  // Quadrant q = k mod 4 = 2b + a with a, b ∈ {0, 1}, found by arithmetic only.
  const S m = round_nearest_small(k * S(0.25) - S(0.375));  // floor(k / 4)
  const S q = k - S(4.0) * m;
  const S b = round_nearest_small(q * S(0.5) - S(0.25));  // floor(q / 2)
  const S a = q - S(2.0) * b;
  const S sign_b = S(1.0) - S(2.0) * b;
  *sin_x = sign_b * ((S(1.0) - a) * sin_r + a * cos_r);
  *cos_x = sign_b * ((S(1.0) - a) * cos_r - a * sin_r);
}

// The same bits as sin_cos_reduced, without the reduction where it is the identity
// (kSinCosNoReductionBound; below_reduction_bound is found by ADL for lane packs).
template <typename S>
inline void sin_cos_kernel(const S& x, S* sin_x, S* cos_x) {
  if (below_reduction_bound(x)) {
    sin_cos_polynomials(x, sin_x, cos_x);
    return;
  }
  sin_cos_reduced(x, sin_x, cos_x);
}

// sin and cos for every scalar type of the project (Jets: value by the kernel,
// derivative by the chain rule).
template <typename S>
inline void sin_cos(const S& x, S* sin_x, S* cos_x) {
  if constexpr (IsJet<S>::value) {
    decltype(x.a) s, c;
    sin_cos_kernel(x.a, &s, &c);
    *sin_x = S(s, c * x.v);
    *cos_x = S(c, -s * x.v);
  } else {
    static_assert(!DualLike<S>, "include objectives/jet_scalar.hpp before instantiating with a Jet");
    sin_cos_kernel(x, sin_x, cos_x);
  }
}

inline double sin_of(double x) {
  double s, c;
  sin_cos_kernel(x, &s, &c);
  return s;
}
inline double cos_of(double x) {
  double s, c;
  sin_cos_kernel(x, &s, &c);
  return c;
}

// select(c, a, b) = c ? a : b. The one way shared templates branch on a comparison of S
// values: for double and ceres::Jet the comparison is a bool and this is the ternary; the
// SIMD lane pack (plant/lanes.hpp) compares to a per-lane mask and overloads select as a
// per-lane blend, so the same source computes the same bits on every lane.
template <typename S>
inline S select(bool c, const S& a, const S& b) {
  return c ? a : b;
}

// sign with sign(0) = 0 (docs/scenario.md); derivative zero for Jets.
template <typename S>
inline S sign(const S& x) {
  return select(x > S(0.0), S(1.0), select(x < S(0.0), S(-1.0), S(0.0)));
}

// Saturation sat(x) = clamp(x, −1, 1): the boundary-layer replacement of sign(s/φ).
template <typename S>
inline S saturate_unit(const S& x) {
  return select(x > S(1.0), S(1.0), select(x < S(-1.0), S(-1.0), x));
}

template <typename S>
inline S abs_of(const S& x) {
  using std::abs;
  return abs(x);
}

template <typename S>
inline S sqrt_of(const S& x) {
  using std::sqrt;
  return sqrt(x);
}

template <typename S>
inline bool is_finite(const S& x) {
  if constexpr (IsJet<S>::value) {
    return std::isfinite(x.a);
  } else {
    return std::isfinite(x);
  }
}

template <typename S>
inline double value_of(const S& x) {
  if constexpr (IsJet<S>::value) {
    return x.a;
  } else {
    return x;
  }
}

}  // namespace auvtune
