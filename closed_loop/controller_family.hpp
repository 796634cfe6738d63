// The registered controller families (closed_loop/registered_laws.hpp lists their laws):
// each family's name, label, IOH id, parameter vector (names, bounds) and entry points into
// the templated rollouts. Code that needs "which controller" takes a ControllerFamily
// handle and asks it; nobody switches on a family or hard-codes a parameter count.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "closed_loop/indices.hpp"
#include "closed_loop/rollout.hpp"
#include "closed_loop/scenario.hpp"
#include "controllers/parameter_spec.hpp"

namespace auvtune {

// What a registration (make_family<Law> in controller_family.cpp) fills in from the law.
struct ControllerFamilyInfo {
  std::string name;         // CLI name: "smc", "sta", "fsmc", "pid"
  std::string label;        // report label of the tuned law: "SMC-PSO", ..., "PID"
  std::string description;  // one line for --help and `auvtune controllers`
  int ioh_id = 0;           // IOHprofiler function id, unique per family
  int dimension = 0;        // length of θ
  ParameterSpec (*parameters)(const ControllerSettings&) = nullptr;
  // One double rollout (what `simulate` and every objective evaluation run).
  Indices<double> (*simulate)(const Scenario&, const double* theta, const SampleSink* sink, int trace_every,
                              IndexScope scope) = nullptr;
  // `count` rollouts (1..width) on SIMD lanes of `width` ∈ {1, 2, 4}, or 16 with the sample
  // scope where wide_lanes_supported(), lane l with theta[l]
  // (closed_loop/batch_rollout.hpp); bit-identical to `simulate` per lane. With
  // `inputs.abandon_above` (count thresholds, or null), lanes may stop early (early
  // abandoning; width 1 never does); `inputs.disturbance_table`: the batch's E(t_n).
  void (*simulate_lanes)(const Scenario&, const double* const* theta, int count, int width, IndexScope scope,
                         Indices<double>* out, const LaneInputs& inputs) = nullptr;
};

// A handle to one registered family: cheap to copy, compared by identity.
class ControllerFamily {
 public:
  ControllerFamily();  // the first registered family (smc)
  explicit ControllerFamily(const ControllerFamilyInfo* info) : info_(info) {}
  const ControllerFamilyInfo& info() const { return *info_; }
  const ControllerFamilyInfo* operator->() const { return info_; }
  friend bool operator==(ControllerFamily a, ControllerFamily b) { return a.info_ == b.info_; }

 private:
  const ControllerFamilyInfo* info_;
};

// Every registered family, in registration order.
std::vector<ControllerFamily> controller_families();
// Their names, comma-separated ("smc, sta, fsmc, pid"), for help texts.
std::string controller_family_names();

// The family called `name`; throws std::invalid_argument naming the value otherwise.
ControllerFamily parse_family(const std::string& name);
std::string family_name(ControllerFamily family);
std::string family_label(ControllerFamily family);

// Names and bounds of θ (the bounds of FSMC depend on the scenario's fuzzy universes).
ParameterSpec parameter_spec(ControllerFamily family, const Scenario& scenario);

// The paper's Table 3 columns whose parameter names are this family's ("paper-smc",
// "paper-smc-pso" for smc; "paper-sta-pso" for sta), read from paper/table3.csv.
std::vector<std::string> named_parameter_sets(ControllerFamily family);
// Throws std::invalid_argument for an unknown name or a set of another family.
Eigen::VectorXd named_parameters(ControllerFamily family, const std::string& name);

// Throws std::invalid_argument if θ has the wrong length or a non-finite entry.
void check_parameters(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta);

// One rollout in double (what `simulate` and every objective evaluation run). By default
// every index (IndexScope::kStages); the objective asks for kSamples, which skips the
// per-stage control indices and leaves the objective bit for bit the same.
Indices<double> simulate(ControllerFamily family, const Scenario& scenario,
                         const Eigen::VectorXd& theta, Trace* trace = nullptr, int trace_every = 1,
                         IndexScope scope = IndexScope::kStages);
// The same, each traced sample passed to `sink` (if not null) as the rollout goes.
Indices<double> simulate_to(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                            const SampleSink* sink, int trace_every = 1, IndexScope scope = IndexScope::kStages);

}  // namespace auvtune
