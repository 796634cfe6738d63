#include "cli/cli.hpp"

#include <csignal>

#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/scenario_file.hpp"
#include "problems/problem.hpp"

#include <iostream>
#include <stdexcept>

namespace auvtune {

void add_scenario_options(CLI::App* cmd, ScenarioOptions* options) {
  cmd->add_option("--scenario", options->scenario_file,
                  "scenario TOML file (default: built-in = scenarios/paper.toml)");
  cmd->add_option("--set", options->overrides, "override a scenario key: key=value (repeatable)")
      ->allow_extra_args(false);
}

void add_target_options(CLI::App* cmd, TargetOptions* options) {
  cmd->add_option("--controller", options->controller, "controller family: " + controller_family_names())
      ->capture_default_str();
  cmd->add_option("--problem", options->problem,
                  "a suite problem <suite>/<controller> (`auvtune problems` lists them) instead of --controller/--scenario");
  cmd->add_option("--instance", options->instance, "instance of --problem (1 = the suite's scenario class as written)")
      ->capture_default_str();
  add_scenario_options(cmd, &options->scenario);
}

ResolvedTarget resolve_target(const CLI::App& cmd, const TargetOptions& o) {
  ResolvedTarget t;
  if (o.problem.empty()) {
    if (cmd.count("--instance")) throw std::invalid_argument("--instance needs --problem");
    t.family = parse_family(o.controller);
    t.scenario = load_scenario(o.scenario.scenario_file, o.scenario.overrides);
    return t;
  }
  if (cmd.count("--controller")) throw std::invalid_argument("--problem and --controller exclude each other");
  if (cmd.count("--scenario")) throw std::invalid_argument("--problem and --scenario exclude each other");
  const Problem p = make_problem(o.problem, o.instance, o.scenario.overrides);
  t.family = p.family;
  t.scenario = p.scenario;
  t.problem = p.id;
  t.instance = p.instance;
  t.objective = p.objective;
  return t;
}

int run_cli(int argc, char** argv) {
  // A file size limit (ulimit -f) makes write(2) fail with EFBIG, reported with the file's
  // name like any other write error, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // AUVTUNE_LANES (closed_loop/batch_rollout.hpp) is checked before any work.
  int lanes = 0;
  try {
    lanes = batch_lane_width();
  } catch (const std::invalid_argument& e) {
    std::cerr << "auvtune: error: " << e.what() << "\n";
    return 2;
  }
  CLI::App app{"auvtune: benchmark controller tuners on the AUV FSMC paper's closed loop"};
  // The version, and which batched-rollout path this run takes (the same bits either way).
  const std::string path = lanes == kWideBatchLanes ? "AVX-512, 16 lanes"
                           : wide_lanes_supported() ? "AVX2, 4 lanes: AUVTUNE_LANES=4"
                                                    : "AVX2, 4 lanes";
  app.set_version_flag("--version", std::string("auvtune ") + AUVTUNE_VERSION + " (batched rollout: " + path + ")");
  app.require_subcommand(1);
  add_simulate_command(app);
  add_tune_command(app);
  add_front_command(app);
  add_compare_command(app);
  add_reproduce_command(app);
  add_problems_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);  // prints the version, exit 0
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "auvtune: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "auvtune: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace auvtune
