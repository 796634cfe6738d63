// Classical fixed-step Runge–Kutta 4 (docs/scenario.md), generic over the state type.
#pragma once

namespace auvtune {

// One step from (t, x) with step h, given k1 = f(t, x) already evaluated (the rollout
// needs the first stage anyway for the applied control and the indices).
// f(t, x) returns ẋ. The combination order is fixed, so every scalar type rounds alike.
template <typename State, typename Derivative>
State rk4_step(double t, const State& x, const State& k1, double h, Derivative&& f) {
  using Scalar = typename State::Scalar;
  const Scalar half_h(0.5 * h), full_h(h), sixth_h(h / 6.0), two(2.0);
  const State k2 = f(t + 0.5 * h, State(x + half_h * k1));
  const State k3 = f(t + 0.5 * h, State(x + half_h * k2));
  const State k4 = f(t + h, State(x + full_h * k3));
  return State(x + sixth_h * (k1 + two * k2 + two * k3 + k4));
}

}  // namespace auvtune
