// Limit-cycle statistics of a closed-loop trace (docs/model.md, "Scheduler variants"):
// how often the sliding surface s changes sign, how far the scheduled gains λ and k move
// from one row to the next and whether those moves alternate in sign, and how much of the
// chattering index falls early in the run.
//
// "Per step" means per trace row: take the trace with trace_every = 1 (one row per step)
// for the step-level figures to mean what their names say; then chattering_N equals the
// rollout's chattering index at the samples t_n (docs/indices.md (I10)) over the traced span.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "closed_loop/rollout.hpp"

namespace auvtune {

struct ChannelLimitCycle {
  double surface_sign_flips_per_s = 0.0;  // rows n with s_{n−1} · s_n < 0, per second of trace
  double lambda_step_mean = 0.0;          // mean |λ_n − λ_{n−1}|
  double lambda_step_max = 0.0;           // max |λ_n − λ_{n−1}|
  // Fraction of consecutive pairs of λ moves with opposite signs (Δλ_n · Δλ_{n−1} < 0):
  // ≈ 1 when λ zig-zags every step, 0 for a monotone or piecewise-constant λ.
  double lambda_step_alternation = 0.0;
  double k_step_mean = 0.0;  // mean |k_n − k_{n−1}|
  double k_step_max = 0.0;   // max |k_n − k_{n−1}|
};

struct LimitCycleStats {
  std::array<ChannelLimitCycle, 3> channel;  // x, y, ψ
  double duration_s = 0.0;                   // t_last − t_first
  double chattering_N = 0.0;                 // Σ_n Σ_i |τ_i,n − τ_i,n−1| over the trace
  double chattering_early_N = 0.0;           // the part of it with t_n ≤ early_s
  double chattering_early_fraction = 0.0;    // early / total (0 if the total is 0)
};

// Throws std::invalid_argument for a trace of fewer than 2 rows or a time column that
// does not increase.
inline LimitCycleStats limit_cycle_stats(const Trace& trace, double early_s = 2.0) {
  if (trace.size() < 2)
    throw std::invalid_argument("limit_cycle_stats: the trace needs at least 2 rows, got " +
                                std::to_string(trace.size()));
  LimitCycleStats out;
  const std::size_t rows = trace.size();
  std::array<int, 3> flips{}, alternations{};
  for (std::size_t n = 1; n < rows; ++n) {
    const TraceRow& a = trace[n - 1];
    const TraceRow& b = trace[n];
    if (!(b.t_s > a.t_s))
      throw std::invalid_argument("limit_cycle_stats: time does not increase at row " + std::to_string(n) + " (t = " +
                                  std::to_string(b.t_s) + " s)");
    double dtau = 0.0;
    for (int c = 0; c < 3; ++c) {
      ChannelLimitCycle& ch = out.channel[c];
      if (a.surface[c] * b.surface[c] < 0.0) ++flips[c];
      const double dl = b.lambda[c] - a.lambda[c];
      const double dk = b.k[c] - a.k[c];
      ch.lambda_step_mean += std::abs(dl);
      ch.lambda_step_max = std::max(ch.lambda_step_max, std::abs(dl));
      ch.k_step_mean += std::abs(dk);
      ch.k_step_max = std::max(ch.k_step_max, std::abs(dk));
      if (n >= 2 && dl * (a.lambda[c] - trace[n - 2].lambda[c]) < 0.0) ++alternations[c];
      dtau += std::abs(b.tau[c] - a.tau[c]);
    }
    out.chattering_N += dtau;
    if (b.t_s <= early_s) out.chattering_early_N += dtau;
  }
  out.duration_s = trace.back().t_s - trace.front().t_s;
  const double moves = static_cast<double>(rows - 1);
  for (int c = 0; c < 3; ++c) {
    ChannelLimitCycle& ch = out.channel[c];
    ch.surface_sign_flips_per_s = flips[c] / out.duration_s;
    ch.lambda_step_mean /= moves;
    ch.k_step_mean /= moves;
    ch.lambda_step_alternation = rows > 2 ? alternations[c] / static_cast<double>(rows - 2) : 0.0;
  }
  out.chattering_early_fraction = out.chattering_N > 0.0 ? out.chattering_early_N / out.chattering_N : 0.0;
  return out;
}

}  // namespace auvtune
