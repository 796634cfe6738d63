// auvtune simulate: one closed-loop rollout, its indices (JSON or a table beside the
// paper's Table 4) and optionally its trace.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "support/atomic_file.hpp"
#include "support/parse_number.hpp"
#include "cli/cli.hpp"
#include "experiments/indices_io.hpp"
#include "paper/paper_data.hpp"
#include "experiments/parameters_io.hpp"
#include "objectives/auv_objective.hpp"
#include "experiments/tuning_run.hpp"
#include "closed_loop/scenario_file.hpp"

namespace auvtune {
namespace {

struct SimulateOptions {
  TargetOptions target;
  std::string params;
  std::string trace_path;
  std::string trace_every = "1";  // numbers parsed by support/parse_number.hpp
  bool json = false;
  bool gradient = false;
  std::string gradient_boundary_layer = "0";
};

void print_table(std::FILE* out, const std::string& controller, const ParsedParameters& p, const Indices<double>& r,
                 const Scenario& s) {
  const std::string column = table4_column(p.set_name);
  std::fprintf(out, "controller %s, parameters %s, scenario %s (h = %g s, T = %g s, %s)\n", controller.c_str(),
              p.set_name.empty() ? "(given)" : p.set_name.c_str(), s.name.c_str(), s.step_s, s.horizon_s,
              s.mode == ControllerMode::kSampled ? "sampled" : "continuous");
  const bool with_paper = !column.empty();
  if (with_paper)
    std::fprintf(out, "%-5s %-4s %12s %12s %9s\n", "chan", "idx", "ours", "paper", "dev");
  else
    std::fprintf(out, "%-5s %-4s %12s\n", "chan", "idx", "ours");
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 5; ++i) {
      const double ours = index_value(r.channel[c], i);
      std::fprintf(out, "%-5s %-4s %12.4f", channel_name(c), kIndexNames[i], ours);
      if (with_paper) {
        const auto theirs = paper_table4(column, kIndexNames[i], c);
        if (theirs) std::fprintf(out, " %12.4f %+8.1f%%", *theirs, 100.0 * (ours - *theirs) / *theirs);
      }
      std::fprintf(out, "\n");
    }
  std::fprintf(out, "objective (ITAE x+y+psi) %.6f", r.objective);
  if (with_paper) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) sum += paper_table4(column, "ITAE", c).value_or(0.0);
    std::fprintf(out, "   paper %.4f", sum);
  }
  std::fprintf(out, "\ncontrol effort %.6g N^2 s, chattering %.6g N (over every evaluation of the law: RK4 stages)\n",
               r.control_effort_stages, r.chattering_stages);
  std::fprintf(out, "control effort %.6g N^2 s, chattering %.6g N (at the samples t_n only)\n",
               r.control_effort_samples, r.chattering_samples);
  std::fprintf(out, "peak |tau| surge %.6g N, sway %.6g N, yaw %.6g N m%s\n", r.peak_abs_tau[0], r.peak_abs_tau[1],
               r.peak_abs_tau[2], r.nonfinite ? "   STATE WENT NON-FINITE (objective is the penalty)" : "");
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "run one closed-loop rollout and print its indices");
  add_target_options(cmd, &opt->target);
  cmd->add_option("--params", opt->params,
                  "a named set (paper-smc, paper-smc-pso, paper-sta-pso; centre = the middle of the box), v1,v2,... or a JSON file")
      ->required();
  cmd->add_option("--trace", opt->trace_path,
                  "write the trace (CSV) to this file ('-': to stdout, the table then goes to stderr)");
  cmd->add_option("--trace-every", opt->trace_every, "trace every n-th step (>= 1)")->capture_default_str();
  cmd->add_flag("--json", opt->json, "print one JSON object");
  cmd->add_flag("--gradient", opt->gradient,
                "also print dO/dtheta by autodiff (ceres::Jet) through the rollout");
  cmd->add_option("--gradient-boundary-layer", opt->gradient_boundary_layer,
                  "phi of the smoothed law the gradient is taken of (0 = the exact law)")
      ->capture_default_str();
  cmd->callback([opt, cmd] {
    const int trace_every = static_cast<int>(parse_integer("--trace-every", opt->trace_every, 1));
    const double gradient_boundary_layer =
        parse_real("--gradient-boundary-layer", opt->gradient_boundary_layer, Sign::kNonNegative);
    const bool trace_to_stdout = opt->trace_path == "-";
    if (trace_to_stdout && opt->json) throw std::invalid_argument("--trace - and --json both write to stdout");
    const ResolvedTarget target = resolve_target(*cmd, opt->target);
    const ControllerFamily family = target.family;
    const Scenario& scenario = target.scenario;
    const ParsedParameters p = parse_parameters(family, scenario, opt->params);
    // The trace streams as the rollout goes (memory independent of the horizon): to stdout,
    // or into a file that appears complete at the end (support/atomic_file.hpp).
    std::unique_ptr<AtomicFileWriter> file;
    if (!opt->trace_path.empty() && !trace_to_stdout) file = std::make_unique<AtomicFileWriter>(opt->trace_path);
    std::string pending = trace_csv_header();
    auto drain = [&](bool all) {
      if (!all && pending.size() < (1u << 16)) return;
      if (file) file->write(pending);
      else std::cout.write(pending.data(), static_cast<std::streamsize>(pending.size()));
      pending.clear();
    };
    const SampleSink sink = [&](const TraceRow& row) {
      append_trace_csv_row(row, &pending);
      drain(false);
    };
    const Indices<double> r =
        simulate_to(family, scenario, p.theta, opt->trace_path.empty() ? nullptr : &sink, trace_every);
    if (!opt->trace_path.empty()) {
      drain(true);
      if (file) file->commit();
      else if (!(std::cout << std::flush)) throw std::runtime_error("cannot write the trace to stdout");
    }
    // A problem whose objective is not the ITAE sum of this one rollout (a scenario set, the
    // effort-priced sum): its own value, and each scenario's (the indices are of the first).
    struct ProblemValue {
      double value;
      std::vector<std::string> names;
      std::vector<double> parts;
      int rollouts;
    };
    std::optional<ProblemValue> problem;
    if (!target.objective.is_default()) {
      const AuvObjective objective(family, scenario, AuvObjectiveOptions{}, target.objective);
      ProblemValue v;
      v.value = objective.evaluate_parts(p.theta, &v.parts);
      v.names = part_names(target.objective);
      v.names.resize(std::min(v.names.size(), v.parts.size()));
      v.rollouts = objective.rollouts_per_evaluation();
      problem = std::move(v);
    }
    if (opt->json) {
      nlohmann::json j;
      j["controller"] = family_name(family);
      if (!target.problem.empty()) {
        j["problem"] = target.problem;
        j["instance"] = target.instance;
      }
      j["params"] = std::vector<double>(p.theta.data(), p.theta.data() + p.theta.size());
      j.update(indices_to_json(r));
      if (problem) {
        j["problem_objective"] = objective_json(target.objective);
        j["problem_objective"]["value"] = problem->value;
        for (std::size_t i = 0; i < problem->names.size(); ++i)
          j["problem_objective"]["values"][problem->names[i]] = problem->parts[i];
        j["problem_objective"]["rollouts"] = problem->rollouts;
      }
      if (opt->gradient) {
        Scenario smoothed = scenario;
        smoothed.boundary_layer = gradient_boundary_layer;
        Eigen::VectorXd g;
        const double value = objective_gradient(family, smoothed, p.theta, &g);
        j["gradient"] = std::vector<double>(g.data(), g.data() + g.size());
        j["gradient_boundary_layer"] = gradient_boundary_layer;
        j["gradient_objective"] = value;  // O of the (possibly smoothed) law the gradient belongs to
      }
      nonfinite_as_text(&j);
      std::cout << j.dump() << std::endl;
    } else {
      FILE* out = trace_to_stdout ? stderr : stdout;
      print_table(out, family_name(family), p, r, scenario);
      if (problem) {  // the table is of the problem's first scenario; the problem minimises this
        std::fprintf(out, "problem %s instance %d: objective %s%s = %.6f", target.problem.c_str(), target.instance,
                     target.objective.kind.c_str(),
                     target.objective.scenario_set.empty()
                         ? ""
                         : (" (mean over " + std::to_string(target.objective.scenario_set.size()) + " scenarios)").c_str(),
                     problem->value);
        if (problem->names.size() > 1) {
          std::fprintf(out, "; parts");
          for (std::size_t i = 0; i < problem->names.size(); ++i)
            std::fprintf(out, " %s %.6f", problem->names[i].c_str(), problem->parts[i]);
          std::fprintf(out, " (the table above is of the first)");
        }
        std::fprintf(out, "\n");
      }
    }
  });
}

}  // namespace auvtune
