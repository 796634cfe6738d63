// The auvtune command line: one CLI11 app with a subcommand per file
// (simulate_command.cpp, tune_command.cpp, compare_command.cpp, reproduce_command.cpp).
// Exit codes: 0 success, 2 bad input (the message names the offending value), 1 failure.
#pragma once

#include "objectives/objective_spec.hpp"
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"

namespace auvtune {

// Options every subcommand that simulates shares.
struct ScenarioOptions {
  std::string scenario_file;         // --scenario (empty: built-in defaults = scenarios/paper.toml)
  std::vector<std::string> overrides;  // --set key=value
};
void add_scenario_options(CLI::App* cmd, ScenarioOptions* options);

// What to simulate or tune: a suite problem (--problem ID [--instance K]) or a controller
// family on a scenario (--controller, --scenario); --set applies on top of either.
struct TargetOptions {
  std::string controller = "smc";
  std::string problem;   // "<suite>/<family>"; empty: --controller on --scenario
  int instance = 1;
  ScenarioOptions scenario;
};
void add_target_options(CLI::App* cmd, TargetOptions* options);
struct ResolvedTarget {
  ControllerFamily family;
  Scenario scenario;
  std::string problem;  // empty unless --problem
  int instance = 0;     // 0 unless --problem
  ObjectiveSpec objective;  // the problem's (default: the ITAE sum of `scenario`)
};
// Throws std::invalid_argument for --problem together with --controller or --scenario.
ResolvedTarget resolve_target(const CLI::App& cmd, const TargetOptions& options);

// auvtune problems [--suite S] [--json]
void add_problems_command(CLI::App& app);

// Each registers its subcommand; the callback runs the command.
void add_simulate_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_front_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);

int run_cli(int argc, char** argv);

}  // namespace auvtune
