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

// Fuzzy gain scheduler settings of the FSMC (docs/model.md).
struct FuzzySettings {
  Vec3<double> s_range = Vec3<double>(5.0, 30.0, 2.0);       // S: normalises |s|
  Vec3<double> sdot_range = Vec3<double>(50.0, 300.0, 20.0); // Ṡ: normalises |ṡ|
  double lambda_lo = 0.1, lambda_hi = 10.0;  // output universe of λ
  double k_lo = 0.1, k_hi = 150.0;           // output universe of k
  CentroidKind centroid = CentroidKind::kExact;
  int centroid_samples = 101;  // for CentroidKind::kSampled (MATLAB's default)
};

struct ControllerSettings {
  AuvParameters model;  // what model-based control inverts (the nominal vehicle)
  double step_s = 1e-3; // h: FSMC's backward difference of s
  SurfaceKind surface = SurfaceKind::kProportional;
  // Boundary layer φ: 0 = exact sign(s); φ > 0 = sat(s/φ) and √(s²+φ²) (smoothed law).
  double boundary_layer = 0.0;
  FuzzySettings fuzzy;
};

}  // namespace auvtune
