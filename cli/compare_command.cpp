// auvtune compare: the tuner tournament — every (controller, tuner, seed) run on
// the same objective, bounds and budget, then tables, curves, ECDFs, rankings with rank
// tests, IOHprofiler logs, a slice plot and compare.md, all built from the run files on
// disk. Layout: compare_plan.hpp; scheduling (processes / MPI ranks): compare_runner.hpp;
// report: compare_report.hpp.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli/cli.hpp"
#include "experiments/landscape_slice.hpp"
#include "experiments/peak_force.hpp"
#include "support/atomic_file.hpp"
#include "support/dir_lock.hpp"
#include "support/format.hpp"
#include "support/output_dir.hpp"
#include "support/parse_number.hpp"
#include "experiments/compare_plan.hpp"
#include "reports/compare_report.hpp"
#include "reports/suite_report.hpp"
#include "problems/problem.hpp"
#include "problems/reference_value.hpp"
#include "experiments/compare_runner.hpp"
#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/scenario_file.hpp"
#include <nlohmann/json.hpp>
#include "tuners/tuner_registry.hpp"

namespace auvtune {
namespace {

// The reference tournament's tuners: the paper's PSO, a random-search baseline, NLopt's
// stochastic global CRS2 and deterministic DIRECT-L, three derivative-free local methods
// from the box centre, Ceres' trust region on a central-difference gradient, and the
// baselines an optimisation researcher asks for first: pagmo's CMA-ES, IPOP-CMA-ES, xNES,
// DE and SaDE, and Nelder–Mead and BOBYQA restarted from seeded points until the budget is
// spent (one run per seed, unlike their single deterministic run from the centre). The
// autodiff (Jet) tuners are left out by default: a gradient rollout with Jet<double, 18>
// costs ~20 rollouts, and sign() has a zero derivative almost everywhere (docs/model.md); `all`
// or --tuners adds them.
const std::vector<std::string> kDefaultTuners = {
    "pso",           "random_search", "nlopt:GN_CRS2_LM",     "nlopt:GN_DIRECT_L",         "nlopt:LN_BOBYQA",
    "nlopt:LN_SBPLX", "nlopt:LN_NELDERMEAD", "ceres:trust_region_numeric", "pagmo:cmaes", "pagmo:ipop_cmaes",
    "pagmo:xnes", "pagmo:de", "pagmo:sade", "restart:nlopt:LN_NELDERMEAD", "restart:nlopt:LN_BOBYQA"};
const std::vector<std::string> kQuickTuners = {"pso", "random_search", "nlopt:GN_CRS2_LM", "nlopt:GN_DIRECT_L",
                                               "nlopt:LN_BOBYQA", "ceres:trust_region_numeric"};

// What compare writes into its directory (removed by --force; nothing else is touched).
const std::vector<std::string> kCompareOutputs = {"runs", "tables", "wall", "ioh", "plots", "compare.md", "compare.json",
                                                  "problems"};

// Runs of one family per worker process, their evaluations batched (experiments/compare_runner.hpp):
// one chunk of the batched rollout's 16 lanes where the CPU has AVX-512, else two of its 4
// lanes. Measured (bench/compare_broker.sh, 16 CMA-ES and Nelder-Mead runs on a Xeon VM): 6.1
// ms CPU per evaluation with 16 per worker, 8.2 with 8, 20.8 with one. Results do not depend on it.
int default_runs_per_worker() { return batch_lane_width() == kWideBatchLanes ? kWideBatchLanes : 2 * kBatchLanes; }

struct CompareOptions {
  std::string controllers = "all";
  std::string tuners;  // empty: the default list (or the quick list)
  // Numbers as given (support/parse_number.hpp); empty: not given.
  std::string seeds;      // default 10 (quick: 3)
  std::string budget;     // default 5000 (quick: 300)
  std::string threads;    // default: hardware concurrency
  std::string runs_per_worker;  // default default_runs_per_worker()
  std::string horizon_s;  // default: the scenario's (quick: 5 s, unless --set gives the horizon)
  std::string out_dir;  // empty: a new runs/compare-<time>
  bool quick = false, resume = false, force = false, quiet = false, report_only = false, no_plots = false;
  bool early_abandoning = false;
  std::string worker_run, fail_run, crash_run;
  std::vector<std::string> include;  // run directories of tuners that are not auvtune's
  std::string suite, problem;         // --suite S / --problem ID: the tournament over suite problems
  std::string instance;               // --instance K (default 1)
  std::string reference;              // --reference FILE instead of suites/<suite>_reference.csv
  ScenarioOptions scenario;
};

int runs_per_worker_of(const CompareOptions& o, const CLI::App& cmd) {
  return cmd.count("--runs-per-worker")
             ? static_cast<int>(parse_integer("--runs-per-worker", o.runs_per_worker, 1, 64))
             : default_runs_per_worker();
}

// How the runs were executed, for the report and wall/sessions.csv (no commas).
std::string execution_text(int processes, int runs_per_worker) {
  if (runs_per_worker == 1) return std::to_string(processes) + " worker process(es); one run each";
  return std::to_string(processes) + " worker process(es); up to " + std::to_string(runs_per_worker) +
         " runs of one family each with their evaluations batched";
}

// "a,b,c": every entry non-empty and given once; throws std::invalid_argument naming the
// option and the entry.
std::vector<std::string> parse_list(const std::string& option, const std::string& text) {
  if (text.empty()) throw std::invalid_argument(option + ": empty list");
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.empty()) throw std::invalid_argument(option + ": empty entry in '" + text + "'");
    if (std::find(out.begin(), out.end(), item) != out.end())
      throw std::invalid_argument(option + ": '" + item + "' is listed twice in '" + text + "'");
    out.push_back(item);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

// --instance: "K", "K-L" or "a,b,c" (each >= 1, given once, at most 1000 of them);
// throws std::invalid_argument naming the text.
std::vector<int> parse_instances(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : parse_list("--instance", text)) {
    const auto dash = item.find('-', 1);
    if (dash == std::string::npos) {
      out.push_back(static_cast<int>(parse_integer("--instance", item, 1, 1000000)));
      continue;
    }
    const int lo = static_cast<int>(parse_integer("--instance", item.substr(0, dash), 1, 1000000));
    const int hi = static_cast<int>(parse_integer("--instance", item.substr(dash + 1), 1, 1000000));
    if (lo > hi) throw std::invalid_argument("--instance '" + item + "': the range's first instance is above its last");
    if (hi - lo >= 1000) throw std::invalid_argument("--instance '" + item + "': more than 1000 instances");
    for (int k = lo; k <= hi; ++k) out.push_back(k);
  }
  std::vector<int> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1])
      throw std::invalid_argument("--instance '" + text + "': instance " + std::to_string(sorted[i]) + " is given twice");
  if (out.size() > 1000) throw std::invalid_argument("--instance '" + text + "': more than 1000 instances");
  return out;
}


// Whether an override "key=value" sets the horizon (an unknown key is reported later by
// load_scenario, with its context).
bool sets_horizon(const std::string& assignment) {
  try {
    return resolve_scenario_key(assignment.substr(0, assignment.find('='))) == "simulation.horizon";
  } catch (const std::invalid_argument&) {
    return false;
  }
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

CompareConfig make_config(const CompareOptions& o, const CLI::App& cmd) {
  CompareConfig c;
  if (o.controllers == "all") c.controllers = controller_families();
  else
    for (const std::string& name : parse_list("--controllers", o.controllers)) c.controllers.push_back(parse_family(name));
  if (o.tuners == "all") c.tuners = tuners::tuner_names();
  else if (cmd.count("--tuners") == 0) c.tuners = o.quick ? kQuickTuners : kDefaultTuners;
  else c.tuners = parse_list("--tuners", o.tuners);
  for (const std::string& t : c.tuners) tuners::tuner_info(t);  // unknown: invalid_argument
  c.seeds = cmd.count("--seeds") ? static_cast<int>(parse_integer("--seeds", o.seeds, 1)) : (o.quick ? 3 : 10);
  c.budget = cmd.count("--budget") ? static_cast<int>(parse_integer("--budget", o.budget, 1)) : (o.quick ? 300 : 5000);
  // The horizon: --set and --horizon are explicit and beat --quick's 5 s; both at once is
  // ambiguous.
  const bool set_horizon =
      std::any_of(o.scenario.overrides.begin(), o.scenario.overrides.end(), sets_horizon);
  if (cmd.count("--horizon") && set_horizon)
    throw std::invalid_argument("--horizon and --set simulation.horizon both give the horizon: give it once");
  if (cmd.count("--horizon"))
    c.overrides.push_back("simulation.horizon=" + format_double(parse_real("--horizon", o.horizon_s, Sign::kPositive)));
  else if (o.quick && !set_horizon)
    c.overrides.push_back("simulation.horizon=5");
  c.overrides.insert(c.overrides.end(), o.scenario.overrides.begin(), o.scenario.overrides.end());
  c.scenario_file = o.scenario.scenario_file;
  c.scenario = load_scenario(o.scenario.scenario_file, c.overrides);
  c.out_dir = o.out_dir;
  c.fail_run = o.fail_run;
  c.crash_run = o.crash_run;
  c.accept_unkeyed_runs = o.report_only;
  c.early_abandoning = o.early_abandoning;
  return c;
}

// `compare --suite S` / `--problem ID`: one tournament per (problem, instance) in
// DIR/problems/<suite>_<family>/instance-<k>, then the suite report (reports/suite_report.hpp).
void run_suite_compare(const CompareOptions& o, const CLI::App& cmd) {
  if (!o.suite.empty() && !o.problem.empty()) throw std::invalid_argument("--suite and --problem exclude each other");
  for (const char* other : {"--controllers", "--scenario", "--include"})
    if (cmd.count(other))
      throw std::invalid_argument(std::string(other) + " does not go with " + (o.suite.empty() ? "--problem" : "--suite") +
                                  " (the problems give the controllers and scenarios)");
  const std::vector<int> instances = cmd.count("--instance") ? parse_instances(o.instance) : std::vector<int>{1};
  const std::string instance_text = cmd.count("--instance") ? o.instance : "1";
  CompareOptions base_options = o;
  base_options.controllers = "smc";
  const CompareConfig base = make_config(base_options, cmd);
  std::vector<std::string> ids;
  if (!o.suite.empty()) {
    for (ControllerFamily f : load_suite(o.suite).families) ids.push_back(o.suite + "/" + f->name);
  } else {
    ids.push_back(o.problem);
  }
  const int threads = cmd.count("--threads") ? static_cast<int>(parse_integer("--threads", o.threads, 1, 1024))
                                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SuiteTournament suite;
  const std::string which = (instances.size() == 1 ? " (instance " : " (instances ") + instance_text + ")";
  suite.label = o.suite.empty() ? "problem " + o.problem + which : "suite " + o.suite + which;
  suite.out_dir = o.out_dir.empty() ? std::filesystem::path() : std::filesystem::path(o.out_dir);
  for (const std::string& id : ids)  // every problem resolved (bad input: exit 2) before any work
  for (const int instance : instances) {
    const Problem p = make_problem(id, instance, base.overrides);
    CompareConfig c = base;
    c.controllers = {p.family};
    c.scenario = p.scenario;
    c.problem = p.id;
    c.instance = p.instance;
    c.objective = p.objective;
    std::string overrides;  // the key of the reference row: f_ref of this very problem
    for (const std::string& a : base.overrides) overrides += (overrides.empty() ? "" : ";") + a;
    if (const std::optional<ReferenceValue> ref = find_reference_value(p.id, p.instance, overrides, o.reference)) {
      c.f_ref = ref->f_ref;
      c.f_ref_source = ref->source;
    }
    suite.problems.push_back(std::move(c));
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string started = utc_now();
  // Under MPI (`mpirun -np N auvtune compare --suite …`) every rank resolves the same
  // problems from the same suite files; rank 0 owns the directory and the reports, and the
  // ranks drain each problem's pending runs round-robin, in-process, one problem after the
  // other (as the plain compare does under MPI).
  const MpiSession mpi;
  const bool on_ranks = mpi.size() > 1 || mpi_launched();
  std::unique_ptr<DirectoryLock> lock;
  if (suite.out_dir.empty()) {
    if (o.resume || o.report_only)
      throw std::invalid_argument(std::string(o.resume ? "--resume" : "--report-only") +
                                  " needs --out DIR, the directory of the tournament");
    if (o.force) throw std::invalid_argument("--force needs --out DIR, the directory to replace");
    std::string dir;
    if (mpi.rank() == 0) dir = claim_default_output_dir("compare").string();
    suite.out_dir = mpi.broadcast(dir);
    if (mpi.rank() == 0) lock = std::make_unique<DirectoryLock>(suite.out_dir, "compare");
  } else {
    check_output_dir(suite.out_dir, true, false);
    if (o.report_only && !std::filesystem::is_directory(suite.out_dir))
      throw std::invalid_argument("--report-only: no tournament in " + suite.out_dir.string() + " (no such directory)");
    if (mpi.rank() == 0) {
      std::filesystem::create_directories(suite.out_dir);
      lock = std::make_unique<DirectoryLock>(suite.out_dir, "compare");
      check_output_dir(suite.out_dir, o.resume || o.report_only, o.force);
      if (o.force) remove_owned_entries(suite.out_dir, kCompareOutputs);
    }
    mpi.barrier();
  }
  for (CompareConfig& c : suite.problems) {
    const std::string family = family_name(c.controllers.front());
    c.out_dir = suite.out_dir / "problems" / (c.problem.substr(0, c.problem.find('/')) + "_" + family) /
                ("instance-" + std::to_string(c.instance));
    if (o.report_only && !std::filesystem::exists(c.out_dir / "compare.json"))
      throw std::invalid_argument("--report-only: no tournament of " + c.problem + " instance " +
                                  std::to_string(c.instance) + " in " + c.out_dir.string() + " (no compare.json)");
    if (o.resume || o.report_only) check_tournament(c);  // other settings: exit 2 before any run
  }
  ReportSetup setup;
  const int runs_per_worker = runs_per_worker_of(o, cmd);
  setup.execution = on_ranks ? std::to_string(mpi.size()) + " MPI rank(s), static round-robin over the pending runs"
                             : execution_text(threads, runs_per_worker);
  setup.threads = threads;
  setup.plots = !o.no_plots;
  setup.quiet = o.quiet;
  int planned = 0, failed = 0;
  for (const CompareConfig& c : suite.problems) {
    const auto problem_start = std::chrono::steady_clock::now();
    if (mpi.rank() == 0) std::filesystem::create_directories(c.out_dir);
    const std::vector<RunSpec> plan = plan_runs(c);
    planned += static_cast<int>(plan.size());
    if (mpi.rank() == 0 && !o.report_only)
      for (const RunSpec& r : plan) StagedDirectory::remove_leftovers(run_dir(c, r));
    mpi.barrier();  // leftovers gone before any rank reads the run states
    std::vector<RunSpec> pending;
    for (const RunSpec& r : plan) {
      std::string unreadable;
      if (run_state(c, r, &unreadable) != RunState::kFinished) pending.push_back(r);
    }
    if (mpi.rank() == 0 && !o.report_only) write_tournament(c);
    if (!o.quiet && mpi.rank() == 0)
      std::cerr << "compare: " << c.problem << " instance " << c.instance << ": " << plan.size() << " runs, "
                << pending.size() << (o.report_only ? " not finished (--report-only: none are run)" : " to run")
                << "; f_ref "
                << (c.f_ref ? format_double(*c.f_ref) : std::string("missing (targets from the best found)")) << "\n";
    if (o.report_only) {
      // nothing runs, nothing is appended to wall/sessions.csv: the report is rebuilt from disk
    } else if (on_ranks) {
      mpi.barrier();  // every rank has computed `pending` before anyone writes
      run_on_ranks(c, pending, mpi, o.quiet || mpi.rank() != 0);
      mpi.barrier();
    } else {
      run_in_processes(c, pending, threads, o.quiet, runs_per_worker);
    }
    if (mpi.rank() != 0) continue;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - problem_start).count();
    if (!o.report_only) append_session(c, started, elapsed, static_cast<int>(pending.size()), setup.execution);
    write_peak_forces(c);  // an experiment: before the report
    ReportSetup quiet_setup = setup;
    quiet_setup.quiet = true;
    build_report(c, quiet_setup);
    for (const RunSpec& r : plan) failed += run_state(c, r) == RunState::kFailed ? 1 : 0;
  }
  if (mpi.rank() != 0) return;
  const int loaded = build_suite_report(suite, setup);
  (void)start;
  std::cout << "compare: " << loaded << "/" << planned << " runs in the report; wrote "
            << (suite.out_dir / "compare.md").string() << std::endl;
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(planned) +
                             " runs failed (see the problems' compare.md); --resume --out " + suite.out_dir.string() +
                             " tries them again");
}

void run_compare(const CompareOptions& o, const CLI::App& cmd) {
  if (!o.worker_run.empty()) {  // a worker process: one run (its job on stdin), then exit
    run_worker_job(std::cin);
    return;
  }
  if (o.report_only && (o.force || o.resume))
    throw std::invalid_argument(std::string("--report-only does not go with ") + (o.force ? "--force" : "--resume") +
                                " (it runs nothing and removes nothing)");
  if (!o.suite.empty() || !o.problem.empty()) {
    run_suite_compare(o, cmd);
    return;
  }
  if (cmd.count("--instance")) throw std::invalid_argument("--instance needs --suite or --problem");
  const MpiSession mpi;
  CompareConfig config = make_config(o, cmd);
  if (mpi.size() > 1) {  // every rank runs with rank 0's resolved scenario
    const nlohmann::json a = nlohmann::json::parse(mpi.broadcast(nlohmann::json(scenario_assignments(config.scenario)).dump()));
    config.scenario = load_scenario("", a.get<std::vector<std::string>>());
  }
  const int threads = cmd.count("--threads") ? static_cast<int>(parse_integer("--threads", o.threads, 1, 1024))
                                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto start = std::chrono::steady_clock::now();
  const std::string started = utc_now();

  // Where to write: a new runs/compare-<time>, or --out under the rule of
  // support/output_dir.hpp (a non-empty one needs --resume or --force).
  std::unique_ptr<DirectoryLock> lock;  // held until the report is written
  if (o.out_dir.empty()) {
    if (o.resume || o.report_only)
      throw std::invalid_argument(std::string(o.resume ? "--resume" : "--report-only") +
                                  " needs --out DIR, the directory of the tournament");
    if (o.force) throw std::invalid_argument("--force needs --out DIR, the directory to replace");
    std::string dir;
    if (mpi.rank() == 0) dir = claim_default_output_dir("compare").string();
    config.out_dir = mpi.broadcast(dir);
    if (mpi.rank() == 0) lock = std::make_unique<DirectoryLock>(config.out_dir, "compare");
  } else {
    // One compare at a time per directory (support/dir_lock.hpp), then the rule for a
    // non-empty --out, read under the lock.
    check_output_dir(config.out_dir, true, false);  // only a file in the way: the contents are read under the lock
    if (mpi.rank() == 0) {
      std::filesystem::create_directories(config.out_dir);
      lock = std::make_unique<DirectoryLock>(config.out_dir, "compare");
    }
    check_output_dir(config.out_dir, o.resume || o.report_only, o.force);
    if (o.force && mpi.rank() == 0) remove_owned_entries(config.out_dir, kCompareOutputs);
    mpi.barrier();
  }
  if (o.resume || o.report_only) {
    check_tournament(config);
    restore_included_tuners(&config);
  }
  // Runs made elsewhere (auvtune.Run): every one checked before any is copied in.
  for (const std::string& dir : o.include) {
    RunSpec spec;
    check_included_run(config, dir, &spec);
  }
  if (mpi.rank() == 0)
    for (const std::string& dir : o.include) include_run(&config, dir);
  else
    for (const std::string& dir : o.include) {  // the same tuner list on every rank, no copying
      RunSpec spec;
      check_included_run(config, dir, &spec);
      if (std::find(config.tuners.begin(), config.tuners.end(), spec.tuner) == config.tuners.end())
        config.tuners.push_back(spec.tuner);
      if (!is_included(config, spec.tuner)) config.included_tuners.push_back(spec.tuner);
    }
  mpi.barrier();
  const std::vector<RunSpec> plan = plan_runs(config);
  // Finished runs are kept; failed ones (recorded in failed.json) are tried again.
  std::vector<RunSpec> pending;
  int finished = 0, failed_before = 0;
  for (const RunSpec& r : plan) {
    if (!o.report_only && mpi.rank() == 0) StagedDirectory::remove_leftovers(run_dir(config, r));  // of a killed compare
    std::string unreadable;
    const RunState state = run_state(config, r, &unreadable);
    if (!unreadable.empty() && mpi.rank() == 0)
      std::cerr << "compare: run " << r.id() << ": " << unreadable << "; the run is done again\n";
    if (state == RunState::kFinished) {
      ++finished;
      continue;
    }
    if (is_included(config, r.tuner)) continue;  // never run here: missing in the report if not included
    if (state == RunState::kFailed) ++failed_before;
    pending.push_back(r);
  }
  if (mpi.rank() == 0 && !o.report_only) write_tournament(config);
  std::string execution;
  int executed = 0;
  const bool quiet_rank = o.quiet || mpi.rank() != 0;
  if (mpi.rank() == 0 && !o.quiet)
    std::cerr << "compare: " << plan.size() << " runs planned, " << finished << " finished on disk, "
              << failed_before << " failed before (tried again), " << pending.size() << " to run"
              << (o.report_only ? " (--report-only: none are run)" : "") << "\n";
  if (mpi.size() > 1 || mpi_launched()) {
    execution = std::to_string(mpi.size()) + " MPI rank(s), static round-robin over the pending runs";
    mpi.barrier();  // every rank has computed `pending` before anyone writes
    if (!o.report_only) executed = run_on_ranks(config, pending, mpi, quiet_rank);
    mpi.barrier();
  } else {
    const int runs_per_worker = runs_per_worker_of(o, cmd);
    execution = execution_text(threads, runs_per_worker);
    if (!o.report_only) executed = run_in_processes(config, pending, threads, o.quiet, runs_per_worker);
  }
  if (mpi.rank() != 0) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.report_only) append_session(config, started, elapsed, static_cast<int>(pending.size()), execution);
  (void)executed;
  if (!o.report_only) write_landscape_slices(config, threads);  // an experiment: before the report
  write_peak_forces(config);  // one rollout per (controller, tuner): also for --report-only
  ReportSetup setup;
  setup.execution = execution;
  setup.threads = threads;
  setup.plots = !o.no_plots;
  setup.quiet = o.quiet;
  const int loaded = build_report(config, setup);
  std::cout << "compare: " << loaded << "/" << plan.size() << " runs in the report; wrote "
            << (config.out_dir / "compare.md").string() << std::endl;
  int failed = 0;
  for (const RunSpec& r : plan) failed += run_state(config, r) == RunState::kFailed ? 1 : 0;
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(plan.size()) +
                             " runs failed (their messages: " + (config.out_dir / "compare.md").string() +
                             ", \"Failed runs\"); --resume --out " + config.out_dir.string() + " tries them again");
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "tuner tournament: every controller x tuner x seed, tables and plots");
  cmd->add_option("--controllers", opt->controllers, "comma-separated families (" + controller_family_names() + ") or all")->capture_default_str();
  cmd->add_option("--tuners", opt->tuners,
                  "comma-separated tuner names, or 'all' (default: pso, random_search, nlopt:GN_CRS2_LM, "
                  "nlopt:GN_DIRECT_L, nlopt:LN_BOBYQA, nlopt:LN_SBPLX, nlopt:LN_NELDERMEAD, "
                  "ceres:trust_region_numeric, pagmo:cmaes, pagmo:ipop_cmaes, pagmo:xnes, pagmo:de, pagmo:sade, "
                  "restart:nlopt:LN_NELDERMEAD, restart:nlopt:LN_BOBYQA)");
  cmd->add_option("--seeds", opt->seeds, "seeds 1..N for stochastic tuners (default 10; --quick 3)");
  cmd->add_option("--budget", opt->budget, "objective evaluations per run (default 5000; --quick 300)");
  cmd->add_option("--threads", opt->threads,
                  "concurrent runs (worker processes), default: the number of cores; ignored under MPI");
  cmd->add_option("--runs-per-worker", opt->runs_per_worker,
                  "runs of one controller family per worker process, one thread each, their evaluations batched "
                  "across SIMD lanes (default 16 on a CPU with AVX-512 unless AUVTUNE_LANES=4, else 8; 1: one run "
                  "per process); changes the speed, never a result");
  cmd->add_option("--horizon", opt->horizon_s, "simulation horizon in seconds (default: the scenario's; --quick 5 unless --set gives it)");
  cmd->add_option("--out", opt->out_dir,
                  "output directory (default: a new runs/compare-<UTC time>); a non-empty one needs --resume or --force");
  cmd->add_flag("--quick", opt->quick, "small tournament: 3 seeds, budget 300, horizon 5 s, 6 tuners");
  cmd->add_flag("--resume", opt->resume,
                "continue the tournament in --out: skip its finished runs, try its failed ones again (a run made with "
                "other settings: exit 2)");
  cmd->add_flag("--force", opt->force, "start the tournament in --out again: remove what compare wrote there first");
  cmd->add_flag("--report-only", opt->report_only, "run nothing; rebuild tables, plots and compare.md from disk");
  cmd->add_flag("--no-plots", opt->no_plots, "skip the PNGs");
  cmd->add_flag("--early-abandoning", opt->early_abandoning,
                "pso and random_search let rollouts stop once past the value they compare them with: the same "
                "results, faster; traces mark those values as lower bounds (give it again with --resume)");
  cmd->add_option("--include", opt->include,
                  "a run directory of an optimiser that is not auvtune's (auvtune.Run in Python, docs/python.md), "
                  "made with this tournament's scenario and budget; copied into --out and ranked with the tuners "
                  "(repeatable)");
  cmd->add_flag("--quiet", opt->quiet, "no progress lines");
  cmd->add_option("--suite", opt->suite,
                  "the tournament over every problem of this suite (`auvtune problems`), targets from its committed "
                  "reference values; replaces --controllers/--scenario");
  cmd->add_option("--problem", opt->problem, "the tournament on one suite problem <suite>/<controller>");
  cmd->add_option("--instance", opt->instance,
                  "instance(s) of the --suite/--problem problems: K, K-L or a list (default 1); the suite report "
                  "aggregates over every (problem, instance)");
  cmd->add_option("--reference", opt->reference,
                  "reference values f_ref (CSV as suites/<suite>_reference.csv) instead of the suite's committed ones");
  cmd->add_option("--worker-run", opt->worker_run)->group("");  // internal: one run in a worker process
  cmd->add_option("--fail-run", opt->fail_run)->group("");      // test hook: this run throws
  cmd->add_option("--crash-run", opt->crash_run)->group("");    // test hook: this run aborts
  add_scenario_options(cmd, &opt->scenario);
  cmd->callback([opt, cmd] { run_compare(*opt, *cmd); });
}

}  // namespace auvtune
