#include "experiments/tuning_run.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "support/atomic_file.hpp"
#include "experiments/json_numbers.hpp"
#include "experiments/run_store.hpp"
#include "objectives/auv_objective.hpp"
#include "tuners/evaluation_budget.hpp"
#include "tuners/trace.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune {

BoundOverride parse_bound_override(const std::string& text) {
  const auto eq = text.find('=');
  const auto colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos)
    throw std::invalid_argument("--bound '" + text + "': expected name=lo:hi");
  BoundOverride b;
  b.name = text.substr(0, eq);
  try {
    std::size_t u1 = 0, u2 = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1), hi = text.substr(colon + 1);
    b.lower = std::stod(lo, &u1);
    b.upper = std::stod(hi, &u2);
    if (u1 != lo.size() || u2 != hi.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    throw std::invalid_argument("--bound '" + text + "': lo and hi must be numbers");
  }
  return b;
}

namespace {

// The AUV objective with the request's bound overrides applied.
class BoundedAuvObjective : public AuvObjective {
 public:
  BoundedAuvObjective(const TuningRequest& r)
      : AuvObjective(r.family, r.scenario, AuvObjectiveOptions{.gradient_boundary_layer = r.gradient_boundary_layer},
                     r.objective) {
    bounds_ = AuvObjective::bounds();
    const std::vector<std::string> n = names();
    for (const BoundOverride& b : r.bounds) {
      int index = -1;
      for (int i = 0; i < static_cast<int>(n.size()); ++i)
        if (n[i] == b.name) index = i;
      if (index < 0) {
        std::string known;
        for (const auto& s : n) known += (known.empty() ? "" : ", ") + s;
        throw std::invalid_argument("--bound: unknown parameter '" + b.name + "' for controller " +
                                    family_name(r.family) + "; known: " + known);
      }
      if (!(b.lower <= b.upper) || !std::isfinite(b.lower) || !std::isfinite(b.upper)) {
        std::ostringstream os;
        os << "--bound " << b.name << ": lower " << b.lower << " > upper " << b.upper
           << " (both must be finite, lower <= upper)";
        throw std::invalid_argument(os.str());
      }
      bounds_.lower[index] = b.lower;
      bounds_.upper[index] = b.upper;
    }
    tuners::check_bounds(bounds_, dimension());
  }
  tuners::Bounds bounds() const override { return bounds_; }

 private:
  tuners::Bounds bounds_;
};

std::vector<double> to_vector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The request's x0 as the tuner's start point, checked against the tuner and the bounds.
std::optional<Eigen::VectorXd> start_point(const TuningRequest& r, const tuners::Objective& objective) {
  if (r.x0.empty()) return std::nullopt;
  if (!tuners::tuner_info(r.tuner).uses_start_point) {
    std::vector<std::string> users;
    for (const tuners::TunerInfo& info : tuners::tuner_catalog())
      if (info.uses_start_point) users.push_back(info.name);
    throw std::invalid_argument("--x0: tuner '" + r.tuner + "' does not start from a point; these do: " +
                                joined(users));
  }
  const std::vector<std::string> names = objective.names();
  if (r.x0.size() != names.size())
    throw std::invalid_argument("--x0 has " + std::to_string(r.x0.size()) + " values; controller " +
                                family_name(r.family) + " has " + std::to_string(names.size()) +
                                " parameters: " + joined(names));
  const tuners::Bounds b = objective.bounds();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    if (!(r.x0[i] >= b.lower[k] && r.x0[i] <= b.upper[k]))
      throw std::invalid_argument("--x0: " + names[i] + " = " + format_double(r.x0[i]) + " is outside its bounds [" +
                                  format_double(b.lower[k]) + ", " + format_double(b.upper[k]) + "]");
  }
  return Eigen::Map<const Eigen::VectorXd>(r.x0.data(), static_cast<Eigen::Index>(r.x0.size()));
}

}  // namespace

tuners::Summary run_tuning(const TuningRequest& request, tuners::ProgressCallback progress,
                           TraceRecorder* recorder, tuners::EvaluationBroker::Member* broker) {
  // Unknown tuner or option: invalid_argument before any work.
  tuners::check_tuner_options(request.tuner, request.tuner_options);
  const BoundedAuvObjective objective(request);
  if (tuners::tuner_info(request.tuner).uses_gradient && !objective.has_gradient())
    throw std::invalid_argument("tuner '" + request.tuner + "' needs gradients, which objective '" +
                                request.objective.kind + "' does not provide; choose a derivative-free tuner");
  tuners::TunerRunOptions run;
  run.budget = request.budget;
  run.seed = request.seed;
  run.threads = request.threads;
  run.validate = request.validate;
  run.x0 = start_point(request, objective);
  run.early_abandoning = request.early_abandoning;
  run.progress = std::move(progress);
  if (recorder) run.trace_output = recorder->output();
  if (!broker) return tuners::run_tuner(request.tuner, objective, run, request.tuner_options);
  const tuners::BrokeredObjective brokered(objective, broker);
  tuners::Summary summary = tuners::run_tuner(request.tuner, brokered, run, request.tuner_options);
  broker->pause();  // what follows (writing the run's files) is not the group's business
  return summary;
}

nlohmann::json summary_to_json(const tuners::Summary& s, const TuningRequest& r,
                               std::optional<int> nonfinite_rollouts) {
  const BoundedAuvObjective objective(r);
  nlohmann::json j;
  j["controller"] = family_name(r.family);
  if (!r.problem.empty()) {
    j["problem"] = r.problem;
    j["instance"] = r.instance;
  }
  j["tuner"] = s.tuner;
  j["tuner_options"] = r.tuner_options;
  j["seed"] = r.seed;
  j["budget"] = r.budget;
  j["threads"] = r.threads;
  j["scenario"] = r.scenario.name;
  j["step_s"] = r.scenario.step_s;
  j["horizon_s"] = r.scenario.horizon_s;
  j["gradient_boundary_layer"] = r.gradient_boundary_layer;
  if (!r.x0.empty()) j["x0"] = r.x0;
  j["parameter_names"] = objective.names();
  j["lower"] = to_vector(objective.bounds().lower);
  j["upper"] = to_vector(objective.bounds().upper);
  j["termination_reason"] = tuners::to_string(s.termination_reason);
  j["message"] = s.message;
  j["best_theta"] = to_vector(s.best_theta);
  j["params"] = to_vector(s.best_theta);  // so `simulate --params summary.json` works
  j["best_cost"] = s.best_cost;
  j["initial_cost"] = s.initial_cost;
  j["evaluations_used"] = s.evaluations_used;
  // One evaluation is one θ; with a scenario set it is K rollouts (objective_spec.hpp).
  j["objective"] = objective_json(r.objective);
  j["rollouts_per_evaluation"] = objective.rollouts_per_evaluation();
  j["rollouts_used"] = static_cast<long long>(s.evaluations_used) * objective.rollouts_per_evaluation();
  // Rollouts whose state or objective went non-finite score exactly the penalty (docs/indices.md):
  // count them.
  if (!nonfinite_rollouts) {
    int nonfinite = 0;
    for (const tuners::TraceRow& row : s.trace) nonfinite += row.value == kNonFinitePenalty ? 1 : 0;
    nonfinite_rollouts = nonfinite;
  }
  j["nonfinite_rollouts"] = *nonfinite_rollouts;
  j["gradient_evaluations"] = s.gradient_evaluations;
  if (r.early_abandoning) {
    j["early_abandoning"] = true;
    j["abandoned_evaluations"] = s.abandoned_evaluations;  // their trace values are lower bounds
  }
  j["wall_time_s"] = s.wall_time_s;
  j["iteration_best_cost"] = s.iteration_best_cost;
  if (s.has_validated) {
    j["validated"] = {{"mean", s.validated.mean}, {"stddev", s.validated.stddev}, {"min", s.validated.min},
                      {"max", s.validated.max}, {"values", s.validated.values}};
  }
  j["brief_report"] = s.BriefReport();
  nonfinite_as_text(&j);  // "inf", never null (experiments/json_numbers.hpp)
  j["run_key"] = run_key(r);  // what decided this result (experiments/run_store.hpp)
  j["fingerprint"] = fingerprint(j["run_key"]);
  return j;
}

nlohmann::json objective_json(const ObjectiveSpec& o) {
  nlohmann::json j;
  j["kind"] = o.kind;
  if (objective_kind(o.kind).uses_effort) {
    j["effort_weight"] = o.effort_weight;
    j["effort_reference_n2s"] = o.effort_reference_n2s;
  }
  if (!o.scenario_set.empty()) j["parts"] = part_names(o);
  return j;
}

void write_tuning_outputs(const std::filesystem::path& dir, const tuners::Summary& summary,
                          const TuningRequest& request) {
  std::ostringstream trace;
  const std::vector<std::string> parts = part_names(request.objective);
  const bool bounds = request.early_abandoning;
  tuners::write_trace_csv_header(trace, summary.trace.empty() ? 0 : summary.trace.front().theta.size(), parts, bounds);
  for (const tuners::TraceRow& row : summary.trace) tuners::write_trace_csv_row(trace, row, parts.size(), bounds);
  write_file_atomically(dir / "trace.csv", trace.str());
  write_file_atomically(dir / "summary.json", summary_to_json(summary, request).dump(2) + "\n");
}

}  // namespace auvtune
