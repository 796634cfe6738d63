// The straightforward scalar baseline: the nominal closed loop of docs/model.md written the
// way a competent engineer writes it in an afternoon, without any of the project's
// machinery — the honest denominator of the speed ratios in bench/rollout_benchmark.cpp.
//
//   - the state a std::array, the model written out component by component from (M1)–(M9):
//     ζ̇ = J(ψ)ν, ν̇ = M⁻¹(−C(ν)ν − D(ν)ν + τ), f = J̇ν + J M⁻¹(−Cν − Dν);
//   - std::sin / std::cos from libm (one sin/cos of ψ and one of ω t per evaluation);
//   - the law a plain struct passed as a template parameter (no virtual call), evaluated
//     at every RK4 stage (continuous mode, (M12)): SMC (C5) or STA (C6) on the proportional
//     surface (C2), τ = M Jᵀ w (C1);
//   - ITAE by the trapezoid rule over the samples t_n = n h (docs/indices.md); only ITAE,
//     the objective — none of the other indices the project's rollout also accumulates.
//   - compiled with the project's flags (-O3 -march=x86-64-v3 -mno-fma -ffp-contract=off).
//
// It solves the same problem as simulate() on the nominal scenario (the paper's vehicle and
// reference, no disturbance, saturation or measurement noise). The arithmetic is written in
// the order of docs/model.md's formulas, which is also the project's (multiplications by
// M⁻¹'s diagonal, the same association), because the SMC's exact sign(s) turns a rounding
// difference into a different chattering sequence (with divisions by m_u, m_v, m_r instead
// of multiplications by their inverses the objective moves by about 1 %). What still
// differs is libm's sin/cos; tests/straightforward_rollout_test.cpp bounds the effect on the
// objective (relative 1e-9) and checks that with the project's sin/cos plugged in
// (the Trig parameter) the objective is simulate()'s bit for bit.
#pragma once

#include <array>
#include <cmath>

namespace straightforward {

struct Libm {
  static void sin_cos(double x, double* s, double* c) {
    *s = std::sin(x);
    *c = std::cos(x);
  }
};

// The paper's Table 2 (Fossen's signs): M = diag(m − X_u̇, m − Y_v̇, I_z − N_ṙ), D(ν) linear +
// quadratic; docs/model.md (M3)–(M6).
struct Vehicle {
  double m_u = 185.0 + 30.0, m_v = 185.0 + 80.0, m_r = 50.0 + 30.0;
  double inv_m_u = 1.0 / m_u, inv_m_v = 1.0 / m_v, inv_m_r = 1.0 / m_r;
  double x_u = -70.0, y_v = -100.0, n_r = -50.0, x_uu = -100.0, y_vv = -200.0, n_rr = -100.0;

  // M⁻¹(−C(ν)ν − D(ν)ν): C(ν)ν = [−m_v v r, m_u u r, m_v v u − m_u u v], D(ν)ν diagonal.
  std::array<double, 3> unforced(double u, double v, double r) const {
    const double cu = -m_v * v * r, cv = m_u * u * r, cr = m_v * v * u - m_u * u * v;
    const double du = (-x_u - x_uu * std::abs(u)) * u;
    const double dv = (-y_v - y_vv * std::abs(v)) * v;
    const double dr = (-n_r - n_rr * std::abs(r)) * r;
    return {(-cu - du) * inv_m_u, (-cv - dv) * inv_m_v, (-cr - dr) * inv_m_r};
  }
};

inline double sgn(double s) { return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0); }

// What a law sees at one evaluation point: the state, sin/cos of ψ, the reference
// ζ_d(t) = [2 t, 3 sin(0.5 t), 0.3] and its derivatives (docs/scenario.md), and the model.
struct Point {
  const double* x;
  double c, s;
  double zd[3], zd_dot[3], zd_ddot[3];
  std::array<double, 3> a;  // M⁻¹(−Cν − Dν)
};

// e, ė, s = ė + Λe and w_eq = −f + ζ̈_d − Λė for channel i, (C2).
struct Sliding {
  double s[3], w_eq[3];
  Sliding(const Point& p, const double* lambda) {
    const double u = p.x[3], v = p.x[4], r = p.x[5];
    const double zeta_dot[3] = {p.c * u - p.s * v, p.s * u + p.c * v, r};
    const double f[3] = {r * (-p.s * u - p.c * v) + (p.c * p.a[0] - p.s * p.a[1]),
                         r * (p.c * u - p.s * v) + (p.s * p.a[0] + p.c * p.a[1]), p.a[2]};
    for (int i = 0; i < 3; ++i) {
      const double e = p.x[i] - p.zd[i];
      const double e_dot = zeta_dot[i] - p.zd_dot[i];
      s[i] = e_dot + lambda[i] * e;
      w_eq[i] = -f[i] + p.zd_ddot[i] - lambda[i] * e_dot;
    }
  }
};

// τ = M Jᵀ(ψ) w, (C1).
inline std::array<double, 3> body_force(const Vehicle& v, const Point& p, const double* w) {
  return {v.m_u * (p.c * w[0] + p.s * w[1]), v.m_v * (-p.s * w[0] + p.c * w[1]), v.m_r * w[2]};
}

// θ = [λ (3), k (3)]: w = w_eq − K sign(s).
struct Smc {
  static constexpr int kStates = 0;
  double lambda[3], k[3];
  explicit Smc(const double* theta) {
    for (int i = 0; i < 3; ++i) {
      lambda[i] = theta[i];
      k[i] = theta[3 + i];
    }
  }
  std::array<double, 3> tau(const Vehicle& v, const Point& p, double*) const {
    const Sliding t(p, lambda);
    double w[3];
    for (int i = 0; i < 3; ++i) w[i] = t.w_eq[i] - k[i] * sgn(t.s[i]);
    return body_force(v, p, w);
  }
};

// θ = [λ (3), k1 (3), k2 (3)]: w = w_eq − K₁ |s|^½ sign(s) + z, ż = −K₂ sign(s); z = x[6..8].
struct Sta {
  static constexpr int kStates = 3;
  double lambda[3], k1[3], k2[3];
  explicit Sta(const double* theta) {
    for (int i = 0; i < 3; ++i) {
      lambda[i] = theta[i];
      k1[i] = theta[3 + i];
      k2[i] = theta[6 + i];
    }
  }
  std::array<double, 3> tau(const Vehicle& v, const Point& p, double* z_dot) const {
    const Sliding t(p, lambda);
    double w[3];
    for (int i = 0; i < 3; ++i) {
      w[i] = t.w_eq[i] - k1[i] * std::sqrt(std::abs(t.s[i])) * sgn(t.s[i]) + p.x[6 + i];
      z_dot[i] = -k2[i] * sgn(t.s[i]);
    }
    return body_force(v, p, w);
  }
};

struct Result {
  double itae[3] = {0.0, 0.0, 0.0};
  double objective = 0.0;  // ITAE_x + ITAE_y + ITAE_ψ (1e10 if the state blew up)
  bool nonfinite = false;
};

// The nominal scenario: ζ(0) = [1, 9, 0.5], ν(0) = [1, 1, 0.1], horizon T, step h, RK4.
template <typename Law, typename Trig = Libm>
Result rollout(const Law& law, double horizon_s = 40.0, double h = 1e-3) {
  constexpr int kDim = 6 + Law::kStates;
  using State = std::array<double, kDim>;
  const Vehicle vehicle;
  const double vx = 2.0, amplitude = 3.0, omega = 0.5, psi_d = 0.3;
  const auto f = [&](double t, const State& x) {
    Point p;
    p.x = x.data();
    Trig::sin_cos(x[2], &p.s, &p.c);
    double sr, cr;
    Trig::sin_cos(omega * t, &sr, &cr);
    p.zd[0] = vx * t, p.zd[1] = amplitude * sr, p.zd[2] = psi_d;
    p.zd_dot[0] = vx, p.zd_dot[1] = amplitude * omega * cr, p.zd_dot[2] = 0.0;
    p.zd_ddot[0] = 0.0, p.zd_ddot[1] = -amplitude * omega * omega * sr, p.zd_ddot[2] = 0.0;
    p.a = vehicle.unforced(x[3], x[4], x[5]);
    State dx;
    const std::array<double, 3> tau = law.tau(vehicle, p, dx.data() + 6);
    dx[0] = p.c * x[3] - p.s * x[4];
    dx[1] = p.s * x[3] + p.c * x[4];
    dx[2] = x[5];
    dx[3] = p.a[0] + tau[0] * vehicle.inv_m_u;
    dx[4] = p.a[1] + tau[1] * vehicle.inv_m_v;
    dx[5] = p.a[2] + tau[2] * vehicle.inv_m_r;
    return dx;
  };
  const auto axpy = [](const State& x, double a, const State& k) {
    State y;
    for (int i = 0; i < kDim; ++i) y[i] = x[i] + a * k[i];
    return y;
  };
  const long steps = static_cast<long>(horizon_s / h + 0.5);
  State x{};
  x[0] = 1.0, x[1] = 9.0, x[2] = 0.5, x[3] = 1.0, x[4] = 1.0, x[5] = 0.1;
  Result r;
  for (long n = 0;; ++n) {
    const double t = static_cast<double>(n) * h;
    const double wt = ((n == 0 || n == steps) ? 0.5 * h : h) * t;
    double sr, cr;
    Trig::sin_cos(omega * t, &sr, &cr);
    r.itae[0] += wt * std::abs(x[0] - vx * t);
    r.itae[1] += wt * std::abs(x[1] - amplitude * sr);
    r.itae[2] += wt * std::abs(x[2] - psi_d);
    if (n == steps) break;
    const State k1 = f(t, x);
    const State k2 = f(t + 0.5 * h, axpy(x, 0.5 * h, k1));
    const State k3 = f(t + 0.5 * h, axpy(x, 0.5 * h, k2));
    const State k4 = f(t + h, axpy(x, h, k3));
    bool finite = true;
    for (int i = 0; i < kDim; ++i) {
      x[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      finite = finite && std::isfinite(x[i]);
    }
    if (!finite) {
      r.nonfinite = true;
      r.objective = 1e10;
      return r;
    }
  }
  r.objective = r.itae[0] + r.itae[1] + r.itae[2];
  return r;
}

}  // namespace straightforward
