// Classical sliding-mode controller (paper eq. 14, docs/model.md).
//   proportional surface (default): s = ė + Λe,   w = −f + ζ̈_d − Λė − K sign(s)
//   integral surface (as printed):  s = ė + Λ∫e,  w = −f + ζ̈_d − Λe − K sign(s)
//   τ = β⁻¹ w = M Jᵀ w.
// θ = [λ_x, λ_y, λ_ψ, k_x, k_y, k_ψ].
#pragma once

#include "controllers/controller.hpp"
#include "controllers/parameter_spec.hpp"
#include "paper/paper_data.hpp"

namespace auvtune {

template <typename S>
class Smc {
 public:
  static constexpr const char* kName = "smc";
  static constexpr const char* kLabel = "SMC-PSO";  // the paper's label of the tuned law
  static constexpr const char* kDescription = "classical sliding mode, w = w_eq - K sign(s) (6 gains)";
  static constexpr int kIohId = 1;
  static constexpr int kParameters = 6;
  // The paper's PSO search box for SMC-PSO (paper/bounds.csv).
  static ParameterSpec parameters(const ControllerSettings&) {
    const PaperBounds& b = paper_bounds("SMC-PSO");
    return ParameterSpec{b.names, b.lower, b.upper};
  }
  // ∫e for the integral surface; with the proportional surface its rate is +0 and it stays 0.
  static constexpr int kStates = 3;
  static bool states_constant(const ControllerSettings& settings) { return settings.surface == SurfaceKind::kProportional; }

  Smc(const ControllerSettings& settings, const S* theta)
      : model_(settings.model), surface_(settings.surface), boundary_layer_(settings.boundary_layer) {
    for (int i = 0; i < 3; ++i) {
      lambda_[i] = theta[i];
      k_[i] = theta[3 + i];
    }
  }

  void initial_states(S* xc) const {
    for (int i = 0; i < kStates; ++i) xc[i] = S(0.0);
  }
  void begin_step(const ControlPoint<S>&, const S*) {}

  void law(const ControlPoint<S>& p, const S* xc, LawOutput<S, kStates>* out) const {
    const bool integral = surface_ == SurfaceKind::kIntegral;
    const SlidingTerms<S> t = integral ? SlidingTerms<S>::integral(model_, p, lambda_, xc)
                                       : SlidingTerms<S>::proportional(model_, p, lambda_);
    Vec3<S> w;
    for (int i = 0; i < 3; ++i) {
      w[i] = t.w_eq[i] - k_[i] * switching(t.surface[i], boundary_layer_);
      out->state_rate[i] = integral ? t.err.e[i] : S(0.0);  // d/dt ∫e
    }
    out->surface = t.surface;
    out->tau_body = model_.inverse_input_map(p.sin_psi, p.cos_psi, w);
  }

  Vec3<S> lambda_in_force() const { return lambda_; }
  Vec3<S> k_in_force() const { return k_; }

 private:
  AuvModel model_;
  SurfaceKind surface_;
  double boundary_layer_;
  Vec3<S> lambda_, k_;
};

}  // namespace auvtune
