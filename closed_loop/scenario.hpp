// The typed, validated description of one closed-loop experiment (docs/model.md, docs/scenario.md).
// Built by closed_loop/scenario_file.hpp from scenarios/*.toml; everything below takes this.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "controllers/controller_settings.hpp"
#include "plant/auv_model.hpp"
#include "plant/reference.hpp"

namespace auvtune {

// Controller evaluation inside RK4 (docs/scenario.md).
enum class ControllerMode {
  kContinuous,  // law evaluated at every RK4 stage, controller integrators in the ODE
  kSampled,     // τ computed at t_n and held over [t_n, t_n+1) (digital controller at 1/h)
};



// E(t) = level · n(t), n ~ N(0, I) per step, held over the step (docs/model.md), plus the
// beyond-the-paper perturbations: constant ocean current, actuator saturation.
struct Disturbance {
  double level = 0.0;       // N (or N·m for yaw) per unit normal; 0 = nominal scenario
  std::uint64_t seed = 1;   // seed of the per-step noise
  // false: n(t) has three independent entries; true: n(t) = (n₁, n₁, n₁), one standard
  // normal (the first entry of the same draw) applied to all three channels.
  bool shared = false;
  double current_speed_mps = 0.0;     // constant earth-frame current
  double current_direction_rad = 0.0; // direction of the current in the earth frame
  Vec3<double> tau_max = Vec3<double>::Zero();  // |τ_i| ≤ tau_max_i; 0 = unlimited
};


// Noise on the state the controller is fed (not on the plant): ζ_meas = ζ + σ_ζ ⊙ n_ζ,
// ν_meas = ν + σ_ν ⊙ n_ν, with n ~ N(0, I) drawn per step (per control sample in sampled
// mode) from counter-based streams of `seed` and held over it (docs/model.md). 0 = exact.
struct MeasurementNoise {
  Vec3<double> pose_std = Vec3<double>::Zero();  // m, m, rad
  Vec3<double> nu_std = Vec3<double>::Zero();    // m/s, m/s, rad/s
  std::uint64_t seed = 2;
  bool active() const { return !(pose_std.isZero(0.0) && nu_std.isZero(0.0)); }
};

struct Scenario {
  std::string name = "paper";
  Vec3<double> pose0 = Vec3<double>(1.0, 9.0, 0.5);  // ζ(0): x m, y m, ψ rad
  Vec3<double> nu0 = Vec3<double>(1.0, 1.0, 0.1);    // ν(0): u m/s, v m/s, r rad/s
  Reference reference;
  double step_s = 1e-3;
  double horizon_s = 40.0;
  ControllerMode mode = ControllerMode::kContinuous;
  // Sampled mode: τ is recomputed every control_period_s (a whole number of steps) and held
  // in between — a digital controller slower than the integrator; 0 = every step.
  double control_period_s = 0.0;
  MeasurementNoise measurement;
  AuvParameters plant;            // the simulated vehicle
  double plant_mass_scale = 1.0;  // model mismatch: plant = nominal scaled
  double plant_damping_scale = 1.0;
  AuvParameters controller_model;  // what model-based control inverts (nominal)
  Disturbance disturbance;
  SurfaceKind surface = SurfaceKind::kProportional;
  // Boundary layer φ of the switching law: 0 = exact sign(s) (the paper); φ > 0 replaces
  // sign(s) by sat(s/φ) and |s| in STA's √|s| by √(s²+φ²) — a smoothed law offered to
  // gradient tuners only, always labelled.
  double boundary_layer = 0.0;
  FuzzySettings fuzzy;

  long steps() const { return static_cast<long>(horizon_s / step_s + 0.5); }
  // Steps per control sample (≥ 1).
  long control_period_steps() const {
    return control_period_s > 0.0 ? std::max(1L, static_cast<long>(control_period_s / step_s + 0.5)) : 1L;
  }
  ControllerSettings controller_settings() const {
    // The law's sampling interval: what FSMC's backward difference of s divides by.
    const double period_s = static_cast<double>(control_period_steps()) * step_s;
    return ControllerSettings{controller_model, control_period_steps() > 1 ? period_s : step_s, surface,
                              boundary_layer, fuzzy};
  }
  AuvParameters simulated_plant() const {
    return plant.scaled(plant_mass_scale, plant_damping_scale);
  }
};

// `scenario` started from `pose0` instead of its own ζ(0) (a batch member's own start,
// closed_loop/batch_rollout.hpp).
inline Scenario started_from(Scenario scenario, const Vec3<double>& pose0) {
  scenario.pose0 = pose0;
  return scenario;
}

}  // namespace auvtune
