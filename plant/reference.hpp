// The reference trajectory ζ_d(t) the vehicle tracks (docs/model.md) and its first two
// derivatives, evaluated in double (the reference does not depend on θ).
#pragma once

#include "plant/auv_model.hpp"
#include "plant/scalar_math.hpp"

namespace auvtune {

// ζ_d(t) = [v_x t, A sin(ω t), ψ_d] (docs/scenario.md) and its first two derivatives.
struct Reference {
  double x_speed_mps = 2.0;
  double y_amplitude_m = 3.0;
  double y_omega_radps = 0.5;
  double psi_rad = 0.3;

  struct Sample {
    Vec3<double> pose, rate, accel;  // ζ_d, ζ̇_d, ζ̈_d (earth frame)
  };
  Sample at(double t_s) const {
    double s, c;
    sin_cos_kernel(y_omega_radps * t_s, &s, &c);
    Sample out;
    out.pose = Vec3<double>(x_speed_mps * t_s, y_amplitude_m * s, psi_rad);
    out.rate = Vec3<double>(x_speed_mps, y_amplitude_m * y_omega_radps * c, 0.0);
    out.accel = Vec3<double>(0.0, -y_amplitude_m * y_omega_radps * y_omega_radps * s, 0.0);
    return out;
  }
};

}  // namespace auvtune
