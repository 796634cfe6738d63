// Indices and traces as JSON / CSV (the formats `simulate`, `tune` and reports share).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "closed_loop/indices.hpp"
#include "closed_loop/rollout.hpp"
#include "experiments/json_numbers.hpp"

namespace auvtune {

inline const char* kIndexNames[5] = {"IAE", "ITAE", "ISE", "ITSE", "RMSE"};

inline double index_value(const ChannelIndices<double>& c, int index) {
  switch (index) {
    case 0: return c.iae;
    case 1: return c.itae;
    case 2: return c.ise;
    case 3: return c.itse;
    default: return c.rmse;
  }
}

// {"objective":…, "indices":{"x":{"IAE":…},…}, "control_effort":…, "chattering":…, "nonfinite":…}
// "control_effort" and "chattering" are the indices at the samples t_n (I9), (I10), also
// under their explicit names "control_effort_samples", "chattering_samples". A rollout run
// with IndexScope::kStages adds "control_effort_stages", "chattering_stages" and
// "peak_abs_tau": {"surge_N", "sway_N", "yaw_Nm"} (I14)–(I16).
inline nlohmann::json indices_to_json(const Indices<double>& r) {
  nlohmann::json j;
  j["objective"] = r.objective;
  nlohmann::json idx;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 5; ++i) idx[channel_name(c)][kIndexNames[i]] = index_value(r.channel[c], i);
  j["indices"] = idx;
  j["control_effort"] = r.control_effort_samples;
  j["chattering"] = r.chattering_samples;
  j["control_effort_samples"] = r.control_effort_samples;
  j["chattering_samples"] = r.chattering_samples;
  if (r.stage_indices) {
    j["control_effort_stages"] = r.control_effort_stages;
    j["chattering_stages"] = r.chattering_stages;
    j["peak_abs_tau"] = {{"surge_N", r.peak_abs_tau[0]}, {"sway_N", r.peak_abs_tau[1]}, {"yaw_Nm", r.peak_abs_tau[2]}};
  }
  j["nonfinite"] = r.nonfinite;
  j["steps_completed"] = r.steps_completed;
  nonfinite_as_text(&j);  // an overflowed index is "inf", never null
  return j;
}

// The trace CSV: one row per sample: t, ζ, ζ_d, ν, τ, s, λ and k in force.
inline const char* trace_csv_header() {
  return "t_s,x_m,y_m,psi_rad,x_ref_m,y_ref_m,psi_ref_rad,u_mps,v_mps,r_radps,tau_surge_N,tau_sway_N,"
         "tau_yaw_Nm,s_x,s_y,s_psi,lambda_x,lambda_y,lambda_psi,k_x,k_y,k_psi\n";
}

// Appends one row of the trace CSV to `out`.
inline void append_trace_csv_row(const TraceRow& row, std::string* out) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", row.t_s);
  *out += buf;
  for (const Vec3<double>* v : {&row.pose, &row.pose_ref, &row.nu, &row.tau, &row.surface, &row.lambda, &row.k})
    for (int i = 0; i < 3; ++i) {
      std::snprintf(buf, sizeof buf, ",%.10g", (*v)[i]);
      *out += buf;
    }
  *out += "\n";
}

inline std::string trace_to_csv(const Trace& trace) {
  std::string out = trace_csv_header();
  for (const TraceRow& row : trace) append_trace_csv_row(row, &out);
  return out;
}

}  // namespace auvtune
