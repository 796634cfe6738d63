// Mamdani fuzzy gain scheduler of the FSMC (docs/model.md, paper Table 1).
//
// Per channel i, two normalised inputs a = min(|s_i|/S_i, 1) and b = min(|ṡ_i|/Ṡ_i, 1)
// (the caller normalises) are mapped to the sliding-mode gains λ_i and k_i:
//
//   inputs  a, b ∈ [0, 1], terms Low = tri(0, 0, 0.5), Med = tri(0, 0.5, 1),
//           High = tri(0.5, 1, 1)
//   rules   (L,L)→L (L,M)→L (L,H)→M (M,L)→M (M,M)→M (M,H)→H (H,L)→H (H,M)→H (H,H)→H,
//           the same antecedents for λ and k
//   AND = min, implication = min (clip), aggregation = max, defuzzification = centroid
//   output  universe [lo, hi], peaks c_L ≤ c_M ≤ c_H (sorted here),
//           Low = tri(lo, c_L, c_M), Med = tri(c_L, c_M, c_H), High = tri(c_M, c_H, hi)
//   no rule fires → the universe midpoint.
//
// The centroid is computed exactly (docs/model.md: "the aggregated set is piecewise linear, not
// sampled"); a sampled centroid (n points over the universe including both ends, MATLAB's
// way, n = 101 by default) is kept as a reference mode for tests and benchmarks.
//
// Everything is a template on the scalar so ceres::Jet can flow through. Branches are
// comparisons only (Jet compares the value part), no std:: math is called, and nothing
// allocates: one channel's firing and both centroids are about 250 operations, fewer than 150
// in the lower half (below). What is constant over a rollout (each output's segment widths and
// midpoint) is prepared once (prepare_output).
//
// ----------------------------------------------------------------------------------
// Geometry of the exact centroid
// ----------------------------------------------------------------------------------
// Write p0 = lo, p1 = c_L, p2 = c_M, p3 = c_H, p4 = hi. The three output triangles tile the
// universe so that on each of the four segments [p_k, p_{k+1}] at most one term falls and
// at most one rises, with the local coordinate t = (y − p_k)/(p_{k+1} − p_k) ∈ [0, 1]:
//
//   segment 0 [lo,  c_L]: Low rises (t)                          μ = min(w_L, t)
//   segment 1 [c_L, c_M]: Low falls (1−t), Med rises (t)         μ = max(min(w_L,1−t), min(w_M,t))
//   segment 2 [c_M, c_H]: Med falls (1−t), High rises (t)        μ = max(min(w_M,1−t), min(w_H,t))
//   segment 3 [c_H, hi ]: High falls (1−t)                       μ = min(w_H, 1−t)
//
// All four are the same shape f_{u,v}(t) = max(min(u, 1−t), min(v, t)) with
// (u, v) = (0, w_L), (w_L, w_M), (w_M, w_H), (w_H, 0). In local coordinates the shape
// depends only on the firing strengths, not on the peaks, so its area A = ∫₀¹ f dt and first
// moment M = ∫₀¹ t f dt are computed once per channel and reused for λ and for k; a segment of
// width W = p_{k+1} − p_k then contributes
//
//   ∫ μ dy   = W · A,        ∫ y μ dy = W · (p_k · A + W · M).
//
// A zero-width segment (coincident peaks, a peak on the universe edge: a triangle with a
// vertical side) contributes exactly zero, so degenerate terms need no special case and no
// division happens anywhere except the final moment / area. Evaluating the shape per
// segment (rather than evaluating the global memberships at points) also gets the jumps at
// vertical edges right: e.g. with c_M = c_H the aggregate jumps from w_M to w_H at that
// point, and each side is integrated with its own limit.
//
// Closed form of A and M for f_{u,v}: g(t) = min(u, 1−t) is non-increasing and
// h(t) = min(v, t) is non-decreasing, g(0) = u ≥ 0 = h(0) and g(1) = 0 ≤ v = h(1), so g − h
// changes sign once, at t*, and f = g on [0, t*], f = h on [t*, 1]. Solving g = h:
//   u ≤ v:  t* = min(u, ½)      (plateau u meets the rising edge t, or the edges meet at ½)
//   u > v:  t* = max(1 − v, ½)  (falling edge 1−t meets plateau v, or the edges meet at ½)
// With the clipped-ramp integrals (m = min(c, x))
//   R(c, x)  = ∫₀ˣ min(c, t) dt   = m·x − m²/2
//   Rm(c, x) = ∫₀ˣ t·min(c, t) dt = m·x²/2 − m³/6
// and the substitution s = 1 − t for the falling part:
//   A = [R(u,1) − R(u,1−t*)]                               + [R(v,1) − R(v,t*)]
//   M = [R(u,1) − R(u,1−t*)] − [Rm(u,1) − Rm(u,1−t*)]      + [Rm(v,1) − Rm(v,t*)].
// This equals the trapezoid-moment sum over the breakpoints {t*, 1−u, v, …} of f, without
// having to collect and sort them.
//
// ----------------------------------------------------------------------------------
// The lower half: a, b ∈ [+0, ½], where no High input term fires
// ----------------------------------------------------------------------------------
// There the input terms are Low = 1 − 2x, Med = 2x, High = +0 exactly, so every rule with a
// High antecedent fires +0: w_H = +0, and the (L,H)→M rule drops out of w_M. Segment 3 then
// has area and moment +0, and segment 2, f_{w_M, 0}, is the falling part alone — the
// closed form of segment 3 with u = w_M. Every term dropped this way is an exact +0 added to
// a sum that is not −0, so the general path and schedule_lower_half give the same bits
// (the step-by-step argument is at schedule_lower_half). On the paper scenario 99 % of an
// FSMC's channel-steps are in the lower half (16 random θ, every lane at once), so
// schedule_prepared (and schedule_channels, channel by channel) takes this path whenever
// both inputs are there — for double and for lane packs (every lane). Not for ceres::Jet:
// at an input exactly 0 a Jet's w_H can have value 0 and a non-zero derivative, which the
// general path keeps.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "plant/scalar_math.hpp"

namespace auvtune {

namespace fuzzy_detail {

// Comparison-only helpers: for ceres::Jet `a < b` compares the value part, so these
// pick one operand (and its derivative) without needing std::min overloads.
template <typename S>
inline S min_(const S& a, const S& b) {
  return select(b < a, b, a);
}
template <typename S>
inline S max_(const S& a, const S& b) {
  return select(a < b, b, a);
}
template <typename S>
inline S clamp_(const S& x, const S& lo, const S& hi) {
  return select(x < lo, lo, select(hi < x, hi, x));
}
// Compare-exchange: (x, y) ← (min, max) exactly as `if (y < x) swap(x, y)`.
template <typename S>
inline void order2_(S& x, S& y) {
  const auto swap = y < x;
  const S lo = select(swap, y, x), hi = select(swap, x, y);
  x = lo;
  y = hi;
}
template <typename S>
inline void sort3_(S& x, S& y, S& z) {
  order2_(x, y);
  order2_(y, z);
  order2_(x, y);
}

// Triangular membership tri(x; a, b, c) with fuzzylite's / MATLAB trimf's convention for
// zero-width sides: value 1 at x == b, 0 outside [a, c]. The divisions are only reached
// when the side they divide by has positive width.
template <typename S>
inline S tri_(const S& x, const S& a, const S& b, const S& c) {
  if (x < a || c < x) return S(0);
  if (x == b) return S(1);
  if (x < b) return (x - a) / (b - a);
  return (c - x) / (c - b);
}

// R(c, x) and Rm(c, x) above (c, x ∈ [0, 1]), from the clip m = min(c, x) when the caller
// knows it (segment_shape_moments_lower_half), or computing it.
template <typename S>
inline S ramp_area_clipped_(const S& m, const S& x) {
  return m * x - m * m * S(0.5);
}
template <typename S>
inline S ramp_moment_clipped_(const S& m, const S& x) {
  return m * x * x * S(0.5) - m * m * m * S(1.0 / 6.0);  // 1/6 rounded once, as S(1)/S(6) would be
}
template <typename S>
inline S ramp_area_(const S& c, const S& x) {
  return ramp_area_clipped_(min_(c, x), x);
}
template <typename S>
inline S ramp_moment_(const S& c, const S& x) {
  return ramp_moment_clipped_(min_(c, x), x);
}

// R(c, 1) and Rm(c, 1) for c ∈ [0, 1], the same bits: there min(c, 1) selects c, c·1 = c
// exactly, and so R(c, 1) = c − c·c·½ and Rm(c, 1) = c·½ − c·c·c·(1/6). (A NaN c gives NaN
// either way; for ceres::Jet min selects by the value part, so the Jet is c's as well.)
// Every firing strength is in [0, 1], so the segment closed forms below use these.
template <typename S>
inline S ramp_area_to_one_(const S& c) {
  return c - c * c * S(0.5);
}
template <typename S>
inline S ramp_moment_to_one_(const S& c) {
  return c * S(0.5) - c * c * c * S(1.0 / 6.0);
}

}  // namespace fuzzy_detail

// docs/model.md output universe of one output variable (λ ∈ [0.1, 10], k ∈ [0.1, 150]).
template <typename Scalar>
struct Universe {
  Scalar lo;
  Scalar hi;
};

// Aggregated firing strength per consequent term: the max over the rules whose
// consequent is that term (docs/model.md rule table, AND = min). Each is in [0, 1].
template <typename Scalar>
struct FiringStrengths {
  Scalar low;
  Scalar med;
  Scalar high;
};

// Input fuzzification and rule evaluation (docs/model.md). a and b are the normalised inputs;
// they are clamped to [0, 1] (docs/model.md defines them as min(·, 1) of a non-negative ratio). For
// x ∈ [0, 1] the input terms are Low = max(0, 1−2x), Med = min(2x, 2−2x),
// High = max(0, 2x−1), identical to tri(0,0,½), tri(0,½,1), tri(½,1,1).
template <typename Scalar>
inline FiringStrengths<Scalar> fire(const Scalar& a_in, const Scalar& b_in) {
  using fuzzy_detail::max_;
  using fuzzy_detail::min_;
  const Scalar zero(0), one(1), two(2);
  const Scalar a = fuzzy_detail::clamp_(a_in, zero, one), b = fuzzy_detail::clamp_(b_in, zero, one);
  const Scalar a_low = max_(zero, one - two * a), a_med = min_(two * a, two - two * a),
               a_high = max_(zero, two * a - one);
  const Scalar b_low = max_(zero, one - two * b), b_med = min_(two * b, two - two * b),
               b_high = max_(zero, two * b - one);
  FiringStrengths<Scalar> w;
  // (L,L)→L, (L,M)→L
  w.low = max_(min_(a_low, b_low), min_(a_low, b_med));
  // (L,H)→M, (M,L)→M, (M,M)→M
  w.med = max_(min_(a_low, b_high), max_(min_(a_med, b_low), min_(a_med, b_med)));
  // (M,H)→H, (H,L)→H, (H,M)→H, (H,H)→H
  w.high = max_(max_(min_(a_med, b_high), min_(a_high, b_low)),
                max_(min_(a_high, b_med), min_(a_high, b_high)));
  return w;
}

// fire() for a, b ∈ [+0, ½] (inputs_in_lower_half), the same bits: there 1 − 2x ≥ +0 and
// 2x ≤ 1 ≤ 2 − 2x, so max(0, 1 − 2x) and min(2x, 2 − 2x) select 1 − 2x and 2x, and
// max(0, 2x − 1) selects +0. Every rule with a High antecedent is then min(·, +0) = +0, and
// max(+0, y) = y for the y ≥ +0 here: w.low is fire()'s, w.med loses its (L,H) rule, w.high = +0.
// The two remaining rules of each output share their a-term: max(min(x, y), min(x, z)) =
// min(x, max(y, z)). min and max select an operand, and here every value is a number ≥ +0
// (never −0 or NaN), so both sides select the same bits.
template <typename Scalar>
inline FiringStrengths<Scalar> fire_lower_half(const Scalar& a, const Scalar& b) {
  using fuzzy_detail::max_;
  using fuzzy_detail::min_;
  const Scalar one(1), two(2);
  const Scalar a_low = one - two * a, a_med = two * a;
  const Scalar b_low = one - two * b, b_med = two * b;
  const Scalar b_low_or_med = max_(b_low, b_med);
  FiringStrengths<Scalar> w;
  w.low = min_(a_low, b_low_or_med);
  w.med = min_(a_med, b_low_or_med);
  w.high = Scalar(0);
  return w;
}

// Whether both inputs lie in [+0, ½]: a test on the bits, so −0, negative inputs and NaN
// are outside (the general path clamps and handles them). Only double and lane packs
// (controllers/fsmc_lanes.hpp, found by ADL) take the lower half; any other scalar
// (ceres::Jet) never does, see the note at the top.
template <typename Scalar>
inline bool inputs_in_lower_half(const Scalar&, const Scalar&) {
  return false;
}
inline bool inputs_in_lower_half(double a, double b) {
  const std::uint64_t half = std::bit_cast<std::uint64_t>(0.5);
  return std::bit_cast<std::uint64_t>(a) <= half && std::bit_cast<std::uint64_t>(b) <= half;
}

// Area A_k = ∫₀¹ f dt and first moment M_k = ∫₀¹ t f dt of the aggregate on each of the four
// segments in local coordinates (see the geometry note at the top). Depends only on the
// firing strengths, so one channel computes it once for both outputs.
template <typename Scalar>
struct SegmentMoments {
  std::array<Scalar, 4> area;
  std::array<Scalar, 4> moment;
};

// One segment: f(t) = max(min(u, 1−t), min(v, t)), u, v ∈ [0, 1].
template <typename Scalar>
inline void segment_shape_moments(const Scalar& u, const Scalar& v, Scalar& area,
                                  Scalar& moment) {
  using namespace fuzzy_detail;
  const Scalar one(1), half(0.5);
  // Crossing of the falling part g and the rising part h.
  const Scalar t_star = select(v < u, max_(one - v, half), min_(u, half));
  // Falling part on [0, t*], via s = 1 − t: ∫_{1−t*}^{1} min(u, s) (1, 1−s) ds.
  const Scalar fall_area = ramp_area_to_one_(u) - ramp_area_(u, one - t_star);
  const Scalar fall_moment = fall_area - (ramp_moment_to_one_(u) - ramp_moment_(u, one - t_star));
  // Rising part on [t*, 1].
  const Scalar rise_area = ramp_area_to_one_(v) - ramp_area_(v, t_star);
  const Scalar rise_moment = ramp_moment_to_one_(v) - ramp_moment_(v, t_star);
  area = fall_area + rise_area;
  moment = fall_moment + rise_moment;
}

// The outer segments' closed forms (both are exactly what segment_shape_moments returns for
// these (u, v)): (u, v) = (0, v) gives t* = 0 and f = min(v, t), only the rising part;
// (u, v) = (u, 0) gives t* = 1 and f = min(u, 1 − t), only the falling part.
template <typename Scalar>
inline void rising_part_moments(const Scalar& v, Scalar& area, Scalar& moment) {
  area = fuzzy_detail::ramp_area_to_one_(v);
  moment = fuzzy_detail::ramp_moment_to_one_(v);
}
template <typename Scalar>
inline void falling_part_moments(const Scalar& u, Scalar& area, Scalar& moment) {
  area = fuzzy_detail::ramp_area_to_one_(u);
  moment = area - fuzzy_detail::ramp_moment_to_one_(u);
}

template <typename Scalar>
inline SegmentMoments<Scalar> segment_moments(const FiringStrengths<Scalar>& w) {
  SegmentMoments<Scalar> m;
  rising_part_moments(w.low, m.area[0], m.moment[0]);            // [lo, c_L]: (0, w_L)
  segment_shape_moments(w.low, w.med, m.area[1], m.moment[1]);   // [c_L, c_M]
  segment_shape_moments(w.med, w.high, m.area[2], m.moment[2]);  // [c_M, c_H]
  falling_part_moments(w.high, m.area[3], m.moment[3]);          // [c_H, hi]: (w_H, 0)
  return m;
}

// segment_shape_moments() for (u, v) = (w.low, w.med) of fire_lower_half, the same bits with
// fewer operations. There u = min(1 − 2a, m) and v = min(2a, m) (m = max(1 − 2b, 2b)), so:
// - v < u implies v ≤ ½: if v > ½ then 2a > ½, 1 − 2a is exact (Sterbenz) and below ½, so
//   u ≤ 1 − 2a < v. Then 1 − v rounds to a value ≥ ½, and t* = max(1 − v, ½) selects 1 − v.
// - v ≥ u implies u ≤ ½ (the same argument with the roles swapped: u > ½ needs 2a < ½, so
//   v ≤ 2a < u), so t* = min(u, ½) selects u.
// Hence t* = (v < u ? 1 − v : u), and the rising part's clip min(v, t*) is v in the first case
// (v ≤ ½ ≤ t*) and u in the second (u ≤ v): min(u, v), the same operand. Every value here is a
// number ≥ +0, so each select picks the same bits as the general form.
template <typename Scalar>
inline void segment_shape_moments_lower_half(const Scalar& u, const Scalar& v, Scalar& area, Scalar& moment) {
  using namespace fuzzy_detail;
  const Scalar one(1);
  const Scalar t_star = select(v < u, one - v, u);
  const Scalar fall_end = one - t_star;
  const Scalar fall_area = ramp_area_to_one_(u) - ramp_area_(u, fall_end);
  const Scalar fall_moment = fall_area - (ramp_moment_to_one_(u) - ramp_moment_(u, fall_end));
  const Scalar rise_clip = min_(u, v);  // min(v, t*), as argued above
  const Scalar rise_area = ramp_area_to_one_(v) - ramp_area_clipped_(rise_clip, t_star);
  const Scalar rise_moment = ramp_moment_to_one_(v) - ramp_moment_clipped_(rise_clip, t_star);
  area = fall_area + rise_area;
  moment = fall_moment + rise_moment;
}

// segment_moments() for w.high = +0 (fire_lower_half), the same bits on segments 0–2;
// segment 3 is +0 and centroid_from_prepared<3> leaves it out. With u = w.med ≥ +0 and
// v = +0, segment_shape_moments computes: u > 0: t* = max(1, ½) = 1, R(u, +0) = Rm(u, +0) =
// +0 and R(+0, ·) = Rm(+0, ·) = +0, so area = R(u, 1) − (+0) + (+0 − (+0)) = R(u, 1) and
// moment = R(u, 1) − Rm(u, 1) (both > 0, so adding +0 keeps them); u = +0: t* = +0 and
// every ramp is +0, as is the falling part's closed form, which is what is used here.
template <typename Scalar>
inline SegmentMoments<Scalar> segment_moments_lower_half(const FiringStrengths<Scalar>& w) {
  SegmentMoments<Scalar> m;
  rising_part_moments(w.low, m.area[0], m.moment[0]);
  segment_shape_moments_lower_half(w.low, w.med, m.area[1], m.moment[1]);
  falling_part_moments(w.med, m.area[2], m.moment[2]);  // f_{w_M, +0}, as argued above
  m.area[3] = Scalar(0);
  m.moment[3] = Scalar(0);
  return m;
}

// Output peaks as the centroid needs them: clamped to [lo, hi] (the tuner bounds them by
// the universe; the clamp keeps every segment width ≥ 0 so the result is a convex
// combination inside [lo, hi]) and sorted ascending. Requires lo ≤ hi.
template <typename Scalar>
inline std::array<Scalar, 3> prepare_peaks(const std::array<Scalar, 3>& peaks, const Scalar& lo,
                                           const Scalar& hi) {
  using namespace fuzzy_detail;
  Scalar c_low = clamp_(peaks[0], lo, hi), c_med = clamp_(peaks[1], lo, hi),
         c_high = clamp_(peaks[2], lo, hi);
  sort3_(c_low, c_med, c_high);
  return {c_low, c_med, c_high};
}

// One output variable as the centroid needs it: the breakpoints p0 = lo, p1..p3 = the
// prepared peaks, p4 = hi, the widths p_{k+1} − p_k of the four segments (each ≥ +0) and the
// universe midpoint (lo + hi)·½. They are constant over a rollout, so the FSMC prepares them
// once instead of once per step, each with the operation the centroid's formula names, so the
// centroid has the bits of the per-step form (tests/fuzzy_scheduler_test.cpp compares them).
template <typename Scalar>
struct PreparedOutput {
  std::array<Scalar, 5> point;
  std::array<Scalar, 4> width;
  Scalar midpoint;
  // The prepared peaks (prepare_peaks) p1, p2, p3.
  std::array<Scalar, 3> sorted_peaks() const { return {point[1], point[2], point[3]}; }
};

template <typename Scalar>
inline PreparedOutput<Scalar> prepare_output(const std::array<Scalar, 3>& peaks, const Universe<Scalar>& universe) {
  const std::array<Scalar, 3> sorted = prepare_peaks(peaks, universe.lo, universe.hi);
  PreparedOutput<Scalar> out;
  out.point = {universe.lo, sorted[0], sorted[1], sorted[2], universe.hi};
  for (int k = 0; k < 4; ++k) out.width[k] = out.point[k + 1] - out.point[k];
  out.midpoint = (universe.lo + universe.hi) * Scalar(0.5);
  return out;
}

// Exact centroid from precomputed segment moments and a prepared output.
// Zero total area → universe midpoint (docs/model.md). kSegments = 3 leaves out segment 3,
// for moments whose segment 3 is +0 (segment_moments_lower_half): its terms, W·(+0) and
// W·(p·(+0) + W·(+0)) with a finite width W ≥ 0 and a finite peak p, are +0, and the sums
// they would be added to start at +0 and are never −0, so leaving them out changes no bit.
// (A NaN peak makes the width of segment 2 or lower NaN too: NaN area either way.)
// The area's sum starts at its first term rather than at +0 + that term: a width ≥ +0 times
// an area ≥ +0, neither of them ever −0, is never −0 (an underflow gives +0), and adding a
// value that is not −0 to +0 gives its bits. The moment's sum keeps its +0: with a negative
// peak its terms can be −0 (W = +0, or a product that underflows, e.g. peaks within 1e-176
// of lo = −1e-160), and a sum of only −0 terms would then end at −0 instead of +0 with an
// area > 0 (tests/fuzzy_scheduler_test.cpp has that case). ceres::Jet takes the general path
// (kSegments = 4), which keeps +0 + term for the area too, so a Jet's derivative parts keep
// their bits, −0 included.
template <int kSegments = 4, typename Scalar>
inline Scalar centroid_from_prepared(const SegmentMoments<Scalar>& m, const PreparedOutput<Scalar>& out) {
  static_assert(kSegments == 3 || kSegments == 4, "the centroid sums segments 0-2 or 0-3");
  Scalar area = out.width[0] * m.area[0], moment(0);
  if constexpr (kSegments == 4) area = Scalar(0) + area;
  moment += out.width[0] * (out.point[0] * m.area[0] + out.width[0] * m.moment[0]);
  for (int k = 1; k < kSegments; ++k) {
    area += out.width[k] * m.area[k];
    moment += out.width[k] * (out.point[k] * m.area[k] + out.width[k] * m.moment[k]);
  }
  // (Both sides are computed; with area = 0 the quotient is inf/NaN and not selected.)
  const auto fired = Scalar(0) < area;
  // ceres::Jet divides by multiplying with the reciprocal; doing the same here keeps the
  // double and the Jet rollouts bit-identical (a 1-ulp difference is amplified by the
  // chattering band, docs/indices.md).
  return select(fired, moment * (Scalar(1) / area), out.midpoint);
}

// Exact centroid from precomputed segment moments; peaks in any order.
template <typename Scalar>
inline Scalar centroid_from_moments(const SegmentMoments<Scalar>& m,
                                    const std::array<Scalar, 3>& peaks, const Scalar& lo,
                                    const Scalar& hi) {
  return centroid_from_prepared(m, prepare_output(peaks, Universe<Scalar>{lo, hi}));
}

// Exact centroid of max(min(w_L, Low), min(w_M, Med), min(w_H, High)) over [lo, hi].
template <typename Scalar>
inline Scalar centroid_exact(const std::array<Scalar, 3>& peaks, const Scalar& lo,
                             const Scalar& hi, const FiringStrengths<Scalar>& w) {
  return centroid_from_moments(segment_moments(w), peaks, lo, hi);
}

// Reference mode (docs/model.md): n_points evenly spaced samples over [lo, hi] including both
// ends, centroid = Σ y μ(y) / Σ μ(y) (MATLAB's defuzz over a 101-point grid by default).
// Memberships use the point convention of tri_ (1 at a peak even on a vertical side).
// Same peak handling as centroid_from_moments; n_points < 2 behaves as 2.
template <typename Scalar>
inline Scalar centroid_sampled(const std::array<Scalar, 3>& peaks, const Scalar& lo,
                               const Scalar& hi, const FiringStrengths<Scalar>& w,
                               int n_points = 101) {
  using namespace fuzzy_detail;
  if (n_points < 2) n_points = 2;
  Scalar c_low = clamp_(peaks[0], lo, hi), c_med = clamp_(peaks[1], lo, hi),
         c_high = clamp_(peaks[2], lo, hi);
  sort3_(c_low, c_med, c_high);
  const Scalar step = (hi - lo) / Scalar(n_points - 1);
  Scalar sum_mu(0), sum_y_mu(0);
  for (int i = 0; i < n_points; ++i) {
    // The last point is hi exactly (no accumulated rounding past the universe).
    const Scalar y = (i == n_points - 1) ? hi : lo + Scalar(i) * step;
    const Scalar mu = max_(max_(min_(w.low, tri_(y, lo, c_low, c_med)),
                                min_(w.med, tri_(y, c_low, c_med, c_high))),
                           min_(w.high, tri_(y, c_med, c_high, hi)));
    sum_mu += mu;
    sum_y_mu += y * mu;
  }
  if (!(Scalar(0) < sum_mu)) return (lo + hi) * Scalar(0.5);
  return sum_y_mu / sum_mu;
}

// Both scheduled gains of one channel.
template <typename Scalar>
struct ChannelSchedule {
  Scalar lambda;
  Scalar k;
};

// Both outputs' centroids from one channel's segment moments (kSegments as in
// centroid_from_prepared).
template <int kSegments, typename Scalar>
inline ChannelSchedule<Scalar> both_centroids(const SegmentMoments<Scalar>& m, const PreparedOutput<Scalar>& lambda,
                                              const PreparedOutput<Scalar>& k) {
  return {centroid_from_prepared<kSegments>(m, lambda), centroid_from_prepared<kSegments>(m, k)};
}

// One firing, both outputs (prepared by prepare_output), by the general formulas.
template <typename Scalar>
inline ChannelSchedule<Scalar> schedule_general(const Scalar& a, const Scalar& b, const PreparedOutput<Scalar>& lambda,
                                                const PreparedOutput<Scalar>& k) {
  return both_centroids<4>(segment_moments(fire(a, b)), lambda, k);
}

// The same for inputs in the lower half (inputs_in_lower_half; the note at the top): the
// same bits with about a third fewer operations.
template <typename Scalar>
inline ChannelSchedule<Scalar> schedule_lower_half(const Scalar& a, const Scalar& b,
                                                   const PreparedOutput<Scalar>& lambda,
                                                   const PreparedOutput<Scalar>& k) {
  return both_centroids<3>(segment_moments_lower_half(fire_lower_half(a, b)), lambda, k);
}

// One channel's firing, both outputs prepared. The lower-half test needs no clamp before it:
// it is true only for inputs in [+0, ½], which clamping leaves as they are, and the general
// path clamps in fire().
template <typename Scalar>
inline ChannelSchedule<Scalar> schedule_prepared(const Scalar& a, const Scalar& b,
                                                 const PreparedOutput<Scalar>& lambda,
                                                 const PreparedOutput<Scalar>& k) {
  if (inputs_in_lower_half(a, b)) return schedule_lower_half(a, b, lambda, k);
  return schedule_general(a, b, lambda, k);
}

// The FSMC's per-step call: every channel's schedule_prepared, the same bits. When all the
// channels are in the lower half, the work is laid out phase by phase across them (every
// firing, every channel's moments, then the λ centroids, then the k centroids), so the
// out-of-order core has the channels' independent chains side by side rather than one
// channel's long chain at a time: about 5 % of a 16-lane FSMC rollout on the 2-core EPYC.
template <typename Scalar, std::size_t kChannels>
inline std::array<ChannelSchedule<Scalar>, kChannels> schedule_channels(
    const std::array<Scalar, kChannels>& a, const std::array<Scalar, kChannels>& b,
    const std::array<PreparedOutput<Scalar>, kChannels>& lambda, const std::array<PreparedOutput<Scalar>, kChannels>& k) {
  std::array<ChannelSchedule<Scalar>, kChannels> out;
  std::array<bool, kChannels> in_lower_half;  // each channel tested once
  bool all_in_lower_half = true;
  for (std::size_t c = 0; c < kChannels; ++c) {
    in_lower_half[c] = inputs_in_lower_half(a[c], b[c]);
    all_in_lower_half = all_in_lower_half && in_lower_half[c];
  }
  if (!all_in_lower_half) {  // schedule_prepared's choice, channel by channel
    for (std::size_t c = 0; c < kChannels; ++c)
      out[c] = in_lower_half[c] ? schedule_lower_half(a[c], b[c], lambda[c], k[c])
                                : schedule_general(a[c], b[c], lambda[c], k[c]);
    return out;
  }
  std::array<FiringStrengths<Scalar>, kChannels> w;
  for (std::size_t c = 0; c < kChannels; ++c) w[c] = fire_lower_half(a[c], b[c]);
  std::array<SegmentMoments<Scalar>, kChannels> m;
  for (std::size_t c = 0; c < kChannels; ++c) m[c] = segment_moments_lower_half(w[c]);
  for (std::size_t c = 0; c < kChannels; ++c) out[c].lambda = centroid_from_prepared<3>(m[c], lambda[c]);
  for (std::size_t c = 0; c < kChannels; ++c) out[c].k = centroid_from_prepared<3>(m[c], k[c]);
  return out;
}

// docs/model.md per-channel scheduler: one firing (same antecedents) feeds both outputs.
template <typename Scalar>
inline ChannelSchedule<Scalar> schedule(const Scalar& a, const Scalar& b,
                                        const std::array<Scalar, 3>& lambda_peaks,
                                        const std::array<Scalar, 3>& k_peaks,
                                        const Universe<Scalar>& lambda_universe,
                                        const Universe<Scalar>& k_universe) {
  return schedule_prepared(a, b, prepare_output(lambda_peaks, lambda_universe), prepare_output(k_peaks, k_universe));
}

// The same with the sampled reference centroid.
template <typename Scalar>
inline ChannelSchedule<Scalar> schedule_sampled(const Scalar& a, const Scalar& b,
                                                const std::array<Scalar, 3>& lambda_peaks,
                                                const std::array<Scalar, 3>& k_peaks,
                                                const Universe<Scalar>& lambda_universe,
                                                const Universe<Scalar>& k_universe,
                                                int n_points = 101) {
  const FiringStrengths<Scalar> w = fire(a, b);
  return {centroid_sampled(lambda_peaks, lambda_universe.lo, lambda_universe.hi, w, n_points),
          centroid_sampled(k_peaks, k_universe.lo, k_universe.hi, w, n_points)};
}

}  // namespace auvtune
