// Any of a table of NLopt algorithms as a tuner ("nlopt:LN_BOBYQA", ...), docs/tuners.md.
//
// - Start point: TunerRunOptions::x0, default the centre of the bounds. The local LN_/LD_
//   methods start there; CRS2, ISRES, ESCH and MLSL evaluate it first, as one member of
//   their initial population; DIRECT-L ignores it (TunerInfo::uses_start_point says so).
// - Budget: maxeval is set to the budget, but NLopt treats maxeval as soft, so the
//   EvaluationBudget is the authority: a refused evaluation calls force_stop and the run
//   ends as "budget exhausted" (not an error).
// - Gradient algorithms (LD_, or GN_MLSL_LDS with an LD_ local optimiser) call
//   Objective::evaluate_with_gradient for EVERY point, also where NLopt asks only for a
//   value, so that value and gradient always belong to the same (possibly smoothed)
//   function. They refuse (std::invalid_argument) an objective without a gradient.
// - Exception barrier: the callback catches everything the objective throws, stores it,
//   calls force_stop, and the exception is rethrown after optimize() returns.
// - Seed: NLopt's random generator (used by CRS2, ISRES, ESCH, MLSL) is seeded by
//   nlopt::srand right before optimize(). Debian's libnlopt keeps the generator's state in
//   thread-local storage (its TLS segment holds the Mersenne-Twister state), so runs on
//   different threads of one process — the runs of an evaluation broker's group — keep
//   separate streams and need no lock; evaluation_broker_test checks concurrent CRS2 runs
//   against the same runs made alone.
#pragma once

#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/tuner.hpp"

namespace auvtune::tuners {

struct NloptAlgorithmInfo {
  std::string name;         // NLopt's name without the prefix, e.g. "LN_BOBYQA"
  bool uses_gradient;       // LD_ algorithms
  bool global;              // GN_ algorithms
  std::string description;  // one line
};

// The supported algorithms (GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH, GN_MLSL_LDS,
// LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, LN_COBYLA, LD_LBFGS, LD_MMA).
const std::vector<NloptAlgorithmInfo>& nlopt_algorithms();

struct NloptOptions {
  std::string algorithm = "LN_BOBYQA";  // one of nlopt_algorithms()
  // Local optimiser of GN_MLSL_LDS (ignored otherwise): a local (LN_/LD_) entry of the table.
  std::string local_algorithm = "LN_BOBYQA";
  // Stopping tolerances of the main algorithm (0 disables one); the budget always applies.
  double xtol_rel = 1e-8;
  double ftol_rel = 1e-12;
  double ftol_abs = 0.0;
  // Tolerances of each local search of GN_MLSL_LDS (they must stop well before the budget).
  double local_xtol_rel = 1e-6;
  double local_ftol_rel = 1e-10;
  // Population of CRS2, ISRES, ESCH, MLSL (points per iteration); 0: NLopt's default.
  int population = 0;
  // Initial step of the local LN_ methods as a fraction of (ub − lb), e.g. 0.1; 0: NLopt's
  // default heuristic from the bounds.
  double initial_step_fraction = 0.0;

  bool IsValid(std::string* why) const;
  bool uses_gradient() const;  // main or (for MLSL) local algorithm is an LD_ one
};

// Throws std::invalid_argument for invalid options/run options/bounds, or a gradient
// algorithm on an objective without a gradient; rethrows the objective's exceptions.
Summary run_nlopt(const Objective& objective, const TunerRunOptions& run,
                  const NloptOptions& options = {});

}  // namespace auvtune::tuners
