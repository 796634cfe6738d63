// A pack of N doubles advanced in lockstep: the scalar type of the batched rollout
// (closed_loop/batch_rollout.hpp). Lane l of every value belongs to rollout l of the batch.
//
// Every operation is the IEEE double operation applied lane by lane (+, −, ×, /, sqrt,
// |·|, comparisons, blends), so lane l computes exactly the bits that the same template
// instantiated with S = double computes for rollout l: nothing here reassociates, fuses
// (the build has -ffp-contract=off -mno-fma) or approximates.
//
// Storage: N doubles, contiguous, as N/W chunks of W = 8 (N ≥ 16, N a multiple of 8), 4, 2
// or 1 lanes, each chunk a GCC vector-extension value (one zmm register for W = 8 where the
// calling function is compiled for AVX-512, else GCC splits it; one ymm register for W = 4).
// The operators are written on the chunks rather than as per-lane loops left to the
// auto-vectoriser: GCC 12's SLP pass vectorised the per-lane loops only partly (scalar
// compares and shuffles in the blends) and is the pass that forms vfmaddsub (see
// CMakeLists.txt); on chunks the vector code is explicit. Lane access: x[l], x.set(l, v), lane_of(), set_lane().
//
// Comparisons return a LaneMask<N> (all-ones / all-zeros per lane). Code shared with the
// scalar types branches on S comparisons only through select(mask, a, b)
// (plant/scalar_math.hpp has the bool overload), so sign(), saturate_unit() and the
// actuator clamp are written once for double, ceres::Jet and Lanes. The one exception is
// sin_cos_kernel's shortcut, taken for a pack only when its condition holds on every lane
// (below_reduction_bound), and giving each lane the bits either branch gives.
//
// A controller whose once-per-step work has data-dependent control flow (the FSMC gain
// scheduler) can run that part lane by lane on doubles with lane_of()/set_lane() under
// `if constexpr (IsLanes<S>::value)`; the result is the scalar code's by construction.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "plant/scalar_math.hpp"

namespace auvtune {

namespace lanes_detail {

// Lanes are stored as K chunks of W doubles, each chunk a GCC vector-extension value (zmm
// for W = 8 under AVX-512, ymm for W = 4 with AVX, xmm for W = 2). Operators are written on
// the chunks, so the vector code does not depend on the auto-vectoriser (whose SLP pass also
// forms fused vfmaddsub from scalar code, see CMakeLists.txt).
template <int N>
constexpr int chunk_width() {
  return (N >= 16 && N % 8 == 0) ? 8 : (N % 4 == 0 ? 4 : (N % 2 == 0 ? 2 : 1));
}
typedef double F64x8 __attribute__((vector_size(64)));
typedef std::int64_t I64x8 __attribute__((vector_size(64)));
typedef double F64x4 __attribute__((vector_size(32)));
typedef std::int64_t I64x4 __attribute__((vector_size(32)));
typedef double F64x2 __attribute__((vector_size(16)));
typedef std::int64_t I64x2 __attribute__((vector_size(16)));

template <int W>
struct ChunkTypes;
template <>
struct ChunkTypes<8> {
  using F = F64x8;
  using I = I64x8;
};
template <>
struct ChunkTypes<4> {
  using F = F64x4;
  using I = I64x4;
};
template <>
struct ChunkTypes<2> {
  using F = F64x2;
  using I = I64x2;
};
template <>
struct ChunkTypes<1> {  // odd widths: plain scalars
  using F = double;
  using I = std::int64_t;
};

}  // namespace lanes_detail

// Per-lane truth values: all bits set (-1) = true, 0 = false.
template <int N>
struct LaneMask {
  static_assert(N >= 1, "a lane pack has at least one lane");
  static constexpr int kW = lanes_detail::chunk_width<N>();
  static constexpr int kK = N / kW;
  using Chunk = typename lanes_detail::ChunkTypes<kW>::I;
  Chunk c[kK];

  static LaneMask all(bool value) {
    LaneMask r;
    for (int k = 0; k < kK; ++k) r.c[k] = Chunk{} - (value ? 1 : 0);
    return r;
  }
  static LaneMask first(int count) {  // lanes 0..count−1 true
    LaneMask r;
    for (int l = 0; l < N; ++l) r.set(l, l < count);
    return r;
  }
  bool operator[](int l) const { return lane_bits(l) != 0; }
  void set(int l, bool value) {
    if constexpr (kW == 1) c[l] = value ? -1 : 0;
    else c[l / kW][l % kW] = value ? -1 : 0;
  }

 private:
  std::int64_t lane_bits(int l) const {
    if constexpr (kW == 1) return c[l];
    else return c[l / kW][l % kW];
  }
};

template <int N>
struct Lanes {
  static_assert(N >= 1, "a lane pack has at least one lane");
  static constexpr int kWidth = N;
  static constexpr int kW = lanes_detail::chunk_width<N>();
  static constexpr int kK = N / kW;
  using Chunk = typename lanes_detail::ChunkTypes<kW>::F;
  Chunk c[kK];

  Lanes() = default;  // uninitialised, like double
  // Broadcast: S(1.0), S(p.ref.pose[i]) in the shared templates put a constant in every lane.
  // +0 + x gives +0 for x = −0 (double would keep −0). The forms that keep it (x − 0, 1·x,
  // lane by lane) made GCC 12 compile both 16-lane kernels into far more broadcasts and
  // stack moves, 3–3.9× slower (README, "The routes that were left, measured"). The
  // lane-versus-scalar tests agree bit for bit on every scenario they run.
  explicit Lanes(double x) {
    for (int k = 0; k < kK; ++k) c[k] = Chunk{} + x;
  }

  double operator[](int l) const {
    if constexpr (kW == 1) return c[l];
    else return c[l / kW][l % kW];
  }
  void set(int l, double x) {
    if constexpr (kW == 1) c[l] = x;
    else c[l / kW][l % kW] = x;
  }

  Lanes& operator+=(const Lanes& b) {
    for (int k = 0; k < kK; ++k) c[k] += b.c[k];
    return *this;
  }
  Lanes& operator-=(const Lanes& b) {
    for (int k = 0; k < kK; ++k) c[k] -= b.c[k];
    return *this;
  }
  Lanes& operator*=(const Lanes& b) {
    for (int k = 0; k < kK; ++k) c[k] *= b.c[k];
    return *this;
  }
  Lanes& operator/=(const Lanes& b) {
    for (int k = 0; k < kK; ++k) c[k] /= b.c[k];
    return *this;
  }
};

template <typename S>
struct IsLanes : std::false_type {};
template <int N>
struct IsLanes<Lanes<N>> : std::true_type {};

// ---- arithmetic -----------------------------------------------------------------------
#define AUVTUNE_LANES_BINARY(op)                                          \
  template <int N>                                                        \
  inline Lanes<N> operator op(const Lanes<N>& a, const Lanes<N>& b) {     \
    Lanes<N> r;                                                           \
    for (int k = 0; k < Lanes<N>::kK; ++k) r.c[k] = a.c[k] op b.c[k];     \
    return r;                                                             \
  }
AUVTUNE_LANES_BINARY(+)
AUVTUNE_LANES_BINARY(-)
AUVTUNE_LANES_BINARY(*)
AUVTUNE_LANES_BINARY(/)
#undef AUVTUNE_LANES_BINARY

template <int N>
inline Lanes<N> operator-(const Lanes<N>& a) {
  Lanes<N> r;
  for (int k = 0; k < Lanes<N>::kK; ++k) r.c[k] = -a.c[k];
  return r;
}
template <int N>
inline Lanes<N> operator+(const Lanes<N>& a) {
  return a;
}

// ---- comparisons and masks ------------------------------------------------------------
// A vector comparison yields -1 / 0 per lane; for scalar chunks the bool is widened.
#define AUVTUNE_LANES_COMPARE(op)                                                   \
  template <int N>                                                                  \
  inline LaneMask<N> operator op(const Lanes<N>& a, const Lanes<N>& b) {            \
    LaneMask<N> r;                                                                  \
    for (int k = 0; k < Lanes<N>::kK; ++k) {                                        \
      if constexpr (Lanes<N>::kW == 1) r.c[k] = a.c[k] op b.c[k] ? -1 : 0;          \
      else r.c[k] = a.c[k] op b.c[k];                                               \
    }                                                                               \
    return r;                                                                       \
  }
AUVTUNE_LANES_COMPARE(<)
AUVTUNE_LANES_COMPARE(<=)
AUVTUNE_LANES_COMPARE(>)
AUVTUNE_LANES_COMPARE(>=)
AUVTUNE_LANES_COMPARE(==)
AUVTUNE_LANES_COMPARE(!=)
#undef AUVTUNE_LANES_COMPARE

template <int N>
inline LaneMask<N> operator&(const LaneMask<N>& a, const LaneMask<N>& b) {
  LaneMask<N> r;
  for (int k = 0; k < LaneMask<N>::kK; ++k) r.c[k] = a.c[k] & b.c[k];
  return r;
}
template <int N>
inline LaneMask<N> operator|(const LaneMask<N>& a, const LaneMask<N>& b) {
  LaneMask<N> r;
  for (int k = 0; k < LaneMask<N>::kK; ++k) r.c[k] = a.c[k] | b.c[k];
  return r;
}
template <int N>
inline LaneMask<N> operator!(const LaneMask<N>& a) {
  LaneMask<N> r;
  for (int k = 0; k < LaneMask<N>::kK; ++k) r.c[k] = ~a.c[k];
  return r;
}

namespace lanes_detail {
// Whether every lane of a mask chunk is true (kAll) or any lane is, read from the lanes' sign
// bits with one vmovmskpd: every mask lane is all ones or all zeros (comparisons, the >> 63
// of is_finite and the like, set(), and the logical operators above all keep it so). GCC 12
// reduces a vector chunk with | or & one lane at a time otherwise (a vmovq or vpextrq and an
// integer op per lane: about 9 instructions for a ymm chunk, about 20 for a zmm one in the
// AVX-512 kernel), at each such test of every step. An 8-wide chunk is folded to 4 lanes
// first (its two halves & or |), which is valid with or without AVX-512 in the calling
// function.
template <bool kAll, typename I>
inline bool lanes_true(const I& x) {
  if constexpr (std::is_same_v<I, std::int64_t>) {
    return x != 0;
#if defined(__AVX__)
  } else if constexpr (std::is_same_v<I, I64x8>) {
    const I64x4 lo = __builtin_shufflevector(x, x, 0, 1, 2, 3), hi = __builtin_shufflevector(x, x, 4, 5, 6, 7);
    if constexpr (kAll) return lanes_true<kAll>(lo & hi);
    else return lanes_true<kAll>(lo | hi);
  } else if constexpr (std::is_same_v<I, I64x4>) {
    const int signs = __builtin_ia32_movmskpd256(reinterpret_cast<F64x4>(x));
    return kAll ? signs == 0xf : signs != 0;
#endif
#if defined(__SSE2__)
  } else if constexpr (std::is_same_v<I, I64x2>) {
    const int signs = __builtin_ia32_movmskpd(reinterpret_cast<F64x2>(x));
    return kAll ? signs == 0x3 : signs != 0;
#endif
  } else {
    std::int64_t r = kAll ? -1 : 0;
    for (int l = 0; l < static_cast<int>(sizeof(I) / sizeof(std::int64_t)); ++l) r = kAll ? (r & x[l]) : (r | x[l]);
    return r != 0;
  }
}
}  // namespace lanes_detail

// any_lane / all_lanes reduce the chunks with | / & first (K − 1 vector operations), then the
// one chunk that is left (lanes_detail::lanes_true).
template <int N>
inline bool any_lane(const LaneMask<N>& a) {
  typename LaneMask<N>::Chunk any = a.c[0];
  for (int k = 1; k < LaneMask<N>::kK; ++k) any = any | a.c[k];
  return lanes_detail::lanes_true<false>(any);
}
template <int N>
inline bool all_lanes(const LaneMask<N>& a) {
  typename LaneMask<N>::Chunk all = a.c[0];
  for (int k = 1; k < LaneMask<N>::kK; ++k) all = all & a.c[k];
  return lanes_detail::lanes_true<true>(all);
}

// select(c, a, b)[l] = c[l] ? a[l] : b[l] — the lane form of scalar_math.hpp's select()
// (a blend: no arithmetic, so no rounding).
template <int N>
inline Lanes<N> select(const LaneMask<N>& c, const Lanes<N>& a, const Lanes<N>& b) {
  Lanes<N> r;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) r.c[k] = c.c[k] ? a.c[k] : b.c[k];
    else r.c[k] = c.c[k] != 0 ? a.c[k] : b.c[k];
  }
  return r;
}

// ---- elementary functions (found by ADL from scalar_math.hpp's abs_of / sqrt_of) ------
// |x| clears the sign bit, exactly what std::fabs does.
template <int N>
inline Lanes<N> abs(const Lanes<N>& a) {
  Lanes<N> r;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) {
      r.c[k] = std::fabs(a.c[k]);
    } else {
      using I = typename LaneMask<N>::Chunk;
      using F = typename Lanes<N>::Chunk;
      r.c[k] = reinterpret_cast<F>(reinterpret_cast<I>(a.c[k]) & (I{} + 0x7fffffffffffffffLL));
    }
  }
  return r;
}
// Correctly rounded per lane (IEEE sqrt: vsqrtpd here, vsqrtsd in the scalar path).
template <int N>
inline Lanes<N> sqrt(const Lanes<N>& a) {
  Lanes<N> r;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) {
      r.c[k] = std::sqrt(a.c[k]);
#if defined(__AVX__)
    } else if constexpr (Lanes<N>::kW == 4) {
      r.c[k] = __builtin_ia32_sqrtpd256(a.c[k]);
    } else if constexpr (Lanes<N>::kW == 8) {
      // Two 256-bit square roots: valid with or without AVX-512 in the calling function
      // (the 8-wide chunk serves the AVX-512 rollout, rollout_wide_with in batch_rollout.hpp).
      using lanes_detail::F64x4;
      const F64x4 lo = __builtin_ia32_sqrtpd256(__builtin_shufflevector(a.c[k], a.c[k], 0, 1, 2, 3));
      const F64x4 hi = __builtin_ia32_sqrtpd256(__builtin_shufflevector(a.c[k], a.c[k], 4, 5, 6, 7));
      r.c[k] = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
#endif
#if defined(__SSE2__)
    } else if constexpr (Lanes<N>::kW == 2) {
      r.c[k] = __builtin_ia32_sqrtpd(a.c[k]);
#endif
    } else {
      for (int l = 0; l < Lanes<N>::kW; ++l) r.c[k][l] = std::sqrt(a.c[k][l]);
    }
  }
  return r;
}

// The lane form of scalar_math.hpp's is_finite (a mask, not a bool): finite iff the
// exponent field is not all ones, exactly std::isfinite. Written as integer arithmetic,
// not as a comparison: e = bits & exponent mask lies in [0, mask], and e − mask is negative
// (its arithmetic shift by 63 all ones) iff e < mask. GCC 12 turns a 512-bit vector
// comparison whose result is kept as a mask (not consumed by a blend) into one scalar
// compare per lane; this check, once per state value and step, was a fifth of the 16-lane
// SMC kernel's time.
template <int N>
inline LaneMask<N> is_finite(const Lanes<N>& a) {
  LaneMask<N> r;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) {
      r.c[k] = std::isfinite(a.c[k]) ? -1 : 0;
    } else {
      using I = typename LaneMask<N>::Chunk;
      const I exponent = I{} + 0x7ff0000000000000LL;
      r.c[k] = ((reinterpret_cast<I>(a.c[k]) & exponent) - exponent) >> 63;
    }
  }
  return r;
}

// Whether every lane's |x| is below kSinCosNoReductionBound (NaN: no), for sin_cos_kernel
// (plant/scalar_math.hpp). For x ≥ 0 the order of the bit patterns as integers is the order
// of the values, with NaN and ∞ above every finite value; so |x| < bound iff
// bits(|x|) − bits(bound) is negative, integer arithmetic as in is_finite.
template <int N>
inline bool below_reduction_bound(const Lanes<N>& x) {
  LaneMask<N> below;
  for (int k = 0; k < Lanes<N>::kK; ++k) {
    if constexpr (Lanes<N>::kW == 1) {
      below.c[k] = below_reduction_bound(x.c[k]) ? -1 : 0;
    } else {
      using I = typename LaneMask<N>::Chunk;
      const std::int64_t bound_bits = std::bit_cast<std::int64_t>(kSinCosNoReductionBound);
      const I magnitude = reinterpret_cast<I>(x.c[k]) & (I{} + 0x7fffffffffffffffLL);
      below.c[k] = (magnitude - bound_bits) >> 63;
    }
  }
  return all_lanes(below);
}

// ---- lane access ----------------------------------------------------------------------
template <int N>
inline double lane_of(const Lanes<N>& a, int l) {
  return a[l];
}
template <int N>
inline void set_lane(Lanes<N>* a, int l, double x) {
  a->set(l, x);
}

}  // namespace auvtune

namespace Eigen {

// Lets Eigen::Matrix<Lanes<N>, R, C> hold lane packs. Eigen never vectorises a custom
// scalar itself (no packet traits): every coefficient operation is a Lanes operator, and
// the lanes are the vector dimension.
template <int N>
struct NumTraits<auvtune::Lanes<N>> : GenericNumTraits<double> {
  using Real = auvtune::Lanes<N>;
  using NonInteger = auvtune::Lanes<N>;
  using Nested = auvtune::Lanes<N>;
  using Literal = auvtune::Lanes<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = N,
    AddCost = N,
    MulCost = N
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static Real infinity() { return Real(std::numeric_limits<double>::infinity()); }
  static Real quiet_NaN() { return Real(std::numeric_limits<double>::quiet_NaN()); }
};

}  // namespace Eigen
