// One multi-objective tuning run of one controller family (what `auvtune front` runs): a
// tuner from tuners/multi_objective_registry.hpp on a bi-objective problem
// (objectives/auv_multi_objective.hpp), the paper's four tuned controllers evaluated on the
// same two objectives, the hypervolume reference taken from them, every front point
// re-simulated, and the run's files (docs/tuners.md section 6):
//
//   summary.json     settings, reference (scales, reference point, rule), counts, the
//                    hypervolume, the marks, the re-simulation check, run key
//   front.csv        the non-dominated set: eval, the two values (from the re-simulation),
//                    θ by parameter name; sorted by the first objective
//   hypervolume.csv  evaluations, hypervolume, front_size: after the initial population,
//                    after each generation and at the end
//   marks.csv        the paper's four controllers on the same objectives
//   trace.csv        one row per evaluation: eval, wall time, values, hypervolume and front
//                    size after it, θ (streamed as the run goes)
//
// Reference (T10): the objectives are divided by the values of the paper's hand-tuned SMC
// ("paper-smc", Table 3) on the same scenario, z; the reference point is 1.1 × the nadir,
// in those units, of the paper's three printed parameter sets (paper-smc, paper-smc-pso,
// paper-sta-pso): r_i = 1.1 · max_s f_i(θ_s)/z_i. A --reference-point (in the objectives'
// units) replaces r (divided by z). The fourth mark, FSMC-PSO, is our reproduction's PSO
// tuning of FSMC (the paper prints no FSMC parameters) and takes no part in the reference,
// so the reference depends on printed numbers and the scenario only.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/scenario.hpp"
#include "tuners/multi_objective_tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune {

struct FrontRequest {
  ControllerFamily family = parse_family("smc");
  Scenario scenario;                   // the scenario (the first of the set for a set problem)
  std::vector<Scenario> scenario_set;  // K > 1 scenarios averaged (a suite set problem); empty: {scenario}
  std::string problem;                 // suite problem id, if the run is one
  int instance = 0;
  std::string objectives = "itae,effort";  // objectives/auv_multi_objective.hpp's pairs
  std::string tuner = "nsga2";
  tuners::OptionMap tuner_options;
  int budget = 2000;
  std::uint64_t seed = 1;
  int threads = 1;
  std::vector<double> reference_point;  // in the objectives' units; empty: the rule (T10)

  // The scenarios one evaluation rolls out.
  std::vector<Scenario> scenarios() const { return scenario_set.empty() ? std::vector<Scenario>{scenario} : scenario_set; }
};

// One of the paper's tuned controllers placed in the objective space.
struct FrontMark {
  std::string set;     // "paper-smc", "paper-smc-pso", "paper-sta-pso", "fsmc-pso"
  std::string label;   // "SMC (Table 3)", ..., "FSMC-PSO (reproduction)"
  std::string source;  // where θ comes from
  ControllerFamily family;
  Eigen::VectorXd theta;
  Eigen::VectorXd values;      // the pair's two values on the request's scenario(s)
  bool in_reference = false;   // one of the sets the reference point is taken from
  bool dominated_by_front = false;
};

struct FrontResult {
  tuners::MultiObjectiveSummary summary;  // front values replaced by the re-simulated ones
  tuners::HypervolumeReference reference;
  bool reference_given = false;
  std::vector<FrontMark> marks;
  double marks_hypervolume = 0.0;  // of the four marks as one set
  int resimulated = 0;             // front points re-simulated (all of them)
  // The ITAE sum of each front point validated as a tuning run's best point is (13 rollouts
  // under tiny initial-state perturbations, docs/indices.md), in front order.
  std::vector<tuners::ValidatedCost> itae_validated;
  int nonfinite_rollouts = 0;      // evaluations that scored the non-finite penalty
};

// Checks everything a run needs before any work: the pair, the tuner and its options, the
// budget, threads, the reference point (two finite values > 0). Throws std::invalid_argument
// naming the offending value.
void check_front_request(const FrontRequest& request);

// The four marks on the request's scenario(s) and objectives (θ from paper/table3.csv and
// from <data dir>/reproduction/fsmc-pso.json).
std::vector<FrontMark> paper_marks(const FrontRequest& request);
// (T10) from the marks, or the request's reference point divided by the scales. Throws
// std::runtime_error if paper-smc's value of an objective is not finite and > 0.
tuners::HypervolumeReference front_reference(const FrontRequest& request, const std::vector<FrontMark>& marks);

// Runs the request; streams trace.csv into `dir` (which must exist) and writes the other
// files there. Throws std::runtime_error if a front point does not re-simulate to the values
// the run saw, bit for bit (nothing is then written but the trace's temporary, removed).
FrontResult run_front(const FrontRequest& request, const std::filesystem::path& dir,
                      tuners::MultiObjectiveProgressCallback progress = {});

nlohmann::json front_summary_json(const FrontResult& result, const FrontRequest& request);

// The files a front run writes into its directory (the --force check of the CLI).
const std::vector<std::string>& front_run_files();

}  // namespace auvtune
