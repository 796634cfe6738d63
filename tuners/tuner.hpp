// What all tuners share (docs/tuners.md: "One interface for all: minimise O(θ) over box bounds
// with a budget counted in objective evaluations (rollouts), a seed, and an observer").
//
// Each tuner is a function `Summary run_<tuner>(const Objective&, const TunerRunOptions&,
// const <Tuner>Options&)` (pso.hpp, random_search.hpp, nlopt_tuner.hpp, ceres_tuner.hpp);
// tuner_registry.hpp runs any of them by name. Options follow Ceres' Solver::Options:
// in-class defaults, IsValid(std::string* why), std::invalid_argument naming the bad value.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tuners/evaluation_budget.hpp"
#include "tuners/objective.hpp"
#include "tuners/trace.hpp"

namespace auvtune::tuners {

// How much a run may spend and how it is observed; the same for every tuner.
struct TunerRunOptions {
  int budget = 5000;          // objective evaluations (docs/tuners.md: the paper's PSO uses 5 000)
  std::uint64_t seed = 1;     // every random choice of the run derives from it
  int threads = 1;            // for population evaluation (PSO, random search, pagmo); >= 1
  bool validate = true;       // compute Summary::validated after the run (not budgeted)
  ProgressCallback progress;  // optional; at most ~10 calls per second, plus a final one
  TraceOutput trace_output;   // Summary::trace (default) and/or a streaming sink (trace.hpp)
  // Start point of the tuners that start from one point (TunerInfo::uses_start_point: the
  // local NLopt methods, the Ceres tuners, pagmo's compass search and simulated annealing,
  // restart:*'s first run; NLopt's CRS2, ISRES, ESCH and MLSL evaluate it first); without it
  // they start at the centre of the box (simulated annealing at a random point). Must have the objective's dimension and lie inside its
  // bounds (checked when the run starts); the other tuners ignore it.
  std::optional<Eigen::VectorXd> x0;
  // Early abandoning (docs/tuners.md): the tuners that only compare a value against a
  // threshold (PSO: the particle's best; random search: the run's best) pass it with their
  // batches, so a rollout may stop once its partial ITAE sum is past it. The run — points,
  // bests, summary — is the same bit for bit; the abandoned evaluations' trace values are
  // lower bounds (TraceRow::lower_bound). The other tuners ignore it.
  bool early_abandoning = false;

  bool IsValid(std::string* why) const;
};

enum class TerminationReason {
  kConverged,        // the method's own convergence test (tolerances) was met
  kIterationLimit,   // the method's own iteration count ran out (e.g. PSO's 100 iterations)
  kBudgetExhausted,  // the tuner wanted more evaluations than the budget allowed
  kSolverFailure,    // the method gave up (failed line search, round-off limit, ...)
};
const char* to_string(TerminationReason reason);

struct Summary {
  std::string tuner;  // registry name, e.g. "pso", "nlopt:LN_BOBYQA"
  TerminationReason termination_reason = TerminationReason::kSolverFailure;
  std::string message;  // the method's own words (NLopt result, Ceres message)

  Eigen::VectorXd best_theta;  // best evaluated point (from the trace, not the solver)
  double best_cost = 0.0;      // its value
  // Cost of the tuner's first iteration: the start point of a local method (NLopt LN/LD,
  // Ceres, pagmo's compass search and simulated annealing: x0 or the centre of the bounds),
  // the best of the initial population/first batch for population methods (PSO, random
  // search, pagmo), the first evaluation for NLopt's GN methods, the first local run's for
  // restart:*.
  double initial_cost = 0.0;
  int evaluations_used = 0;      // == trace.size() <= budget
  int gradient_evaluations = 0;  // how many of those were value+gradient calls
  int abandoned_evaluations = 0;  // how many of those stopped early (a lower bound as value)
  double wall_time_s = 0.0;      // the run, without validation

  // Objective::validate(best_theta), after the run, not counted against the budget
  // (docs/indices.md). has_validated is false if TunerRunOptions::validate was off.
  bool has_validated = false;
  ValidatedCost validated;

  std::vector<TraceRow> trace;  // every evaluation, in order (empty if TraceOutput::keep was off)
  // Best-so-far after each iteration of the method (PSO: per swarm iteration incl. the
  // initial swarm; random search: per batch; Ceres: per solver iteration incl. the start,
  // whose entry also counts the start's finite-difference probes; pagmo: per generation
  // incl. the initial population, per CMA-ES run for ipop_cmaes, empty for compass search
  // and simulated annealing; restart:*: per local run; NLopt has no iteration hook:
  // empty). For convergence plots.
  std::vector<double> iteration_best_cost;

  // One line, e.g. "pso: iteration limit, best 0.0123 (initial 4.56), 5000 evals
  // (0 gradient), 1.23 s, validated 0.0125 ± 0.0004 (n=12)".
  std::string BriefReport() const;
};

namespace detail {

// Fills the fields every tuner fills the same way from the wrapper (best, counts, trace,
// wall time), then validates if asked, and reports final progress. Called once at the end
// of each run_<tuner>.
Summary finish_summary(EvaluationBudget& budget, const TunerRunOptions& run, std::string tuner,
                       TerminationReason reason, std::string message, double initial_cost,
                       std::vector<double> iteration_best_cost);

// TunerRunOptions::x0 if given, else the centre of the box. Throws std::invalid_argument
// naming the problem if x0 has the wrong dimension or a coordinate outside the bounds, e.g.
// "x0[2] = 7 is outside the bounds [-5, 5]".
Eigen::VectorXd start_point(const EvaluationBudget& budget, const TunerRunOptions& run);

// Throws std::invalid_argument("<what>: <why>") unless options.IsValid(&why).
template <typename Options>
void require_valid(const Options& options, const char* what) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(std::string(what) + ": " + why);
}

}  // namespace detail

}  // namespace auvtune::tuners
