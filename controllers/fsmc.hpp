// Fuzzy sliding-mode controller (docs/model.md): the SMC law (proportional surface) with
// λ_i(t), k_i(t) set per channel by the Mamdani scheduler of controllers/fuzzy_scheduler.hpp,
// updated once per step at t_n (begin_step) and held over the step.
//   s_i(t_n) = ė_i + λ_i e_i  with the λ in force (at n = 0: the Med peak of λ_i)
//   ṡ_i ≈ (s_i(t_n) − s_i(t_{n−1})) / h   (0 at n = 0)
//   a = min(|s_i| / S_i, 1),  b = min(|ṡ_i| / Ṡ_i, 1)  →  (λ_i, k_i) = scheduler(a, b; Θ)
// Scheduler variants (FuzzySettings::sdot, lambda_rate_max, k_rate_max; docs/model.md):
//   difference    ṡ as above (the paper's reading; its Δλ·e/h term drives a step-to-step
//                 cycle of the gains);
//   fixed_lambda  ṡ from s̄_i = ė_i + λ̄_i e_i, λ̄_i = the middle λ peak, so the scheduler's
//                 own Δλ does not enter ṡ (a and the law still use the λ in force);
//   lowpass       ṡ_f ← ṡ_f + α (ṡ − ṡ_f), α = 1 − exp(−h/τ), ṡ_f = 0 at n = 0 (default,
//                 τ = 50 ms);
//   rate limits   λ_n = λ_{n−1} + clamp(λ* − λ_{n−1}, ±r_λ h), the same for k.
// The scheduler's memory (s_{n−1}, ṡ_f, the gains in force) is discrete state held between
// control samples and updated in begin_step, not ODE state: kStates stays 0, so the lanes
// and Jet instantiations carry it as plain members.
// θ = Θ (18): [λ_x^{L,M,H}, λ_y^{L,M,H}, λ_ψ^{L,M,H}, k_x^{L,M,H}, k_y^{L,M,H}, k_ψ^{L,M,H}].
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "controllers/controller.hpp"
#include "controllers/parameter_spec.hpp"
#include "controllers/fuzzy_scheduler.hpp"

namespace auvtune {

// Per-channel inputs and prepared outputs (prepare_output: peaks clamped to the universe and
// sorted, segment widths) of the three channels x, y, ψ.
template <typename S>
using PerChannel = std::array<S, 3>;
template <typename S>
using OutputsPerChannel = std::array<PreparedOutput<S>, 3>;

// The scheduler of the three channels on the project's scalar types. The batched rollout
// overloads this for lane packs (controllers/fsmc_lanes.hpp).
template <typename S>
inline PerChannel<ChannelSchedule<S>> fsmc_schedule(const PerChannel<S>& a, const PerChannel<S>& b,
                                                    const OutputsPerChannel<S>& lambda, const OutputsPerChannel<S>& k,
                                                    const FuzzySettings& fz) {
  if (fz.centroid == CentroidKind::kSampled) {
    const Universe<S> lu{S(fz.lambda_lo), S(fz.lambda_hi)};
    const Universe<S> ku{S(fz.k_lo), S(fz.k_hi)};
    PerChannel<ChannelSchedule<S>> out;
    for (int c = 0; c < 3; ++c)
      out[c] = schedule_sampled(a[c], b[c], lambda[c].sorted_peaks(), k[c].sorted_peaks(), lu, ku,
                                fz.centroid_samples);
    return out;
  }
  return schedule_channels(a, b, lambda, k);
}

template <typename S>
class Fsmc {
 public:
  static constexpr const char* kName = "fsmc";
  static constexpr const char* kLabel = "FSMC-PSO";
  static constexpr const char* kDescription = "fuzzy-scheduled sliding mode (18 output peaks of lambda and k)";
  static constexpr int kIohId = 3;
  static constexpr int kParameters = 18;
  // The 18 output-term peaks, each bounded by its output universe.
  static ParameterSpec parameters(const ControllerSettings& settings) {
    ParameterSpec spec;
    const FuzzySettings& fz = settings.fuzzy;
    for (const char* out : {"lambda", "k"}) {
      const bool is_lambda = std::string(out) == "lambda";
      for (const char* c : {"x", "y", "psi"})
        for (const char* term : {"L", "M", "H"})
          spec.add(std::string(out) + "_" + c + "_" + term, is_lambda ? fz.lambda_lo : fz.k_lo,
                   is_lambda ? fz.lambda_hi : fz.k_hi);
    }
    return spec;
  }
  static constexpr int kStates = 0;

  Fsmc(const ControllerSettings& settings, const S* theta)
      : model_(settings.model),
        fuzzy_(settings.fuzzy),
        boundary_layer_(settings.boundary_layer),
        inv_h_(S(1.0 / settings.step_s)),
        lowpass_alpha_(S(1.0 - std::exp(-settings.step_s / settings.fuzzy.sdot_tau_s))),
        lambda_step_max_(settings.fuzzy.lambda_rate_max * settings.step_s),
        k_step_max_(settings.fuzzy.k_rate_max * settings.step_s) {
    const Universe<S> lambda_universe{S(fuzzy_.lambda_lo), S(fuzzy_.lambda_hi)};
    const Universe<S> k_universe{S(fuzzy_.k_lo), S(fuzzy_.k_hi)};
    for (int c = 0; c < 3; ++c) {
      inv_s_range_[c] = S(1.0 / fuzzy_.s_range[c]);  // divisions hoisted out of the step
      inv_sdot_range_[c] = S(1.0 / fuzzy_.sdot_range[c]);
      lambda_out_[c] = prepare_output<S>({theta[3 * c], theta[3 * c + 1], theta[3 * c + 2]}, lambda_universe);
      k_out_[c] = prepare_output<S>({theta[9 + 3 * c], theta[9 + 3 * c + 1], theta[9 + 3 * c + 2]}, k_universe);
      lambda_[c] = med_peak(lambda_out_[c]);  // after clamping and sorting
      k_[c] = med_peak(k_out_[c]);
      s_prev_[c] = S(0.0);
      sdot_filtered_[c] = S(0.0);
    }
  }

  void initial_states(S*) const {}

  // Once per step at t_n: schedule (λ, k) from s and ṡ, held until the next step. Every
  // channel's inputs first, then one scheduler call for the three (fsmc_schedule).
  void begin_step(const ControlPoint<S>& p, const S*) {
    const TrackingError<S> err = TrackingError<S>::from(p);
    PerChannel<S> s;
    for (int c = 0; c < 3; ++c) s[c] = err.e_dot[c] + lambda_[c] * err.e[c];
    const PerChannel<S> s_dot = estimate_sdot(s, err);
    PerChannel<S> a, b;
    for (int c = 0; c < 3; ++c) {
      a[c] = min1(abs_of(s[c]) * inv_s_range_[c]);
      b[c] = min1(abs_of(s_dot[c]) * inv_sdot_range_[c]);
    }
    const PerChannel<ChannelSchedule<S>> g = fsmc_schedule(a, b, lambda_out_, k_out_, fuzzy_);
    for (int c = 0; c < 3; ++c) {
      lambda_[c] = lambda_step_max_ > 0.0 ? rate_limited(lambda_[c], g[c].lambda, lambda_step_max_) : g[c].lambda;
      k_[c] = k_step_max_ > 0.0 ? rate_limited(k_[c], g[c].k, k_step_max_) : g[c].k;
    }
    first_step_ = false;
  }

  // The SMC law (paper eq. 14) with the gains in force.
  void law(const ControlPoint<S>& p, const S*, LawOutput<S, kStates>* out) const {
    const SlidingTerms<S> t = SlidingTerms<S>::proportional(model_, p, lambda_);
    Vec3<S> w;
    for (int i = 0; i < 3; ++i) w[i] = t.w_eq[i] - k_[i] * switching(t.surface[i], boundary_layer_);
    out->surface = t.surface;
    out->tau_body = model_.inverse_input_map(p.sin_psi, p.cos_psi, w);
  }

  Vec3<S> lambda_in_force() const { return lambda_; }
  Vec3<S> k_in_force() const { return k_; }

 private:
  static const S& med_peak(const PreparedOutput<S>& out) { return out.point[2]; }
  static S min1(const S& x) { return fuzzy_detail::min_(x, S(1.0)); }
  static S rate_limited(const S& in_force, const S& scheduled, double step_max) {
    return in_force + fuzzy_detail::clamp_(scheduled - in_force, S(-step_max), S(step_max));
  }

  // The scheduler's ṡ inputs of the three channels at this step (updates the held state). The
  // estimator's kind is tested once for the three channels.
  PerChannel<S> estimate_sdot(const PerChannel<S>& s, const TrackingError<S>& err) {
    PerChannel<S> sdot;
    if (fuzzy_.sdot == SdotKind::kFixedLambda) {
      for (int c = 0; c < 3; ++c) {
        const S s_fixed = err.e_dot[c] + med_peak(lambda_out_[c]) * err.e[c];
        sdot[c] = first_step_ ? S(0.0) : (s_fixed - s_prev_[c]) * inv_h_;
        s_prev_[c] = s_fixed;
      }
      return sdot;
    }
    for (int c = 0; c < 3; ++c) sdot[c] = first_step_ ? S(0.0) : (s[c] - s_prev_[c]) * inv_h_;
    for (int c = 0; c < 3; ++c) s_prev_[c] = s[c];
    if (fuzzy_.sdot == SdotKind::kLowpass) {
      for (int c = 0; c < 3; ++c) {
        sdot_filtered_[c] = sdot_filtered_[c] + lowpass_alpha_ * (sdot[c] - sdot_filtered_[c]);
        sdot[c] = sdot_filtered_[c];
      }
    }
    return sdot;
  }

  AuvModel model_;
  FuzzySettings fuzzy_;
  double boundary_layer_;
  // The step's constants as S, converted once (S(x) of the same double, so the same bits).
  S inv_h_;
  S lowpass_alpha_;                       // α of the lowpass ṡ (SdotKind::kLowpass)
  double lambda_step_max_, k_step_max_;   // rate limits × control interval; 0 = off
  PerChannel<S> inv_s_range_, inv_sdot_range_;
  OutputsPerChannel<S> lambda_out_, k_out_;
  Vec3<S> lambda_, k_, s_prev_, sdot_filtered_;
  bool first_step_ = true;
};

}  // namespace auvtune
