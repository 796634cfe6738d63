// auvtune reproduce: the paper's experiment end to end (experiments/reproduce_run.hpp).
#include <memory>

#include "cli/cli.hpp"
#include "experiments/reproduce_run.hpp"
#include "reports/report_reproduction.hpp"
#include "support/csv.hpp"
#include "support/parse_number.hpp"

namespace auvtune {

void add_reproduce_command(CLI::App& app) {
  auto opt = std::make_shared<ReproduceOptions>();
  auto out = std::make_shared<std::string>(opt->out_dir.string());
  auto scenario = std::make_shared<ScenarioOptions>();
  // Numbers as given, parsed by support/parse_number.hpp (never by CLI11, which wraps).
  struct Numbers {
    std::string threads = "2", seed = "1", budget, horizon, seeds = "10", trace_every = "20";
  };
  auto numbers = std::make_shared<Numbers>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "the paper's experiment end to end: Table 3 sets, PSO re-tunings, Table 4, figures, report (DIR/reproduction.md)");
  cmd->add_flag("--quick", opt->quick, "PSO budget 500 (10 iterations of 50) instead of 5000; the report says so");
  cmd->add_option("--out", *out,
                  "output directory (default: a new runs/reproduce-<UTC time>); a non-empty one needs --resume or --force");
  cmd->add_option("--threads", numbers->threads, "threads (results do not depend on it)")->capture_default_str();
  cmd->add_option("--seed", numbers->seed, "PSO seed, in [0, 2^64)")->capture_default_str();
  cmd->add_flag("--quiet", opt->quiet, "no progress output");
  cmd->add_flag("--resume", opt->resume,
                "continue in --out: reuse its finished PSO runs (one made with other settings: exit 2)");
  cmd->add_flag("--force", opt->force, "replace what an earlier reproduction wrote into --out");
  cmd->add_flag("--report-only", opt->report_only, "only rebuild the figures and reproduction.md from DIR");
  // For tests and quick looks (shown in --help, but not part of the paper's setup).
  cmd->add_option("--budget", numbers->budget, "PSO evaluations per tuning (default 5000, --quick 500)");
  cmd->add_option("--horizon", numbers->horizon, "override the horizon T (s) of every run");
  cmd->add_option("--seeds", numbers->seeds, "disturbance seeds per (controller, level)")->capture_default_str();
  cmd->add_option("--trace-every", numbers->trace_every, "trace every n-th step for the time plots")
      ->capture_default_str();
  add_scenario_options(cmd, scenario.get());
  cmd->callback([opt, out, scenario, numbers, cmd] {
    ReproduceOptions o = *opt;
    o.threads = static_cast<int>(parse_integer("--threads", numbers->threads, 1, 1024));
    o.seed = parse_seed("--seed", numbers->seed);
    if (cmd->count("--budget")) o.budget = static_cast<int>(parse_integer("--budget", numbers->budget, 1));
    if (cmd->count("--horizon")) o.horizon_s = parse_real("--horizon", numbers->horizon, Sign::kPositive);
    o.robustness_seeds = static_cast<int>(parse_integer("--seeds", numbers->seeds, 1));
    o.trace_every = static_cast<int>(parse_integer("--trace-every", numbers->trace_every, 1));
    o.out_dir = *out;
    o.scenario_file = scenario->scenario_file;
    o.overrides = scenario->overrides;
    std::string line = "auvtune reproduce";
    if (o.quick) line += " --quick";
    if (!o.out_dir.empty()) line += " --out " + o.out_dir.string();
    if (o.resume) line += " --resume";
    if (o.force) line += " --force";
    line += " --threads " + std::to_string(o.threads) + " --seed " + std::to_string(o.seed);
    if (cmd->count("--budget")) line += " --budget " + std::to_string(o.budget);
    if (cmd->count("--horizon")) line += " --horizon " + num(o.horizon_s);
    if (cmd->count("--seeds")) line += " --seeds " + std::to_string(o.robustness_seeds);
    if (cmd->count("--trace-every")) line += " --trace-every " + std::to_string(o.trace_every);
    if (!o.scenario_file.empty()) line += " --scenario " + o.scenario_file;
    for (const auto& s : o.overrides) line += " --set " + s;
    o.command_line = line;
    o.build_report = build_reproduction_report;
    run_reproduction(o);
  });
}

}  // namespace auvtune
