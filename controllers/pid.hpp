// Computed-torque PID (docs/model.md, the PID section): the model's drift is cancelled
// through the same input map β⁻¹ as the sliding laws, and a PID acts on the tracking error
//   w = −f + ζ̈_d − K_d ė − K_p e − K_i ∫e,   τ = β⁻¹ w,
// so that, with a perfect model and no disturbance, ë + K_d ė + K_p e + K_i ∫e = 0 per
// channel. ∫e is a controller state integrated with the plant by RK4.
// θ = [kp_x, kp_y, kp_psi, ki_x, ki_y, ki_psi, kd_x, kd_y, kd_psi].
#pragma once

#include "controllers/controller.hpp"
#include "controllers/parameter_spec.hpp"

namespace auvtune {

template <typename S>
class Pid {
 public:
  static constexpr const char* kName = "pid";
  static constexpr const char* kLabel = "PID";
  static constexpr const char* kDescription = "computed-torque PID on the tracking error (9 gains: kp, ki, kd)";
  static constexpr int kIohId = 4;
  static constexpr int kParameters = 9;
  static constexpr int kStates = 3;  // ∫e

  // Bounds (ours; the paper has no PID): K_p ≤ 100 s⁻² (natural frequency up to 10 rad/s),
  // K_i ≤ 50 s⁻³, K_d ≤ 30 s⁻¹ (damping ratio ≥ 1 reachable at every K_p in the box). All far
  // inside RK4's stability limit at h = 1 ms.
  static ParameterSpec parameters(const ControllerSettings&) {
    ParameterSpec spec;
    spec.add_channels("kp", 0.0, 100.0);
    spec.add_channels("ki", 0.0, 50.0);
    spec.add_channels("kd", 0.0, 30.0);
    return spec;
  }

  Pid(const ControllerSettings& settings, const S* theta) : model_(settings.model) {
    for (int i = 0; i < 3; ++i) {
      kp_[i] = theta[i];
      ki_[i] = theta[3 + i];
      kd_[i] = theta[6 + i];
    }
  }

  void initial_states(S* xc) const {
    for (int i = 0; i < kStates; ++i) xc[i] = S(0.0);
  }
  void begin_step(const ControlPoint<S>&, const S*) {}

  void law(const ControlPoint<S>& p, const S* xc, LawOutput<S, kStates>* out) const {
    const TrackingError<S> err = TrackingError<S>::from(p);
    const Vec3<S> f = drift_at(model_, p);
    Vec3<S> w;
    for (int i = 0; i < 3; ++i) {
      w[i] = -f[i] + S(p.ref.accel[i]) - kd_[i] * err.e_dot[i] - kp_[i] * err.e[i] - ki_[i] * xc[i];
      out->state_rate[i] = err.e[i];  // d/dt ∫e
      out->surface[i] = err.e_dot[i] + kp_[i] * err.e[i];  // no surface: traced for plots only
    }
    out->tau_body = model_.inverse_input_map(p.sin_psi, p.cos_psi, w);
  }

  Vec3<S> lambda_in_force() const { return kp_; }
  Vec3<S> k_in_force() const { return kd_; }

 private:
  AuvModel model_;
  Vec3<S> kp_, ki_, kd_;
};

}  // namespace auvtune
