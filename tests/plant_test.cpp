// Plant: RK4 order, passivity of the unforced vehicle, sin/cos kernel, double vs Jet.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "objectives/jet_scalar.hpp"
#include "plant/auv_model.hpp"
#include "plant/rk4.hpp"
#include "closed_loop/rollout.hpp"
#include "controllers/smc.hpp"

namespace auvtune {
namespace {

using State2 = Eigen::Matrix<double, 2, 1>;

// ẍ = −x − 0.1 ẋ + sin t: smooth, with no closed form needed — compare against a
// reference solution at a tiny step.
State2 damped_oscillator(double t, const State2& x) {
  return State2(x[1], -x[0] - 0.1 * x[1] + std::sin(t));
}

State2 integrate(double h, double horizon) {
  State2 x(1.0, 0.0);
  const long n = static_cast<long>(std::lround(horizon / h));
  for (long i = 0; i < n; ++i) {
    const double t = i * h;
    x = rk4_step(t, x, damped_oscillator(t, x), h, damped_oscillator);
  }
  return x;
}

TEST(Rk4, HalvingTheStepDividesTheErrorBySixteen) {
  const State2 reference = integrate(1e-4, 5.0);
  const double e1 = (integrate(0.1, 5.0) - reference).norm();
  const double e2 = (integrate(0.05, 5.0) - reference).norm();
  const double e3 = (integrate(0.025, 5.0) - reference).norm();
  EXPECT_NEAR(e1 / e2, 16.0, 1.5);
  EXPECT_NEAR(e2 / e3, 16.0, 1.5);
}

TEST(SinCosKernel, MatchesLibmToAFewUlp) {
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i * 0.0123;
    double s, c;
    sin_cos_kernel(x, &s, &c);
    EXPECT_NEAR(s, std::sin(x), 4e-16 * std::max(1.0, std::abs(x))) << x;
    EXPECT_NEAR(c, std::cos(x), 4e-16 * std::max(1.0, std::abs(x))) << x;
  }
}

TEST(SinCosKernel, ShortcutWithoutReductionHasTheBitsOfTheReducedPath) {
  // The double kernel skips the reduction by π/2 for |x| < kSinCosNoReductionBound; the
  // lanes always reduce. Both must give the same bits (the scalar and the batched rollout
  // are compared with EXPECT_EQ), near the bound, near 0 and at ±0 included.
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-300, 5e-324, kSinCosNoReductionBound,
                            std::nextafter(kSinCosNoReductionBound, 0.0), -std::nextafter(kSinCosNoReductionBound, 0.0)};
  for (int i = -200000; i <= 200000; ++i) xs.push_back(i * (kSinCosNoReductionBound / 200000.0));
  for (const double x : xs) {
    double s_fast, c_fast, s_full, c_full;
    sin_cos_kernel(x, &s_fast, &c_fast);
    sin_cos_reduced(x, &s_full, &c_full);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(s_fast), std::bit_cast<std::uint64_t>(s_full)) << x;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(c_fast), std::bit_cast<std::uint64_t>(c_full)) << x;
  }
}

TEST(AuvModel, UnforcedVehicleLosesKineticEnergy) {
  // T = ½ νᵀ M ν; with τ = 0, Ṫ = −νᵀ D(ν) ν < 0 (νᵀC(ν)ν = 0): passivity (docs/model.md).
  const AuvModel model;
  Eigen::Matrix<double, 6, 1> x;
  x << 0, 0, 0.3, 1.5, -0.8, 0.4;
  auto f = [&](double, const Eigen::Matrix<double, 6, 1>& s) {
    Eigen::Matrix<double, 6, 1> d;
    const Vec3<double> nu = s.segment<3>(3);
    const Vec3<double> rate = AuvModel::pose_rate(std::sin(s[2]), std::cos(s[2]), nu);
    const Vec3<double> no_force = Vec3<double>::Zero();
    const Vec3<double> acc = model.body_acceleration(nu, no_force);
    d.head<3>() = rate;
    d.tail<3>() = acc;
    return d;
  };
  auto energy = [&](const Eigen::Matrix<double, 6, 1>& s) {
    return 0.5 * (model.m_u() * s[3] * s[3] + model.m_v() * s[4] * s[4] + model.m_r() * s[5] * s[5]);
  };
  double previous = energy(x);
  for (int i = 0; i < 5000; ++i) {
    x = rk4_step(i * 1e-3, x, f(i * 1e-3, x), 1e-3, f);
    const double now = energy(x);
    ASSERT_LT(now, previous) << "step " << i;
    previous = now;
  }
  EXPECT_LT(previous, 0.5 * energy((Eigen::Matrix<double, 6, 1>() << 0, 0, 0.3, 1.5, -0.8, 0.4).finished()));
}

TEST(AuvModel, CoriolisDoesNoWork) {
  // νᵀ(−C(ν)ν) = 0: with damping removed, the unforced energy rate is zero.
  AuvParameters p;
  p.x_u = p.y_v = p.n_r = p.x_uu = p.y_vv = p.n_rr = 0.0;
  const AuvModel model(p);
  const Vec3<double> nu(1.2, -0.7, 0.35);
  const Vec3<double> a = model.unforced_acceleration(nu);
  const double power = model.m_u() * nu[0] * a[0] + model.m_v() * nu[1] * a[1] + model.m_r() * nu[2] * a[2];
  EXPECT_NEAR(power, 0.0, 1e-12);
}

TEST(AuvModel, InverseInputMapInvertsBeta) {
  // β = J M⁻¹: applying τ = β⁻¹w and then β must give w back.
  const AuvModel model;
  const double psi = 0.7;
  const Vec3<double> w(0.3, -1.1, 0.25);
  const Vec3<double> tau = model.inverse_input_map(std::sin(psi), std::cos(psi), w);
  const Vec3<double> body(tau[0] / model.m_u(), tau[1] / model.m_v(), tau[2] / model.m_r());
  const Vec3<double> back = AuvModel::pose_rate(std::sin(psi), std::cos(psi), body);
  EXPECT_NEAR((back - w).norm(), 0.0, 1e-12);
}

TEST(Rollout, DoubleAndJetGiveTheSameValues) {
  Scenario s;
  s.horizon_s = 2.0;
  const double theta[6] = {3, 3, 2, 5, 40, 3};
  const Indices<double> d = rollout<double, Smc>(s, theta);
  using J = ceres::Jet<double, 6>;
  J theta_jet[6];
  for (int i = 0; i < 6; ++i) theta_jet[i] = J(theta[i], i);
  const Indices<J> j = rollout<J, Smc>(s, theta_jet);
  EXPECT_EQ(d.objective, j.objective.a);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(d.channel[c].iae, j.channel[c].iae.a);
    EXPECT_EQ(d.channel[c].ise, j.channel[c].ise.a);
    EXPECT_EQ(d.channel[c].rmse, j.channel[c].rmse.a);
  }
}

TEST(Rollout, JetGradientOfSmoothedLawMatchesFiniteDifferences) {
  Scenario s;
  s.horizon_s = 2.0;
  s.boundary_layer = 0.5;  // smooth law: the objective is differentiable
  const double theta[6] = {3, 3, 2, 5, 40, 3};
  using J = ceres::Jet<double, 6>;
  J theta_jet[6];
  for (int i = 0; i < 6; ++i) theta_jet[i] = J(theta[i], i);
  const Indices<J> j = rollout<J, Smc>(s, theta_jet);
  for (int i = 0; i < 6; ++i) {
    double tp[6], tm[6];
    std::copy(theta, theta + 6, tp);
    std::copy(theta, theta + 6, tm);
    const double step = 1e-5 * std::max(1.0, theta[i]);
    tp[i] += step;
    tm[i] -= step;
    const double fd = (rollout<double, Smc>(s, tp).objective - rollout<double, Smc>(s, tm).objective) / (2 * step);
    EXPECT_NEAR(j.objective.v[i], fd, 1e-4 * std::max(1.0, std::abs(fd))) << "parameter " << i;
  }
}

}  // namespace
}  // namespace auvtune
