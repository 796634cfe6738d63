// auvtune problems: the benchmark problems of the suites (problems/problem.hpp).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "problems/problem.hpp"
#include "support/format.hpp"

namespace auvtune {
namespace {

struct ProblemsOptions {
  std::string suite;  // empty: every suite
  bool json = false;
};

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
  j["objective"] = "ITAE_x + ITAE_y + ITAE_psi";
  j["description"] = p.description;
  j["scenario_class"] = suite.scenario;
  return j;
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
          std::cout << "  " << p.id << "  dim " << p.dimension() << "  " << p.family->description << "\n";
        }
      }
    }
    if (opt->json) std::cout << all.dump(2) << std::endl;
  });
}

}  // namespace auvtune
