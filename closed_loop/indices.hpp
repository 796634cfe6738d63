// Performance indices of one rollout (docs/indices.md).
#pragma once

#include <array>
#include <string>

namespace auvtune {

enum Channel { kX = 0, kY = 1, kPsi = 2 };
inline const char* channel_name(int c) { return c == kX ? "x" : (c == kY ? "y" : "psi"); }

// Integrals by the trapezoid rule over the N+1 samples t_n = n·h.
template <typename S>
struct ChannelIndices {
  S iae = S(0.0);   // ∫|e| dt
  S itae = S(0.0);  // ∫t|e| dt
  S ise = S(0.0);   // ∫e² dt
  S itse = S(0.0);  // ∫t e² dt
  S rmse = S(0.0);  // sqrt(mean e²)
};

// A finite, large objective for rollouts whose state went non-finite, or whose objective
// did (a finite state far from the reference can overflow ITAE: ζ(0) = 1e308;
// docs/indices.md).
inline constexpr double kNonFinitePenalty = 1.0e10;

// Which indices a rollout computes (docs/indices.md section 4). kSamples: everything taken at
// the samples t_n (all the objective needs; what tuning runs). kStages: in addition the
// control indices over every point where the law is evaluated (the RK4 stages), which
// cost a few more operations per stage.
enum class IndexScope { kSamples, kStages };

template <typename S>
struct Indices {
  std::array<ChannelIndices<S>, 3> channel;
  S objective = S(0.0);       // ITAE_x + ITAE_y + ITAE_ψ, or kNonFinitePenalty
  // At the samples t_n only (I9), (I10):
  S control_effort_samples = S(0.0);  // Σ_n w_n ‖τ(t_n)‖² (N²·s, trapezoid)
  S chattering_samples = S(0.0);      // Σ_n ‖τ(t_n+1) − τ(t_n)‖₁ (N)
  // At every evaluation point of the law (I14)–(I16); computed with IndexScope::kStages only
  // (stage_indices says so), zero otherwise:
  bool stage_indices = false;
  S control_effort_stages = S(0.0);  // ∫‖τ‖² dt by the RK4 rule over the stage values (N²·s)
  S chattering_stages = S(0.0);      // Σ_k ‖τ_k − τ_k−1‖₁ over consecutive evaluation points (N)
  std::array<S, 3> peak_abs_tau = {S(0.0), S(0.0), S(0.0)};  // max_k |τ_k,i|: surge N, sway N, yaw N·m
  bool nonfinite = false;     // the state or the objective went non-finite; objective is the penalty
  long steps_completed = 0;   // steps integrated before the end (or the blow-up, or the abandoning)
  // Early abandoning (simulate_batch with thresholds): the rollout stopped once its partial
  // ITAE sum (samples t_0..t_n, n = steps_completed) passed the threshold; `objective` is
  // that partial sum, a lower bound of the full rollout's, and the other indices are partial.
  bool abandoned = false;
};

// Scores a non-finite objective as the penalty, flagged nonfinite (every path of
// simulate / simulate_batch ends here; a finite objective is left untouched).
inline void score_nonfinite_objective(Indices<double>* r) {
  if (!(r->objective - r->objective == 0.0)) {  // inf or NaN
    r->objective = kNonFinitePenalty;
    r->nonfinite = true;
  }
}

}  // namespace auvtune
