// Selectable objectives, the robust suite, reference values and `compare --suite`
// (objectives/objective_spec.hpp, problems/problem.hpp, problems/reference_value.hpp,
// reports/suite_report.hpp). Short horizons and tiny budgets.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "closed_loop/batch_rollout.hpp"
#include "experiments/parameters_io.hpp"
#include "experiments/run_store.hpp"
#include "experiments/trace_recorder.hpp"
#include "experiments/tuning_run.hpp"
#include "objectives/auv_objective.hpp"
#include "problems/problem.hpp"
#include "problems/reference_value.hpp"
#include "support/csv.hpp"
#include "support/format.hpp"

namespace auvtune {
namespace {

using testing::CliRun;
using testing::run;

Eigen::VectorXd centre(const Problem& p) { return 0.5 * (p.parameters.lower + p.parameters.upper); }

AuvObjective objective_of(const Problem& p) { return AuvObjective(p.family, p.scenario, {}, p.objective); }

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("auvtune_suite_test_" + name);
  std::filesystem::remove_all(d);
  return d;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SuiteObjectives, PaperAndRealisticKeepTheItaeSumBitForBit) {
  for (const std::string id : {"paper/smc", "realistic/pid"}) {
    const Problem p = make_problem(id, 2, {"horizon=2"});
    EXPECT_TRUE(p.objective.is_default()) << id;
    EXPECT_EQ(objective_of(p).evaluate(centre(p)), simulate(p.family, p.scenario, centre(p)).objective) << id;
    TuningRequest r;
    r.family = p.family;
    r.scenario = p.scenario;
    r.objective = p.objective;
    EXPECT_FALSE(run_key(r).contains("objective")) << "a default objective leaves the run key as it was";
  }
}

// The validated cost: the value at θ, then one value per (pose component, delta) with every
// scenario's start shifted, component-major — checked against rollouts made here, and the
// same bits whatever the number of threads that run them.
TEST(SuiteObjectives, ValidationIsTheValueAndItsShiftedStartsWhateverTheThreads) {
  const Problem paper = make_problem("paper/fsmc", 1, {"horizon=1"});
  const AuvObjective o = objective_of(paper);
  const Eigen::VectorXd theta = centre(paper);
  const AuvObjectiveOptions defaults;
  const tuners::ValidatedCost one = o.validate(theta, 1);
  std::vector<double> expected = {simulate(paper.family, paper.scenario, theta).objective};
  for (int component = 0; component < 3; ++component)
    for (const double delta : defaults.validation_deltas) {
      Scenario shifted = paper.scenario;
      shifted.pose0[component] += delta;
      expected.push_back(simulate(paper.family, shifted, theta).objective);
    }
  EXPECT_EQ(one.values, expected);
  ASSERT_EQ(one.values.size(), 1u + 3u * defaults.validation_deltas.size());
  for (const int threads : {2, 3, 16}) {
    const tuners::ValidatedCost many = o.validate(theta, threads);
    EXPECT_EQ(many.values, one.values) << threads << " threads";
    EXPECT_EQ(many.mean, one.mean);
    EXPECT_EQ(many.stddev, one.stddev);
  }
  // A scenario set (the robust suite's four instances): the same with every scenario shifted,
  // each value the set's mean, as the scalar evaluate() of a set shifted here gives it.
  const Problem robust = make_problem("robust/smc", 2, {"horizon=1"});
  const AuvObjective set = objective_of(robust);
  ASSERT_GT(robust.objective.scenario_set.size(), 1u);
  std::vector<double> set_expected = {set.evaluate(centre(robust))};
  for (int component = 0; component < 3; ++component)
    for (const double delta : defaults.validation_deltas) {
      Problem shifted = robust;
      shifted.scenario.pose0[component] += delta;
      for (Scenario& s : shifted.objective.scenario_set) s.pose0[component] += delta;
      set_expected.push_back(objective_of(shifted).evaluate(centre(robust)));
    }
  EXPECT_EQ(set.validate(centre(robust), 1).values, set_expected);
  EXPECT_EQ(set.validate(centre(robust), 2).values, set_expected);
}

TEST(SuiteObjectives, RobustIsTheMeanOverItsFourRealisticInstancesWithPartsAndBatchesAgree) {
  const Problem p = make_problem("robust/smc", 2, {"horizon=1"});
  ASSERT_EQ(p.set_instances, (std::vector<int>{6, 7, 8, 9}));
  EXPECT_EQ(rollouts_per_evaluation(p), 4);
  const AuvObjective o = objective_of(p);
  EXPECT_EQ(o.part_names(), (std::vector<std::string>{"instance_6", "instance_7", "instance_8", "instance_9"}));
  const Eigen::VectorXd theta = centre(p);
  double sum = 0;
  std::vector<double> expected;
  for (int k : p.set_instances) {
    const Problem r = make_problem("realistic/smc", k, {"horizon=1"});
    expected.push_back(simulate(r.family, r.scenario, theta).objective);
    sum += expected.back();
  }
  std::vector<double> parts;
  const double value = o.evaluate_parts(theta, &parts);
  EXPECT_EQ(parts, expected);
  EXPECT_EQ(value, sum / 4);
  EXPECT_EQ(o.evaluate(theta), value);
  std::vector<Eigen::VectorXd> pop = {theta, p.parameters.lower + 0.3 * (p.parameters.upper - p.parameters.lower)};
  std::vector<double> values;
  std::vector<std::vector<double>> batch_parts;
  o.evaluate_batch_parts(pop, &values, &batch_parts, 2);
  EXPECT_EQ(values[0], value);
  EXPECT_EQ(batch_parts[0], expected);
  EXPECT_EQ(values[1], o.evaluate(pop[1]));
  EXPECT_THROW(make_problem("robust/smc", 4), std::invalid_argument);  // 3 instances
}

TEST(SuiteObjectives, EffortObjectiveAddsTheWeightedNormalisedEffortAndItsReferenceIsThePaperSmc) {
  const Suite s = load_suite("realistic_effort");
  EXPECT_EQ(s.objective.kind, "itae_effort");
  // The stated reference: the effort of the paper's hand-tuned SMC on realistic instance 1.
  const Problem base = make_problem("realistic/smc", 1);
  const Indices<double> smc = simulate(base.family, base.scenario, named_parameters(base.family, "paper-smc"));
  EXPECT_NEAR(s.objective.effort_reference_n2s, smc.control_effort_samples, 1e-6 * smc.control_effort_samples);
  const Problem p = make_problem("realistic_effort/pid", 3, {"horizon=1"});
  const Indices<double> r = simulate(p.family, p.scenario, centre(p));
  const double expected = r.objective + s.objective.effort_weight / s.objective.effort_reference_n2s * r.control_effort_samples;
  EXPECT_DOUBLE_EQ(objective_of(p).evaluate(centre(p)), expected);
  // The Jet path differentiates the same objective: its value equals the scalar one.
  Eigen::VectorXd g;
  EXPECT_NEAR(objective_of(p).evaluate_with_gradient(centre(p), &g), expected, 1e-9 * expected);
  EXPECT_EQ(g.size(), p.dimension());
}

TEST(SuiteObjectives, BadObjectivesAreRefusedNamingTheValue) {
  ObjectiveSpec o;
  o.kind = "mse";
  EXPECT_THROW(validate_objective_spec(o), std::invalid_argument);
  o.kind = "itae_effort";
  o.effort_weight = -1;
  try {
    validate_objective_spec(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
}

TEST(SuiteObjectives, TuneTraceCarriesOneValueColumnPerInstanceAndCountsRollouts) {
  const std::filesystem::path dir = scratch("trace");
  const CliRun r = run("tune --problem robust/pid --instance 1 --tuner random_search --budget 6 --seed 3 --set horizon=0.5 "
                       "--quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = CsvTable::read(dir / "trace.csv");
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t row = 0; row < t.size(); ++row) {
    double sum = 0;
    for (int k = 2; k <= 5; ++k) sum += t.number(row, "value_instance_" + std::to_string(k));
    EXPECT_DOUBLE_EQ(t.number(row, "value"), sum / 4);
  }
  const std::string summary = read(dir / "summary.json");
  EXPECT_NE(summary.find("\"rollouts_used\": 24"), std::string::npos) << summary;
  // simulate --json reports the problem's objective and each instance's value.
  const CliRun s = run("simulate --problem robust/pid --params centre --set horizon=0.5 --json");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_NE(s.output.find("\"instance_5\""), std::string::npos) << s.output;
  // The text table says so too (its indices are of the first scenario), with the same value.
  const CliRun text = run("simulate --problem robust/pid --params centre --set horizon=0.5");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  const nlohmann::json j = nlohmann::json::parse(s.output);
  char expected[128];
  std::snprintf(expected, sizeof expected, "objective itae (mean over 4 scenarios) = %.6f; parts instance_2 %.6f",
                j["problem_objective"]["value"].get<double>(), j["problem_objective"]["values"]["instance_2"].get<double>());
  EXPECT_NE(text.output.find(expected), std::string::npos) << text.output;
  std::filesystem::remove_all(dir);
}

TEST(SuiteObjectives, ReferenceValuesAreFoundForTheRealisticSuite) {
  const std::optional<ReferenceValue> v = find_reference_value("realistic/smc", 1);
  ASSERT_TRUE(v.has_value());
  EXPECT_GT(v->f_ref, 0.0);
  // Another file (`compare --reference`): its rows only; a pair it lacks has none (the
  // flagged fallback), and a provisional row says so.
  const std::filesystem::path file = scratch("one_row_reference.csv");
  std::ofstream(file) << "problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n"
                         "paper/smc,15,,2.5,pso (made up),5000,1,2000-01-01,provisional\n";
  EXPECT_FALSE(find_reference_value("paper/pid", 15, "", file.string()).has_value());
  const std::optional<ReferenceValue> provisional = find_reference_value("paper/smc", 15, "", file.string());
  ASSERT_TRUE(provisional.has_value());
  EXPECT_EQ(provisional->f_ref, 2.5);
  EXPECT_TRUE(provisional->provisional);
}

// `compare --suite` at a quick size writes the aggregated ECDF and the per-problem tables,
// with targets from the committed f_ref: a third tuner does not move them.
TEST(SuiteCompare, WritesTheAggregatedEcdfAndPerProblemTablesAndTargetsComeFromReference) {
  const std::filesystem::path dir = scratch("compare");
  // Reference values for this short horizon (the committed ones are for the problems as
  // defined, and a row applies only to the overrides it names).
  const std::filesystem::path ref = scratch("reference.csv");
  {
    std::ofstream out(ref);
    out << "problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n";
    for (const std::string f : {"smc", "sta", "fsmc", "pid"})
      out << "realistic/" << f << ",1,simulation.horizon=0.5,0.05,test,1,1,2000-01-01,provisional\n";
  }
  const std::string base = "compare --suite realistic --seeds 2 --budget 12 --horizon 0.5 --threads 2 --quiet --no-plots "
                           "--reference " + ref.string() + " ";
  CliRun r = run(base + "--tuners random_search,pso --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "tables" / "suite_ecdf.csv"));
  const std::string md = read(dir / "compare.md");
  for (const std::string id : {"realistic/smc", "realistic/sta", "realistic/fsmc", "realistic/pid"})
    EXPECT_NE(md.find("### " + id + ", instance 1"), std::string::npos) << id;
  const std::filesystem::path targets = dir / "problems" / "realistic_smc" / "instance-1" / "tables" / "targets_smc.csv";
  const std::string before = read(targets);
  ASSERT_FALSE(before.empty());
  EXPECT_NE(before.find("ref_x1.1,1.1 x the reference value f_ref,0.055"), std::string::npos) << before;
  const std::string ioh = read(dir / "problems" / "realistic_smc" / "instance-1" / "ioh" / "pso" / "IOHprofiler_f1_SMC.info");
  EXPECT_NE(ioh.find("funcName = 'realistic/smc'"), std::string::npos) << ioh;
  // Peak applied force of each problem's best run: within the realistic envelope, and the
  // peaks of the best run's θ simulated again on the problem.
  const CsvTable peaks = CsvTable::read(dir / "tables" / "suite_peak_force.csv");
  ASSERT_EQ(peaks.size(), 4u);
  for (std::size_t row = 0; row < peaks.size(); ++row) {
    const std::string id = peaks.cell(row, "problem");
    const Problem p = make_problem(id, 1, {"simulation.horizon=0.5"});
    const std::string family = family_name(p.family);
    EXPECT_EQ(peaks.number(row, "within_limits"), 1.0) << id;
    EXPECT_EQ(peaks.number(row, "limit_surge_N"), p.scenario.disturbance.tau_max[0]) << id;
    const std::filesystem::path run_dir = dir / "problems" / ("realistic_" + family) / "instance-1" / "runs" / family /
                                          peaks.cell(row, "tuner") / ("seed-" + peaks.cell(row, "seed"));
    const Eigen::VectorXd theta = parse_parameters(p.family, p.scenario, (run_dir / "summary.json").string()).theta;
    const Indices<double> again = simulate(p.family, p.scenario, theta);
    EXPECT_EQ(peaks.number(row, "peak_surge_N"), again.peak_abs_tau[0]) << id;
    EXPECT_EQ(peaks.number(row, "peak_yaw_Nm"), again.peak_abs_tau[2]) << id;
    for (int c = 0; c < 3; ++c) EXPECT_LE(again.peak_abs_tau[c], p.scenario.disturbance.tau_max[c]) << id;
  }
  EXPECT_NE(md.find("Best run per problem and its applied force"), std::string::npos);
  // Each problem's Setup names the problem's scenario and what it adds, not the paper's.
  const Problem smc_problem = make_problem("realistic/smc", 1, {"simulation.horizon=0.5"});
  const std::string setup = read(dir / "problems" / "realistic_smc" / "instance-1" / "compare.md");
  EXPECT_NE(setup.find("- Scenario: instance 1 of `realistic/smc`"), std::string::npos) << setup.substr(0, 2000);
  EXPECT_NE(setup.find("|τ| ≤ " + format_double(smc_problem.scenario.disturbance.tau_max[0]) + " N"), std::string::npos);
  EXPECT_NE(setup.find("measurement noise on the fed-back state"), std::string::npos);
  EXPECT_EQ(setup.find("(built-in)"), std::string::npos);
  r = run(base + "--tuners random_search,pso,nlopt:GN_DIRECT_L --resume --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(targets), before) << "targets come from f_ref, not from the runs";
  EXPECT_NE(read(dir / "tables" / "suite_ecdf.csv").find("nlopt:GN_DIRECT_L"), std::string::npos);
  // Without a matching row (the committed file is for the full horizon) the report flags it.
  const std::filesystem::path flagged = scratch("flagged");
  r = run("compare --problem realistic/pid --seeds 1 --budget 5 --horizon 0.5 --tuners random_search --threads 1 "
          "--quiet --no-plots --out " + flagged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read(flagged / "compare.md").find("best found (no f_ref)"), std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(flagged);
  std::filesystem::remove(ref);
}

// `compare --problem … --report-only` rebuilds the reports from disk: new targets from a
// changed reference file, no run, no session appended; with --force or --resume: exit 2.
TEST(SuiteCompare, ReportOnlyRebuildsTheTablesFromDiskAndRunsNothing) {
  const std::filesystem::path dir = scratch("report_only");
  const std::filesystem::path ref = scratch("report_only_reference.csv");
  const auto write_ref = [&](const std::string& f_ref) {
    std::ofstream out(ref);
    out << "problem,instance,overrides,f_ref,tuner,budget,seed,date,status\n"
        << "realistic/pid,1,simulation.horizon=0.5," << f_ref << ",test,1,1,2000-01-01,provisional\n";
  };
  write_ref("0.05");
  const std::string options = "compare --problem realistic/pid --seeds 2 --budget 6 --horizon 0.5 --tuners random_search "
                              "--threads 1 --quiet --no-plots --reference " + ref.string() + " --out ";
  const std::string base = options + dir.string();
  CliRun r = run(base);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::filesystem::path instance = dir / "problems" / "realistic_pid" / "instance-1";
  const std::filesystem::path runs = instance / "runs" / "pid" / "random_search";
  const std::filesystem::path targets = instance / "tables" / "targets_pid.csv";
  const std::string sessions = read(instance / "wall" / "sessions.csv");
  const std::string tournament = read(instance / "compare.json");
  const std::string summary = read(runs / "seed-1" / "summary.json");
  EXPECT_NE(read(targets).find(",0.055"), std::string::npos) << read(targets);
  // A missing run and a leftover of a killed one: --report-only neither makes nor removes them.
  std::filesystem::remove_all(runs / "seed-2");
  std::filesystem::create_directories(runs / ".seed-2.tmp.999");
  write_ref("0.07");
  r = run(base + " --report-only");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read(targets).find(",0.077"), std::string::npos) << read(targets);
  EXPECT_EQ(read(instance / "wall" / "sessions.csv"), sessions);
  EXPECT_EQ(read(instance / "compare.json"), tournament);
  EXPECT_EQ(read(runs / "seed-1" / "summary.json"), summary);
  EXPECT_FALSE(std::filesystem::exists(runs / "seed-2"));
  EXPECT_TRUE(std::filesystem::exists(runs / ".seed-2.tmp.999"));
  for (const std::string other : {"--force", "--resume"}) {
    r = run(base + " --report-only " + other);
    EXPECT_EQ(r.exit_code, 2) << other << ": " << r.output;
    EXPECT_NE(r.output.find("--report-only does not go with " + other), std::string::npos) << r.output;
  }
  EXPECT_TRUE(std::filesystem::exists(runs / "seed-1" / "summary.json"));
  // Nothing to rebuild: exit 2, and no directory is made.
  const std::filesystem::path none = scratch("report_only_none");
  r = run(options + none.string() + " --report-only");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no tournament"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(none));
  std::filesystem::remove_all(dir);
  std::filesystem::remove(ref);
}

// `--instance 1-2,4`: one tournament per instance, all in the one report; bad lists: exit 2.
TEST(SuiteCompare, SeveralInstancesAreTournamentsOfTheirOwnInOneReport) {
  const std::filesystem::path dir = scratch("instances");
  const std::string base = "compare --problem realistic/smc --seeds 1 --budget 6 --horizon 0.5 --tuners random_search "
                           "--threads 2 --quiet --no-plots ";
  CliRun r = run(base + "--instance 1-2,4 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read(dir / "compare.md");
  for (const int k : {1, 2, 4}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "problems" / "realistic_smc" / ("instance-" + std::to_string(k)) /
                                        "runs" / "smc" / "random_search" / "seed-1" / "summary.json"))
        << k;
    EXPECT_NE(md.find("### realistic/smc, instance " + std::to_string(k)), std::string::npos) << k;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "problems" / "realistic_smc" / "instance-3"));
  EXPECT_NE(md.find("instances 1-2,4"), std::string::npos) << md.substr(0, 400);
  for (const std::string bad : {"3-1", "1,1", "0", "1-x", "2,1-3"}) {
    r = run(base + "--instance " + bad + " --out " + scratch("bad_instances").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--instance"), std::string::npos) << bad << ": " << r.output;
  }
  std::filesystem::remove_all(dir);
}

// Under MPI the suite's tournaments are drained by the ranks: the same tables as the
// worker processes make.
TEST(SuiteCompare, TwoMpiRanksGiveTheSameTables) {
#ifndef AUVTUNE_HAVE_MPI
  GTEST_SKIP() << "built without MPI";
#endif
  if (testing::run_shell("command -v mpirun").exit_code != 0) GTEST_SKIP() << "mpirun not installed";
  const std::filesystem::path plain = scratch("mpi_plain"), ranks = scratch("mpi_ranks");
  const std::string args = " compare --problem realistic/pid --instance 1-2 --seeds 2 --budget 8 --horizon 0.5 "
                           "--tuners random_search,pso,nlopt:LN_BOBYQA --quiet --no-plots ";
  CliRun r = run(args + "--threads 2 --out " + plain.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string root = geteuid() == 0 ? " --allow-run-as-root" : "";
  r = testing::run_shell("mpirun" + root + " --oversubscribe -np 2 " + std::string(AUVTUNE_BINARY) + args + "--out " +
                         ranks.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read(ranks / "problems" / "realistic_pid" / "instance-2" / "compare.md").find("2 MPI rank(s)"),
            std::string::npos);
  int compared = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(plain / "problems")) {
    if (e.path().parent_path().filename() != "tables") continue;
    const std::filesystem::path other = ranks / std::filesystem::relative(e.path(), plain);
    EXPECT_EQ(read(e.path()), read(other)) << other;
    ++compared;
  }
  EXPECT_GT(compared, 10);
  for (const std::string t : {"suite_ecdf.csv", "suite_problems.csv", "suite_peak_force.csv"})
    EXPECT_EQ(read(plain / "tables" / t), read(ranks / "tables" / t)) << t;
  std::filesystem::remove_all(plain);
  std::filesystem::remove_all(ranks);
}

}  // namespace
}  // namespace auvtune
