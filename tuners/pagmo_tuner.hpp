// pagmo2 (2.18) algorithms as tuners: "pagmo:cmaes", "pagmo:de", ... and "pagmo:ipop_cmaes"
// (CMA-ES restarted with a doubled population each time). Defined in the pagmo plugin,
// loaded at the first call (tuners/pagmo_plugin.hpp); pagmo_algorithms() is plain data
// (pagmo_catalog.cpp) and loads nothing.
//
// - Problem. A pagmo user-defined problem whose fitness is one evaluation of the
//   EvaluationBudget (counted, projected into the box, traced); its bounds are the
//   Objective's. It also has batch_fitness, one EvaluationBudget::evaluate_batch call (the
//   Objective's batched rollout over `threads`), which pagmo reaches through a member_bfe
//   batch evaluator. Of the algorithms here only pso_gen accepts a batch evaluator in
//   pagmo 2.18 (set_bfe); all the others call the fitness ONE POINT AT A TIME (cmaes, xnes,
//   de, sade, de1220, sga, bee_colony, gwo, sea, simulated_annealing, compass_search, ihs),
//   so for them only the initial population is evaluated in parallel (see below). The
//   problem declares thread_safety::none, so pagmo never calls it from several threads.
// - Initial population: `population` points uniform in the box from a generator seeded by
//   TunerRunOptions::seed (UniformRng, the same on every platform), evaluated as one batch,
//   handed to pagmo with their values. compass_search starts from TunerRunOptions::x0
//   (default the box centre); simulated_annealing from x0 or, without it, one uniform point.
// - Size and length from the budget. population = 0 (the default) means the algorithm's
//   usual size for the dimension n (CMA-ES and xNES: 4 + ⌊3 ln n⌋; the DE family: 5n;
//   pso_gen, sga: 50; bee_colony: 25; gwo: 30; sea, ihs: 10), capped at budget/20 so that at
//   least about 20 generations fit, and never below what the algorithm needs (CMA-ES 5,
//   xNES 4, DE 5, SaDE and DE1220 7, GWO 3, pso_gen, sga and bee_colony 2, ...).
//   generations = 0 (the default) means as many as the rest of the budget allows:
//   ⌈(budget − population) / evaluations per generation⌉ (λ for CMA-ES/xNES, the population
//   for DE/SaDE/DE1220/pso_gen/sga/gwo, twice it for bee_colony, 1 for sea and ihs), so the
//   last generation is the one the budget cuts. simulated_annealing's bin_size = 0 sizes one
//   annealing schedule to the budget (n_T_adj · n_range_adj · bin_size · n evaluations); when
//   a schedule ends with budget left, it starts again from its best point at Ts (reheating).
//   compass_search gets max_fevals = the budget.
// - One evolve call. The algorithm object is built with the planned number of generations
//   and evolve() runs them, generation by generation, inside pagmo. Calling evolve(gen = 1)
//   repeatedly instead would not be the same algorithm: GWO's coefficient a falls from 2 to
//   0 over the generations of ONE call, IHS's pitch rate and bandwidth follow the same
//   schedule, the bee colony's abandonment counters and DE's per-call bests start afresh in
//   each call, and xNES checks its tolerances after evaluating a generation.
// - Stop at the budget. When the EvaluationBudget refuses an evaluation (or cuts a batch) the
//   fitness throws a private exception type, which unwinds pagmo and is caught around
//   evolve(): the run spends exactly the budget and the Summary says "budget exhausted". The
//   exception is the barrier for the objective's own exceptions too: the fitness catches
//   them, stores the first, throws the private type, and the stored exception is rethrown
//   after evolve() has been left. The population pagmo was evolving is dropped; the result
//   is the EvaluationBudget's best (the trace), as for every tuner.
// - Termination. "budget exhausted" as above; "converged" when evolve() returned early with
//   budget left (an algorithm's own tolerances: ftol/xtol of CMA-ES, xNES and the DE family,
//   stop_range of compass_search); "iteration limit" when a given `generations` ran out.
// - Seeds: from TunerRunOptions::seed, two derived 32-bit seeds (derive_seed): one for the
//   algorithm's generator, one for the initial population. pagmo draws its own numbers
//   through std::uniform_real_distribution/normal_distribution, whose algorithms are not
//   fixed by the C++ standard: a seed gives the same run for a given standard library (here
//   libstdc++), whatever the thread count.
// - Iteration bests: Summary::iteration_best_cost has the best so far after the initial
//   population and after each generation (from the trace: every generation costs a fixed
//   number of evaluations); empty for simulated_annealing and compass_search; one entry per
//   CMA-ES run for ipop_cmaes.
// - IPOP-CMA-ES (Auger & Hansen 2005): CMA-ES runs until its ftol/xtol test stops it, then
//   starts again on a fresh uniform population of twice the size (λ, 2λ, 4λ, ...) with a
//   new derived seed, until the budget is spent. Each run's mean starts at the best point of
//   its initial population (that is how pagmo's CMA-ES starts).
//
// Settings (--opt key=value) are the pagmo constructor arguments of each algorithm, with
// pagmo's defaults (each entry of pagmo_algorithms() lists its keys; so does the README).
// Values pagmo would reject are rejected before the run (std::invalid_argument naming them).
#pragma once

#include <string>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/pagmo_options.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

struct PagmoAlgorithmInfo {
  std::string name;         // without the prefix, e.g. "cmaes"
  std::string description;  // one line, with the option keys and their defaults
  bool stochastic;          // compass_search is deterministic
  bool uses_start_point;    // compass_search, simulated_annealing
  bool local;               // compass_search: restart:pagmo:compass_search exists
  bool batch;               // evaluates populations through the batch evaluator (pso_gen)
};

// cmaes, xnes, de, sade, de1220, pso_gen, sga, bee_colony, gwo, sea, simulated_annealing,
// compass_search, ihs, ipop_cmaes.
const std::vector<PagmoAlgorithmInfo>& pagmo_algorithms();

// Throws std::invalid_argument for invalid options, run options, bounds or x0, or a
// `population` below what the algorithm needs; rethrows the objective's exceptions.
Summary run_pagmo(const Objective& objective, const TunerRunOptions& run,
                  const PagmoOptions& options = {});

// The Options of "pagmo:<algorithm>" from `--opt key=value` pairs (the keys its entry of
// pagmo_algorithms() lists). Throws std::invalid_argument naming an unknown key, a bad value
// or a value pagmo would reject.
PagmoOptions pagmo_options(const std::string& algorithm, const OptionMap& map);

}  // namespace auvtune::tuners
