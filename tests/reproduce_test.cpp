// auvtune reproduce: a tiny end-to-end run (short horizon, small PSO budget) must write
// every file, a report that names each inconsistency of docs/paper_discrepancies.md, parameter sets that
// re-simulate to exactly the indices of its Table 4 CSV, resume finished PSO runs, and
// reject bad input with exit code 2. AUVTUNE_BINARY is set by CMake.
#include <gtest/gtest.h>

#include "tests/cli_runner.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "support/format.hpp"

#include <sstream>

namespace {

namespace fs = std::filesystem;

using auvtune::testing::CliRun;
using auvtune::testing::run;

const fs::path kScratch = auvtune::testing::scratch_dir("reproduce_test");
fs::path base_dir() { return kScratch; }

// One tiny reproduction shared by the tests of this file (run once).
const std::string kTinyArgs = " --quick --budget 100 --horizon 3 --seeds 2 --threads 2 --quiet";

const fs::path& tiny_run() {
  static const fs::path dir = [] {
    const fs::path d = base_dir() / "tiny";
    fs::remove_all(d);
    const CliRun r = run("reproduce" + kTinyArgs + " --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

const char* kSets[] = {"paper-smc", "paper-smc-pso", "paper-sta-pso", "smc-pso", "sta-pso", "fsmc-pso"};

TEST(Reproduce, WritesEveryExpectedFile) {
  const fs::path& d = tiny_run();
  std::vector<std::string> files = {
      "reproduction.md", "run.json", "table4.csv", "sets.csv", "improvements.csv", "horizon_20s.csv",
      "step_refinement.csv", "integral_surface.csv", "bounds_check.csv", "robustness_runs.csv",
      "robustness_summary.csv", "fig05_pso_convergence.csv", "traces/reference.csv",
      "traces/paper-smc_integral_surface.csv"};
  for (const char* s : kSets) {
    files.push_back(std::string("params/") + s + ".json");
    files.push_back(std::string("traces/") + s + ".csv");
    files.push_back(std::string("traces/") + s + "_zoom.csv");
    files.push_back(std::string("robust_paths/") + s + ".csv");
  }
  // The scheduler study: one table, the traces of each variant, the re-tunings of the
  // variants other than today's scheduler (whose tuning is tuning/fsmc-pso).
  files.push_back("scheduler_study.csv");
  for (const char* v : {"difference", "fixed_lambda", "lowpass", "rate_limit"}) {
    files.push_back(std::string("traces/scheduler_") + v + ".csv");
    files.push_back(std::string("traces/scheduler_") + v + "_fsmc-pso.csv");
  }
  for (const char* v : {"difference", "fixed_lambda", "rate_limit"}) {
    files.push_back(std::string("tuning/fsmc-pso-") + v + "/summary.json");
    files.push_back(std::string("tuning/fsmc-pso-") + v + "/trace.csv");
  }
  files.push_back("thrust_envelope.csv");
  for (const char* c : {"smc", "sta", "fsmc"}) {
    files.push_back(std::string("tuning/") + c + "-pso-thrust/summary.json");
    files.push_back(std::string("tuning/") + c + "-pso-thrust/trace.csv");
  }
  for (const char* c : {"smc", "sta", "fsmc"}) {
    files.push_back(std::string("tuning/") + c + "-pso/summary.json");
    files.push_back(std::string("tuning/") + c + "-pso/trace.csv");
    files.push_back(std::string("params/") + c + "-pso.json");  // DIR/params/<controller>-pso.json
  }
  if (have_gnuplot())
    for (const char* f : {"fig05_pso_convergence", "fig08_xy", "fig08_xy_table3", "fig09_fsmc_gains", "fig10_pose",
                          "fig11_error", "fig12_velocity", "fig13_control", "fig13_control_zoom", "fig14_robustness",
                          "fig14_xy_noise", "fig14_ey_noise", "step_refinement", "scheduler_gains",
                          "scheduler_gains_zoom", "thrust_envelope"}) {
      files.push_back(std::string("figures/") + f + ".png");
      files.push_back(std::string("figures/") + f + ".gp");
    }
  for (const auto& f : files) {
    EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
    if (fs::is_regular_file(d / f)) {
      EXPECT_GT(fs::file_size(d / f), 0u) << f;
    }
  }
  // No temporary left behind by the atomic writes.
  for (const auto& e : fs::recursive_directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // 6 sets × 5 indices × 3 channels.
  EXPECT_EQ(auvtune::CsvTable::read(d / "table4.csv").size(), 90u);
  // 6 sets × 6 levels × 2 seeds.
  EXPECT_EQ(auvtune::CsvTable::read(d / "robustness_runs.csv").size(), 72u);
}

TEST(Reproduce, SchedulerStudyRowsReSimulateAndTheLowpassRowIsTheFsmcPsoRun) {
  const fs::path& d = tiny_run();
  const auvtune::CsvTable t = auvtune::CsvTable::read(d / "scheduler_study.csv");
  ASSERT_EQ(t.size(), 8u);  // 4 variants × {FSMC-PSO θ, re-tuned θ}
  const auvtune::CsvTable sets = auvtune::CsvTable::read(d / "sets.csv");
  const double fsmc_pso = sets.number(sets.find({{"set", "fsmc-pso"}}), "itae_sum");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string v = t.cell(r, "variant"), theta = t.cell(r, "theta");
    SCOPED_TRACE(v + " " + theta);
    // Today's scheduler: both rows are the FSMC-PSO set of Table 4.
    if (v == "lowpass") {
      EXPECT_EQ(t.cell(r, "tuning_dir"), "tuning/fsmc-pso");
      EXPECT_EQ(t.number(r, "itae_sum"), fsmc_pso);
    }
    if (theta == "retuned") {
      // The re-tuned row's ITAE sum is the PSO's found cost, and re-simulates through the CLI.
      EXPECT_EQ(t.number(r, "itae_sum"), t.number(r, "found_cost"));
      const auto s = nlohmann::json::parse(auvtune::read_file(d / t.cell(r, "tuning_dir") / "summary.json"));
      EXPECT_EQ(s["evaluations_used"].get<int>(), 100);
      std::string params;
      for (const auto& x : s["params"]) params += (params.empty() ? "" : ",") + auvtune::format_double(x.get<double>());
      std::string sets_args = " --set simulation.horizon=3";
      std::istringstream overrides(t.cell(r, "overrides"));
      for (std::string a; overrides >> a;) sets_args += " --set " + a;
      const CliRun sim = run("simulate --controller fsmc --params " + params + " --json" + sets_args);
      ASSERT_EQ(sim.exit_code, 0) << sim.output;
      EXPECT_EQ(nlohmann::json::parse(sim.output)["objective"].get<double>(), t.number(r, "itae_sum"));
    }
    const double share = t.number(r, "chattering_first_2s_fraction");
    EXPECT_GE(share, 0.0);
    EXPECT_LE(share, 1.0);
  }
  const std::string md = auvtune::read_file(d / "reproduction.md");
  EXPECT_NE(md.find("FSMC scheduler variants"), std::string::npos);
  EXPECT_NE(md.find("fixed_lambda"), std::string::npos);
}

// The thrust-envelope section: the committed sets and the three re-tunings under the
// realistic suite's envelope; every peak within it, the re-tuned rows re-simulate through
// the CLI with the envelope given as --set, and the committed rows are the Table 4 sets.
TEST(Reproduce, ThrustEnvelopeRowsStayWithinTheEnvelopeAndReSimulate) {
  const fs::path& d = tiny_run();
  const auvtune::CsvTable t = auvtune::CsvTable::read(d / "thrust_envelope.csv");
  ASSERT_EQ(t.size(), 7u);  // 4 committed sets + 3 re-tunings
  const auvtune::CsvTable sets = auvtune::CsvTable::read(d / "sets.csv");
  const auto info = nlohmann::json::parse(auvtune::read_file(d / "run.json"));
  std::string envelope;
  for (const auto& a : info["thrust_envelope"]["overrides"]) envelope += " --set " + a.get<std::string>();
  EXPECT_NE(envelope.find("actuator.tau_max_sway=1000"), std::string::npos) << envelope;
  const char* peaks[3] = {"peak_tau_surge_N", "peak_tau_sway_N", "peak_tau_yaw_Nm"};
  const char* limits[3] = {"tau_max_surge_N", "tau_max_sway_N", "tau_max_yaw_Nm"};
  const double expected_limit[3] = {1000.0, 1000.0, 300.0};
  std::vector<int> ranks;
  int retuned = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string id = t.cell(r, "row");
    SCOPED_TRACE(id);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(t.number(r, limits[c]), expected_limit[c]);
      EXPECT_GT(t.number(r, peaks[c]), 0.0);
      EXPECT_LE(t.number(r, peaks[c]), expected_limit[c] * (1.0 + 1e-12));
    }
    EXPECT_EQ(t.number(r, "itae_sum"), t.number(r, "ITAE_x") + t.number(r, "ITAE_y") + t.number(r, "ITAE_psi"));
    ranks.push_back(std::stoi(t.cell(r, "rank")));
    std::string params_file = (d / t.cell(r, "source")).string();
    if (t.cell(r, "theta") == "retuned") {
      ++retuned;
      params_file = (d / t.cell(r, "source") / "summary.json").string();
      const auto s = nlohmann::json::parse(auvtune::read_file(params_file));
      EXPECT_EQ(s["evaluations_used"].get<int>(), 100);
      EXPECT_EQ(t.number(r, "itae_sum"), t.number(r, "found_cost"));
    } else {
      // Unchanged θ: without the envelope it is the Table 4 row of that set.
      EXPECT_EQ(t.number(r, "itae_sum_unlimited"), sets.number(sets.find({{"set", id}}), "itae_sum"));
    }
    const CliRun sim = run("simulate --controller " + t.cell(r, "controller") + " --params " + params_file +
                           " --json --set simulation.horizon=3" + envelope);
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    const auto j = nlohmann::json::parse(sim.output);
    EXPECT_EQ(j["objective"].get<double>(), t.number(r, "itae_sum"));
  }
  EXPECT_EQ(retuned, 3);
  std::sort(ranks.begin(), ranks.end());
  EXPECT_EQ(ranks, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  const std::string md = auvtune::read_file(d / "reproduction.md");
  EXPECT_NE(md.find("Under a thrust envelope"), std::string::npos);
  EXPECT_NE(md.find("only change is the thrust envelope"), std::string::npos);
  EXPECT_NE(md.find("Every peak is within the envelope"), std::string::npos);
}

TEST(Reproduce, ReportNamesEverySpecSection7ItemAndTheRunSettings) {
  const std::string md = auvtune::read_file(tiny_run() / "reproduction.md");
  for (const char* must : {
           "QUICK RUN",                                    // --quick says so
           "Horizon 3 s",                                  // so does the horizon override
           "Wall time of the whole run",                   // the wall time
           "looks computed over 20 s",                     // §7.1
           "ISE / RMSE²",                                  // §7.1 with numbers
           "Fig. 5's final costs do not equal",            // §7.2
           "outside the printed PSO bounds",               // §7.3
           "lambda_psi = 8.0039", "k1_x = 134.0524", "k1_y = 121.8453",
           "worse than hand-tuned SMC",                    // §7.4
           "86.58",                                        // §7.5
           "integral sliding surface cannot converge",     // §7.6
           "step",                                         // step refinement
           "h = 1e-05 s",
           "validated",                                    // validated cost beside found cost
           "do the paper's claims hold here?",             // the verdict
           "Scenario choices", "sign(0)", "exact centroid", "proportional", "continuous",
           "figures/fig05_pso_convergence.png", "figures/fig14_robustness.png",
           "chattering, stages (N)", "chattering, t_n (N)",  // both chattering figures, clearly named
           "Peak applied force", "Thrust the results need",  // peak forces and what the winners need
           "tests this implementation",                      // the verdict's scope
           "k_x (L, M, H)",                                  // FSMC peaks as stored and as used
           "disturbance.shared"}) {
    EXPECT_NE(md.find(must), std::string::npos) << "report lacks: " << must;
  }
}

TEST(Reproduce, SavedParameterSetsReSimulateToTheTable4Values) {
  const fs::path& d = tiny_run();
  const auto run_info = nlohmann::json::parse(auvtune::read_file(d / "run.json"));
  std::string sets;
  for (const auto& o : run_info["overrides"]) sets += " --set " + o.get<std::string>();
  ASSERT_NE(sets.find("horizon"), std::string::npos);
  const auvtune::CsvTable t4 = auvtune::CsvTable::read(d / "table4.csv");
  int compared = 0;
  for (const char* s : kSets) {
    const auto params = nlohmann::json::parse(auvtune::read_file(d / "params" / (std::string(s) + ".json")));
    const std::string controller = params["controller"];
    const CliRun r = run("simulate --controller " + controller + " --params " +
                         (d / "params" / (std::string(s) + ".json")).string() + " --json" + sets);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto sim = nlohmann::json::parse(r.output);
    for (std::size_t row = 0; row < t4.size(); ++row) {
      if (t4.cell(row, "set") != s) continue;
      EXPECT_EQ(t4.cell(row, "params_file"), std::string("params/") + s + ".json");
      const double written = t4.number(row, "ours");
      const double again = sim["indices"][t4.cell(row, "channel")][t4.cell(row, "index")].get<double>();
      EXPECT_EQ(written, again) << s << " " << t4.cell(row, "index") << " " << t4.cell(row, "channel");
      ++compared;
    }
    // The ITAE sum of sets.csv, and for our PSO runs the found cost, are the same number.
    const auvtune::CsvTable sc = auvtune::CsvTable::read(d / "sets.csv");
    const std::size_t row = sc.find({{"set", s}});
    EXPECT_EQ(sc.number(row, "itae_sum"), sim["objective"].get<double>()) << s;
    if (sc.cell(row, "source") == "ours") {
      EXPECT_EQ(sc.number(row, "found_cost"), sim["objective"].get<double>()) << s;
    }
  }
  EXPECT_EQ(compared, 90);
  // DIR/params/<controller>-pso.json equals the tuning's summary.json "params".
  for (const char* c : {"smc", "sta", "fsmc"}) {
    const auto p = nlohmann::json::parse(auvtune::read_file(d / "params" / (std::string(c) + "-pso.json")));
    const auto s = nlohmann::json::parse(auvtune::read_file(d / "tuning" / (std::string(c) + "-pso") / "summary.json"));
    EXPECT_EQ(p["params"], s["params"]) << c;
    EXPECT_EQ(s["evaluations_used"].get<int>(), 100) << c;
  }
}

TEST(Reproduce, RerunReusesFinishedPsoRunsAndReproducesTheTables) {
  const fs::path& d = tiny_run();
  const fs::path copy = base_dir() / "rerun";
  fs::remove_all(copy);
  fs::create_directories(copy);
  fs::copy(d / "tuning", copy / "tuning", fs::copy_options::recursive);
  // A non-empty --out needs --resume (or --force): without it nothing is written.
  const CliRun refused = run("reproduce" + kTinyArgs + " --out " + copy.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--resume"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(copy / "run.json"));
  // Finished tunings made with other settings are refused by name, before any work.
  const CliRun other = run("reproduce --quick --budget 101 --horizon 3 --seeds 2 --threads 2 --quiet --resume --out " +
                           copy.string());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("budget: 100 on disk, 101 now"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(copy / "run.json"));
  // A tuning without the envelope where the one under the envelope belongs is refused: the
  // run key covers the envelope.
  {
    const fs::path swapped = base_dir() / "swapped";
    fs::remove_all(swapped);
    fs::create_directories(swapped);
    fs::copy(d / "tuning", swapped / "tuning", fs::copy_options::recursive);
    fs::remove_all(swapped / "tuning" / "sta-pso-thrust");
    fs::copy(d / "tuning" / "sta-pso", swapped / "tuning" / "sta-pso-thrust", fs::copy_options::recursive);
    const CliRun mismatch = run("reproduce" + kTinyArgs + " --resume --out " + swapped.string());
    EXPECT_EQ(mismatch.exit_code, 2) << mismatch.output;
    EXPECT_NE(mismatch.output.find("sta-pso-thrust"), std::string::npos) << mismatch.output;
    EXPECT_NE(mismatch.output.find("tau_max"), std::string::npos) << mismatch.output;
    EXPECT_FALSE(fs::exists(swapped / "run.json"));
    fs::remove_all(swapped);
  }
  const CliRun r = run("reproduce" + kTinyArgs + " --resume --out " + copy.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto info = nlohmann::json::parse(auvtune::read_file(copy / "run.json"));
  EXPECT_EQ(info["reused_tunings"].size(), 3u) << info.dump();
  EXPECT_EQ(info["scheduler_study"]["reused_tunings"].size(), 3u) << info.dump();
  EXPECT_EQ(info["thrust_envelope"]["reused_tunings"].size(), 3u) << info.dump();
  EXPECT_EQ(auvtune::read_file(copy / "thrust_envelope.csv"), auvtune::read_file(d / "thrust_envelope.csv"));
  EXPECT_EQ(auvtune::read_file(copy / "scheduler_study.csv"), auvtune::read_file(d / "scheduler_study.csv"));
  EXPECT_EQ(auvtune::read_file(copy / "table4.csv"), auvtune::read_file(d / "table4.csv"));
  EXPECT_EQ(auvtune::read_file(copy / "robustness_runs.csv"), auvtune::read_file(d / "robustness_runs.csv"));
  // The report can be rebuilt from the files alone.
  const std::string report = auvtune::read_file(copy / "reproduction.md");
  fs::remove(copy / "reproduction.md");
  const CliRun again = run("reproduce --report-only --quiet --out " + copy.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(auvtune::read_file(copy / "reproduction.md"), report);
}

TEST(Reproduce, WritesIntoANewRunsFolderByDefaultAndLeavesResultsAlone) {
  // As from the repository root: results/reproduction holds a committed run.
  const fs::path root = base_dir() / "root";
  fs::remove_all(root);
  fs::create_directories(root / "results" / "reproduction");
  auvtune::write_file_atomically(root / "results" / "reproduction" / "reproduction.md", "committed\n");
  const CliRun r = auvtune::testing::run_in(root, "reproduce --quick --budget 50 --horizon 1 --seeds 1 --threads 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(auvtune::read_file(root / "results" / "reproduction" / "reproduction.md"), "committed\n");
  std::vector<fs::path> made;
  for (const auto& e : fs::directory_iterator(root / "runs")) made.push_back(e.path());
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].filename().string().rfind("reproduce-", 0), 0u) << made[0];
  EXPECT_TRUE(fs::exists(made[0] / "reproduction.md"));
  EXPECT_NE(r.output.find("runs/" + made[0].filename().string() + "/reproduction.md"), std::string::npos) << r.output;
  // --force replaces an earlier reproduction (its stale files go), other files stay.
  auvtune::write_file_atomically(made[0] / "tuning" / "stale.txt", "x");
  auvtune::write_file_atomically(made[0] / "notes.txt", "mine");
  const CliRun f = run("reproduce --quick --budget 50 --horizon 1 --seeds 1 --threads 2 --quiet --force --out " +
                       made[0].string());
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_FALSE(fs::exists(made[0] / "tuning" / "stale.txt"));
  EXPECT_EQ(auvtune::read_file(made[0] / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(made[0] / "tuning" / "smc-pso" / "summary.json"));
  fs::remove_all(root);
}

TEST(Reproduce, BadInputExitsWith2AndNamesTheProblem) {
  const fs::path blocker = base_dir() / "a_file";
  fs::create_directories(base_dir());
  auvtune::write_file_atomically(blocker, "x");
  struct Case {
    std::string args, mention;
  };
  const Case cases[] = {
      {"reproduce --threads 0 --out " + (base_dir() / "bad1").string(), "threads"},
      {"reproduce --budget 0 --out " + (base_dir() / "bad2").string(), "budget"},
      {"reproduce --seeds 0 --out " + (base_dir() / "bad3").string(), "seeds"},
      {"reproduce --horizon 0 --out " + (base_dir() / "bad4").string(), "horizon"},
      {"reproduce --out " + (blocker / "sub").string(), (blocker / "sub").string()},
      {"reproduce --set simulation.step=-1 --out " + (base_dir() / "bad5").string(), "step"},
      {"reproduce --report-only --out " + (base_dir() / "nothing_here").string(), "run.json"},
      {"reproduce --resume", "--out"},
      {"reproduce --resume --force --out " + (base_dir() / "bad6").string(), "exclude"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(base_dir() / "bad1" / "run.json"));
}

}  // namespace
