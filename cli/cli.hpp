// The auvtune command line: one CLI11 app with a subcommand per file
// (simulate_command.cpp, tune_command.cpp, compare_command.cpp, reproduce_command.cpp).
// Exit codes: 0 success, 2 bad input (the message names the offending value), 1 failure.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace auvtune {

// Options every subcommand that simulates shares.
struct ScenarioOptions {
  std::string scenario_file;         // --scenario (empty: built-in defaults = scenarios/paper.toml)
  std::vector<std::string> overrides;  // --set key=value
};
void add_scenario_options(CLI::App* cmd, ScenarioOptions* options);

// Each registers its subcommand; the callback runs the command.
void add_simulate_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);

int run_cli(int argc, char** argv);

}  // namespace auvtune
