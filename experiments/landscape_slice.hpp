// The objective along each parameter around a tournament's best θ: an experiment (it runs
// rollouts) whose table the report reads (reports never simulate).
//
// For each controller of the tournament, the finished run with the lowest validated cost
// gives θ*; then θ*_i (1 + δ), δ ∈ [−1 %, +1 %] in 41 steps (θ*_i = 0: θ*_i + δ (ub − lb)),
// one parameter at a time, not clamped to the bounds (this shows the landscape, not a
// tuner's search space). Written to DIR/tables/slice_<controller>.csv
// (parameter,index,rel_offset,theta,cost,cost_rel_change) and slice_<controller>.json
// ({"from": "<tuner> seed <k>", "centre_cost": O(θ*)}), each complete or absent.
#pragma once

#include "experiments/compare_plan.hpp"

namespace auvtune {

inline constexpr int kSlicePoints = 41;          // per parameter
inline constexpr double kSliceHalfWidth = 0.01;  // ±1 %

// Writes the slice of every controller that has a finished run; removes a stale slice of
// one that has none. Rollouts over `threads` threads (the values do not depend on it).
void write_landscape_slices(const CompareConfig& config, int threads);

}  // namespace auvtune
