// One closed-loop rollout (docs/model.md): plant + controller integrated by RK4, indices
// accumulated at the samples t_n = n·h, n = 0..N. Written once for every scalar type.
#pragma once

#include <array>
#include <concepts>
#include <functional>
#include <type_traits>
#include <vector>

#include "controllers/controller.hpp"
#include "closed_loop/scenario.hpp"
#include "plant/disturbance.hpp"
#include "plant/lanes.hpp"
#include "closed_loop/indices.hpp"
#include "plant/rk4.hpp"

// `flatten` for the rollout loops (here and closed_loop/batch_rollout.hpp); off in the
// sanitizer build (AUVTUNE_NO_FLATTEN), where it makes GCC take too long.
#ifdef AUVTUNE_NO_FLATTEN
#define AUVTUNE_FLATTEN
#else
#define AUVTUNE_FLATTEN __attribute__((flatten))
#endif

namespace auvtune {

// One row of an optional trace, at t_n (doubles: traces are for people and plots).
struct TraceRow {
  double t_s;
  Vec3<double> pose, pose_ref, nu, tau, surface, lambda, k;
};
using Trace = std::vector<TraceRow>;
// Receives each traced sample as the rollout goes (a CSV writer streaming to disk, so a
// long horizon costs no memory).
using SampleSink = std::function<void(const TraceRow&)>;

// Whether a scenario uses the closed loop's optional features (measurement noise, a control
// period of more than one step). Rollouts instantiate ClosedLoop with kExtras = false when
// it does not, so the default path carries none of their code (the lanes kernel is
// register-bound: the extra branches alone cost ~12 % of its instructions).
inline bool uses_loop_extras(const Scenario& s) {
  return s.measurement.active() || (s.mode == ControllerMode::kSampled && s.control_period_steps() > 1);
}

// The one place that maps a scenario and an index scope to the loop's two compile-time
// switches: calls run(extras, stages) with std::true_type / std::false_type for
// kExtras = uses_loop_extras(scenario) and kStages = (scope == IndexScope::kStages), and
// returns what it returns. The scalar and the lane rollouts dispatch through it.
template <typename Run>
decltype(auto) with_loop_switches(const Scenario& scenario, IndexScope scope, Run&& run) {
  const bool stages = scope == IndexScope::kStages;
  if (uses_loop_extras(scenario)) return stages ? run(std::true_type{}, std::true_type{}) : run(std::true_type{}, std::false_type{});
  return stages ? run(std::false_type{}, std::true_type{}) : run(std::false_type{}, std::false_type{});
}

// E(t_n) (docs/model.md (M13)): level · n(t_n), per channel or one draw shared by all three.
// It depends on the scenario and n only, so a batch of rollouts can compute it once
// (simulate_batch) and hand every chunk the table.
inline Vec3<double> process_disturbance(const Disturbance& d, long n) {
  if (d.level == 0.0) return Vec3<double>::Zero();
  const Vec3<double> draw = step_noise(d.seed, n);
  if (d.shared) return Vec3<double>::Constant(d.level * draw[0]);
  return Vec3<double>(d.level * draw);
}

// What simulate_batch hands a chunk of SIMD lanes besides θ (closed_loop/batch_rollout.hpp).
struct LaneInputs {
  const double* abandon_above = nullptr;            // one threshold per lane used (early abandoning), or null
  const Vec3<double>* disturbance_table = nullptr;  // E(t_n), n = 0..N−1 (process_disturbance), or null
  const Vec3<double>* pose0 = nullptr;              // ζ(0) of each lane used, or null: the scenario's pose0
};

// Whether Controller's ODE states keep their initial values on this scenario: their rate is
// identically +0 (SMC's ∫e on the proportional surface). A law says so with an optional
// `static bool states_constant(const ControllerSettings&)`; without it, never. Then RK4 leaves
// them at their initial values bit for bit (x + h·(+0) = x for the +0 they start at), so a
// loop may hold them instead of integrating them (ClosedLoop's kIntegrateStates = false).
template <template <typename> class Controller>
inline constexpr bool kMayHoldStates =
    Controller<double>::kStates > 0 &&
    requires(const ControllerSettings& settings) { { Controller<double>::states_constant(settings) } -> std::convertible_to<bool>; };
template <template <typename> class Controller>
bool controller_states_constant(const Scenario& scenario) {
  if constexpr (kMayHoldStates<Controller>) return Controller<double>::states_constant(scenario.controller_settings());
  else return false;
}

// What ClosedLoop::advance is handed when no index wants the RK4 stages.
struct NoStageIndices {
  static constexpr bool kStages = false;
};

// The closed loop of one controller: ODE state x = [ζ (3), ν (3), xc (kStates)]. With
// kIntegrateStates = false (only where controller_states_constant holds), x = [ζ, ν] and the
// controller is handed its initial states at every evaluation instead (constant_states_): the same values,
// without the RK4 work and the registers of states that do not move (the 16-lane kernel is
// register-bound).
template <typename S, template <typename> class Controller, bool kExtras = true, bool kIntegrateStates = true>
class ClosedLoop {
 public:
  using Ctrl = Controller<S>;
  static constexpr int kStates = Ctrl::kStates;
  static constexpr int kOdeStates = kIntegrateStates ? kStates : 0;  // the states x holds
  static constexpr int kDim = 6 + kOdeStates;
  // DontAlign, and with EIGEN_UNALIGNED_VECTORIZE=0 (CMakeLists.txt) Eigen then leaves the RK4
  // arithmetic on x scalar. Vectorised, the double rollout loaded as one vector what the
  // derivative had just stored element by element, and a 40 s SMC rollout took 12-13 % longer
  // for it (2-core EPYC of CPU family 23, the same instructions and bits). Lane packs are not
  // Eigen-vectorisable types, so this changes nothing for the batched rollout.
  using State = Eigen::Matrix<S, kDim, 1, Eigen::DontAlign>;
  using Law = LawOutput<S, kStates>;
  // Sharing M⁻¹(−Cν − Dν) between law and plant (share_unforced_): -9 % instructions per
  // scalar SMC rollout, but +9 % in the lanes kernel, where the extra live lane values cost
  // more register moves and re-broadcast constants than the shared arithmetic saves
  // (callgrind, one 40 s SMC chunk); so the lanes do not.
  static constexpr bool kMayShareUnforced = !IsLanes<S>::value;

  // `disturbance_table`: E(t_n) for n = 0..N−1 (process_disturbance), computed once for a
  // batch of rollouts; null: computed at each step. Either way the same values.
  ClosedLoop(const Scenario& scenario, const S* theta, const Vec3<double>* disturbance_table = nullptr)
      : scenario_(scenario),
        plant_(scenario.simulated_plant()),
        controller_(scenario.controller_settings(), theta),
        period_steps_(kExtras && scenario.mode == ControllerMode::kSampled ? scenario.control_period_steps() : 1),
        measurement_on_(kExtras && scenario.measurement.active()),
        disturbance_table_(disturbance_table),
        // The current's earth-frame components, once per rollout instead of at every stage.
        current_x_mps_(scenario.disturbance.current_speed_mps * cos_of(scenario.disturbance.current_direction_rad)),
        current_y_mps_(scenario.disturbance.current_speed_mps * sin_of(scenario.disturbance.current_direction_rad)),
        // The plant's M⁻¹(−Cν − Dν) is also the law's when the law inverts the plant's own
        // model, sees the true ν (no measurement noise) and no current shifts ν to ν − JᵀV_c.
        saturates_(scenario.disturbance.tau_max[0] > 0.0 || scenario.disturbance.tau_max[1] > 0.0 ||
                   scenario.disturbance.tau_max[2] > 0.0),
        share_unforced_(kMayShareUnforced && !measurement_on_ && scenario.disturbance.current_speed_mps == 0.0 &&
                        same_bits(scenario.simulated_plant(), scenario.controller_model)) {
    if constexpr (!kIntegrateStates) controller_.initial_states(constant_states_.data());
  }

  State initial_state() const {
    State x;
    for (int i = 0; i < 3; ++i) {
      x[i] = S(scenario_.pose0[i]);
      x[3 + i] = S(scenario_.nu0[i]);
    }
    if constexpr (kIntegrateStates) controller_.initial_states(x.data() + 6);
    return x;
  }
  // The controller states at state x: x's, or the constant ones.
  const S* controller_states(const State& x) const {
    if constexpr (kIntegrateStates) return x.data() + 6;
    else return constant_states_.data();
  }

  // What the controller is fed at step n: the true point, or with measurement noise the
  // point plus the noise of step n (pose, velocity; sin/cos of the measured ψ).
  ControlPoint<S> measured(const ControlPoint<S>& p, long n) const {
    if (!kExtras || !measurement_on_) return p;
    const MeasurementNoise& m = scenario_.measurement;
    const Vec3<double> np = step_noise(m.seed ^ 0x6d656173706f7365ULL, n);  // "measpose"
    const Vec3<double> nv = step_noise(m.seed ^ 0x6d65617376656c6fULL, n);  // "measvelo"
    ControlPoint<S> q = p;
    for (int i = 0; i < 3; ++i) {
      q.pose_earth[i] = q.pose_earth[i] + S(m.pose_std[i] * np[i]);
      q.nu_body[i] = q.nu_body[i] + S(m.nu_std[i] * nv[i]);
    }
    sin_cos(q.pose_earth[2], &q.sin_psi, &q.cos_psi);
    q.has_unforced = false;  // of the true ν, not the measured one
    return q;
  }

  ControlPoint<S> point(double t_s, const State& x) const {
    ControlPoint<S> p;
    p.t_s = t_s;
    p.pose_earth = x.template head<3>();
    p.nu_body = x.template segment<3>(3);
    sin_cos(p.pose_earth[2], &p.sin_psi, &p.cos_psi);
    p.ref = scenario_.reference.at(t_s);
    if (kMayShareUnforced && share_unforced_) {
      p.unforced_accel = plant_.unforced_acceleration(p.nu_body);
      p.has_unforced = true;
    }
    return p;
  }

  Ctrl& controller() { return controller_; }

  // ẋ given the control law output at this point; `force_extra` is the held
  // disturbance E(t_n) (body frame).
  State derivative(const ControlPoint<S>& p, const Law& law, const Vec3<double>& disturbance) const {
    State xdot;
    const Vec3<S> pose_rate = AuvModel::pose_rate(p.sin_psi, p.cos_psi, p.nu_body);
    Vec3<S> force = applied(law.tau_body);
    for (int i = 0; i < 3; ++i) force[i] = force[i] + S(disturbance[i]);
    Vec3<S> nu_rel = p.nu_body;
    if (scenario_.disturbance.current_speed_mps != 0.0) {
      // Constant earth-frame current V_c: damping and Coriolis act on ν_r = ν − Jᵀ V_c
      // (the usual simplification that neglects ν̇_c).
      nu_rel[0] = nu_rel[0] - (p.cos_psi * S(current_x_mps_) + p.sin_psi * S(current_y_mps_));
      nu_rel[1] = nu_rel[1] - (-p.sin_psi * S(current_x_mps_) + p.cos_psi * S(current_y_mps_));
    }
    // p.has_unforced only without a current (ν_r = ν): the shared value is the plant's.
    const Vec3<S> nu_dot = p.has_unforced ? plant_.body_acceleration_from(p.unforced_accel, force)
                                          : plant_.body_acceleration(nu_rel, force);
    for (int i = 0; i < 3; ++i) {
      xdot[i] = pose_rate[i];
      xdot[3 + i] = nu_dot[i];
    }
    for (int i = 0; i < kOdeStates; ++i) xdot[6 + i] = law.state_rate[i];
    return xdot;
  }

  // What the loop computes at a sample t_n = n·h.
  struct Sample {
    ControlPoint<S> point;  // state and reference at t_n
    Law law;                // the law at t_n (after the controller's per-step update)
    Vec3<S> tau_applied;    // τ(t_n) after saturation
  };

  // Sample n: the controller's per-step update (FSMC's scheduler), the law, and the
  // indices' contribution of t_n (docs/indices.md).
  // With a control period of p > 1 steps (sampled mode), the law runs at n = 0, p, 2p, …
  // and its output is held in between.
  template <typename Accumulator>
  Sample sample(long n, const State& x, Accumulator* acc) {
    Sample out;
    const double t = static_cast<double>(n) * scenario_.step_s;
    out.point = point(t, x);
    if (!kExtras || period_steps_ == 1 || n % period_steps_ == 0) {
      if (kExtras && measurement_on_) {
        const ControlPoint<S> fed = measured(out.point, n);
        controller_.begin_step(fed, controller_states(x));
        controller_.law(fed, controller_states(x), &out.law);
      } else {  // no copy of the point on the default path
        controller_.begin_step(out.point, controller_states(x));
        controller_.law(out.point, controller_states(x), &out.law);
      }
      if (kExtras && period_steps_ > 1) held_law_ = out.law;
    } else {
      out.law = held_law_;
    }
    out.tau_applied = applied(out.law.tau_body);
    Vec3<S> error;
    for (int i = 0; i < 3; ++i) error[i] = out.point.pose_earth[i] - S(out.point.ref.pose[i]);
    acc->add(n, error, out.tau_applied);
    return out;
  }

  // x(t_n) → x(t_n+1) by RK4 (docs/scenario.md): the law at every stage in continuous mode, τ and
  // ẋc held from t_n in sampled mode; the disturbance E(t_n) held over the step (docs/model.md).
  // An accumulator with kStages (IndexScope::kStages) is handed the applied τ of stages 2–4
  // in order (stage 1 is τ(t_n), which sample() handed it); without one nothing is added.
  template <typename Accumulator = NoStageIndices>
  State advance(long n, const State& x, const Sample& at_n, Accumulator* acc = nullptr) const {
    const double h = scenario_.step_s;
    const double t = static_cast<double>(n) * h;
    const bool sampled = scenario_.mode == ControllerMode::kSampled;
    const Vec3<double> e_dist = disturbance_at(n);
    const State k1 = derivative(at_n.point, at_n.law, e_dist);
    [[maybe_unused]] int stage = 1;  // the RK4 stage f evaluates, once incremented (2, 3, 4 in turn)
    auto f = [&](double ts, const State& xs) -> State {
      const ControlPoint<S> ps = point(ts, xs);
      if constexpr (Accumulator::kStages) ++stage;
      if (sampled) {
        if constexpr (Accumulator::kStages) acc->stage(at_n.tau_applied, stage_weight(stage));
        return derivative(ps, at_n.law, e_dist);
      }
      Law ls;
      if (kExtras && measurement_on_) controller_.law(measured(ps, n), controller_states(xs), &ls);
      else controller_.law(ps, controller_states(xs), &ls);
      if constexpr (Accumulator::kStages) acc->stage(applied(ls.tau_body), stage_weight(stage));
      return derivative(ps, ls, e_dist);
    };
    return rk4_step(t, x, k1, h, f);
  }

  // E(t_n): from the batch's table if there is one.
  Vec3<double> disturbance_at(long n) const {
    if (disturbance_table_ != nullptr) return disturbance_table_[n];
    return process_disturbance(scenario_.disturbance, n);
  }

  // The RK4 quadrature weight of stage 1..4 (h/6, h/3, h/3, h/6): ∫‖τ‖² dt over a step
  // as RK4 would integrate it as one more state (docs/indices.md (I14)).
  double stage_weight(int stage) const {
    return (stage == 1 || stage == 4) ? scenario_.step_s / 6.0 : scenario_.step_s / 3.0;
  }

  // Actuator saturation |τ_i| ≤ τ_max,i where τ_max,i > 0 (docs/model.md, beyond the paper).
  Vec3<S> applied(const Vec3<S>& tau) const {
    if (!saturates_) return tau;  // one test per call on the unlimited default
    Vec3<S> out = tau;
    for (int i = 0; i < 3; ++i) {
      const double m = scenario_.disturbance.tau_max[i];
      if (m > 0.0) out[i] = select(out[i] > S(m), S(m), select(out[i] < S(-m), S(-m), out[i]));
    }
    return out;
  }

 private:
  const Scenario& scenario_;
  AuvModel plant_;
  Ctrl controller_;
  long period_steps_;
  bool measurement_on_;
  const Vec3<double>* disturbance_table_;
  double current_x_mps_, current_y_mps_;  // V_c (cos β_c, sin β_c)
  bool saturates_;       // some τ_max,i > 0
  bool share_unforced_;  // point() computes M⁻¹(−Cν − Dν) once for the law and the plant
  Law held_law_{};  // the law output held between control samples (period_steps_ > 1)
  std::array<S, kIntegrateStates ? 0 : kStates> constant_states_;  // their initial values (kIntegrateStates = false)
};

// Accumulates the indices of docs/indices.md sample by sample; with kStages also the
// control indices over every evaluation point of the law (IndexScope::kStages): sample
// n hands it τ(t_n), advance() the τ of RK4 stages 2–4 of step n, in this order.
template <typename S, bool kStagesOn = false>
class IndexAccumulator {
 public:
  static constexpr bool kStages = kStagesOn;
  IndexAccumulator(double step_s, long steps) : h_(step_s), steps_(steps) {}

  // One evaluation point k of the law, in evaluation order, with its applied τ_k and
  // its quadrature weight for the effort (I14)–(I16).
  void stage(const Vec3<S>& tau_applied, double weight) {
    if constexpr (kStages) {
      S norm_sq = tau_applied[0] * tau_applied[0];
      norm_sq = norm_sq + tau_applied[1] * tau_applied[1];
      norm_sq = norm_sq + tau_applied[2] * tau_applied[2];
      out_.control_effort_stages = out_.control_effort_stages + S(weight) * norm_sq;
      if (stage_points_ > 0) {
        out_.chattering_stages = out_.chattering_stages + abs_of(tau_applied[0] - last_stage_tau_[0]) +
                                 abs_of(tau_applied[1] - last_stage_tau_[1]) +
                                 abs_of(tau_applied[2] - last_stage_tau_[2]);
      }
      for (int c = 0; c < 3; ++c) {
        const S a = abs_of(tau_applied[c]);
        out_.peak_abs_tau[c] = select(a > out_.peak_abs_tau[c], a, out_.peak_abs_tau[c]);
      }
      last_stage_tau_ = tau_applied;
      ++stage_points_;
    }
  }

  void add(long n, const Vec3<S>& error, const Vec3<S>& tau_applied) {
    const double t = static_cast<double>(n) * h_;
    const double w = (n == 0 || n == steps_) ? 0.5 * h_ : h_;  // trapezoid weight
    for (int c = 0; c < 3; ++c) {
      const S abs_e = abs_of(error[c]);
      const S sq_e = error[c] * error[c];
      ChannelIndices<S>& ch = out_.channel[c];
      ch.iae = ch.iae + S(w) * abs_e;
      ch.itae = ch.itae + S(w * t) * abs_e;
      ch.ise = ch.ise + S(w) * sq_e;
      ch.itse = ch.itse + S(w * t) * sq_e;
      sum_sq_[c] = sum_sq_[c] + sq_e;
    }
    out_.control_effort_samples = out_.control_effort_samples +
        S(w) * (tau_applied[0] * tau_applied[0] + tau_applied[1] * tau_applied[1] +
                tau_applied[2] * tau_applied[2]);
    if (n > 0) {
      out_.chattering_samples = out_.chattering_samples + abs_of(tau_applied[0] - last_tau_[0]) +
                                abs_of(tau_applied[1] - last_tau_[1]) + abs_of(tau_applied[2] - last_tau_[2]);
    }
    last_tau_ = tau_applied;
    // τ(t_n) is stage 1 of step n (weight h/6), or the last evaluation point (t_N: no step).
    if constexpr (kStages) stage(tau_applied, n < steps_ ? h_ / 6.0 : 0.0);
  }

  // ITAE_x + ITAE_y + ITAE_ψ over the samples added so far, summed as finish() sums the
  // objective: every term added is ≥ 0 and rounding is monotone, so the partial sum never
  // exceeds the full rollout's (the lower bound early abandoning compares).
  S itae_sum() const { return out_.channel[0].itae + out_.channel[1].itae + out_.channel[2].itae; }

  Indices<S> finish(bool nonfinite, long steps_completed) {
    out_.nonfinite = nonfinite;
    out_.steps_completed = steps_completed;
    out_.stage_indices = kStages;
    const S inv_samples(1.0 / static_cast<double>(steps_ + 1));
    for (int c = 0; c < 3; ++c) out_.channel[c].rmse = sqrt_of(sum_sq_[c] * inv_samples);
    out_.objective = out_.channel[0].itae + out_.channel[1].itae + out_.channel[2].itae;
    if (nonfinite) out_.objective = S(kNonFinitePenalty);
    return out_;
  }

 private:
  double h_;
  long steps_;
  Indices<S> out_;
  Vec3<S> sum_sq_ = Vec3<S>::Constant(S(0.0));
  Vec3<S> last_tau_ = Vec3<S>::Constant(S(0.0));
  Vec3<S> last_stage_tau_ = Vec3<S>::Constant(S(0.0));
  long stage_points_ = 0;
};

template <typename S>
inline Vec3<double> to_double(const Vec3<S>& v) {
  return Vec3<double>(value_of(v[0]), value_of(v[1]), value_of(v[2]));
}

// Runs the closed loop of Controller with parameters θ on the scenario.
// If `sink` is given, it receives one row per sample every `trace_every` steps.
template <typename S, template <typename> class Controller, bool kExtras, bool kStages>
Indices<S> rollout_loop(const Scenario& scenario, const S* theta, const SampleSink* sink, int trace_every) {
  using Loop = ClosedLoop<S, Controller, kExtras>;
  using State = typename Loop::State;
  Loop loop(scenario, theta);
  const long steps = scenario.steps();
  IndexAccumulator<S, kStages> acc(scenario.step_s, steps);
  State x = loop.initial_state();
  bool nonfinite = false;
  long n = 0;
  for (;; ++n) {
    const typename Loop::Sample at_n = loop.sample(n, x, &acc);
    if (sink && n % trace_every == 0) {
      (*sink)({at_n.point.t_s, to_double(at_n.point.pose_earth), at_n.point.ref.pose,
                        to_double(at_n.point.nu_body), to_double(at_n.tau_applied),
                        to_double(at_n.law.surface), to_double(loop.controller().lambda_in_force()),
                        to_double(loop.controller().k_in_force())});
    }
    if (n == steps) break;
    x = loop.advance(n, x, at_n, &acc);
    bool finite = true;
    for (int i = 0; i < Loop::kDim; ++i) finite = finite && is_finite(x[i]);
    if (!finite) {
      nonfinite = true;
      break;
    }
  }
  return acc.finish(nonfinite, nonfinite ? n : steps);
}

// The double rollout (simulate() and every scalar objective evaluation) with the whole step
// inlined into one function, as rollout_lanes_with does for the lanes: the state stays in
// registers instead of passing through memory between the non-inlined law, model and
// sin/cos (BM_RolloutDouble). Same operations in the same order, so the same bits.
template <template <typename> class Controller, bool kExtras, bool kStages>
AUVTUNE_FLATTEN Indices<double> rollout_double_flat(const Scenario& scenario, const double* theta,
                                                    const SampleSink* sink, int trace_every) {
  return rollout_loop<double, Controller, kExtras, kStages>(scenario, theta, sink, trace_every);
}

template <typename S, template <typename> class Controller, bool kExtras, bool kStages>
Indices<S> rollout_with(const Scenario& scenario, const S* theta, const SampleSink* sink, int trace_every) {
  if constexpr (std::is_same_v<S, double>) {
    return rollout_double_flat<Controller, kExtras, kStages>(scenario, theta, sink, trace_every);
  } else {  // Jets: flattening the gradient rollout would only grow the code
    return rollout_loop<S, Controller, kExtras, kStages>(scenario, theta, sink, trace_every);
  }
}

template <typename S, template <typename> class Controller>
Indices<S> rollout_to(const Scenario& scenario, const S* theta, const SampleSink* sink, int trace_every = 1,
                      IndexScope scope = IndexScope::kSamples) {
  return with_loop_switches(scenario, scope, [&](auto extras, auto stages) {
    return rollout_with<S, Controller, decltype(extras)::value, decltype(stages)::value>(scenario, theta, sink,
                                                                                         trace_every);
  });
}

// The same, with the samples (if asked for) kept in `trace`.
template <typename S, template <typename> class Controller>
Indices<S> rollout(const Scenario& scenario, const S* theta, Trace* trace = nullptr, int trace_every = 1,
                   IndexScope scope = IndexScope::kSamples) {
  if (!trace) return rollout_to<S, Controller>(scenario, theta, nullptr, trace_every, scope);
  const SampleSink keep = [trace](const TraceRow& row) { trace->push_back(row); };
  return rollout_to<S, Controller>(scenario, theta, &keep, trace_every, scope);
}

}  // namespace auvtune
