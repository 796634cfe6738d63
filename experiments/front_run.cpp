#include "experiments/front_run.hpp"

#include <cmath>
#include <stdexcept>

#include "closed_loop/indices.hpp"
#include "experiments/json_numbers.hpp"
#include "experiments/parameters_io.hpp"
#include "experiments/run_store.hpp"
#include "objectives/auv_multi_objective.hpp"
#include "objectives/auv_objective.hpp"
#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "support/data_dir.hpp"
#include "tuners/hypervolume.hpp"
#include "tuners/multi_objective_registry.hpp"
#include "tuners/non_dominated_set.hpp"

namespace auvtune {

namespace {

// The factor on the nadir of the reference sets (T10).
constexpr double kNadirFactor = 1.1;
constexpr const char* kScaleSet = "paper-smc";

struct MarkSource {
  const char* set;
  const char* label;
  const char* controller;
  bool in_reference;  // a printed (Table 3) set
};

const MarkSource kMarks[] = {
    {"paper-smc", "SMC (Table 3)", "smc", true},
    {"paper-smc-pso", "SMC-PSO (Table 3)", "smc", true},
    {"paper-sta-pso", "STA-PSO (Table 3)", "sta", true},
    {"fsmc-pso", "FSMC-PSO (reproduction)", "fsmc", false},
};

std::filesystem::path fsmc_pso_file() { return data_dir() / "reproduction" / "fsmc-pso.json"; }

std::vector<double> to_vector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string rule_text(bool given) {
  if (given)
    return "objectives divided by paper-smc's values on the same scenario; reference point as given "
           "(--reference-point), divided by the same values";
  return "objectives divided by paper-smc's values on the same scenario; reference point 1.1 x the nadir, in those "
         "units, of the paper's printed sets paper-smc, paper-smc-pso, paper-sta-pso";
}

// The trace's CSV header and rows (parameter names as columns). (Appending rather than
// "," + text: g++ 12 -O2 warns falsely, -Wrestrict, GCC bug 105329, for the latter.)
std::string trace_header(const tuners::MultiObjective& f) {
  std::string h = "eval,wall_time_s";
  for (const std::string& c : f.objective_names()) h.append(",").append(c);
  h.append(",hypervolume,front_size");
  for (const std::string& n : f.names()) h.append(",").append(n);
  return h.append("\n");
}

std::string trace_line(const tuners::MultiObjectiveTraceRow& row) {
  std::string line = std::to_string(row.eval);
  line.append(",").append(format_double(row.wall_time_s));
  for (Eigen::Index i = 0; i < row.values.size(); ++i) line.append(",").append(format_double(row.values[i]));
  line.append(",").append(format_double(row.hypervolume)).append(",").append(std::to_string(row.front_size));
  for (Eigen::Index i = 0; i < row.theta.size(); ++i) line.append(",").append(format_double(row.theta[i]));
  return line.append("\n");
}

nlohmann::json named_values(const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = v[static_cast<Eigen::Index>(i)];
  return j;
}

nlohmann::json front_run_key(const FrontRequest& r) {
  nlohmann::json key;
  key["format"] = kRunFormat;
  key["command"] = "front";
  key["code_version"] = project_version();
  key["controller"] = family_name(r.family);
  key["objectives"] = r.objectives;
  key["tuner"] = r.tuner;
  key["tuner_options"] = r.tuner_options;
  key["budget"] = r.budget;
  key["seed"] = r.seed;
  key["reference_point"] = r.reference_point;
  nlohmann::json scenarios = nlohmann::json::array();
  for (const Scenario& s : r.scenarios()) scenarios.push_back(scenario_to_json(s));
  key["scenarios"] = scenarios;
  return key;
}

}  // namespace

const std::vector<std::string>& front_run_files() {
  static const std::vector<std::string> files = {"summary.json", "front.csv", "hypervolume.csv", "marks.csv",
                                                 "trace.csv",    "front.png", "front.gp",        "hypervolume.png",
                                                 "hypervolume.gp"};
  return files;
}

void check_front_request(const FrontRequest& r) {
  objective_pair(r.objectives);
  tuners::check_multi_objective_tuner_options(r.tuner, r.tuner_options);
  if (r.budget <= 0) throw std::invalid_argument("--budget must be > 0, got " + std::to_string(r.budget));
  if (r.threads < 1) throw std::invalid_argument("--threads must be >= 1, got " + std::to_string(r.threads));
  if (!r.reference_point.empty()) {
    if (r.reference_point.size() != 2)
      throw std::invalid_argument("--reference-point needs 2 values (one per objective), got " +
                                  std::to_string(r.reference_point.size()));
    for (double v : r.reference_point)
      if (!(std::isfinite(v) && v > 0.0))
        throw std::invalid_argument("--reference-point: every value must be finite and > 0, got " + format_double(v));
  }
}

std::vector<FrontMark> paper_marks(const FrontRequest& r) {
  std::vector<FrontMark> out;
  const std::vector<Scenario> scenarios = r.scenarios();
  for (const MarkSource& m : kMarks) {
    FrontMark mark;
    mark.set = m.set;
    mark.label = m.label;
    mark.family = parse_family(m.controller);
    mark.in_reference = m.in_reference;
    if (m.in_reference) {
      mark.theta = named_parameters(mark.family, m.set);
      mark.source = "paper/table3.csv";
    } else {
      const std::filesystem::path file = fsmc_pso_file();
      mark.theta = parse_parameters(mark.family, scenarios.front(), file.string()).theta;
      mark.source = "reproduction/fsmc-pso.json (the committed reproduction's PSO tuning, 50 x 100, seed 1)";
    }
    mark.values = AuvMultiObjective(mark.family, scenarios, r.objectives).evaluate(mark.theta);
    out.push_back(std::move(mark));
  }
  return out;
}

tuners::HypervolumeReference front_reference(const FrontRequest& r, const std::vector<FrontMark>& marks) {
  const FrontMark* scale_mark = nullptr;
  for (const FrontMark& m : marks)
    if (m.set == kScaleSet) scale_mark = &m;
  if (!scale_mark) throw std::logic_error("front_reference: no paper-smc mark");
  const ObjectivePair& pair = objective_pair(r.objectives);
  tuners::HypervolumeReference ref;
  ref.scale = scale_mark->values;
  for (Eigen::Index i = 0; i < ref.scale.size(); ++i)
    if (!(std::isfinite(ref.scale[i]) && ref.scale[i] > 0.0))
      throw std::runtime_error(std::string("cannot scale the hypervolume: ") + kScaleSet + "'s " +
                               pair.columns[static_cast<std::size_t>(i)] + " is " + format_double(ref.scale[i]) +
                               " on this scenario (give --reference-point and check the scenario)");
  ref.point = Eigen::VectorXd::Zero(ref.scale.size());
  if (!r.reference_point.empty()) {
    for (Eigen::Index i = 0; i < ref.point.size(); ++i)
      ref.point[i] = r.reference_point[static_cast<std::size_t>(i)] / ref.scale[i];
  } else {
    for (const FrontMark& m : marks)
      if (m.in_reference) ref.point = ref.point.cwiseMax(m.values.cwiseQuotient(ref.scale));
    ref.point *= kNadirFactor;
  }
  std::string why;
  if (!ref.IsValid(&why)) throw std::runtime_error("hypervolume reference: " + why);
  return ref;
}

FrontResult run_front(const FrontRequest& r, const std::filesystem::path& dir,
                      tuners::MultiObjectiveProgressCallback progress) {
  check_front_request(r);
  const AuvMultiObjective objective(r.family, r.scenarios(), r.objectives);
  FrontResult result;
  result.marks = paper_marks(r);
  result.reference = front_reference(r, result.marks);
  result.reference_given = !r.reference_point.empty();

  AtomicFileWriter trace(dir / "trace.csv");
  trace.write(trace_header(objective));
  tuners::MultiObjectiveRunOptions run;
  run.budget = r.budget;
  run.seed = r.seed;
  run.threads = r.threads;
  run.reference = result.reference;
  run.progress = std::move(progress);
  run.trace_output.keep = false;
  run.trace_output.sink = [&](const tuners::MultiObjectiveTraceRow& row) {
    if (row.values[0] == kNonFinitePenalty) ++result.nonfinite_rollouts;
    trace.write(trace_line(row));
  };
  result.summary = tuners::run_multi_objective_tuner(r.tuner, objective, run, r.tuner_options);
  trace.commit();

  // Every front point re-simulated (a fresh scalar rollout): the values written are these,
  // and they must be the ones the run saw (from the batched rollout or the scalar one).
  for (tuners::FrontPoint& p : result.summary.front) {
    const Eigen::VectorXd fresh = objective.evaluate(p.theta);
    if (!(fresh.array() == p.values.array()).all())
      throw std::runtime_error("front point of evaluation " + std::to_string(p.eval) + " re-simulates to (" +
                               format_double(fresh[0]) + ", " + format_double(fresh[1]) + "), the run saw (" +
                               format_double(p.values[0]) + ", " + format_double(p.values[1]) + ")");
    p.values = fresh;
    ++result.resimulated;
  }
  // The ITAE sum of every front point validated: a point on the chattering band of one
  // rollout (found low, validated high) is not a trade-off anyone can use.
  ObjectiveSpec itae;
  itae.scenario_set = r.scenario_set;
  const AuvObjective itae_objective(r.family, r.scenario, {}, itae);
  for (const tuners::FrontPoint& p : result.summary.front) result.itae_validated.push_back(itae_objective.validate(p.theta, r.threads));
  std::vector<Eigen::VectorXd> mark_values;
  for (FrontMark& m : result.marks) {
    mark_values.push_back(m.values);
    for (const tuners::FrontPoint& p : result.summary.front)
      if (tuners::dominates(p.values, m.values)) m.dominated_by_front = true;
  }
  result.marks_hypervolume = tuners::hypervolume(mark_values, result.reference);

  // The files (each complete or absent; the CLI stages the whole directory).
  const std::vector<std::string> columns = objective.objective_names();
  const std::vector<std::string> names = objective.names();
  std::vector<std::string> header = {"eval"};
  header.insert(header.end(), columns.begin(), columns.end());
  header.insert(header.end(), names.begin(), names.end());
  header.insert(header.end(), {"itae_validated_mean", "itae_validated_stddev"});
  CsvWriter front(header);
  for (std::size_t k = 0; k < result.summary.front.size(); ++k) {
    const tuners::FrontPoint& p = result.summary.front[k];
    std::vector<std::string> row = {std::to_string(p.eval)};
    for (Eigen::Index i = 0; i < p.values.size(); ++i) row.push_back(format_double(p.values[i]));
    for (Eigen::Index i = 0; i < p.theta.size(); ++i) row.push_back(format_double(p.theta[i]));
    row.push_back(format_double(result.itae_validated[k].mean));
    row.push_back(format_double(result.itae_validated[k].stddev));
    front.row(row);
  }
  front.write(dir / "front.csv");

  CsvWriter curve({"evaluations", "hypervolume", "front_size"});
  for (const tuners::HypervolumeSample& s : result.summary.hypervolume_curve)
    curve.row({std::to_string(s.evaluations), format_double(s.hypervolume), std::to_string(s.front_size)});
  curve.write(dir / "hypervolume.csv");

  CsvWriter marks({"set", "label", "controller", columns[0], columns[1], "in_reference", "dominated_by_front"});
  for (const FrontMark& m : result.marks)
    marks.row({m.set, m.label, family_name(m.family), format_double(m.values[0]), format_double(m.values[1]),
               m.in_reference ? "1" : "0", m.dominated_by_front ? "1" : "0"});
  marks.write(dir / "marks.csv");

  write_file_atomically(dir / "summary.json", front_summary_json(result, r).dump(2) + "\n");
  return result;
}

nlohmann::json front_summary_json(const FrontResult& result, const FrontRequest& r) {
  const tuners::MultiObjectiveSummary& s = result.summary;
  const ObjectivePair& pair = objective_pair(r.objectives);
  const AuvMultiObjective objective(r.family, r.scenarios(), r.objectives);
  nlohmann::json j;
  j["command"] = "front";
  j["controller"] = family_name(r.family);
  if (!r.problem.empty()) {
    j["problem"] = r.problem;
    j["instance"] = r.instance;
  }
  j["objectives"] = {{"pair", pair.name},
                     {"names", pair.columns},
                     {"labels", pair.axis_labels},
                     {"description", pair.description},
                     {"rollouts_per_evaluation", static_cast<int>(r.scenarios().size())}};
  j["tuner"] = s.tuner;
  j["tuner_options"] = r.tuner_options;
  j["batch_evaluation"] = tuners::multi_objective_tuner_info(r.tuner).batch;
  j["seed"] = r.seed;
  j["budget"] = r.budget;
  j["threads"] = r.threads;
  j["scenario"] = r.scenario.name;
  j["step_s"] = r.scenario.step_s;
  j["horizon_s"] = r.scenario.horizon_s;
  j["parameter_names"] = objective.names();
  j["lower"] = to_vector(objective.bounds().lower);
  j["upper"] = to_vector(objective.bounds().upper);
  j["population"] = s.population;
  j["generations"] = s.generations;
  j["termination_reason"] = tuners::to_string(s.termination_reason);
  j["message"] = s.message;
  j["evaluations_used"] = s.evaluations_used;
  j["wall_time_s"] = s.wall_time_s;
  j["nonfinite_rollouts"] = result.nonfinite_rollouts;
  j["front_size"] = static_cast<int>(s.front.size());
  j["hypervolume"] = s.hypervolume;
  j["hypervolume_rounding_holds"] = s.hypervolume_rounding_holds;
  j["reference"] = {{"rule", rule_text(result.reference_given)},
                    {"scale_set", kScaleSet},
                    {"scale", named_values(pair.columns, result.reference.scale)},
                    {"point_scaled", to_vector(result.reference.point)},
                    {"point", named_values(pair.columns, result.reference.point_in_units())},
                    {"given", result.reference_given}};
  nlohmann::json marks = nlohmann::json::array();
  for (const FrontMark& m : result.marks)
    marks.push_back({{"set", m.set},
                     {"label", m.label},
                     {"controller", family_name(m.family)},
                     {"source", m.source},
                     {"params", to_vector(m.theta)},
                     {"values", named_values(pair.columns, m.values)},
                     {"in_reference", m.in_reference},
                     {"dominated_by_front", m.dominated_by_front}});
  j["marks"] = marks;
  j["marks_hypervolume"] = result.marks_hypervolume;
  j["resimulation"] = {{"points", result.resimulated},
                       {"identical", result.resimulated == static_cast<int>(s.front.size())},
                       {"what", "every front point re-simulated by a fresh scalar rollout; front.csv holds those "
                                "values, equal bit for bit to the ones the run saw"}};
  int holds = 0;  // validated ITAE within 5 % of the found one
  double worst = 0.0;
  for (std::size_t k = 0; k < result.itae_validated.size(); ++k) {
    const double found = s.front[k].values[0], gap = (result.itae_validated[k].mean - found) / found;
    holds += std::abs(gap) <= 0.05 ? 1 : 0;
    worst = std::max(worst, std::abs(gap));
  }
  j["itae_validation"] = {{"points", static_cast<int>(result.itae_validated.size())},
                          {"within_5_percent", holds},
                          {"largest_relative_gap", worst},
                          {"what", "the ITAE sum of every front point validated as a tuning run's best point (13 "
                                   "rollouts under tiny initial-state perturbations; front.csv columns "
                                   "itae_validated_mean and itae_validated_stddev); a point whose validated ITAE is "
                                   "far above its found one sits on a lucky spot of one rollout"}};
  j["files"] = {{"front", "front.csv"},
                {"hypervolume_curve", "hypervolume.csv"},
                {"marks", "marks.csv"},
                {"trace", "trace.csv"},
                {"plots", {"front.png", "hypervolume.png"}}};
  j["brief_report"] = s.BriefReport();
  nonfinite_as_text(&j);
  j["run_key"] = front_run_key(r);
  j["fingerprint"] = fingerprint(j["run_key"]);
  return j;
}

}  // namespace auvtune
