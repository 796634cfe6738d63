// What the multi-objective tuners share: how a run is set up (budget, seed, threads, the
// hypervolume reference, observers) and what it returns (the non-dominated set of
// everything evaluated, the hypervolume curve, the trace). Each tuner is a function
// `MultiObjectiveSummary run_<tuner>(const MultiObjective&, const MultiObjectiveRunOptions&,
// const <Tuner>Options&)`; tuners/multi_objective_registry.hpp runs any of them by name.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tuners/hypervolume.hpp"
#include "tuners/multi_objective.hpp"
#include "tuners/multi_objective_budget.hpp"
#include "tuners/non_dominated_set.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

struct MultiObjectiveRunOptions {
  int budget = 2000;       // evaluations of θ
  std::uint64_t seed = 1;  // every random choice of the run derives from it
  int threads = 1;         // for batch evaluation; the result does not depend on it
  HypervolumeReference reference;  // scales and reference point of the hypervolume (required)
  MultiObjectiveProgressCallback progress;
  MultiObjectiveTraceOutput trace_output;

  bool IsValid(std::string* why) const;
};

struct MultiObjectiveSummary {
  std::string tuner;  // registry name, e.g. "nsga2"
  TerminationReason termination_reason = TerminationReason::kSolverFailure;
  std::string message;
  int population = 0;   // the population (swarm) size used
  int generations = 0;  // planned generations after the initial population

  // The non-dominated set of every point evaluated, sorted by the first objective
  // (NonDominatedSet::sorted()); the values are those the run saw.
  std::vector<FrontPoint> front;
  double hypervolume = 0.0;  // of `front`, against MultiObjectiveRunOptions::reference
  // After the initial population, after every generation and after the last evaluation.
  std::vector<HypervolumeSample> hypervolume_curve;
  int hypervolume_rounding_holds = 0;  // MultiObjectiveBudget::rounding_holds()
  int evaluations_used = 0;
  double wall_time_s = 0.0;
  std::vector<MultiObjectiveTraceRow> trace;  // empty if trace_output.keep was off

  // One line: "nsga2: budget exhausted, 23 points on the front, hypervolume 0.61, 2000 evals, 3.2 s".
  std::string BriefReport() const;
};

struct MultiObjectiveTunerInfo {
  std::string name;
  std::string description;  // one line, with the --opt keys and their defaults
  bool stochastic = true;
  bool batch = false;  // evaluates each generation as one batch (--threads speeds it up)
};

struct MultiObjectiveTunerEntry {
  MultiObjectiveTunerInfo info;
  // Reads and validates the tuner's Options from `--opt` pairs; throws std::invalid_argument
  // naming an unknown key or a bad value.
  std::function<void(const OptionMap&)> check_options;
  std::function<MultiObjectiveSummary(const MultiObjective&, const MultiObjectiveRunOptions&, const OptionMap&)> run;
};

namespace detail {

// Fills a summary from the budget (front, hypervolume, curve, counts, trace, wall time) and
// reports final progress.
MultiObjectiveSummary finish_multi_objective_summary(MultiObjectiveBudget& budget, std::string tuner,
                                                     TerminationReason reason, std::string message, int population,
                                                     int generations);

}  // namespace detail

}  // namespace auvtune::tuners
