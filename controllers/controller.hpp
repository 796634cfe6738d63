// What every controller of the suite looks like to the rollout (closed_loop/rollout.hpp).
//
// A controller is a class template Controller<S> over the scalar type S (double, a
// ceres::Jet, or the SIMD lane pack), built per rollout from the scenario and a flat
// parameter vector θ, with:
//
//   static constexpr int kStates;   // controller states integrated with the plant by RK4
//                                   // (STA's z, the integral surface's ∫e); may be 0
//   void initial_states(S* xc) const;                      // xc(0)
//   void begin_step(const ControlPoint<S>& p, const S* xc); // once per step at t_n, before
//                                   // RK4 (FSMC's gain scheduler); may update held state
//   void law(const ControlPoint<S>& p, const S* xc, LawOutput<S>* out) const;
//                                   // τ, s and ẋc at one evaluation point (every RK4
//                                   // stage in continuous mode, once per step if sampled)
//   Vec3<S> lambda_in_force() const, k_in_force() const;   // gains, for the trace
//
// The parameter vector's length, names and bounds belong to the controller family
// (closed_loop/controller_family.hpp); nobody else hard-codes them.
#pragma once

#include "plant/auv_model.hpp"
#include "controllers/controller_settings.hpp"
#include "plant/reference.hpp"

namespace auvtune {

// The closed-loop state at one evaluation point, with the reference at that time.
template <typename S>
struct ControlPoint {
  double t_s = 0.0;
  Vec3<S> pose_earth;  // ζ
  Vec3<S> nu_body;     // ν
  S sin_psi, cos_psi;  // of ζ[2], computed once per point by the rollout
  Reference::Sample ref;
  // M⁻¹(−C(ν)ν − D(ν)ν) of this ν, when the rollout computed it with the model the
  // controller inverts (the plant's, no current): the law then reuses it instead of
  // computing it a second time. Same operations on the same values, so the same bits.
  bool has_unforced = false;
  Vec3<S> unforced_accel;
};

// The drift f of the tracking form at p with `model` (the point's shared M⁻¹(−Cν − Dν)
// if it carries one).
template <typename S>
inline Vec3<S> drift_at(const AuvModel& model, const ControlPoint<S>& p) {
  if (p.has_unforced) return model.tracking_drift_from(p.sin_psi, p.cos_psi, p.nu_body, p.unforced_accel);
  return model.tracking_drift(p.sin_psi, p.cos_psi, p.nu_body);
}

template <typename S, int kStates>
struct LawOutput {
  Vec3<S> tau_body;                  // τ (N, N, N·m)
  Vec3<S> surface;                   // s
  Eigen::Matrix<S, kStates, 1> state_rate;  // ẋc
};

// Tracking errors e = ζ − ζ_d, ė = ζ̇ − ζ̇_d (docs/model.md); ζ̇ = J(ψ)ν.
template <typename S>
struct TrackingError {
  Vec3<S> e, e_dot;
  static TrackingError from(const ControlPoint<S>& p) {
    TrackingError out;
    const Vec3<S> pose_rate = AuvModel::pose_rate(p.sin_psi, p.cos_psi, p.nu_body);
    for (int i = 0; i < 3; ++i) {
      out.e[i] = p.pose_earth[i] - S(p.ref.pose[i]);
      out.e_dot[i] = pose_rate[i] - S(p.ref.rate[i]);
    }
    return out;
  }
};

// What every law of docs/model.md shares at one evaluation point: the surface s and the
// equivalent control w_eq, so that
//   SMC, FSMC:  w = w_eq − K switch(s)
//   STA:        w = w_eq − K₁ |s|^½ switch(s) + z.
// Proportional surface: s = ė + Λe,   w_eq = −f + ζ̈_d − Λė.
// Integral surface:     s = ė + Λ∫e,  w_eq = −f + ζ̈_d − Λe   (∫e is a controller state).
template <typename S>
struct SlidingTerms {
  TrackingError<S> err;
  Vec3<S> surface;
  Vec3<S> w_eq;

  static SlidingTerms proportional(const AuvModel& model, const ControlPoint<S>& p, const Vec3<S>& lambda) {
    return make(model, p, lambda, nullptr);
  }
  static SlidingTerms integral(const AuvModel& model, const ControlPoint<S>& p, const Vec3<S>& lambda,
                               const S* integral_of_e) {
    return make(model, p, lambda, integral_of_e);
  }

 private:
  static SlidingTerms make(const AuvModel& model, const ControlPoint<S>& p, const Vec3<S>& lambda,
                           const S* integral_of_e) {
    SlidingTerms t;
    t.err = TrackingError<S>::from(p);
    const Vec3<S> f = drift_at(model, p);
    for (int i = 0; i < 3; ++i) {
      if (integral_of_e == nullptr) {
        t.surface[i] = t.err.e_dot[i] + lambda[i] * t.err.e[i];
        t.w_eq[i] = -f[i] + S(p.ref.accel[i]) - lambda[i] * t.err.e_dot[i];
      } else {
        t.surface[i] = t.err.e_dot[i] + lambda[i] * integral_of_e[i];
        t.w_eq[i] = -f[i] + S(p.ref.accel[i]) - lambda[i] * t.err.e[i];
      }
    }
    return t;
  }
};

// The switching function of the law: sign(s) (the paper), or sat(s/φ) for φ > 0.
template <typename S>
inline S switching(const S& s, double boundary_layer) {
  if (boundary_layer > 0.0) return saturate_unit(s * S(1.0 / boundary_layer));
  return sign(s);
}

}  // namespace auvtune
