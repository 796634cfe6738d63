// The applied force of each tuner's best run in a tournament: an experiment (it runs
// rollouts) whose table the report reads (reports never simulate).
//
// For each controller and tuner, the finished run with the lowest validated cost; its best θ
// simulated again with every index (IndexScope::kStages: τ after saturation at every RK4
// stage, not only at the samples) on the tournament's scenario — on each scenario of a set,
// keeping the largest peak — against the scenario's thrust envelope (0: none). Written to
// DIR/tables/peak_force_<controller>.csv (tuner, seed, validated_mean, peak_surge_N,
// peak_sway_N, peak_yaw_Nm, limit_surge_N, limit_sway_N, limit_yaw_Nm — empty: no limit —,
// within_limits, nonfinite), complete or absent.
#pragma once

#include "experiments/compare_plan.hpp"

namespace auvtune {

// Writes the table of every controller of the tournament from the runs on disk.
void write_peak_forces(const CompareConfig& config);

}  // namespace auvtune
