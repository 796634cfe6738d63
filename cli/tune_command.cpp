// auvtune tune: one tuner on one controller family's objective (docs/tuners.md).
#include <iostream>
#include <memory>
#include <optional>

#include "cli/cli.hpp"
#include "support/atomic_file.hpp"
#include "support/format.hpp"
#include "support/output_dir.hpp"
#include "support/parse_number.hpp"
#include "experiments/progress_line.hpp"
#include "experiments/tuning_run.hpp"
#include "closed_loop/scenario_file.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune {
namespace {

struct TuneOptions {
  TargetOptions target;
  std::string tuner = "pso";
  // Numbers as given, parsed by support/parse_number.hpp (never by CLI11, which wraps).
  std::string budget = "5000";
  std::string seed = "1";
  std::string threads = "2";
  std::string out_dir;
  bool json = false;
  bool quiet = false;
  bool list = false;
  bool force = false;
  bool early_abandoning = false;
  std::string gradient_boundary_layer = "0";
  std::vector<std::string> bounds;
  std::vector<double> x0;
  std::vector<std::string> tuner_options;
};

// --out of tune: a missing or empty directory, or (with --force) one that holds only the
// files a run writes. Anything else is refused before the run (exit 2).
void check_run_output(const std::filesystem::path& dir, bool force) {
  check_output_dir(dir, false, force);
  if (!force) return;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == "summary.json" || name == "trace.csv" || name == "best_so_far.csv" || name == "failed.json" ||
        is_bookkeeping_entry(name))
      continue;
    throw std::invalid_argument("--force: --out '" + dir.string() + "' holds '" + name +
                                "', which is not part of a tuning run; refusing to replace that directory");
  }
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto opt = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand("tune", "tune a controller's parameters with one tuner");
  add_target_options(cmd, &opt->target);
  cmd->add_option("--tuner", opt->tuner, "tuner name (--list-tuners shows them)")->capture_default_str();
  cmd->add_option("--budget", opt->budget, "objective evaluations (rollouts)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of every random choice")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "threads for population evaluation")->capture_default_str();
  cmd->add_option("--out", opt->out_dir,
                  "write summary.json and trace.csv into this directory (an existing run there needs --force)");
  cmd->add_flag("--force", opt->force, "replace the run already in --out");
  cmd->add_option("--opt", opt->tuner_options,
                  "a setting of the tuner: key=value (repeatable; an unknown key is an error naming the known ones)");
  cmd->add_option("--bound", opt->bounds, "override a parameter's bounds: name=lo:hi (repeatable)");
  cmd->add_option("--x0", opt->x0,
                  "start point v1,v2,... (one value per parameter, inside the bounds) of the tuners that start "
                  "from a point: local NLopt/Ceres/pagmo methods, restart:*, pagmo:simulated_annealing, "
                  "NLopt CRS2/ISRES/ESCH/MLSL (default: the box centre)")
      ->delimiter(',');
  cmd->add_option("--gradient-boundary-layer", opt->gradient_boundary_layer,
                  "phi of the smoothed law used for gradients only (0 = exact law)")
      ->capture_default_str();
  cmd->add_flag("--early-abandoning", opt->early_abandoning,
                "let rollouts stop once their partial ITAE sum passes the value the tuner compares them with "
                "(pso, random_search); the same run bit for bit, faster; the trace marks those values as lower bounds");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->add_flag("--quiet", opt->quiet, "no progress line");
  cmd->add_flag("--list-tuners", opt->list, "list the tuners and exit");
  cmd->callback([opt, cmd] {
    if (opt->list) {
      for (const auto& t : tuners::tuner_catalog()) std::cout << t.name << "\t" << t.description << "\n";
      return;
    }
    TuningRequest r;
    const ResolvedTarget target = resolve_target(*cmd, opt->target);
    r.family = target.family;
    r.scenario = target.scenario;
    r.problem = target.problem;
    r.instance = target.instance;
    r.objective = target.objective;
    r.tuner = opt->tuner;
    r.budget = static_cast<int>(parse_integer("--budget", opt->budget, 1));
    r.seed = parse_seed("--seed", opt->seed);
    r.threads = static_cast<int>(parse_integer("--threads", opt->threads, 1, 1024));
    r.gradient_boundary_layer =
        parse_real("--gradient-boundary-layer", opt->gradient_boundary_layer, Sign::kNonNegative);
    r.x0 = opt->x0;
    r.early_abandoning = opt->early_abandoning;
    for (const auto& b : opt->bounds) r.bounds.push_back(parse_bound_override(b));
    r.tuner_options = tuners::parse_option_list(opt->tuner_options);
    if (!opt->out_dir.empty()) check_run_output(opt->out_dir, opt->force);
    const ProgressLine progress(family_name(r.family) + " " + r.tuner, opt->quiet);
    // The trace streams to --out's trace.csv as the run goes (memory independent of the
    // budget); the directory appears whole at the end, the new run or the old one.
    std::optional<StagedDirectory> staged;
    std::optional<TraceRecorder> recorder;
    if (opt->out_dir.empty()) {
      recorder.emplace();
    } else {
      staged.emplace(opt->out_dir);
      recorder.emplace(staged->path(), parameter_spec(r.family, r.scenario).dimension(), false,
                       part_names(r.objective), r.early_abandoning);
    }
    const tuners::Summary s = run_tuning(r, progress.callback(), &*recorder);
    recorder->close();
    const nlohmann::json summary = summary_to_json(s, r, recorder->nonfinite_rollouts());
    if (staged) {
      write_file_atomically(staged->path() / "summary.json", summary.dump(2) + "\n");
      staged->commit();
    }
    if (opt->json) {
      std::cout << summary.dump(2) << std::endl;
      if (!opt->out_dir.empty())
        std::cerr << "wrote " << (std::filesystem::path(opt->out_dir) / "summary.json").string() << ", trace.csv\n";
    }
    if (!opt->json && !opt->quiet) std::cout << s.BriefReport() << std::endl;
    if (!opt->json) {  // what was found and where it went, also with --quiet
      const ParameterSpec spec = parameter_spec(r.family, r.scenario);
      std::cout << "best cost " << format_double(s.best_cost) << " at";
      for (Eigen::Index i = 0; i < s.best_theta.size(); ++i)
        std::cout << ' ' << spec.names[static_cast<std::size_t>(i)] << '=' << format_double(s.best_theta[i]);
      std::cout << '\n';
      if (!opt->out_dir.empty())
        std::cout << "wrote " << (std::filesystem::path(opt->out_dir) / "summary.json").string() << ", trace.csv\n";
    }
  });
}

}  // namespace auvtune
