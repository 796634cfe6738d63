// 3-DOF AUV in the horizontal plane (docs/model.md), written once for every scalar type.
//   ζ̇ = J(ψ) ν,   M ν̇ = −C(ν) ν − D(ν) ν + τ + E(t)
// ζ = [x, y, ψ] earth frame (m, m, rad); ν = [u, v, r] body frame (m/s, m/s, rad/s);
// τ = [surge N, sway N, yaw N·m] body frame.
#pragma once

#include <Eigen/Core>

#include <cstring>

#include "plant/scalar_math.hpp"

namespace auvtune {

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

// Table 2 of the paper with Fossen's signs (added masses and damping derivatives < 0).
struct AuvParameters {
  double m_kg = 185.0;
  double iz_kgm2 = 50.0;
  double x_udot_kg = -30.0;
  double y_vdot_kg = -80.0;
  double n_rdot_kgm2 = -30.0;
  double x_u = -70.0;    // kg/s
  double y_v = -100.0;   // kg/s
  double n_r = -50.0;    // kg m²/s
  double x_uu = -100.0;  // kg/m
  double y_vv = -200.0;  // kg/m
  double n_rr = -100.0;  // kg m²

  // M = diag(m − X_u̇, m − Y_v̇, I_z − N_ṙ) = diag(215, 265, 80) nominally.
  double m_u() const { return m_kg - x_udot_kg; }
  double m_v() const { return m_kg - y_vdot_kg; }
  double m_r() const { return iz_kgm2 - n_rdot_kgm2; }

  // All inertia terms scaled by `mass`, all damping terms by `damping` (model mismatch).
  AuvParameters scaled(double mass, double damping) const {
    AuvParameters p = *this;
    p.m_kg *= mass; p.iz_kgm2 *= mass; p.x_udot_kg *= mass; p.y_vdot_kg *= mass; p.n_rdot_kgm2 *= mass;
    p.x_u *= damping; p.y_v *= damping; p.n_r *= damping;
    p.x_uu *= damping; p.y_vv *= damping; p.n_rr *= damping;
    return p;
  }
};

// Whether two parameter sets are the same bits (then the two models compute the same
// values from the same inputs; == would also call 0.0 and −0.0 equal).
inline bool same_bits(const AuvParameters& a, const AuvParameters& b) {
  return std::memcmp(&a, &b, sizeof(AuvParameters)) == 0;
}

// The model in the form the simulation and the controllers evaluate. Const after
// construction; every evaluation is a pure function of its arguments.
class AuvModel {
 public:
  explicit AuvModel(const AuvParameters& p = AuvParameters())
      : params_(p),
        m_u_(p.m_u()), m_v_(p.m_v()), m_r_(p.m_r()),
        inv_m_u_(1.0 / m_u_), inv_m_v_(1.0 / m_v_), inv_m_r_(1.0 / m_r_) {}

  const AuvParameters& parameters() const { return params_; }
  double m_u() const { return m_u_; }
  double m_v() const { return m_v_; }
  double m_r() const { return m_r_; }

  // ζ̇ = J(ψ) ν (docs/model.md), given sin ψ and cos ψ.
  template <typename S>
  static Vec3<S> pose_rate(const S& sin_psi, const S& cos_psi, const Vec3<S>& nu_body) {
    return Vec3<S>(cos_psi * nu_body[0] - sin_psi * nu_body[1],
                   sin_psi * nu_body[0] + cos_psi * nu_body[1], nu_body[2]);
  }

  // M⁻¹(−C(ν)ν − D(ν)ν): body acceleration without forces (docs/model.md), with
  // C(ν)ν = [−m_v v r, m_u u r, m_v v u − m_u u v] and
  // D(ν) = diag(−X_u − X_|u|u|u|, −Y_v − Y_|v|v|v|, −N_r − N_|r|r|r|).
  template <typename S>
  Vec3<S> unforced_acceleration(const Vec3<S>& nu_body) const {
    const S& u = nu_body[0];
    const S& v = nu_body[1];
    const S& r = nu_body[2];
    const S c_u = S(-m_v_) * v * r;
    const S c_v = S(m_u_) * u * r;
    const S c_r = S(m_v_) * v * u - S(m_u_) * u * v;
    const S d_u = (S(-params_.x_u) - S(params_.x_uu) * abs_of(u)) * u;
    const S d_v = (S(-params_.y_v) - S(params_.y_vv) * abs_of(v)) * v;
    const S d_r = (S(-params_.n_r) - S(params_.n_rr) * abs_of(r)) * r;
    return Vec3<S>((-c_u - d_u) * S(inv_m_u_), (-c_v - d_v) * S(inv_m_v_),
                   (-c_r - d_r) * S(inv_m_r_));
  }

  // ν̇ = M⁻¹(−C(ν)ν − D(ν)ν + τ) with τ including the disturbance E.
  template <typename S>
  Vec3<S> body_acceleration(const Vec3<S>& nu_body, const Vec3<S>& force_body) const {
    return body_acceleration_from(unforced_acceleration(nu_body), force_body);
  }
  // The same, given a = unforced_acceleration(ν) already computed (the rollout shares it
  // with the control law when both use this model: closed_loop/rollout.hpp).
  template <typename S>
  Vec3<S> body_acceleration_from(Vec3<S> a, const Vec3<S>& force_body) const {
    a[0] = a[0] + force_body[0] * S(inv_m_u_);
    a[1] = a[1] + force_body[1] * S(inv_m_v_);
    a[2] = a[2] + force_body[2] * S(inv_m_r_);
    return a;
  }

  // Tracking form ζ̈ = f(ζ, ν) + β(ψ) τ (docs/model.md): f = J̇ν + J M⁻¹(−Cν − Dν),
  // J̇ = r·dJ/dψ, so J̇ν = r·[−sψ u − cψ v, cψ u − sψ v, 0].
  template <typename S>
  Vec3<S> tracking_drift(const S& sin_psi, const S& cos_psi, const Vec3<S>& nu_body) const {
    return tracking_drift_from(sin_psi, cos_psi, nu_body, unforced_acceleration(nu_body));
  }
  // The same, given a = unforced_acceleration(ν) already computed.
  template <typename S>
  Vec3<S> tracking_drift_from(const S& sin_psi, const S& cos_psi, const Vec3<S>& nu_body, const Vec3<S>& a) const {
    const S& u = nu_body[0];
    const S& v = nu_body[1];
    const S& r = nu_body[2];
    return Vec3<S>(r * (-sin_psi * u - cos_psi * v) + (cos_psi * a[0] - sin_psi * a[1]),
                   r * (cos_psi * u - sin_psi * v) + (sin_psi * a[0] + cos_psi * a[1]), a[2]);
  }

  // τ = β⁻¹ w = M Jᵀ(ψ) w (docs/model.md): the body force that produces earth-frame
  // acceleration w on top of the drift.
  template <typename S>
  Vec3<S> inverse_input_map(const S& sin_psi, const S& cos_psi, const Vec3<S>& w_earth) const {
    return Vec3<S>(S(m_u_) * (cos_psi * w_earth[0] + sin_psi * w_earth[1]),
                   S(m_v_) * (-sin_psi * w_earth[0] + cos_psi * w_earth[1]), S(m_r_) * w_earth[2]);
  }

 private:
  AuvParameters params_;
  double m_u_, m_v_, m_r_;
  double inv_m_u_, inv_m_v_, inv_m_r_;
};

}  // namespace auvtune
