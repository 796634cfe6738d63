// The "straightforward scalar implementation" baseline: the same equations as
// plant/ + controllers/ (docs/model.md: 3-DOF model, SMC and STA with the proportional
// surface, RK4 with the law inside the derivative, trapezoid ITAE), written the way a
// textbook or a first MATLAB-to-C++ port writes them:
//   - the state and every matrix are Eigen dynamic-size objects (VectorXd, MatrixXd),
//     J(ψ), C(ν), D(ν) built as matrices at every evaluation and multiplied out;
//   - std::sin / std::cos from libm;
//   - the controller behind a virtual interface, the derivative a std::function.
// M and M⁻¹ are computed once. It is not deliberately slowed down; it is only used by
// bench/rollout_benchmark.cpp as the denominator of the "batched vs naive" ratio, and its
// objective agrees with simulate()'s to rounding (not bit for bit: libm sin/cos, another
// operation order), which the benchmark checks loosely.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <memory>

namespace naive {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Model {
  MatrixXd M, M_inv;
  double x_u = -70, y_v = -100, n_r = -50, x_uu = -100, y_vv = -200, n_rr = -100;
  Model() : M(MatrixXd::Zero(3, 3)) {
    M(0, 0) = 185.0 + 30.0;  // m − X_u̇
    M(1, 1) = 185.0 + 80.0;  // m − Y_v̇
    M(2, 2) = 50.0 + 30.0;   // I_z − N_ṙ
    M_inv = M.inverse();
  }
  static MatrixXd J(double psi) {
    MatrixXd j = MatrixXd::Identity(3, 3);
    j(0, 0) = std::cos(psi);
    j(0, 1) = -std::sin(psi);
    j(1, 0) = std::sin(psi);
    j(1, 1) = std::cos(psi);
    return j;
  }
  static MatrixXd J_dot(double psi, double r) {
    MatrixXd j = MatrixXd::Zero(3, 3);
    j(0, 0) = -std::sin(psi) * r;
    j(0, 1) = -std::cos(psi) * r;
    j(1, 0) = std::cos(psi) * r;
    j(1, 1) = -std::sin(psi) * r;
    return j;
  }
  MatrixXd C(const VectorXd& nu) const {
    MatrixXd c = MatrixXd::Zero(3, 3);
    c(0, 2) = -M(1, 1) * nu(1);
    c(1, 2) = M(0, 0) * nu(0);
    c(2, 0) = M(1, 1) * nu(1);
    c(2, 1) = -M(0, 0) * nu(0);
    return c;
  }
  MatrixXd D(const VectorXd& nu) const {
    MatrixXd d = MatrixXd::Zero(3, 3);
    d(0, 0) = -x_u - x_uu * std::abs(nu(0));
    d(1, 1) = -y_v - y_vv * std::abs(nu(1));
    d(2, 2) = -n_r - n_rr * std::abs(nu(2));
    return d;
  }
};

struct Reference {
  VectorXd pose(double t) const { return (VectorXd(3) << 2 * t, 3 * std::sin(0.5 * t), 0.3).finished(); }
  VectorXd rate(double t) const { return (VectorXd(3) << 2, 1.5 * std::cos(0.5 * t), 0).finished(); }
  VectorXd accel(double t) const { return (VectorXd(3) << 0, -0.75 * std::sin(0.5 * t), 0).finished(); }
};

// x = [ζ (3), ν (3), controller states].
class Controller {
 public:
  virtual ~Controller() = default;
  virtual int states() const = 0;
  // τ and the controller state rate at (t, x).
  virtual VectorXd control(double t, const VectorXd& x, VectorXd* state_rate) const = 0;
};

// Shared by SMC and STA: e, ė and the drift f = J̇ν + J M⁻¹(−Cν − Dν).
class SlidingModeBase : public Controller {
 protected:
  Model model_;
  Reference ref_;
  void errors(double t, const VectorXd& x, VectorXd* e, VectorXd* e_dot, VectorXd* f) const {
    const VectorXd zeta = x.segment(0, 3), nu = x.segment(3, 3);
    const MatrixXd J = Model::J(zeta(2));
    *e = zeta - ref_.pose(t);
    *e_dot = J * nu - ref_.rate(t);
    *f = Model::J_dot(zeta(2), nu(2)) * nu + J * model_.M_inv * (-model_.C(nu) * nu - model_.D(nu) * nu);
  }
  static double sgn(double s) { return s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0); }
};

class Smc : public SlidingModeBase {
 public:
  explicit Smc(const double* theta) : lambda_(3), k_(3) {
    for (int i = 0; i < 3; ++i) {
      lambda_(i) = theta[i];
      k_(i) = theta[3 + i];
    }
  }
  int states() const override { return 0; }
  VectorXd control(double t, const VectorXd& x, VectorXd* state_rate) const override {
    VectorXd e, e_dot, f;
    errors(t, x, &e, &e_dot, &f);
    VectorXd w(3);
    for (int i = 0; i < 3; ++i) {
      const double s = e_dot(i) + lambda_(i) * e(i);
      w(i) = -f(i) + ref_.accel(t)(i) - lambda_(i) * e_dot(i) - k_(i) * sgn(s);
    }
    state_rate->resize(0);
    return model_.M * Model::J(x(2)).transpose() * w;
  }

 private:
  VectorXd lambda_, k_;
};

class Sta : public SlidingModeBase {
 public:
  explicit Sta(const double* theta) : lambda_(3), k1_(3), k2_(3) {
    for (int i = 0; i < 3; ++i) {
      lambda_(i) = theta[i];
      k1_(i) = theta[3 + i];
      k2_(i) = theta[6 + i];
    }
  }
  int states() const override { return 3; }
  VectorXd control(double t, const VectorXd& x, VectorXd* state_rate) const override {
    VectorXd e, e_dot, f;
    errors(t, x, &e, &e_dot, &f);
    VectorXd w(3);
    state_rate->resize(3);
    for (int i = 0; i < 3; ++i) {
      const double s = e_dot(i) + lambda_(i) * e(i);
      w(i) = -f(i) + ref_.accel(t)(i) - lambda_(i) * e_dot(i) - k1_(i) * std::sqrt(std::abs(s)) * sgn(s) + x(6 + i);
      (*state_rate)(i) = -k2_(i) * sgn(s);
    }
    return model_.M * Model::J(x(2)).transpose() * w;
  }

 private:
  VectorXd lambda_, k1_, k2_;
};

struct Result {
  double objective = 0;  // ITAE_x + ITAE_y + ITAE_ψ
  bool nonfinite = false;
};

// Nominal scenario (docs/scenario.md), continuous mode, no disturbance.
inline Result rollout(const Controller& controller, double horizon_s = 40.0, double h = 1e-3) {
  const Model model;
  const Reference ref;
  const long steps = static_cast<long>(horizon_s / h + 0.5);
  VectorXd x = VectorXd::Zero(6 + controller.states());
  x.segment(0, 3) << 1, 9, 0.5;
  x.segment(3, 3) << 1, 1, 0.1;
  const std::function<VectorXd(double, const VectorXd&)> f = [&](double t, const VectorXd& xs) {
    VectorXd rate;
    const VectorXd tau = controller.control(t, xs, &rate);
    const VectorXd nu = xs.segment(3, 3);
    VectorXd dx(xs.size());
    dx.segment(0, 3) = Model::J(xs(2)) * nu;
    dx.segment(3, 3) = model.M_inv * (tau - model.C(nu) * nu - model.D(nu) * nu);
    dx.tail(controller.states()) = rate;
    return dx;
  };
  Result r;
  VectorXd itae = VectorXd::Zero(3);
  for (long n = 0;; ++n) {
    const double t = n * h;
    const double w = (n == 0 || n == steps) ? 0.5 * h : h;
    itae += w * t * (x.segment(0, 3) - ref.pose(t)).cwiseAbs();
    if (n == steps) break;
    const VectorXd k1 = f(t, x);
    const VectorXd k2 = f(t + h / 2, x + h / 2 * k1);
    const VectorXd k3 = f(t + h / 2, x + h / 2 * k2);
    const VectorXd k4 = f(t + h, x + h * k3);
    x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (!x.allFinite()) {
      r.nonfinite = true;
      r.objective = 1e10;
      return r;
    }
  }
  r.objective = itae.sum();
  return r;
}

}  // namespace naive
