// A population of rollouts advanced in lockstep across SIMD lanes.
//
// rollout_lanes<N, Controller> runs up to N closed loops — one θ per lane, the same
// scenario — through the SAME templates as the scalar rollout (closed_loop/rollout.hpp:
// ClosedLoop, IndexAccumulator, rk4_step; the controller's law) instantiated with
// S = Lanes<N> (plant/lanes.hpp). Lane l therefore performs exactly the IEEE operations
// of rollout<double, Controller>(scenario, θ_l) and its Indices are bit-identical to
// what simulate() returns for θ_l — every index, the objective, the non-finite flag and
// steps_completed (tests/batch_rollout_test.cpp checks this with EXPECT_EQ); the one
// exception is the sign bit of a NaN, which a stage index of a non-finite rollout can hold
// (∞ − ∞ in its last step) and which scalar and SIMD instructions set differently.
//
// What differs from the scalar rollout, and why it does not show in the result:
// - A lane whose state goes non-finite at step n is not stopped: the scalar rollout
//   returns the indices of samples 0..n with objective = kNonFinitePenalty; here those
//   indices are snapshotted for that lane at step n (they are exactly the scalar ones)
//   and the lane keeps computing NaN/Inf garbage in lockstep until every real lane has
//   finished, which costs time (the chunk runs to the horizon while any lane is alive)
//   but never reaches the result.
// - The tail of a population (fewer than N real lanes) is padded with copies of lane 0;
//   padded lanes are computed and discarded.
// - No trace (traces are for one rollout: use simulate()).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "plant/lanes.hpp"
#include "closed_loop/rollout.hpp"

namespace auvtune {

// Lane width of the batched path, chosen by bench/rollout_benchmark.cpp
// (BM_BatchChunk/{4,8}): see the comment in closed_loop/batch_rollout.cpp.
inline constexpr int kBatchLanes = 4;

// The wide path: 16 lanes as two 512-bit registers per value, in functions compiled for
// AVX-512 (AUVTUNE_WIDE_TARGET) and taken at run time only on a CPU that has it
// (wide_lanes_supported()). Two independent vectors per value give the out-of-order core
// two dependent chains to overlap; one 512-bit vector (8 lanes) or 32 lanes did not pay
// (stand-alone timings, README "Benchmarks"; BM_BatchChunk/<ctrl>/lanes:16 measures this
// one). Same IEEE operations, no FMA (the target adds AVX-512 instructions, -ffp-contract=off
// still holds; ctest no_fused_multiply_add checks the binaries), so the same bits.
inline constexpr int kWideBatchLanes = 16;
#if defined(__x86_64__) && defined(__GNUC__) && !defined(AUVTUNE_NO_WIDE_LANES)
#define AUVTUNE_WIDE_LANES 1
#define AUVTUNE_WIDE_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx512cd")))
#else
#define AUVTUNE_WIDE_LANES 0
#define AUVTUNE_WIDE_TARGET
#endif

// Whether this build has the wide path and this CPU (and OS) can run it.
bool wide_lanes_supported();
// Which index scopes the wide path serves: the sample scope, what tuning asks for. The stage
// scope runs on kBatchLanes (eight more AVX-512 kernels would grow the registry's
// translation unit, already the slowest to compile, for what only reports use).
constexpr bool wide_lanes_serve(IndexScope scope) { return scope == IndexScope::kSamples; }
// The widest chunk simulate_batch uses by default: kWideBatchLanes where supported, else
// kBatchLanes. The environment variable AUVTUNE_LANES=4 keeps the 4-lane path (for A/B
// measurements on one machine); AUVTUNE_LANES=16 on a CPU without AVX-512, or any other
// value, is an std::invalid_argument naming it (the CLI checks it at start).
int batch_lane_width();

// One unit of simulate_batch's work: members [begin, begin + count) in one chunk of `width`
// lanes (kWideBatchLanes, kBatchLanes, 2, or 1 = the scalar rollout).
struct BatchChunk {
  int begin;
  int count;
  int width;
};
// How simulate_batch cuts `members` into chunks for `threads` threads: with lane_width
// kBatchLanes, full chunks of 4 and the tail in the narrowest chunk that holds it (at least
// `min_width`); with kWideBatchLanes, k chunks of 16 first (the last possibly partly filled),
// the k that finishes first under parallel_for's dynamic schedule, by a cost model measured
// on an AVX-512 machine (a 16-lane chunk ≈ 1.9 four-lane chunks, a 2-lane chunk or a scalar
// rollout ≈ 1; ties: the least total work). E.g. 16 members on 1 or 2 threads: one chunk
// of 16; 24 on 3 threads: two of 16 (one half full); the paper's 50 particles on 2 threads:
// three of 16 and one of 2. Which chunk a member lands in never changes its bits, only the time.
std::vector<BatchChunk> plan_batch_chunks(int members, int threads, int lane_width, int min_width);

namespace batch_detail {

template <int N>
Indices<double> lane_indices(const Indices<Lanes<N>>& r, int l) {
  Indices<double> out;
  for (int c = 0; c < 3; ++c) {
    out.channel[c].iae = r.channel[c].iae[l];
    out.channel[c].itae = r.channel[c].itae[l];
    out.channel[c].ise = r.channel[c].ise[l];
    out.channel[c].itse = r.channel[c].itse[l];
    out.channel[c].rmse = r.channel[c].rmse[l];
  }
  out.objective = r.objective[l];
  out.control_effort_samples = r.control_effort_samples[l];
  out.chattering_samples = r.chattering_samples[l];
  out.stage_indices = r.stage_indices;
  out.control_effort_stages = r.control_effort_stages[l];
  out.chattering_stages = r.chattering_stages[l];
  for (int c = 0; c < 3; ++c) out.peak_abs_tau[c] = r.peak_abs_tau[c][l];
  out.nonfinite = r.nonfinite;
  out.steps_completed = r.steps_completed;
  return out;
}

}  // namespace batch_detail

// Runs `lanes_used` (1..N) rollouts of Controller on `scenario`, lane l with parameters
// theta[l][0 .. Controller<double>::kParameters), and writes out[0 .. lanes_used).
// Lanes lanes_used..N−1 are padded with theta[0]. The loop is rollout()'s (both call
// ClosedLoop::sample and ClosedLoop::advance) with per-lane bookkeeping of the non-finite
// exit. `flatten` inlines the whole step (law, model,
// sin/cos, RK4) into this function so the lane values stay in registers: about 2x faster
// than leaving the inlining to GCC's size heuristics (BM_BatchChunk). The sanitizer build
// (AUVTUNE_SANITIZE) turns it off: flattened and instrumented, this function takes GCC
// longer to compile than the rest of the project together (AUVTUNE_FLATTEN, rollout.hpp).
// `inputs.disturbance_table`: the batch's E(t_n) table (else computed at each step).
// Early abandoning, if `inputs.abandon_above` is not null (abandon_above[0 .. lanes_used)): every
// kAbandonCheckSteps samples, a lane whose partial ITAE sum exceeds its threshold stops
// (Indices::abandoned, objective = that partial sum, a lower bound of the full value). A
// threshold that is not below kNonFinitePenalty never abandons, so "lower bound above the
// threshold" also holds for a rollout that would have blown up. The chunk ends when every
// lane has ended; a lane that does not abandon gets the bits of the full rollout.
inline constexpr long kAbandonCheckSteps = 50;

template <int N, template <typename> class Controller, bool kExtras, bool kStages, bool kIntegrateStates = true>
AUVTUNE_FLATTEN void rollout_lanes_with(const Scenario& scenario, const double* const* theta, int lanes_used,
                                                 Indices<double>* out, const LaneInputs& inputs) {
  const double* abandon_above = inputs.abandon_above;
  using L = Lanes<N>;
  using Loop = ClosedLoop<L, Controller, kExtras, kIntegrateStates>;
  using State = typename Loop::State;
  using Mask = LaneMask<N>;
  constexpr int kParameters = Controller<double>::kParameters;

  L theta_lanes[kParameters];
  for (int p = 0; p < kParameters; ++p) {
    theta_lanes[p] = L(0.0);
    for (int l = 0; l < N; ++l) theta_lanes[p].set(l, theta[l < lanes_used ? l : 0][p]);
  }

  Loop loop(scenario, theta_lanes, inputs.disturbance_table);
  const long steps = scenario.steps();
  IndexAccumulator<L, kStages> acc(scenario.step_s, steps);
  State x = loop.initial_state();
  if (inputs.pose0 != nullptr)  // the value a scenario with that pose0 starts from, lane by lane
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < N; ++l) x[i].set(l, inputs.pose0[l < lanes_used ? l : 0][i]);
  Mask alive = Mask::all(true);
  const Mask real = Mask::first(lanes_used);  // lanes that carry a population member (not padding)
  Mask watched = Mask::all(false);  // lanes with a threshold that can abandon
  if (abandon_above != nullptr)
    for (int l = 0; l < lanes_used; ++l) watched.set(l, abandon_above[l] < kNonFinitePenalty);
  for (long n = 0;; ++n) {
    const typename Loop::Sample at_n = loop.sample(n, x, &acc);
    if (n == steps) break;
    if (n % kAbandonCheckSteps == 0 && n > 0 && any_lane(watched & alive)) {
      const L partial = acc.itae_sum();
      Mask over = Mask::all(false);
      for (int l = 0; l < lanes_used; ++l)
        if (watched[l] && alive[l] && partial[l] > abandon_above[l]) over.set(l, true);
      if (any_lane(over)) {
        IndexAccumulator<L, kStages> snapshot = acc;
        const Indices<L> r = snapshot.finish(false, n);
        for (int l = 0; l < lanes_used; ++l) {
          if (!over[l]) continue;
          out[l] = batch_detail::lane_indices(r, l);
          out[l].abandoned = true;
        }
        alive = alive & !over;
        if (!any_lane(alive & real)) return;
      }
    }
    x = loop.advance(n, x, at_n, &acc);
    Mask finite = Mask::all(true);
    for (int i = 0; i < Loop::kDim; ++i) finite = finite & is_finite(x[i]);
    const Mask died = alive & !finite;
    if (any_lane(died)) {
      // The scalar rollout of these lanes stops here with samples 0..n accumulated.
      IndexAccumulator<L, kStages> snapshot = acc;
      const Indices<L> r = snapshot.finish(true, n);
      for (int l = 0; l < lanes_used; ++l)
        if (died[l]) out[l] = batch_detail::lane_indices(r, l);
      alive = alive & finite;
      if (!any_lane(alive & real)) return;
    }
  }
  const Indices<L> r = acc.finish(false, steps);
  for (int l = 0; l < lanes_used; ++l)
    if (alive[l]) out[l] = batch_detail::lane_indices(r, l);
}

template <int N, template <typename> class Controller>
void rollout_lanes(const Scenario& scenario, const double* const* theta, int lanes_used, Indices<double>* out,
                   IndexScope scope = IndexScope::kSamples, const LaneInputs& inputs = {}) {
  with_loop_switches(scenario, scope, [&](auto extras, auto stages) {
    rollout_lanes_with<N, Controller, decltype(extras)::value, decltype(stages)::value>(scenario, theta, lanes_used,
                                                                                        out, inputs);
  });
}

#if AUVTUNE_WIDE_LANES
// rollout_lanes_with on kWideBatchLanes lanes, compiled for AVX-512: call only where
// wide_lanes_supported(). flatten inlines the whole kernel here, so all of it is AVX-512
// code and nothing else is (no template shared with other callers is compiled for it). In
// the sanitizer build (AUVTUNE_NO_FLATTEN) the kernel stays out of line and is generic
// x86-64-v3 code on 64-byte vectors: the same bits, not the AVX-512 instructions.
template <template <typename> class Controller, bool kExtras, bool kIntegrateStates>
AUVTUNE_WIDE_TARGET AUVTUNE_FLATTEN void rollout_wide_with(const Scenario& scenario, const double* const* theta,
                                                           int lanes_used, Indices<double>* out,
                                                           const LaneInputs& inputs) {
  rollout_lanes_with<kWideBatchLanes, Controller, kExtras, false, kIntegrateStates>(scenario, theta, lanes_used, out,
                                                                                   inputs);
}

// The wide path in the sample scope (wide_lanes_serve). Without the loop's extras and with
// states that do not move (controller_states_constant: SMC on the proportional surface), the
// kernel holds them instead of integrating them: measured on the 2-core EPYC, a 16-lane SMC
// chunk 0.69 -> 0.60 ms per rollout, the same bits (the 4-lane and scalar paths, not
// register-bound, gained nothing, so they integrate them as before).
template <template <typename> class Controller>
void rollout_lanes_wide(const Scenario& scenario, const double* const* theta, int lanes_used, Indices<double>* out,
                        const LaneInputs& inputs = {}) {
  with_loop_switches(scenario, IndexScope::kSamples, [&](auto extras, auto) {
    constexpr bool kExtras = decltype(extras)::value;
    if constexpr (!kExtras && kMayHoldStates<Controller>) {
      if (controller_states_constant<Controller>(scenario)) {
        rollout_wide_with<Controller, false, false>(scenario, theta, lanes_used, out, inputs);
        return;
      }
    }
    rollout_wide_with<Controller, kExtras, true>(scenario, theta, lanes_used, out, inputs);
  });
}
#endif

// Rollouts of a whole population for one controller family, bit-identical per member to
// simulate(family, scenario, population[i]). Chunks as plan_batch_chunks() cuts them for
// min(threads, std::thread::hardware_concurrency()) threads, with
// `lane_width` lanes at most (0: the default, batch_lane_width(); else kBatchLanes or, where
// supported, kWideBatchLanes — anything else is an std::invalid_argument; the stage scope
// always runs on kBatchLanes), the tail in the narrowest chunk (4, 2 lanes, or the scalar
// rollout) that holds it; chunks are
// spread over `threads` OpenMP threads (≤ 0: 1). Each member's result depends on its θ
// only, so it does not depend on `threads` or on the population's size or order.
// Throws std::invalid_argument (from check_parameters) for the lowest-indexed invalid θ,
// before any rollout runs. `scope` as for simulate(): what tuning needs is kSamples.
// With `abandon_above` (one threshold per member, +inf: none), early abandoning: a member
// whose partial ITAE sum passes its threshold may stop there (Indices::abandoned, objective
// = a lower bound > threshold); members that do not are bit-identical to the full rollout.
// A lone tail member then runs on 2 lanes, not the scalar rollout, so whether a member stops
// depends on its θ and threshold only, not on the batch. Families without lanes never stop.
// With `pose0` (one per member), member i starts from (*pose0)[i] instead of the scenario's
// pose0: bit-identical to simulate() on the scenario with that pose0 (validation's shifted
// starts of one θ run as one batch). Defined in closed_loop/batch_rollout.cpp.
std::vector<Indices<double>> simulate_batch(ControllerFamily family, const Scenario& scenario,
                                            const std::vector<Eigen::VectorXd>& population,
                                            int threads, IndexScope scope = IndexScope::kStages,
                                            const std::vector<double>* abandon_above = nullptr,
                                            int lane_width = 0, const std::vector<Vec3<double>>* pose0 = nullptr);

// Whether simulate_batch runs `family` across SIMD lanes (otherwise it falls back to one
// scalar simulate() per member, still over `threads` threads, with the same results).
bool has_lanes_path(ControllerFamily family);

}  // namespace auvtune
