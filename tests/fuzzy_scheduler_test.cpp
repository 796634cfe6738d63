// Tests of the FSMC Mamdani gain scheduler (docs/model.md), controllers/fuzzy_scheduler.hpp.
//
// The reference is an independent library: fuzzylite 6 with the same inputs, rules and
// operators, its integral Centroid at a high resolution. Plus: the sampled reference mode
// against a straightforward re-implementation, convergence of the sampled mode to the exact
// centroid, convexity, closed-form single-term cases, monotonicity and an autodiff check.
#include "objectives/jet_scalar.hpp"
#include "controllers/fuzzy_scheduler.hpp"
#include "controllers/fsmc_lanes.hpp"
#include "tests/bit_pattern.hpp"


#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace auvtune {
namespace {

using Peaks = std::array<double, 3>;

// ----------------------------------------------------------------------------------
// The docs/model.md system in fuzzylite: inputs a, b; one output y with terms L, M, H.
// ----------------------------------------------------------------------------------
class FuzzyliteScheduler {
 public:
  explicit FuzzyliteScheduler(int resolution) {
    a_ = new fl::InputVariable("a", 0.0, 1.0);
    b_ = new fl::InputVariable("b", 0.0, 1.0);
    for (fl::InputVariable* in : {a_, b_}) {
      in->addTerm(new fl::Triangle("L", 0.0, 0.0, 0.5));
      in->addTerm(new fl::Triangle("M", 0.0, 0.5, 1.0));
      in->addTerm(new fl::Triangle("H", 0.5, 1.0, 1.0));
      engine_.addInputVariable(in);
    }
    y_ = new fl::OutputVariable("y", 0.0, 1.0);
    low_ = new fl::Triangle("L", 0.0, 0.25, 0.5);
    med_ = new fl::Triangle("M", 0.25, 0.5, 0.75);
    high_ = new fl::Triangle("H", 0.5, 0.75, 1.0);
    y_->addTerm(low_);
    y_->addTerm(med_);
    y_->addTerm(high_);
    y_->setAggregation(new fl::Maximum);
    y_->setDefuzzifier(new fl::Centroid(resolution));
    y_->setDefaultValue(0.5);
    y_->setLockPreviousValue(false);
    engine_.addOutputVariable(y_);

    auto* rules = new fl::RuleBlock("rules");
    rules->setConjunction(new fl::Minimum);
    rules->setDisjunction(new fl::Maximum);
    rules->setImplication(new fl::Minimum);
    rules->setActivation(new fl::General);
    // docs/model.md rule table.
    for (const char* text : {"if a is L and b is L then y is L", "if a is L and b is M then y is L",
                             "if a is L and b is H then y is M", "if a is M and b is L then y is M",
                             "if a is M and b is M then y is M", "if a is M and b is H then y is H",
                             "if a is H and b is L then y is H", "if a is H and b is M then y is H",
                             "if a is H and b is H then y is H"}) {
      rules->addRule(fl::Rule::parse(text, &engine_));
    }
    engine_.addRuleBlock(rules);
    std::string status;
    if (!engine_.isReady(&status)) throw std::runtime_error("fuzzylite engine: " + status);
  }

  // Peaks must be sorted; the output default value is the universe midpoint (docs/model.md).
  double evaluate(double a, double b, const Peaks& sorted, double lo, double hi) {
    y_->setRange(lo, hi);
    y_->setDefaultValue(0.5 * (lo + hi));
    set_vertices(low_, lo, sorted[0], sorted[1]);
    set_vertices(med_, sorted[0], sorted[1], sorted[2]);
    set_vertices(high_, sorted[1], sorted[2], hi);
    a_->setValue(a);
    b_->setValue(b);
    engine_.process();
    return y_->getValue();
  }

  // Aggregated activation degree of each consequent term after evaluate().
  FiringStrengths<double> degrees() const {
    const fl::Aggregated* out = y_->fuzzyOutput();
    return {out->activationDegree(low_), out->activationDegree(med_),
            out->activationDegree(high_)};
  }

 private:
  static void set_vertices(fl::Triangle* t, double a, double b, double c) {
    t->setVertexA(a);
    t->setVertexB(b);
    t->setVertexC(c);
  }

  fl::Engine engine_;
  fl::InputVariable* a_;
  fl::InputVariable* b_;
  fl::OutputVariable* y_;
  fl::Triangle* low_;
  fl::Triangle* med_;
  fl::Triangle* high_;
};

// ----------------------------------------------------------------------------------
// Random cases, with the degenerate output terms the tuner can produce.
// ----------------------------------------------------------------------------------
struct Case {
  double a, b, lo, hi;
  Peaks peaks;   // as handed to the scheduler (any order)
  Peaks sorted;  // ascending
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c{};
  // Inputs: mostly uniform, sometimes on the input terms' vertices (plateaus, ties).
  const double grid[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  c.a = unit(rng) < 0.15 ? grid[rng() % 5] : unit(rng);
  c.b = unit(rng) < 0.15 ? grid[rng() % 5] : unit(rng);
  // Universe: the documented λ and k universes, or a random one (range ≥ 1, see the tolerance).
  switch (rng() % 4) {
    case 0: c.lo = 0.1; c.hi = 10.0; break;
    case 1: c.lo = 0.1; c.hi = 150.0; break;
    default:
      c.lo = -10.0 + 20.0 * unit(rng);
      c.hi = c.lo + 1.0 + 199.0 * unit(rng);
  }
  auto in_universe = [&] { return c.lo + (c.hi - c.lo) * unit(rng); };
  Peaks p = {in_universe(), in_universe(), in_universe()};
  switch (rng() % 10) {
    case 0: case 1: case 2: break;                           // generic
    case 3: p[1] = p[0]; break;                              // two coincide
    case 4: p[1] = p[0]; p[2] = p[0]; break;                 // all three equal
    case 5: p[0] = c.lo; break;                              // a peak on lo
    case 6: p[2] = c.hi; break;                              // a peak on hi
    case 7: p[0] = c.lo; p[2] = c.hi; break;                 // both edges
    case 8: p[0] = p[1] = p[2] = (rng() % 2 ? c.lo : c.hi); break;  // all on an edge
    case 9: p[0] = p[1] = c.lo; p[2] = c.hi; break;          // two on lo, one on hi
  }
  c.sorted = p;
  std::sort(c.sorted.begin(), c.sorted.end());
  std::shuffle(p.begin(), p.end(), rng);
  c.peaks = p;
  return c;
}

// Exact area ∫μ dy of the aggregate, from the same segment decomposition (used only to
// size tolerances and to recognise zero-area cases).
double area_of(const Peaks& sorted, double lo, double hi, const FiringStrengths<double>& w) {
  const SegmentMoments<double> m = segment_moments(w);
  const double p[5] = {lo, sorted[0], sorted[1], sorted[2], hi};
  double area = 0;
  for (int k = 0; k < 4; ++k) area += (p[k + 1] - p[k]) * m.area[k];
  return area;
}
double exact_area(const Case& c) { return area_of(c.sorted, c.lo, c.hi, fire(c.a, c.b)); }

// Tolerance for fuzzylite's Centroid at resolution R versus the exact centroid c.
//
// fuzzylite computes c_R = Σ x_i μ(x_i) / Σ μ(x_i), x_i = lo + (i + ½) dx, dx = range / R:
// the midpoint rule on R cells. Write the error as
//   c_R − c = [Σ (x_i − c) μ(x_i) dx − ∫ (y − c) μ dy] / A_R          (∫ (y − c) μ dy = 0),
// with A_R = Σ μ(x_i) dx, and split the cells into two kinds:
//  * cells where μ is linear: f = (y − c) μ is quadratic, f'' = 2 μ', and the midpoint rule
//    errs by dx³ f''/24 = dx³ μ'/12 per cell; summed, ≤ dx²/12 · TV(μ). μ has at most six
//    monotone pieces (rise on [lo,c_L]; fall-then-rise on [c_L,c_M] and on [c_M,c_H]; fall
//    on [c_H,hi]) plus jumps at vertical sides, so TV(μ) ≤ 8: ≤ 8 dx²/12. On these cells the
//    midpoint rule is exact for ∫ μ.
//  * cells containing a breakpoint of μ (kink or jump): there |f(x_i) dx − ∫_cell f| ≤
//    dx · osc_cell(f) ≤ dx (dx/2 + range), since 0 ≤ μ ≤ 1 and |y − c| ≤ range; and the
//    error of ∫ μ is ≤ dx. Interior breakpoints: the 3 peaks, one clip kink on each edge
//    segment, and on each inner segment the crossing plus at most one kink of each side:
//    N_b ≤ 3 + 2 + 2·3 = 11. (fuzzylite's 1e-6 tolerance in Triangle::membership only
//    alters μ within 1e-6 of a vertex, i.e. inside those same cells as long as
//    dx/2 > 1e-6: range ≥ 1 and R = 100000 give dx/2 ≥ 5e-6.)
// Hence
//   |c_R − c| ≤ [N_b dx (range + dx/2) + 8 dx²/12] / (A − N_b dx),
// plus a floating-point allowance for summing R terms (1e-9 · range, generous). The bound
// is O(range²/(R · A)): the jumps of degenerate terms make it first order in dx. It is
// only meaningful when A > N_b dx; smaller areas are checked for being in the universe.
double fuzzylite_tolerance(double range, double area, int resolution) {
  const double dx = range / resolution;
  const double n_b = 11.0;
  const double denom = area - n_b * dx;
  if (denom <= 0) return INFINITY;
  return (n_b * dx * (range + 0.5 * dx) + 8.0 * dx * dx / 12.0) / denom + 1e-9 * range;
}

// ----------------------------------------------------------------------------------
// Firing strengths
// ----------------------------------------------------------------------------------
TEST(FuzzySchedulerFire, MatchesFuzzyliteActivationDegrees) {
  FuzzyliteScheduler fz(100);  // resolution irrelevant here
  std::mt19937_64 rng(7);
  for (int i = 0; i < 5000; ++i) {
    const Case c = random_case(rng);
    fz.evaluate(c.a, c.b, c.sorted, c.lo, c.hi);
    const FiringStrengths<double> ref = fz.degrees();
    const FiringStrengths<double> w = fire(c.a, c.b);
    ASSERT_NEAR(w.low, ref.low, 1e-12) << "a=" << c.a << " b=" << c.b;
    ASSERT_NEAR(w.med, ref.med, 1e-12) << "a=" << c.a << " b=" << c.b;
    ASSERT_NEAR(w.high, ref.high, 1e-12) << "a=" << c.a << " b=" << c.b;
  }
}

TEST(FuzzySchedulerFire, SomeRuleFiresAtLeastHalfOnTheUnitSquare) {
  // Low + Med + High = 1 on [0, 1] for each input, so the strongest rule fires ≥ ½: with
  // these input terms the "no rule fires" case cannot arise from a, b ∈ [0, 1].
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const FiringStrengths<double> w = fire(i / 200.0, j / 200.0);
      ASSERT_GE(std::max({w.low, w.med, w.high}), 0.5);
    }
  }
}

// ----------------------------------------------------------------------------------
// Exact centroid against fuzzylite
// ----------------------------------------------------------------------------------
TEST(FuzzySchedulerExact, MatchesFuzzyliteHighResolutionCentroid) {
  constexpr int kResolution = 100000;
  FuzzyliteScheduler fz(kResolution);
  std::mt19937_64 rng(20240601);
  int compared = 0, tiny_area = 0, fuzzylite_nan = 0;
  double worst_ratio = 0;  // max |error| / tolerance
  for (int i = 0; i < 2000; ++i) {
    const Case c = random_case(rng);
    const double exact = centroid_exact(c.peaks, c.lo, c.hi, fire(c.a, c.b));
    const double ref = fz.evaluate(c.a, c.b, c.sorted, c.lo, c.hi);
    ASSERT_TRUE(std::isfinite(exact));
    ASSERT_GE(exact, c.lo);
    ASSERT_LE(exact, c.hi);
    const double area = exact_area(c);
    const double tol = fuzzylite_tolerance(c.hi - c.lo, area, kResolution);
    if (!std::isfinite(tol)) {
      // Area (nearly) zero: e.g. all peaks on lo with only Low/Med firing. fuzzylite then
      // divides 0 by 0 (NaN: its default value is used only when no rule fires at all);
      // the scheduler returns the midpoint when the area is exactly zero.
      ++tiny_area;
      fuzzylite_nan += std::isnan(ref) ? 1 : 0;
      if (area == 0) {
        EXPECT_DOUBLE_EQ(exact, 0.5 * (c.lo + c.hi));
      }
      continue;
    }
    ASSERT_TRUE(std::isfinite(ref));
    ASSERT_NEAR(exact, ref, tol) << "case " << i << ": a=" << c.a << " b=" << c.b
                                 << " universe [" << c.lo << ", " << c.hi << "] peaks "
                                 << c.sorted[0] << " " << c.sorted[1] << " " << c.sorted[2];
    worst_ratio = std::max(worst_ratio, std::abs(exact - ref) / tol);
    ++compared;
  }
  EXPECT_GT(compared, 1800);
  RecordProperty("worst_error_over_tolerance", std::to_string(worst_ratio));
  std::printf("[ info ] compared %d cases; %d with ~zero area (fuzzylite NaN in %d); "
              "worst |err|/tol = %.3g\n", compared, tiny_area, fuzzylite_nan, worst_ratio);
}

TEST(FuzzySchedulerExact, NoRuleFiresGivesUniverseMidpoint) {
  // Not reachable from a, b ∈ [0, 1] (see above), so call the centroid directly.
  const FiringStrengths<double> none{0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(centroid_exact<double>({1.0, 4.0, 8.0}, 0.1, 10.0, none), 5.05);
  EXPECT_DOUBLE_EQ(centroid_sampled<double>({1.0, 4.0, 8.0}, 0.1, 10.0, none), 5.05);
  // fuzzylite with its default value set to the midpoint does the same when no rule fires,
  // which an input outside the input terms' support (a = 1.5) provokes there. (The scheduler
  // clamps a to [0, 1] instead, as the documented a = min(|s|/S, 1) is never above 1.)
  FuzzyliteScheduler fz(1000);
  EXPECT_DOUBLE_EQ(fz.evaluate(1.5, 0.3, {1.0, 4.0, 8.0}, 0.1, 10.0), 5.05);
  // Degenerate universe: zero area, midpoint, no NaN.
  EXPECT_DOUBLE_EQ(centroid_exact<double>({2.0, 2.0, 2.0}, 2.0, 2.0, fire(0.3, 0.9)), 2.0);
}

TEST(FuzzySchedulerExact, SingleFullyFiredTermGivesTriangleCentroid) {
  // With exactly one consequent at strength 1 the aggregate is that triangle, whose
  // centroid is (a + b + c)/3 — also for triangles with a vertical side. A triangle of
  // zero width (a spike) has zero area: the midpoint.
  const double lo = 0.1, hi = 150.0, mid = 0.5 * (lo + hi);
  auto expected = [&](double a, double b, double c) { return a < c ? (a + b + c) / 3 : mid; };
  for (const Peaks& p : {Peaks{10, 60, 120}, Peaks{0.1, 60, 150}, Peaks{30, 30, 30},
                         Peaks{0.1, 0.1, 150}, Peaks{150, 150, 150}, Peaks{0.1, 0.1, 0.1}}) {
    EXPECT_NEAR(centroid_exact(p, lo, hi, fire(0.0, 0.0)), expected(lo, p[0], p[1]), 1e-12);
    EXPECT_NEAR(centroid_exact(p, lo, hi, fire(0.5, 0.5)), expected(p[0], p[1], p[2]), 1e-12);
    EXPECT_NEAR(centroid_exact(p, lo, hi, fire(1.0, 1.0)), expected(p[1], p[2], hi), 1e-12);
  }
  // All peaks equal, all terms fully fired: the aggregate is tri(lo, c, hi).
  const FiringStrengths<double> all{1.0, 1.0, 1.0};
  EXPECT_NEAR(centroid_exact<double>({40, 40, 40}, lo, hi, all), (lo + 40 + hi) / 3, 1e-12);
}

TEST(FuzzySchedulerExact, FiniteAndInsideUniverseForEveryDegenerateCombination) {
  const double lo = -2.0, hi = 3.0;
  const double spots[] = {lo, -1.0, 0.5, 0.5, 2.0, hi};
  const double levels[] = {0.0, 0.2, 0.5, 0.8, 1.0};
  int n = 0;
  for (double p0 : spots)
    for (double p1 : spots)
      for (double p2 : spots)
        for (double wl : levels)
          for (double wm : levels)
            for (double wh : levels) {
              const double y = centroid_exact<double>({p0, p1, p2}, lo, hi, {wl, wm, wh});
              ASSERT_TRUE(std::isfinite(y));
              ASSERT_GE(y, lo);
              ASSERT_LE(y, hi);
              ++n;
            }
  EXPECT_EQ(n, 216 * 125);
}

TEST(FuzzySchedulerExact, MirrorSymmetry) {
  // Reflecting the peaks (y → lo + hi − y; the universe maps onto itself) and swapping the
  // Low/High strengths reflects the centroid.
  std::mt19937_64 rng(3);
  int skipped = 0;
  for (int i = 0; i < 2000; ++i) {
    const Case c = random_case(rng);
    const FiringStrengths<double> w = fire(c.a, c.b), w_mirror{w.high, w.med, w.low};
    const double s = c.lo + c.hi, range = c.hi - c.lo;
    const Peaks mirrored = {s - c.sorted[2], s - c.sorted[1], s - c.sorted[0]};
    // s − hi need not round to lo exactly: a zero-width term on an edge can turn into a
    // 1e-16-wide one, and "zero area → midpoint" is discontinuous in the limit of a
    // vanishing area (as in fuzzylite). Compare only where both areas are clearly non-zero.
    if (area_of(c.sorted, c.lo, c.hi, w) < 1e-9 * range ||
        area_of(mirrored, c.lo, c.hi, w_mirror) < 1e-9 * range) {
      ++skipped;
      continue;
    }
    const double y = centroid_exact(c.peaks, c.lo, c.hi, w);
    const double y_mirror = centroid_exact(mirrored, c.lo, c.hi, w_mirror);
    ASSERT_NEAR(s - y_mirror, y, 1e-10 * (range + std::abs(s))) << "case " << i;
  }
  EXPECT_LT(skipped, 200);
}

TEST(FuzzySchedulerExact, MonotoneAlongTheDiagonal) {
  // The rule table is monotone (a larger |s| or |ṡ| never selects a lower consequent);
  // with distinct peaks the scheduled gain grows along a = b.
  const Peaks lambda_peaks = {1.0, 4.0, 8.0}, k_peaks = {10.0, 60.0, 120.0};
  double prev_lambda = -1, prev_k = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double x = i / 1000.0;
    const ChannelSchedule<double> g =
        schedule(x, x, lambda_peaks, k_peaks, Universe<double>{0.1, 10.0},
                 Universe<double>{0.1, 150.0});
    ASSERT_GE(g.lambda, prev_lambda - 1e-12) << "x=" << x;
    ASSERT_GE(g.k, prev_k - 1e-12) << "x=" << x;
    prev_lambda = g.lambda;
    prev_k = g.k;
  }
  EXPECT_GT(prev_lambda, 5.0);
}

TEST(FuzzySchedulerExact, ScheduleSharesOneFiringForBothOutputs) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Case c = random_case(rng), d = random_case(rng);
    const ChannelSchedule<double> g = schedule(c.a, c.b, c.peaks, d.peaks,
                                               Universe<double>{c.lo, c.hi},
                                               Universe<double>{d.lo, d.hi});
    const FiringStrengths<double> w = fire(c.a, c.b);
    ASSERT_EQ(g.lambda, centroid_exact(c.peaks, c.lo, c.hi, w));
    ASSERT_EQ(g.k, centroid_exact(d.peaks, d.lo, d.hi, w));
    const ChannelSchedule<double> gs = schedule_sampled(
        c.a, c.b, c.peaks, d.peaks, Universe<double>{c.lo, c.hi}, Universe<double>{d.lo, d.hi});
    ASSERT_EQ(gs.lambda, centroid_sampled(c.peaks, c.lo, c.hi, w));
    ASSERT_EQ(gs.k, centroid_sampled(d.peaks, d.lo, d.hi, w));
  }
}

// ----------------------------------------------------------------------------------
// The lower half (a, b in [+0, 1/2]): a shorter path with the general path's bits
// ----------------------------------------------------------------------------------
using testing::bits;

// Inputs on the edges of the lower half and of the input terms' pieces, then uniform ones.
std::vector<double> lower_half_inputs(std::mt19937_64& rng) {
  std::vector<double> v = {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e-17, 0.1, 0.25,
                           0.3, std::nextafter(0.5, 0.0), 0.5};
  std::uniform_real_distribution<double> half(0.0, 0.5);
  for (int i = 0; i < 40; ++i) v.push_back(half(rng));
  return v;
}

TEST(FuzzySchedulerLowerHalf, SameBitsAsTheGeneralPath) {
  std::mt19937_64 rng(23);
  const std::vector<double> inputs = lower_half_inputs(rng);
  int cases = 0;
  for (int peak_set = 0; peak_set < 40; ++peak_set) {
    // random_case supplies peaks (generic, coincident, on an edge) and a universe, some with lo < 0.
    const Case c = random_case(rng), d = random_case(rng);
    const Universe<double> lu{c.lo, c.hi}, ku{d.lo, d.hi};
    const PreparedOutput<double> lambda_out = prepare_output(c.peaks, lu), k_out = prepare_output(d.peaks, ku);
    for (const double a : inputs)
      for (const double b : inputs) {
        ASSERT_TRUE(inputs_in_lower_half(a, b)) << a << " " << b;
        const FiringStrengths<double> w = fire(a, b), w_half = fire_lower_half(a, b);
        ASSERT_EQ(bits(w.low), bits(w_half.low)) << a << " " << b;
        ASSERT_EQ(bits(w.med), bits(w_half.med)) << a << " " << b;
        ASSERT_EQ(bits(w.high), bits(w_half.high)) << a << " " << b;
        const SegmentMoments<double> m = segment_moments(w), m_half = segment_moments_lower_half(w_half);
        for (int k = 0; k < 4; ++k) {
          ASSERT_EQ(bits(m.area[k]), bits(m_half.area[k])) << "segment " << k << " at " << a << " " << b;
          ASSERT_EQ(bits(m.moment[k]), bits(m_half.moment[k])) << "segment " << k << " at " << a << " " << b;
        }
        const ChannelSchedule<double> g = schedule_general(a, b, lambda_out, k_out);
        const ChannelSchedule<double> h = schedule_lower_half(a, b, lambda_out, k_out);
        ASSERT_EQ(bits(g.lambda), bits(h.lambda)) << a << " " << b << " peak set " << peak_set;
        ASSERT_EQ(bits(g.k), bits(h.k)) << a << " " << b << " peak set " << peak_set;
        // schedule_prepared takes the lower half here, and schedule() (which prepares the
        // peaks itself) is the same call.
        const ChannelSchedule<double> s = schedule(a, b, c.peaks, d.peaks, lu, ku);
        ASSERT_EQ(bits(g.lambda), bits(s.lambda));
        ASSERT_EQ(bits(g.k), bits(s.k));
        ++cases;
      }
  }
  EXPECT_EQ(cases, 40 * 49 * 49);
}

// The centroid as docs/model.md writes it, summed segment by segment from +0 with each width
// taken from the breakpoints at the call: prepare_output computes the widths and the midpoint
// once, and centroid_from_prepared starts the area's sum at its first term. Same bits, for
// the general moments (4 segments) and the lower half's (3), universes with lo < 0 included
// (a moment term can be −0 there), degenerate peaks, and inputs that fire no rule.
double centroid_segment_by_segment(const SegmentMoments<double>& m, const Peaks& sorted, double lo, double hi) {
  const double p[5] = {lo, sorted[0], sorted[1], sorted[2], hi};
  double area = 0.0, moment = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double width = p[k + 1] - p[k];
    area += width * m.area[k];
    moment += width * (p[k] * m.area[k] + width * m.moment[k]);
  }
  return 0.0 < area ? moment * (1.0 / area) : (lo + hi) * 0.5;
}

TEST(FuzzySchedulerCentroid, PreparedOutputGivesTheSegmentBySegmentBits) {
  std::mt19937_64 rng(57);
  const std::vector<double> half = lower_half_inputs(rng);
  int lower = 0, general = 0, unfired = 0;
  for (int i = 0; i < 20000; ++i) {
    const Case c = random_case(rng);
    const Peaks sorted = prepare_peaks(c.peaks, c.lo, c.hi);
    const PreparedOutput<double> out = prepare_output(c.peaks, Universe<double>{c.lo, c.hi});
    ASSERT_EQ(bits(out.midpoint), bits((c.lo + c.hi) * 0.5));
    for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(out.sorted_peaks()[k]), bits(sorted[k]));
    // General moments at the case's inputs, or none fired (the midpoint).
    const FiringStrengths<double> w = i % 50 == 0 ? FiringStrengths<double>{0.0, 0.0, 0.0} : fire(c.a, c.b);
    const SegmentMoments<double> m = segment_moments(w);
    ASSERT_EQ(bits(centroid_from_prepared<4>(m, out)), bits(centroid_segment_by_segment(m, sorted, c.lo, c.hi)))
        << "case " << i;
    ++(i % 50 == 0 ? unfired : general);
    // Lower-half moments (segment 3 is +0, which the reference adds and the 3-segment sum leaves out).
    const double a = half[rng() % half.size()], b = half[rng() % half.size()];
    const SegmentMoments<double> m_half = segment_moments_lower_half(fire_lower_half(a, b));
    ASSERT_EQ(bits(centroid_from_prepared<3>(m_half, out)),
              bits(centroid_segment_by_segment(m_half, sorted, c.lo, c.hi)))
        << "case " << i << " at " << a << " " << b;
    ++lower;
  }
  EXPECT_GT(unfired, 300);
  EXPECT_GT(general, 19000);
  EXPECT_EQ(lower, 20000);
}

// Where the moment's sum must start at +0: the peaks within a few ulp of lo = −1e-160, so every
// moment term of segments 0-2 underflows to −0 while the area stays > 0. Summed from +0 the
// centroid is +0; a sum started at its first term would end at −0.
TEST(FuzzySchedulerCentroid, AMomentOfOnlyMinusZeroTermsSumsToPlusZero) {
  const double lo = -1e-160, hi = 1.0;
  const double p0 = std::nextafter(lo, 1.0), p1 = std::nextafter(p0, 1.0), p2 = std::nextafter(p1, 1.0);
  const PreparedOutput<double> out = prepare_output<double>({p0, p1, p2}, Universe<double>{lo, hi});
  int minus_zero_terms = 0;
  for (const double a : {0.1, 0.25, 0.4})
    for (const double b : {0.0, 0.25, 0.5}) {
      const SegmentMoments<double> m = segment_moments_lower_half(fire_lower_half(a, b));
      bool all_minus_zero = true;
      for (int k = 0; k < 3; ++k) {
        const double term = out.width[k] * (out.point[k] * m.area[k] + out.width[k] * m.moment[k]);
        all_minus_zero = all_minus_zero && bits(term) == bits(-0.0);
      }
      minus_zero_terms += all_minus_zero;
      const double y = centroid_from_prepared<3>(m, out);
      EXPECT_EQ(bits(y), bits(centroid_segment_by_segment(m, out.sorted_peaks(), lo, hi))) << a << " " << b;
      EXPECT_EQ(bits(y), bits(0.0)) << a << " " << b;
    }
  EXPECT_EQ(minus_zero_terms, 9);  // the case this test is about
}

TEST(FuzzySchedulerLowerHalf, TheTestIsOnTheBitsAndLeavesOutMinusZeroAndNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(inputs_in_lower_half(0.0, 0.5));
  EXPECT_TRUE(inputs_in_lower_half(std::numeric_limits<double>::denorm_min(), 0.25));
  for (const double outside : {-0.0, std::nextafter(0.5, 1.0), 1.0, nan, -nan, -0.25, 0.75}) {
    EXPECT_FALSE(inputs_in_lower_half(outside, 0.25)) << outside;
    EXPECT_FALSE(inputs_in_lower_half(0.25, outside)) << outside;
  }
  // Jets take the general path (a derivative on a value-0 w_H would otherwise be lost).
  using J = ceres::Jet<double, 2>;
  EXPECT_FALSE(inputs_in_lower_half(J(0.25, 0), J(0.25, 1)));
}

// The lane form: true only when every lane of a and of b is inside; an outside value in the
// first, a middle or the last lane (of either zmm chunk for 16 lanes) makes it false.
template <int N>
void check_lane_lower_half() {
  SCOPED_TRACE(N);
  using L = Lanes<N>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  L inside(0.25);
  inside.set(0, 0.0);
  inside.set(N - 1, 0.5);
  EXPECT_TRUE(inputs_in_lower_half(inside, inside));
  for (const double outside : {-0.0, std::nextafter(0.5, 1.0), 1.0, nan, -nan, -0.25})
    for (const int lane : {0, N / 2, N - 1}) {
      L x = inside;
      x.set(lane, outside);
      EXPECT_FALSE(inputs_in_lower_half(x, inside)) << outside << " in lane " << lane << " of a";
      EXPECT_FALSE(inputs_in_lower_half(inside, x)) << outside << " in lane " << lane << " of b";
      EXPECT_EQ(inputs_in_lower_half(x, inside), inputs_in_lower_half(x[lane], 0.25));
    }
}

TEST(FuzzySchedulerLowerHalf, LanePacksTakeItOnlyWhenEveryLaneIsInside) {
  check_lane_lower_half<1>();
  check_lane_lower_half<2>();
  check_lane_lower_half<4>();
  check_lane_lower_half<8>();
  check_lane_lower_half<16>();
}

// R(c, 1) and Rm(c, 1) without the clip, as the segment closed forms use them, against the
// clipped forms on [0, 1] (edges, the smallest subnormal, random) and NaN.
TEST(FuzzySchedulerRamps, TheUnclippedRampsToOneAreTheClippedOnesOnTheUnitInterval) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> c = {0.0, std::numeric_limits<double>::denorm_min(), 1e-200, 0.5,
                           std::nextafter(1.0, 0.0), 1.0, std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 1000; ++i) c.push_back(unit(rng));
  for (const double x : c) {
    ASSERT_EQ(bits(fuzzy_detail::ramp_area_to_one_(x)), bits(fuzzy_detail::ramp_area_(x, 1.0))) << x;
    ASSERT_EQ(bits(fuzzy_detail::ramp_moment_to_one_(x)), bits(fuzzy_detail::ramp_moment_(x, 1.0))) << x;
  }
}

// Normalised inputs for the per-channel checks: inside the lower half, on and just past its
// edges, on the input terms' vertices, above ½, and what the FSMC never hands over but the
// functions must still take (−0, negative, above 1, ±NaN).
std::vector<double> channel_inputs(std::mt19937_64& rng) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = {0.0, -0.0, 0.25, std::nextafter(0.5, 0.0), 0.5, std::nextafter(0.5, 1.0),
                           0.75, 1.0, -0.25, 1.5, nan, -nan};
  std::uniform_real_distribution<double> half(0.0, 0.5), unit(0.0, 1.0);
  for (int i = 0; i < 12; ++i) v.push_back(half(rng));
  for (int i = 0; i < 4; ++i) v.push_back(unit(rng));
  return v;
}

struct ChannelsCase {
  std::array<double, 3> a, b;
  std::array<PreparedOutput<double>, 3> lambda, k;
};

// Three channels with peaks from random_case: usually every channel in the lower half (the
// FSMC's common case), otherwise one channel's inputs drawn from channel_inputs.
ChannelsCase random_channels(std::mt19937_64& rng, const std::vector<double>& inputs, double lo_l,
                             double hi_l, double lo_k, double hi_k) {
  std::uniform_real_distribution<double> half(0.0, 0.5);
  ChannelsCase c{};
  for (int ch = 0; ch < 3; ++ch) {
    c.a[ch] = half(rng);
    c.b[ch] = half(rng);
    Case l = random_case(rng), k = random_case(rng);
    c.lambda[ch] = prepare_output(l.peaks, Universe<double>{lo_l, hi_l});
    c.k[ch] = prepare_output(k.peaks, Universe<double>{lo_k, hi_k});
  }
  if (rng() % 2 == 0) {
    const int ch = static_cast<int>(rng() % 3);
    c.a[ch] = inputs[rng() % inputs.size()];
    c.b[ch] = inputs[rng() % inputs.size()];
  }
  return c;
}

// schedule_prepared (no clamp of its own, the lower half when both inputs are there) gives
// schedule_general's bits for any input, and schedule_channels gives every channel's
// schedule_prepared bits, whether or not all channels are in the lower half.
TEST(FuzzySchedulerChannels, EveryChannelHasTheBitsOfTheGeneralPath) {
  std::mt19937_64 rng(41);
  const std::vector<double> inputs = channel_inputs(rng);
  const Universe<double> lu{0.1, 10.0}, ku{-5.0, 150.0};
  for (const double a : inputs)
    for (const double b : inputs) {
      const Case c = random_case(rng);
      const PreparedOutput<double> lp = prepare_output(c.peaks, lu), kp = prepare_output(c.peaks, ku);
      const ChannelSchedule<double> g = schedule_general(a, b, lp, kp);
      const ChannelSchedule<double> p = schedule_prepared(a, b, lp, kp);
      ASSERT_EQ(bits(g.lambda), bits(p.lambda)) << a << " " << b;
      ASSERT_EQ(bits(g.k), bits(p.k)) << a << " " << b;
    }
  int all_lower = 0, mixed = 0;
  for (int i = 0; i < 4000; ++i) {
    const ChannelsCase c = random_channels(rng, inputs, lu.lo, lu.hi, ku.lo, ku.hi);
    const std::array<ChannelSchedule<double>, 3> out = schedule_channels(c.a, c.b, c.lambda, c.k);
    bool lower = true;
    for (int ch = 0; ch < 3; ++ch) {
      lower = lower && inputs_in_lower_half(c.a[ch], c.b[ch]);
      const ChannelSchedule<double> g = schedule_general(c.a[ch], c.b[ch], c.lambda[ch], c.k[ch]);
      ASSERT_EQ(bits(g.lambda), bits(out[ch].lambda)) << "case " << i << " channel " << ch;
      ASSERT_EQ(bits(g.k), bits(out[ch].k)) << "case " << i << " channel " << ch;
    }
    ++(lower ? all_lower : mixed);
  }
  // Both branches of schedule_channels were taken, many times.
  EXPECT_GT(all_lower, 1000);
  EXPECT_GT(mixed, 1000);
}

// Lane l of a prepared output on lanes set to a prepared output on doubles.
template <int N>
void set_lane(PreparedOutput<Lanes<N>>& out, int l, const PreparedOutput<double>& lane) {
  for (int i = 0; i < 5; ++i) out.point[i].set(l, lane.point[i]);
  for (int i = 0; i < 4; ++i) out.width[i].set(l, lane.width[i]);
  out.midpoint.set(l, lane.midpoint);
}

// The same on lane packs: lane l of schedule_channels on Lanes<N> is the double schedule of
// lane l's inputs, for packs wholly in the lower half and packs with one lane outside it.
template <int N>
void check_lane_channels() {
  SCOPED_TRACE(N);
  using L = Lanes<N>;
  std::mt19937_64 rng(N);
  const std::vector<double> inputs = channel_inputs(rng);
  const Universe<double> lu{0.1, 10.0}, ku{0.1, 150.0};
  for (int pack = 0; pack < 200; ++pack) {
    std::array<L, 3> a, b;
    std::array<PreparedOutput<L>, 3> lp, kp;
    std::vector<ChannelsCase> lanes;
    const bool one_outside = pack % 2 == 1;
    for (int l = 0; l < N; ++l) {
      ChannelsCase c = random_channels(rng, inputs, lu.lo, lu.hi, ku.lo, ku.hi);
      if (!one_outside || l != pack % N)  // every lane inside except possibly one
        for (int ch = 0; ch < 3; ++ch) {
          c.a[ch] = std::min(std::abs(c.a[ch]), 0.5);
          c.b[ch] = std::min(std::abs(c.b[ch]), 0.5);
          if (std::isnan(c.a[ch])) c.a[ch] = 0.125;
          if (std::isnan(c.b[ch])) c.b[ch] = 0.125;
        }
      else
        c.a[pack % 3] = 0.75;
      for (int ch = 0; ch < 3; ++ch) {
        a[ch].set(l, c.a[ch]);
        b[ch].set(l, c.b[ch]);
        set_lane(lp[ch], l, c.lambda[ch]);
        set_lane(kp[ch], l, c.k[ch]);
      }
      lanes.push_back(c);
    }
    const std::array<ChannelSchedule<L>, 3> out = schedule_channels(a, b, lp, kp);
    for (int l = 0; l < N; ++l) {
      const ChannelsCase& c = lanes[l];
      const std::array<ChannelSchedule<double>, 3> d = schedule_channels(c.a, c.b, c.lambda, c.k);
      for (int ch = 0; ch < 3; ++ch) {
        ASSERT_EQ(bits(d[ch].lambda), bits(out[ch].lambda[l])) << "pack " << pack << " lane " << l << " channel " << ch;
        ASSERT_EQ(bits(d[ch].k), bits(out[ch].k[l])) << "pack " << pack << " lane " << l << " channel " << ch;
      }
    }
  }
}

TEST(FuzzySchedulerChannels, LanePacksHaveEachLanesBits) {
  check_lane_channels<1>();
  check_lane_channels<4>();
  check_lane_channels<16>();
}

// Jets never take the lower half: schedule_channels on Jets is schedule_general channel by
// channel, value and derivative.
TEST(FuzzySchedulerChannels, JetsTakeTheGeneralPathPerChannel) {
  using J = ceres::Jet<double, 2>;
  const Universe<J> lu{J(0.1), J(10.0)}, ku{J(0.1), J(150.0)};
  const std::array<J, 3> a = {J(0.25, 0), J(0.0, 1), J(0.75)}, b = {J(0.125), J(0.5, 0), J(0.3, 1)};
  const std::array<std::array<J, 3>, 3> lp = {{{J(1.0), J(4.0, 0), J(8.0)}, {J(0.5), J(0.5), J(9.0)}, {J(2.0), J(3.0), J(3.0, 1)}}};
  const std::array<std::array<J, 3>, 3> kp = {{{J(10.0), J(40.0), J(90.0, 1)}, {J(5.0, 0), J(60.0), J(150.0)}, {J(0.1), J(20.0), J(30.0)}}};
  std::array<PreparedOutput<J>, 3> lo, ko;
  for (int ch = 0; ch < 3; ++ch) {
    lo[ch] = prepare_output(lp[ch], lu);
    ko[ch] = prepare_output(kp[ch], ku);
  }
  const std::array<ChannelSchedule<J>, 3> out = schedule_channels(a, b, lo, ko);
  for (int ch = 0; ch < 3; ++ch) {
    const ChannelSchedule<J> g = schedule_general(a[ch], b[ch], lo[ch], ko[ch]);
    EXPECT_EQ(bits(g.lambda.a), bits(out[ch].lambda.a)) << ch;
    EXPECT_EQ(bits(g.k.a), bits(out[ch].k.a)) << ch;
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(bits(g.lambda.v[d]), bits(out[ch].lambda.v[d])) << ch << " " << d;
      EXPECT_EQ(bits(g.k.v[d]), bits(out[ch].k.v[d])) << ch << " " << d;
    }
  }
  // The derivatives are there to compare: channel 1's λ depends on its a.
  EXPECT_NE(out[1].lambda.v[1], 0.0);
}

// ----------------------------------------------------------------------------------
// Sampled reference mode
// ----------------------------------------------------------------------------------
// MATLAB-style trimf and defuzz(x, mf, 'centroid'), written independently with vectors.
double trimf(double x, double a, double b, double c) {
  double y = 0;
  if (a != b && a < x && x < b) y = (x - a) / (b - a);
  if (b != c && b < x && x < c) y = (c - x) / (c - b);
  if (x == b) y = 1;
  return y;
}

double independent_sampled_centroid(const Peaks& sorted, double lo, double hi,
                                    const FiringStrengths<double>& w, int n) {
  std::vector<double> x(n), mf(n);
  for (int i = 0; i < n; ++i) x[i] = (i == n - 1) ? hi : lo + i * (hi - lo) / (n - 1);
  for (int i = 0; i < n; ++i) {
    mf[i] = std::max({std::min(w.low, trimf(x[i], lo, sorted[0], sorted[1])),
                      std::min(w.med, trimf(x[i], sorted[0], sorted[1], sorted[2])),
                      std::min(w.high, trimf(x[i], sorted[1], sorted[2], hi))});
  }
  double num = 0, den = 0;
  for (int i = 0; i < n; ++i) {
    num += x[i] * mf[i];
    den += mf[i];
  }
  return den > 0 ? num / den : 0.5 * (lo + hi);
}

TEST(FuzzySchedulerSampled, MatchesIndependentImplementationAt101Points) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 5000; ++i) {
    const Case c = random_case(rng);
    const FiringStrengths<double> w = fire(c.a, c.b);
    ASSERT_NEAR(centroid_sampled(c.peaks, c.lo, c.hi, w, 101),
                independent_sampled_centroid(c.sorted, c.lo, c.hi, w, 101),
                1e-11 * (c.hi - c.lo + std::abs(c.lo)))
        << "case " << i;
  }
}

TEST(FuzzySchedulerSampled, ConvergesToExactAsPointsGrow) {
  // The n-point sum is a Riemann sum with spacing dx = range/(n−1); by the argument of the
  // fuzzylite tolerance above (endpoint weights add at most 2 more "bad" cells) its error is
  // O(range²/(n A)). Check it shrinks and is within that bound at n = 200001.
  std::mt19937_64 rng(9);
  for (int i = 0; i < 200; ++i) {
    const Case c = random_case(rng);
    const double area = exact_area(c);
    const double range = c.hi - c.lo;
    const FiringStrengths<double> w = fire(c.a, c.b);
    const double exact = centroid_exact(c.peaks, c.lo, c.hi, w);
    const int n = 200001;
    const double dx = range / (n - 1);
    const double n_b = 13.0;
    if (area <= 2 * n_b * dx) continue;
    const double tol = n_b * dx * (range + dx) / (area - n_b * dx) + 1e-9 * range;
    ASSERT_NEAR(centroid_sampled(c.peaks, c.lo, c.hi, w, n), exact, tol) << "case " << i;
  }
  // A generic case: the error falls roughly like 1/n² or better with no jumps (kinks only).
  const Peaks p = {2.0, 5.0, 7.5};
  const FiringStrengths<double> w = fire(0.3, 0.8);
  const double exact = centroid_exact(p, 0.1, 10.0, w);
  double prev = INFINITY;
  for (int n : {101, 1001, 10001, 100001}) {
    const double err = std::abs(centroid_sampled(p, 0.1, 10.0, w, n) - exact);
    EXPECT_LT(err, prev) << "n=" << n;
    prev = err;
  }
  EXPECT_LT(prev, 1e-6);
}

// ----------------------------------------------------------------------------------
// Scalar = ceres::Jet: compiles, values agree, derivative w.r.t. a peak and w.r.t. the
// input a match central finite differences (away from kinks).
// ----------------------------------------------------------------------------------
TEST(FuzzySchedulerJet, DerivativesMatchFiniteDifferences) {
  using J = ceres::Jet<double, 2>;
  const double a = 0.37, b = 0.62, lo = 0.1, hi = 150.0;
  const Peaks p = {20.0, 55.0, 110.0};
  const std::array<J, 3> pj = {J(p[0]), J(p[1], 0), J(p[2])};
  const J aj(a, 1);
  const J y = centroid_exact(pj, J(lo), J(hi), fire(aj, J(b)));
  const double y0 = centroid_exact(p, lo, hi, fire(a, b));
  EXPECT_NEAR(y.a, y0, 1e-12);
  const double h = 1e-6;
  const double d_peak = (centroid_exact<double>({p[0], p[1] + h, p[2]}, lo, hi, fire(a, b)) -
                         centroid_exact<double>({p[0], p[1] - h, p[2]}, lo, hi, fire(a, b))) /
                        (2 * h);
  const double d_a = (centroid_exact(p, lo, hi, fire(a + h, b)) -
                      centroid_exact(p, lo, hi, fire(a - h, b))) /
                     (2 * h);
  EXPECT_NEAR(y.v[0], d_peak, 1e-6 * (1 + std::abs(d_peak)));
  EXPECT_NEAR(y.v[1], d_a, 1e-5 * (1 + std::abs(d_a)));
}

}  // namespace
}  // namespace auvtune
