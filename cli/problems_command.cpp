// auvtune problems: the benchmark problems of the suites (problems/problem.hpp).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "problems/problem.hpp"
#include "problems/reference_value.hpp"
#include "support/format.hpp"

namespace auvtune {
namespace {

struct ProblemsOptions {
  std::string suite;  // empty: every suite
  bool json = false;
};

// The committed f_ref of each of the suite's instances that has one, as (instance, value).
std::vector<std::pair<int, ReferenceValue>> reference_values(const Suite& suite, const Problem& p) {
  std::vector<std::pair<int, ReferenceValue>> out;
  for (int k = 1; k <= suite.instances; ++k)
    if (const std::optional<ReferenceValue> v = find_reference_value(p.id, k)) out.emplace_back(k, *v);
  return out;
}

nlohmann::json to_json(const Suite& suite, const Problem& p) {
  nlohmann::json j;
  j["id"] = p.id;
  j["suite"] = p.suite;
  j["controller"] = p.family->name;
  j["ioh_function_id"] = p.family->ioh_id;
  j["dimension"] = p.dimension();
  j["parameter_names"] = p.parameters.names;
  j["lower_bounds"] = std::vector<double>(p.parameters.lower.data(), p.parameters.lower.data() + p.dimension());
  j["upper_bounds"] = std::vector<double>(p.parameters.upper.data(), p.parameters.upper.data() + p.dimension());
  j["instances"] = suite.instances;
  j["objective"] = objective_kind(p.objective.kind).uses_effort
                       ? "ITAE_x + ITAE_y + ITAE_psi + effort_weight * effort / effort_reference"
                       : "ITAE_x + ITAE_y + ITAE_psi";
  j["objective_kind"] = p.objective.kind;
  if (objective_kind(p.objective.kind).uses_effort) {
    j["effort_weight"] = p.objective.effort_weight;
    j["effort_reference_n2s"] = p.objective.effort_reference_n2s;
  }
  // One evaluation = one θ; a set problem averages K rollouts (instance 1's set listed).
  j["rollouts_per_evaluation"] = rollouts_per_evaluation(p);
  if (!suite.base.empty()) j["base_suite"] = suite.base;
  if (!p.set_instances.empty()) j["instance_1_averages_base_instances"] = p.set_instances;
  j["description"] = p.description;
  j["scenario_class"] = suite.scenario;
  // The committed f_ref of each instance that has one (suites/<suite>_reference.csv, the
  // problem as defined: no overrides), which fixes the tournament's targets.
  nlohmann::json refs = nlohmann::json::array();
  for (const auto& [k, v] : reference_values(suite, p))
    refs.push_back({{"instance", k}, {"f_ref", v.f_ref}, {"status", v.provisional ? "provisional" : "final"},
                    {"source", v.source}});
  j["reference_values"] = refs;
  return j;
}

// "f_ref for 15 of 15 instances (3 provisional)" for the text listing.
std::string reference_coverage(const Suite& suite, const Problem& p) {
  const std::vector<std::pair<int, ReferenceValue>> found_values = reference_values(suite, p);
  const int found = static_cast<int>(found_values.size());
  int provisional = 0;
  for (const auto& kv : found_values) provisional += kv.second.provisional ? 1 : 0;
  std::string text = "f_ref for " + std::to_string(found) + " of " + std::to_string(suite.instances) + " instances";
  if (provisional > 0) text += " (" + std::to_string(provisional) + " provisional)";
  return text;
}

}  // namespace

void add_problems_command(CLI::App& app) {
  auto opt = std::make_shared<ProblemsOptions>();
  CLI::App* cmd = app.add_subcommand("problems", "list the benchmark problems of the suites (suites/*.toml)");
  cmd->add_option("--suite", opt->suite, "only this suite");
  cmd->add_flag("--json", opt->json, "print a JSON array");
  cmd->callback([opt] {
    const std::vector<std::string> names = opt->suite.empty() ? suite_names() : std::vector<std::string>{opt->suite};
    nlohmann::json all = nlohmann::json::array();
    for (const std::string& name : names) {
      const Suite suite = load_suite(name);
      if (!opt->json) std::cout << "suite " << suite.name << " (" << suite.instances << " instances): " << suite.description << "\n";
      for (const Problem& p : suite_problems(name)) {
        if (opt->json) {
          all.push_back(to_json(suite, p));
        } else {
          std::cout << "  " << p.id << "  dim " << p.dimension() << "  objective " << p.objective.kind
                    << (rollouts_per_evaluation(p) > 1 ? " (mean of " + std::to_string(rollouts_per_evaluation(p)) +
                                                             " rollouts)"
                                                       : std::string())
                    << "  " << p.family->description << "; " << reference_coverage(suite, p) << "\n";
        }
      }
    }
    if (opt->json) std::cout << all.dump(2) << std::endl;
  });
}

}  // namespace auvtune
