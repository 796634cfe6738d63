// What a control law is built from besides its parameter vector θ: the model it inverts,
// the sampling step, the sliding surface, the boundary layer and the fuzzy scheduler's
// universes (docs/model.md). The closed loop's Scenario carries these and hands them down.
#pragma once

#include "plant/auv_model.hpp"

namespace auvtune {

// Sliding surface of SMC / STA / FSMC (docs/model.md).
enum class SurfaceKind {
  kProportional,  // s = ė + Λe (default: converges)
  kIntegral,      // s = ė + Λ∫e, as printed in the paper (undamped: does not converge)
};

enum class CentroidKind { kExact, kSampled };

// How the FSMC estimates the scheduler's input ṡ (docs/model.md, "Scheduler variants").
enum class SdotKind {
  kDifference,   // backward difference of s built with the λ in force (the paper's reading;
                 // drives a step-to-step cycle of the gains, docs/model.md)
  kFixedLambda,  // backward difference of s̄ = ė + λ̄e, λ̄ = the middle λ peak (fixed per rollout)
  kLowpass,      // the backward difference of kDifference through a first-order low-pass (default)
};

// Fuzzy gain scheduler settings of the FSMC (docs/model.md).
struct FuzzySettings {
  Vec3<double> s_range = Vec3<double>(5.0, 30.0, 2.0);       // S: normalises |s|
  Vec3<double> sdot_range = Vec3<double>(50.0, 300.0, 20.0); // Ṡ: normalises |ṡ|
  double lambda_lo = 0.1, lambda_hi = 10.0;  // output universe of λ
  double k_lo = 0.1, k_hi = 150.0;           // output universe of k
  CentroidKind centroid = CentroidKind::kExact;
  int centroid_samples = 101;  // for CentroidKind::kSampled (MATLAB's default)
  SdotKind sdot = SdotKind::kLowpass;
  double sdot_tau_s = 0.05;      // time constant of the kLowpass filter (s), > 0
  double lambda_rate_max = 0.0;  // max |dλ/dt| of the scheduled λ (1/s per s); 0 = no limit
  double k_rate_max = 0.0;       // max |dk/dt| of the scheduled k (k's unit per s); 0 = no limit
  bool is_default_scheduler() const {
    return sdot == SdotKind::kLowpass && sdot_tau_s == 0.05 && lambda_rate_max == 0.0 && k_rate_max == 0.0;
  }
  // The paper's reading, the default of auvtune 0.2 before the low-pass became the default
  // (run keys of runs made with it do not name a scheduler, experiments/run_store.cpp).
  bool is_difference_scheduler() const {
    return sdot == SdotKind::kDifference && sdot_tau_s == 0.05 && lambda_rate_max == 0.0 && k_rate_max == 0.0;
  }
};

// The names of the ṡ estimators as the scenario key fuzzy.sdot takes them.
struct SdotKindName {
  SdotKind kind;
  const char* name;
};
inline constexpr SdotKindName kSdotKinds[] = {
    {SdotKind::kDifference, "difference"}, {SdotKind::kFixedLambda, "fixed_lambda"}, {SdotKind::kLowpass, "lowpass"}};
inline const char* sdot_kind_name(SdotKind kind) {
  for (const SdotKindName& e : kSdotKinds)
    if (e.kind == kind) return e.name;
  return "unknown";
}

struct ControllerSettings {
  AuvParameters model;  // what model-based control inverts (the nominal vehicle)
  double step_s = 1e-3; // h: FSMC's backward difference of s
  SurfaceKind surface = SurfaceKind::kProportional;
  // Boundary layer φ: 0 = exact sign(s); φ > 0 = sat(s/φ) and √(s²+φ²) (smoothed law).
  double boundary_layer = 0.0;
  FuzzySettings fuzzy;
};

}  // namespace auvtune
