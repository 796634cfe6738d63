// Particle swarm optimisation exactly as the paper's tuner (docs/tuners.md, paper eqs. 18–21).
//
// - Swarm of `swarm_size` particles, `iterations` swarm evaluations including the initial
//   one (defaults 50 × 100 = 5 000 evaluations).
// - Initial positions uniform in the bounds, initial velocities zero.
// - Per iteration and particle i, per dimension d, r1, r2 ~ U(0, 1):
//     v ← w v + c1 r1 (pbest_i − x) + c2 r2 (gbest − x),  v clamped to ±f·(ub − lb),
//     x ← x + v,  x clamped to [lb, ub],
//   with w = 0.72, c1 = c2 = 1.5, f = 0.2. The whole swarm moves with the gbest of the
//   previous iteration (synchronous update); then the swarm is evaluated as one batch and
//   pbest/gbest are updated in particle order (strict improvement, so ties keep the older
//   point).
// - Determinism: all random numbers are drawn serially from one UniformRng(seed) in a fixed
//   order (initial positions particle-major, then r1, r2 per particle and dimension per
//   iteration), and only the objective evaluation is parallel, so the trace is identical
//   for any thread count.
// - Budget: a run spends min(budget, swarm_size × iterations) evaluations. If the budget is
//   smaller, the last iteration evaluates only its first `remaining` particles (particle
//   order), and the others keep their previous pbest; the summary then says "budget
//   exhausted". Random numbers are drawn for the whole swarm regardless, so a run with a
//   small budget is an exact prefix of a run with a larger one.
#pragma once

#include <string>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

struct PsoOptions {
  int swarm_size = 50;
  int iterations = 100;                  // including the initial swarm evaluation
  double inertia = 0.72;                 // w
  double cognitive = 1.5;                // c1
  double social = 1.5;                   // c2
  double velocity_clamp_fraction = 0.2;  // |v_d| <= fraction · (ub_d − lb_d)

  bool IsValid(std::string* why) const;
};

// Throws std::invalid_argument for invalid options, run options or bounds.
// Summary::initial_cost is the best of the initial swarm; Summary::iteration_best_cost has
// gbest after every iteration (index 0: the initial swarm).
Summary run_pso(const Objective& objective, const TunerRunOptions& run,
                const PsoOptions& options = {});

}  // namespace auvtune::tuners
