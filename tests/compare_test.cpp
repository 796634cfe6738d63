// auvtune compare: every output exists; a compare killed half way and finished with
// --resume gives byte-identical tables; a failing (throwing or crashing) run is recorded
// and the others finish; 2 MPI ranks give the same tables; the rank tests' exact values.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "reports/compare_stats.hpp"
#include "tests/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string output;
};

CliRun run_shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

CliRun run(const std::string& args) { return run_shell(std::string(AUVTUNE_BINARY) + " " + args); }

const fs::path kScratch = auvtune::testing::scratch_dir("compare_test");

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = kScratch / name;
  fs::remove_all(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every file under dir/sub, by relative path, with its contents.
std::map<std::string, std::string> files_under(const fs::path& dir, const std::string& sub) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir / sub)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir / sub))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

// The compare under test renames staged run directories into place while this walks the
// tree (a worker's group finishes several runs at once): a walk that loses a directory
// under its feet is simply made again.
int count_files_named(const fs::path& dir, const std::string& name) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    try {
      int n = 0;
      if (!fs::exists(dir)) return 0;
      for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() == name) ++n;
      return n;
    } catch (const fs::filesystem_error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  throw std::runtime_error("the run tree kept changing while it was counted: " + dir.string());
}

// A tiny tournament: every registered controller family (4: smc, sta, fsmc, pid) x 6 tuners
// (3 stochastic x 3 seeds + 3 deterministic
// once) = 48 runs of 40 evaluations on a 1 s horizon.
const std::string kTiny = " --quick --budget 40 --horizon 1 --seeds 3 --threads 2 --quiet ";
constexpr int kTinyRuns = 48;

void expect_same_tables(const fs::path& a, const fs::path& b) {
  for (const std::string sub : {"tables", "ioh"}) {
    const auto fa = files_under(a, sub), fb = files_under(b, sub);
    ASSERT_FALSE(fa.empty()) << sub;
    ASSERT_EQ(fa.size(), fb.size()) << sub;
    for (const auto& [name, contents] : fa) {
      ASSERT_TRUE(fb.count(name)) << name;
      EXPECT_EQ(contents, fb.at(name)) << name << " differs";
    }
  }
}

// The uninterrupted reference, made once per build of the binary: ctest runs every test
// in its own process, so the directory is keyed on the binary's modification time and
// shared (made with --resume; a test process that finds it locked by another waits).
class Compare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new fs::path(fs::temp_directory_path() /
                              ("auvtune_compare_test_reference_" +
                               std::to_string(fs::last_write_time(AUVTUNE_BINARY).time_since_epoch().count())));
    // Another test process may be making it right now (it holds the directory's lock):
    // wait for it, then resume (nothing left to run).
    CliRun r = run("compare" + kTiny + "--resume --out " + reference_->string());
    for (int attempt = 0; attempt < 3000 && r.exit_code == 2 && r.output.find("is in use") != std::string::npos;
         ++attempt) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      r = run("compare" + kTiny + "--resume --out " + reference_->string());
    }
    reference_exit_ = r.exit_code;
    reference_output_ = new std::string(r.output);
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete reference_output_;
  }
  static fs::path* reference_;
  static int reference_exit_;
  static std::string* reference_output_;
};
fs::path* Compare::reference_ = nullptr;
int Compare::reference_exit_ = -1;
std::string* Compare::reference_output_ = nullptr;

TEST_F(Compare, QuickWritesEveryOutput) {
  ASSERT_EQ(reference_exit_, 0) << *reference_output_;
  const fs::path& d = *reference_;
  EXPECT_EQ(count_files_named(d / "runs", "summary.json"), kTinyRuns);
  EXPECT_EQ(count_files_named(d / "runs", "trace.csv"), kTinyRuns);
  EXPECT_EQ(count_files_named(d / "runs", "best_so_far.csv"), kTinyRuns);
  EXPECT_TRUE(fs::exists(d / "runs/smc/nlopt_LN_BOBYQA/seed-1/summary.json"));
  EXPECT_FALSE(fs::exists(d / "runs/smc/nlopt_LN_BOBYQA/seed-2")) << "deterministic tuners run once";
  EXPECT_TRUE(fs::exists(d / "runs/fsmc/pso/seed-3/summary.json"));
  for (const std::string c : {"smc", "sta", "fsmc"}) {
    for (const std::string t : {"summary", "runs", "targets", "ranking", "wins", "pairwise", "ecdf", "slice"})
      EXPECT_TRUE(fs::exists(d / "tables" / (t + "_" + c + ".csv"))) << t << " " << c;
    EXPECT_TRUE(fs::exists(d / "tables" / ("curve_" + c + "_pso.csv")));
    EXPECT_TRUE(fs::exists(d / "wall" / ("summary_" + c + ".csv")));
    EXPECT_TRUE(fs::exists(d / "wall" / ("curve_" + c + "_nlopt_GN_CRS2_LM.csv")));
    // 41 points per parameter + header: SMC has 6 parameters.
    if (c == "smc") {
      const std::string slice = slurp(d / "tables/slice_smc.csv");
      EXPECT_EQ(std::count(slice.begin(), slice.end(), '\n'), 1 + 6 * 41);
    }
    if (run_shell("command -v gnuplot").exit_code == 0) {
      for (const std::string p : {"convergence_", "convergence_wall_", "ecdf_", "slice_"})
        EXPECT_TRUE(fs::exists(d / "plots" / (p + c + ".png"))) << p << c;
    }
  }
  EXPECT_TRUE(fs::exists(d / "wall/sessions.csv"));
  // Summary: the columns a reader of the tournament needs.
  const std::string summary = slurp(d / "tables/summary_smc.csv");
  for (const std::string col : {"found_median", "found_iqr", "found_best", "found_worst", "validated_median",
                                "validated_spread_median", "success_pso_median", "evals_median_best_x1.1",
                                "ert_best_x1.01"})
    EXPECT_NE(summary.find(col), std::string::npos) << col;
  EXPECT_NE(summary.find("nlopt:LN_BOBYQA,deterministic,1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("pso,stochastic,3,"), std::string::npos) << summary;
  // IOHprofiler: .info per function with one "1:<evals>|<best>" per run, .dat blocks.
  const std::string info = slurp(d / "ioh/pso/IOHprofiler_f1_SMC.info");
  EXPECT_EQ(info.rfind("suite = 'auvtune', funcId = 1,", 0), 0u) << info;
  EXPECT_NE(info.find("DIM = 6"), std::string::npos);
  EXPECT_NE(info.find("algId = 'pso'"), std::string::npos);
  EXPECT_NE(info.find("\n%\ndata_f1_SMC/IOHprofiler_f1_DIM6.dat, 1:40|"), std::string::npos) << info;
  const std::string dat = slurp(d / "ioh/pso/data_f1_SMC/IOHprofiler_f1_DIM6.dat");
  size_t headers = 0;
  for (size_t p = dat.find("\"function evaluation\""); p != std::string::npos; p = dat.find("\"function evaluation\"", p + 1))
    ++headers;
  EXPECT_EQ(headers, 3u);
  // The report embeds the plots and states setup and verdicts.
  const std::string md = slurp(d / "compare.md");
  for (const std::string s : {"## Setup", "plots/convergence_smc.png", "plots/ecdf_fsmc.png", "plots/slice_sta.png",
                              "**Verdict.**", "deterministic", "Wall time"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
}

TEST_F(Compare, RefusesToOverwriteWithoutResume) {
  ASSERT_EQ(reference_exit_, 0);
  // Another test process may be resuming the shared reference at this moment (holding its
  // lock, which is refused first, with another message): try again until it is free.
  CliRun r = run("compare" + kTiny + "--out " + reference_->string());
  for (int attempt = 0; attempt < 3000 && r.exit_code == 2 && r.output.find("is in use") != std::string::npos;
       ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    r = run("compare" + kTiny + "--out " + reference_->string());
  }
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
}

TEST_F(Compare, KilledHalfWayThenResumedGivesIdenticalTables) {
  ASSERT_EQ(reference_exit_, 0);
  const fs::path dir = fresh_dir("killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string out = dir.string();
    execl(AUVTUNE_BINARY, AUVTUNE_BINARY, "compare", "--quick", "--budget", "40", "--horizon", "1", "--seeds", "3",
          "--threads", "2", "--quiet", "--no-plots", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  // Wait until about a third of the runs are on disk, then kill the whole process group.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int finished = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    finished = count_files_named(dir / "runs", "summary.json");
    if (finished >= kTinyRuns / 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // workers die with the parent
  finished = count_files_named(dir / "runs", "summary.json");
  ASSERT_GE(finished, 1);
  ASSERT_LT(finished, kTinyRuns) << "the compare finished before it could be killed";
  EXPECT_FALSE(fs::exists(dir / "compare.md"));
  EXPECT_EQ(count_files_named(dir / "runs", "failed.json"), 0) << "a killed run is not a failed run";

  const CliRun resumed = run("compare" + kTiny + "--out " + dir.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), kTinyRuns);
  expect_same_tables(*reference_, dir);
}

// The reference runs up to 8 runs of a family per worker with their evaluations batched
// (the default); one run per worker must give the same runs, bit for bit.
TEST_F(Compare, OneRunPerWorkerGivesTheSameRunsAsBatchedGroups) {
  ASSERT_EQ(reference_exit_, 0);
  const fs::path dir = fresh_dir("one_per_worker");
  const CliRun r = run("compare" + kTiny + "--no-plots --runs-per-worker 1 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_tables(*reference_, dir);
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    if (e.path().filename() != "summary.json") continue;
    const fs::path other = *reference_ / fs::relative(e.path(), dir);
    const nlohmann::json a = nlohmann::json::parse(slurp(e.path())), b = nlohmann::json::parse(slurp(other));
    for (const std::string key : {"best_theta", "best_cost", "validated", "evaluations_used", "fingerprint"})
      EXPECT_EQ(a.at(key), b.at(key)) << e.path() << " " << key;
    ++compared;
  }
  EXPECT_EQ(compared, kTinyRuns);
  EXPECT_NE(slurp(dir / "wall/sessions.csv").find("one run each"), std::string::npos);
  EXPECT_NE(slurp(*reference_ / "wall/sessions.csv").find("evaluations batched"), std::string::npos);
  EXPECT_EQ(run("compare" + kTiny + "--runs-per-worker 0 --out " + fresh_dir("zero_per_worker").string()).exit_code, 2);
}

TEST(CompareFailures, AThrowingAndACrashingRunAreRecordedTheOthersFinishAndResumeRetriesThem) {
  const fs::path dir = fresh_dir("failures");
  const std::string base = "compare --quick --budget 30 --horizon 1 --seeds 2 --threads 2 --quiet --no-plots "
                           "--controllers smc,sta --tuners pso,random_search,nlopt:LN_BOBYQA ";
  const CliRun r = run(base + "--fail-run smc/pso/2 --crash-run sta/random_search/1 --out " + dir.string());
  // The report is written, and the exit code says that runs failed, and how many.
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("2 of 10 runs failed"), std::string::npos) << r.output;
  const fs::path thrown = dir / "runs/smc/pso/seed-2/failed.json";
  const fs::path crashed = dir / "runs/sta/random_search/seed-1/failed.json";
  ASSERT_TRUE(fs::exists(thrown));
  ASSERT_TRUE(fs::exists(crashed));
  EXPECT_NE(slurp(thrown).find("injected failure"), std::string::npos) << slurp(thrown);
  EXPECT_NE(slurp(crashed).find("signal"), std::string::npos) << slurp(crashed);
  // 2 controllers x (2 stochastic x 2 seeds + 1 deterministic) = 10 runs, 2 failed.
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 8);
  EXPECT_NE(slurp(dir / "tables/summary_smc.csv").find("pso,stochastic,2,1,0,"), std::string::npos)
      << slurp(dir / "tables/summary_smc.csv");
  const std::string md = slurp(dir / "compare.md");
  EXPECT_NE(md.find("## Failed runs"), std::string::npos);
  EXPECT_NE(md.find("smc/pso/2"), std::string::npos);
  // --resume tries the failed runs again (and only them): one fails again.
  const auto finished_before = files_under(dir / "runs" / "smc" / "nlopt_LN_BOBYQA", "seed-1");
  CliRun again = run(base + "--fail-run smc/pso/2 --resume --out " + dir.string());
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_NE(again.output.find("1 of 10 runs failed"), std::string::npos) << again.output;
  EXPECT_FALSE(fs::exists(crashed));
  EXPECT_TRUE(fs::exists(dir / "runs/sta/random_search/seed-1/summary.json"));
  EXPECT_EQ(files_under(dir / "runs" / "smc" / "nlopt_LN_BOBYQA", "seed-1"), finished_before);
  // A retried run's directory is replaced whole: nothing of the failed attempt stays.
  { std::ofstream(dir / "runs/smc/pso/seed-2/stale.txt") << "x"; }
  again = run(base + "--resume --out " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(dir / "runs/smc/pso/seed-2/stale.txt"));
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 10);
  EXPECT_EQ(count_files_named(dir / "runs", "failed.json"), 0);
  EXPECT_EQ(slurp(dir / "compare.md").find("## Failed runs"), std::string::npos);
}

TEST(CompareFailures, EveryRunFailingIsExit1AndResumeRunsThemAgain) {
  const fs::path dir = fresh_dir("all_failed");
  const std::string args = " compare --controllers smc --tuners pso,random_search --seeds 2 --budget 200 "
                           "--set horizon=1 --threads 2 --quiet --no-plots --out " + dir.string();
  // A file size limit of 20 KiB: every run's trace.csv is larger.
  const CliRun r = run_shell("(ulimit -f 20; " + std::string(AUVTUNE_BINARY) + args + ")");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("4 of 4 runs failed"), std::string::npos) << r.output;
  EXPECT_EQ(count_files_named(dir / "runs", "failed.json"), 4);
  // Each says why (the write failed: the file is too large) and no temporary is left.
  EXPECT_NE(slurp(dir / "runs/smc/pso/seed-1/failed.json").find("trace.csv: File too large"), std::string::npos)
      << slurp(dir / "runs/smc/pso/seed-1/failed.json");
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  const CliRun again = run_shell(std::string(AUVTUNE_BINARY) + args + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 4);
  EXPECT_EQ(count_files_named(dir / "runs", "failed.json"), 0);
}

// A small tournament for the tests below: 1 controller x 2 stochastic tuners.
std::string small_compare(int seeds, const std::string& extra, const fs::path& out) {
  return "compare --controllers smc --tuners pso,random_search --seeds " + std::to_string(seeds) +
         " --budget 30 --threads 2 --quiet --no-plots --set horizon=1 " + extra + " --out " + out.string();
}

TEST(CompareResume, AnotherScenarioIsRefusedNamingTheField) {
  const fs::path dir = fresh_dir("resume_mismatch");
  ASSERT_EQ(run(small_compare(2, "", dir)).exit_code, 0);
  const auto before = files_under(dir, "runs");
  ASSERT_EQ(count_files_named(dir / "runs", "summary.json"), 4);
  // More seeds and another disturbance level: the runs on disk belong to another scenario.
  CliRun r = run(small_compare(3, "--set disturbance.level=50 --resume", dir));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenario.disturbance.level: 0.0 on disk, 50.0 now"), std::string::npos) << r.output;
  // Without the tournament file the first run's own key says the same.
  fs::remove(dir / "compare.json");
  r = run(small_compare(3, "--set disturbance.level=50 --resume", dir));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run smc/pso/1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scenario.disturbance.level"), std::string::npos) << r.output;
  // Another budget, another initial state, another scenario name: each named.
  for (const auto& [extra, field] : std::vector<std::pair<std::string, std::string>>{
           {"--budget 31", "budget"}, {"--set initial.x=1.5", "scenario.pose0[0]"}, {"--set name=other", "scenario.name"}}) {
    r = run(small_compare(2, extra + " --resume", dir));
    EXPECT_EQ(r.exit_code, 2) << extra << "\n" << r.output;
    EXPECT_NE(r.output.find(field), std::string::npos) << extra << "\n" << r.output;
  }
  EXPECT_EQ(files_under(dir, "runs"), before) << "a refused --resume changes no run";
  // A run from before run keys: --resume cannot tell it apart, --report-only reads it.
  {
    const fs::path file = dir / "runs/smc/pso/seed-1/summary.json";
    auto j = nlohmann::json::parse(slurp(file));
    j.erase("run_key");
    j.erase("fingerprint");
    std::ofstream(file) << j.dump(2) << "\n";
    r = run(small_compare(2, "--resume", dir));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("has no run key"), std::string::npos) << r.output;
    r = run(small_compare(2, "--report-only", dir));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ofstream(file) << before.at("runs/smc/pso/seed-1/summary.json");
  }
  // The same settings with one more seed: the tournament grows by the new seed only.
  r = run(small_compare(3, "--resume", dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 6);
  for (const auto& [name, contents] : before) EXPECT_EQ(slurp(dir / name), contents) << name << " was rewritten";
}

TEST(CompareOutput, ANewRunsFolderByDefaultAndForceStartsAgain) {
  const fs::path root = fresh_dir("default_out");
  fs::create_directories(root);
  const CliRun r = run_shell("cd " + root.string() + " && " + AUVTUNE_BINARY + " compare --controllers smc "
                             "--tuners random_search --seeds 1 --budget 20 --threads 1 --quiet --no-plots --set horizon=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<fs::path> made;
  for (const auto& e : fs::directory_iterator(root / "runs")) made.push_back(e.path());
  ASSERT_EQ(made.size(), 1u);
  const fs::path dir = made[0];
  EXPECT_EQ(dir.filename().string().rfind("compare-", 0), 0u) << dir;
  EXPECT_NE(r.output.find("runs/" + dir.filename().string() + "/compare.md"), std::string::npos) << r.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 1);
  // --resume and --report-only need to be told which tournament.
  for (const std::string flag : {"--resume", "--report-only"}) {
    const CliRun n = run("compare --controllers smc --tuners random_search --quiet " + flag);
    EXPECT_EQ(n.exit_code, 2) << n.output;
    EXPECT_NE(n.output.find("needs --out"), std::string::npos) << n.output;
  }
  // --force: compare's own outputs are replaced, other files stay.
  { std::ofstream(dir / "notes.txt") << "mine"; }
  const CliRun f = run(small_compare(1, "--force", dir));
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 2);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "runs/smc/random_search/seed-1/summary.json"))["budget"].get<int>(), 30);
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine");
  EXPECT_EQ(run(small_compare(1, "--force --resume", dir)).exit_code, 2);
  fs::remove_all(root);
}

TEST(CompareResume, ACorruptSummaryIsNamedAndItsRunDoneAgain) {
  const fs::path dir = fresh_dir("corrupt");
  ASSERT_EQ(run(small_compare(2, "", dir)).exit_code, 0);
  const fs::path broken = dir / "runs/smc/pso/seed-2/summary.json";
  const auto good = nlohmann::json::parse(slurp(broken));
  for (const std::string& bad : {good.dump().substr(0, good.dump().size() / 2), std::string("{ not json")}) {
    { std::ofstream(broken) << bad; }
    const CliRun r = run(small_compare(2, "--resume", dir));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(broken.string() + " is corrupt"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("done again"), std::string::npos) << r.output;
    const auto again = nlohmann::json::parse(slurp(broken));  // done again, with the same result
    EXPECT_EQ(again["best_cost"], good["best_cost"]);
    EXPECT_EQ(again["best_theta"], good["best_theta"]);
  }
}

TEST(CompareLock, ASecondCompareIntoTheSameOutIsKeptOut) {
  const fs::path dir = fresh_dir("locked");
  fs::create_directories(dir);
  // This test process plays the first compare: it holds DIR/.lock.
  const int fd = ::open((dir / ".lock").c_str(), O_RDWR | O_CREAT, 0666);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(getpid()) + "\n";
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  for (const std::string extra : {"", "--resume", "--force"}) {
    const CliRun r = run(small_compare(1, extra, dir));
    EXPECT_EQ(r.exit_code, 2) << extra << "\n" << r.output;
    EXPECT_NE(r.output.find("is in use by another compare (process " + std::to_string(getpid()) + ")"),
              std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "runs"));
  EXPECT_FALSE(fs::exists(dir / "wall/sessions.csv"));
  // Also when the directory already has content: the lock is what is named.
  { std::ofstream(dir / "notes.txt") << "mine"; }
  const CliRun busy = run(small_compare(1, "", dir));
  EXPECT_EQ(busy.exit_code, 2) << busy.output;
  EXPECT_NE(busy.output.find("is in use by another compare"), std::string::npos) << busy.output;
  fs::remove(dir / "notes.txt");
  const CliRun other = run("reproduce --quick --budget 5 --horizon 0.01 --seeds 1 --quiet --resume --out " + dir.string());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("in use"), std::string::npos) << other.output;
  ::close(fd);  // the first one ends: the lock goes with it
  const CliRun r = run(small_compare(1, "", dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_files_named(dir / "runs", "summary.json"), 2);
}

TEST(CompareResume, EditingTheScenarioFileDuringACompareChangesNoRun) {
  const fs::path dir = fresh_dir("edited_scenario");
  fs::create_directories(dir.parent_path());
  const fs::path scenario = dir.parent_path() / "edited.toml";
  { std::ofstream(scenario) << "[simulation]\nhorizon = 1.0\n"; }
  const std::string cmd = std::string(AUVTUNE_BINARY) +
                          " compare --controllers smc,sta --tuners pso,random_search --seeds 3 --budget 30 --threads 1 "
                          "--quiet --no-plots --scenario " + scenario.string() + " --out " + dir.string();
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  // As soon as the first run is on disk, the file says something else.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_files_named(dir / "runs", "summary.json") == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  { std::ofstream(scenario) << "[simulation]\nhorizon = 1.0\n[disturbance]\nlevel = 50.0\n"; }
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  int runs = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    if (e.path().filename() != "summary.json") continue;
    const auto j = nlohmann::json::parse(slurp(e.path()));
    EXPECT_EQ(j["run_key"]["scenario"]["disturbance"]["level"].get<double>(), 0.0) << e.path();
    ++runs;
  }
  EXPECT_EQ(runs, 12);
}

TEST_F(Compare, TwoMpiRanksGiveTheSameTables) {
#ifndef AUVTUNE_HAVE_MPI
  GTEST_SKIP() << "built without MPI";
#endif
  if (run_shell("command -v mpirun").exit_code != 0) GTEST_SKIP() << "mpirun not installed";
  ASSERT_EQ(reference_exit_, 0);
  const fs::path dir = fresh_dir("mpi");
  const std::string root = geteuid() == 0 ? " --allow-run-as-root" : "";
  const CliRun r = run_shell("mpirun" + root + " --oversubscribe -np 2 " + std::string(AUVTUNE_BINARY) + " compare" +
                             kTiny + "--no-plots --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(slurp(dir / "compare.md").find("2 MPI rank(s)"), std::string::npos);
  expect_same_tables(*reference_, dir);
}

TEST(CompareStats, MannWhitneyExactAndNormal) {
  using auvtune::stats::mann_whitney_u;
  const auto a = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.statistic, 0);
  EXPECT_NEAR(a.p_value, 0.1, 1e-12);  // 2 · 1 / C(6, 3)
  const auto b = mann_whitney_u({1, 3, 5}, {2, 4, 6});
  EXPECT_NEAR(b.p_value, 0.7, 1e-12);  // U = 3: P(U <= 3) = 7/20
  std::vector<double> x, y;
  for (int i = 1; i <= 25; ++i) {
    x.push_back(i);
    y.push_back(25 + i);
  }
  const auto c = mann_whitney_u(x, y);  // 625 > 400: normal, z = 312 / sqrt(625 · 51 / 12)
  EXPECT_FALSE(c.exact);
  EXPECT_NEAR(c.p_value, std::erfc(312.0 / std::sqrt(625.0 * 51 / 12) / std::sqrt(2.0)), 1e-15);
  const auto t = mann_whitney_u({1, 1, 2}, {1, 2, 2});  // ties: normal approximation
  EXPECT_FALSE(t.exact);
  EXPECT_GT(t.p_value, 0.05);
  EXPECT_EQ(mann_whitney_u({}, {1}).p_value, 1.0);
}

TEST(CompareStats, WilcoxonSignedRankAgainstAConstant) {
  using auvtune::stats::wilcoxon_signed_rank;
  const auto a = wilcoxon_signed_rank({1, 2, 3, 4, 5}, 0);
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.statistic, 15);
  EXPECT_NEAR(a.p_value, 2.0 / 32, 1e-15);
  std::vector<double> ten;
  for (int i = 1; i <= 10; ++i) ten.push_back(10 + i);
  EXPECT_NEAR(wilcoxon_signed_rank(ten, 0).p_value, 2.0 / 1024, 1e-15);  // smallest p with 10 seeds
  EXPECT_EQ(wilcoxon_signed_rank({3, 3, 3}, 3).p_value, 1.0);           // all zero differences
  EXPECT_NEAR(auvtune::stats::median({4, 1, 3, 2}), 2.5, 1e-15);
  EXPECT_NEAR(auvtune::stats::quantile({1, 2, 3, 4, 5}, 0.25), 2.0, 1e-15);
  const auto r = auvtune::stats::average_ranks({2, 1, 2, 5});
  EXPECT_EQ(r, (std::vector<double>{2.5, 1, 2.5, 4}));
}

}  // namespace
