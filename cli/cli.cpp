#include "cli/cli.hpp"

#include <csignal>
#include <iostream>
#include <stdexcept>

namespace auvtune {

void add_scenario_options(CLI::App* cmd, ScenarioOptions* options) {
  cmd->add_option("--scenario", options->scenario_file,
                  "scenario TOML file (default: built-in = scenarios/paper.toml)");
  cmd->add_option("--set", options->overrides, "override a scenario key: key=value (repeatable)")
      ->allow_extra_args(false);
}

int run_cli(int argc, char** argv) {
  // A file size limit (ulimit -f) makes write(2) fail with EFBIG, reported with the file's
  // name like any other write error, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"auvtune: benchmark controller tuners on the AUV FSMC paper's closed loop"};
  app.set_version_flag("--version", std::string("auvtune ") + AUVTUNE_VERSION);
  app.require_subcommand(1);
  add_simulate_command(app);
  add_tune_command(app);
  add_compare_command(app);
  add_reproduce_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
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
