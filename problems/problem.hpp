// Benchmark problems: a controller family × a scenario class × an objective, in suites
// defined by data files (suites/<name>.toml, installed to <data dir>/suites), each with
// seeded instances. A problem id is "<suite>/<family>" ("paper/smc", "realistic/pid").
//
// Instance 1 of a problem is its scenario class exactly as the suite file writes it (so
// paper/<family> instance 1 is the nominal paper scenario, bit for bit). Instance k ≥ 2
// draws, from a counter-based generator keyed by (suite name, k) only — so every family of
// a suite sees the same k-th scenario — the variations the suite's [instance] table allows:
// initial state within ± half-widths of the class's, reference amplitude and frequency
// scaled within a range, ocean-current direction in a range, model-mismatch scales
// (inertia, damping) in a range, and, if `seeds = true`, disturbance and measurement
// noise seeds derived from k. docs/problems.md describes the suites.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "closed_loop/scenario.hpp"
#include "objectives/objective_spec.hpp"

namespace auvtune {

// What an instance k ≥ 2 may vary (all ranges inclusive; a zero width varies nothing).
struct InstanceVariation {
  std::array<double, 6> initial_half_width{};     // ± on x, y (m), ψ (rad), u, v (m/s), r (rad/s)
  std::array<double, 2> reference_amplitude_scale{1.0, 1.0};
  std::array<double, 2> reference_omega_scale{1.0, 1.0};
  std::array<double, 2> current_direction_rad{0.0, 0.0};  // only when the class has a current
  std::array<double, 2> mass_scale{1.0, 1.0};     // × the class's plant.mass_scale
  std::array<double, 2> damping_scale{1.0, 1.0};  // × the class's plant.damping_scale
  bool seeds = false;  // disturbance.seed = 1000 + k, measurement.seed = 2000 + k
};

// The suite file's [objective] table (docs/problems.md).
struct SuiteObjective {
  std::string kind = "itae";        // objectives/objective_spec.hpp's registry
  double effort_weight = 0.0;       // w
  double effort_reference_n2s = 1.0;  // E_ref, N²·s
  int set_size = 0;                 // K > 0: instance k is the mean over K instances of `base`
};

struct Suite {
  std::string name;
  std::string description;
  std::vector<ControllerFamily> families;
  int instances = 1;                   // instance ids 1..instances
  // Another suite whose instances are this suite's scenarios (then [scenario] and
  // [instance] are not allowed): without a set, instance k is base instance k; with
  // objective.set_size = K, instance k averages base instances 2 + (k−1)K .. 1 + kK.
  std::string base;
  std::vector<std::string> scenario;   // the class: key=value overrides of the paper scenario
  InstanceVariation variation;
  SuiteObjective objective;
  std::string source;                  // the file it was read from
};

struct Problem {
  std::string id;           // "<suite>/<family>"
  std::string suite;
  ControllerFamily family;
  int instance = 1;
  Scenario scenario;        // the instance's fully resolved scenario
  ParameterSpec parameters; // names and bounds of θ
  // What is minimised: kind, effort terms and, for a set problem, its K scenarios (then
  // `scenario` is the first of them) labelled "instance_<j>" by their base instances.
  ObjectiveSpec objective;
  std::vector<int> set_instances;  // base instances averaged (empty: none)
  std::string description;  // one line
  int dimension() const { return parameters.dimension(); }
};

// The suites found in <data dir>/suites, sorted by name.
std::vector<std::string> suite_names();
// Reads and validates suites/<name>.toml; throws std::invalid_argument naming the file,
// key and value for anything malformed, and listing the known suites for an unknown name.
Suite load_suite(const std::string& name);

// The problem `id` ("<suite>/<family>") at `instance` (1..suite.instances), with
// `overrides` (--set key=value) applied last. Throws std::invalid_argument naming an
// unknown suite, family or an instance out of range.
Problem make_problem(const std::string& id, int instance = 1, const std::vector<std::string>& overrides = {});

// Rollouts per evaluation of a problem: K for a set problem, else 1.
inline int rollouts_per_evaluation(const Problem& p) {
  return p.objective.scenario_set.empty() ? 1 : static_cast<int>(p.objective.scenario_set.size());
}

// Every problem of a suite at instance 1, in the suite's family order.
std::vector<Problem> suite_problems(const std::string& suite);

}  // namespace auvtune
