// pagmo2 (2.18) multi-objective algorithms as tuners: "nsga2", "moead", "nspso"
// (docs/tuners.md section 6). Defined in the pagmo plugin, loaded at the first call
// (tuners/pagmo_plugin.hpp).
//
// - Problem. A pagmo user-defined problem with get_nobj() = m whose fitness is one evaluation
//   of the MultiObjectiveBudget (counted, projected into the box, traced, offered to the
//   non-dominated set) and whose batch_fitness is one MultiObjectiveBudget::evaluate_batch
//   call (the objective's batched evaluation over `threads`), reached through pagmo's
//   member_bfe. In pagmo 2.18 nsga2 and nspso accept a batch evaluator (set_bfe): they
//   evaluate each generation's offspring (nsga2) or moved swarm (nspso) as ONE BATCH. moead
//   has no set_bfe in 2.18 and evaluates ONE POINT AT A TIME (`--threads` does not speed it
//   up after the initial population). Both paths give the same run: pagmo draws every random
//   number of a generation before or independently of its evaluations, and each batched value
//   is bit-identical to the one-point value, so a seed gives one result whatever the thread
//   count. The problem declares thread_safety::none: pagmo never calls it from two threads.
// - Initial population: `population` points uniform in the box (UniformRng, seeded by a seed
//   derived from the run's), evaluated as one batch, handed to pagmo with their values.
// - Size and length from the budget, as the single-objective pagmo tuners do. pagmo has no
//   default population for these; population = 0 (the default) means 100, capped at
//   budget/20 so that about 20 generations fit, and never below what the algorithm needs:
//   nsga2 a multiple of 4 and >= 8 (pagmo: >= 5 and a multiple of 4; the capped size is
//   rounded down to a multiple of 4); moead neighbours + 1 (pagmo: neighbours <= size − 1;
//   its "grid" weights for two objectives exist for every size, H = size − 1 divisions; for
//   m >= 3 objectives pagmo refuses sizes the grid does not have); nspso 2. generations = 0
//   means ⌈(budget − population) / population⌉: each generation of the three costs one
//   evaluation per individual, and the budget cuts the last one.
// - Stop at the budget. When the budget refuses an evaluation (or cuts a batch) the fitness
//   throws a private exception that unwinds pagmo's evolve() and is caught around it: the run
//   spends exactly the budget. The objective's own exceptions are carried out the same way
//   and rethrown.
// - Result: the non-dominated set of EVERY point evaluated (not pagmo's final population),
//   the hypervolume curve (after the initial population, after each generation, at the end)
//   and the trace (tuners/multi_objective_budget.hpp).
// - Seeds: from MultiObjectiveRunOptions::seed, derived 32-bit seeds for the algorithm's
//   generator and for the initial population (as tuners/pagmo_tuner.hpp). pagmo draws through
//   libstdc++'s distributions: one seed, one run, for a given standard library.
//
// Settings (--opt key=value) are the pagmo constructor arguments with pagmo's defaults
// (PagmoMultiObjectiveOptions), plus population and generations; values pagmo's constructors
// would reject are rejected before the run, with pagmo's reason.
#pragma once

#include <string>
#include <vector>

#include "tuners/multi_objective.hpp"
#include "tuners/multi_objective_tuner.hpp"

namespace auvtune::tuners {

struct PagmoMultiObjectiveOptions {
  std::string algorithm = "nsga2";  // one of pagmo_multi_objective_algorithms()
  int population = 0;               // 0: from the budget (see above)
  int generations = 0;              // 0: as many as the budget allows

  struct Nsga2 {  // pagmo::nsga2(gen, cr, eta_c, m, eta_m, seed)
    double cr = 0.95;    // crossover probability, [0, 1)
    double eta_c = 10.0;  // distribution index of the SBX crossover, [1, 100]
    double m = 0.01;     // mutation probability, [0, 1]
    double eta_m = 50.0;  // distribution index of the polynomial mutation, [1, 100]
  } nsga2;
  struct Moead {  // pagmo::moead(gen, weight_generation, decomposition, neighbours, CR, F, eta_m, realb, limit, preserve_diversity, seed)
    std::string weight_generation = "grid";  // grid, low discrepancy, random
    std::string decomposition = "tchebycheff";  // tchebycheff, weighted, bi
    int neighbours = 20;  // size of each weight's neighbourhood, >= 2
    double CR = 1.0;      // DE crossover, [0, 1]
    double F = 0.5;       // DE difference weight, [0, 1]
    double eta_m = 20.0;  // polynomial mutation distribution index, >= 0
    double realb = 0.9;   // chance of mating within the neighbourhood, [0, 1]
    int limit = 2;        // most copies of a child inserted
    bool preserve_diversity = true;
  } moead;
  struct Nspso {  // pagmo::nspso(gen, omega, c1, c2, chi, v_coeff, leader_selection_range, diversity_mechanism, memory, seed)
    double omega = 0.6;  // inertia, [0, 1]
    double c1 = 2.0;     // pull to the particle's best, > 0
    double c2 = 2.0;     // pull to the leader, > 0
    double chi = 1.0;    // velocity scaling, > 0
    double v_coeff = 0.5;  // velocity limit as a fraction of the box width, (0, 1]
    int leader_selection_range = 60;  // percent of the non-dominated particles leaders are drawn from, <= 100
    std::string diversity_mechanism = "crowding distance";  // crowding distance, niche count, max min
    bool memory = false;  // keep velocities and bests across evolve calls (one call here: no effect)
  } nspso;

  // The algorithm name, population/generations/neighbours/limit/leader_selection_range
  // >= 0, and every value the chosen algorithm's pagmo constructor rejects (with pagmo's reason).
  bool IsValid(std::string* why) const;
};

struct PagmoMultiObjectiveAlgorithmInfo {
  std::string name;         // "nsga2"
  std::string description;  // one line, with the keys and their defaults
  bool batch;               // evaluates through the batch evaluator (nsga2, nspso)
};
// nsga2, moead, nspso.
const std::vector<PagmoMultiObjectiveAlgorithmInfo>& pagmo_multi_objective_algorithms();

// Throws std::invalid_argument for invalid options or run options, a `population` the
// algorithm cannot use, or a reference of the wrong length; rethrows the objective's exceptions.
MultiObjectiveSummary run_pagmo_multi_objective(const MultiObjective& objective, const MultiObjectiveRunOptions& run,
                                                const PagmoMultiObjectiveOptions& options);

}  // namespace auvtune::tuners
