// auvtune front: one multi-objective tuner on one controller family's bi-objective problem
// (docs/tuners.md section 6): the non-dominated set, its hypervolume curve, the paper's four
// tuned controllers on the same objectives, plots.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/cli.hpp"
#include "closed_loop/scenario_file.hpp"
#include "experiments/front_run.hpp"
#include "experiments/progress_line.hpp"
#include "objectives/auv_multi_objective.hpp"
#include "reports/front_report.hpp"
#include "support/atomic_file.hpp"
#include "support/format.hpp"
#include "support/output_dir.hpp"
#include "support/parse_number.hpp"
#include "tuners/multi_objective_registry.hpp"

namespace auvtune {
namespace {

struct FrontOptions {
  TargetOptions target;
  std::string objectives = "itae,effort";
  std::string tuner = "nsga2";
  // Numbers as given, parsed by support/parse_number.hpp (never by CLI11, which wraps).
  std::string budget = "2000";
  std::string seed = "1";
  std::string threads = "2";
  std::string out_dir;
  std::string reference_point;
  bool force = false;
  bool json = false;
  bool quiet = false;
  bool list = false;
  std::vector<std::string> tuner_options;
};

// --out: missing or empty, or (with --force) holding only a front run's files.
void check_front_output(const std::filesystem::path& dir, bool force) {
  check_output_dir(dir, false, force);
  if (!force) return;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto& files = front_run_files();
    if (std::find(files.begin(), files.end(), name) != files.end() || is_bookkeeping_entry(name)) continue;
    throw std::invalid_argument("--force: --out '" + dir.string() + "' holds '" + name +
                                "', which is not part of a front run; refusing to replace that directory");
  }
}

std::vector<double> parse_reference_point(const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(parse_real("--reference-point", cell, Sign::kPositive));
  if (!text.empty() && text.back() == ',') parse_real("--reference-point", "", Sign::kPositive);
  if (out.size() != 2)
    throw std::invalid_argument("--reference-point: expected two values v1,v2 (one per objective), got '" + text + "'");
  return out;
}

}  // namespace

void add_front_command(CLI::App& app) {
  auto opt = std::make_shared<FrontOptions>();
  CLI::App* cmd = app.add_subcommand(
      "front", "tune a controller for two objectives at once: the non-dominated set and its hypervolume");
  add_target_options(cmd, &opt->target);
  std::string pairs;
  for (const ObjectivePair& p : objective_pairs()) pairs += (pairs.empty() ? "" : ", ") + p.name;
  cmd->add_option("--objectives", opt->objectives, "the two objectives: " + pairs)->capture_default_str();
  cmd->add_option("--tuner", opt->tuner, "multi-objective tuner (--list-tuners shows them)")->capture_default_str();
  cmd->add_option("--budget", opt->budget, "evaluations (one θ = one rollout per scenario)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of every random choice")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "threads for batch evaluation (the result does not depend on it)")
      ->capture_default_str();
  cmd->add_option("--out", opt->out_dir, "output directory (default: runs/front-<UTC time>); must be missing or empty");
  cmd->add_flag("--force", opt->force, "replace the front run already in --out");
  cmd->add_option("--opt", opt->tuner_options,
                  "a setting of the tuner: key=value (repeatable; an unknown key is an error naming the known ones)");
  cmd->add_option("--reference-point", opt->reference_point,
                  "hypervolume reference point v1,v2 in the objectives' units (default: 1.1 x the nadir of the "
                  "paper's printed sets, docs/tuners.md)");
  cmd->add_flag("--json", opt->json, "print summary.json");
  cmd->add_flag("--quiet", opt->quiet, "no progress line");
  cmd->add_flag("--list-tuners", opt->list, "list the multi-objective tuners and exit");
  cmd->callback([opt, cmd] {
    if (opt->list) {
      for (const auto& t : tuners::multi_objective_tuner_catalog()) std::cout << t.name << "\t" << t.description << "\n";
      return;
    }
    // Everything checked before any work (exit 2 naming the value).
    FrontRequest r;
    const ResolvedTarget target = resolve_target(*cmd, opt->target);
    r.family = target.family;
    r.scenario = target.scenario;
    r.scenario_set = target.objective.scenario_set;
    r.problem = target.problem;
    r.instance = target.instance;
    r.objectives = opt->objectives;
    r.tuner = opt->tuner;
    r.budget = static_cast<int>(parse_integer("--budget", opt->budget, 1));
    r.seed = parse_seed("--seed", opt->seed);
    r.threads = static_cast<int>(parse_integer("--threads", opt->threads, 1, 1024));
    r.tuner_options = tuners::parse_option_list(opt->tuner_options);
    r.reference_point = parse_reference_point(opt->reference_point);
    check_front_request(r);
    std::filesystem::path out = opt->out_dir;
    if (!out.empty()) check_front_output(out, opt->force);

    if (out.empty()) out = claim_default_output_dir("front");
    const ProgressLine progress(family_name(r.family) + " " + r.tuner, opt->quiet);
    // The directory appears whole at the end (or not at all, or the old one stays).
    StagedDirectory staged(out);
    const FrontResult result = run_front(r, staged.path(), progress.multi_objective_callback());
    plot_front(staged.path());
    staged.commit();

    const tuners::MultiObjectiveSummary& s = result.summary;
    if (opt->json) {
      std::cout << read_file(out / "summary.json");
      std::cerr << "wrote " << out.string() << "/{summary.json, front.csv, hypervolume.csv, marks.csv, trace.csv, "
                << "front.png, hypervolume.png}\n";
      return;
    }
    if (!opt->quiet) std::cout << s.BriefReport() << "\n";
    const ObjectivePair& pair = objective_pair(r.objectives);
    std::cout << s.front.size() << " non-dominated points, hypervolume " << format_double(s.hypervolume)
              << " (the paper's four controllers: " << format_double(result.marks_hypervolume) << "; reference "
              << pair.columns[0] << " " << format_significant(result.reference.point_in_units()[0], 6) << ", "
              << pair.columns[1] << " " << format_significant(result.reference.point_in_units()[1], 6) << ")\n";
    for (const FrontMark& m : result.marks)
      std::cout << "  " << m.label << ": " << pair.columns[0] << " " << format_significant(m.values[0], 6) << ", "
                << pair.columns[1] << " " << format_significant(m.values[1], 6)
                << (m.dominated_by_front ? "  (dominated by the front)" : "") << "\n";
    std::cout << "wrote " << out.string() << "/{summary.json, front.csv, hypervolume.csv, marks.csv, trace.csv, "
              << "front.png, hypervolume.png}\n";
  });
}

}  // namespace auvtune
