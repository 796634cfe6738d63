// Super-twisting sliding-mode controller (docs/model.md).
//   s = ė + Λe
//   w = −f + ζ̈_d − Λė − K₁ |s|^½ sign(s) + z,   ż = −K₂ sign(s),  z(0) = 0
//   τ = β⁻¹ w.
// θ = [λ_x, λ_y, λ_ψ, k1_x, k1_y, k1_ψ, k2_x, k2_y, k2_ψ]. z is part of the ODE state.
// With a boundary layer φ > 0 (gradient tuners only): sign → sat(·/φ), |s| → √(s²+φ²).
#pragma once

#include "controllers/controller.hpp"
#include "controllers/parameter_spec.hpp"
#include "paper/paper_data.hpp"

namespace auvtune {

template <typename S>
class SuperTwisting {
 public:
  static constexpr const char* kName = "sta";
  static constexpr const char* kLabel = "STA-PSO";
  static constexpr const char* kDescription = "super-twisting sliding mode (9 gains: lambda, k1, k2)";
  static constexpr int kIohId = 2;
  static constexpr int kParameters = 9;
  // The paper's PSO search box for STA-PSO (paper/bounds.csv).
  static ParameterSpec parameters(const ControllerSettings&) {
    const PaperBounds& b = paper_bounds("STA-PSO");
    return ParameterSpec{b.names, b.lower, b.upper};
  }
  static constexpr int kStates = 3;  // z

  SuperTwisting(const ControllerSettings& settings, const S* theta)
      : model_(settings.model), boundary_layer_(settings.boundary_layer) {
    for (int i = 0; i < 3; ++i) {
      lambda_[i] = theta[i];
      k1_[i] = theta[3 + i];
      k2_[i] = theta[6 + i];
    }
  }

  void initial_states(S* xc) const {
    for (int i = 0; i < kStates; ++i) xc[i] = S(0.0);
  }
  void begin_step(const ControlPoint<S>&, const S*) {}

  void law(const ControlPoint<S>& p, const S* xc, LawOutput<S, kStates>* out) const {
    const SlidingTerms<S> t = SlidingTerms<S>::proportional(model_, p, lambda_);
    Vec3<S> w;
    for (int i = 0; i < 3; ++i) {
      const S& s = t.surface[i];
      const S sw = switching(s, boundary_layer_);
      const S magnitude = boundary_layer_ > 0.0
                              ? sqrt_of(s * s + S(boundary_layer_ * boundary_layer_))
                              : abs_of(s);
      w[i] = t.w_eq[i] - k1_[i] * sqrt_of(magnitude) * sw + xc[i];
      out->state_rate[i] = -k2_[i] * sw;  // ż = −K₂ sign(s)
    }
    out->surface = t.surface;
    out->tau_body = model_.inverse_input_map(p.sin_psi, p.cos_psi, w);
  }

  Vec3<S> lambda_in_force() const { return lambda_; }
  Vec3<S> k_in_force() const { return k1_; }

 private:
  AuvModel model_;
  double boundary_layer_;
  Vec3<S> lambda_, k1_, k2_;
};

}  // namespace auvtune
