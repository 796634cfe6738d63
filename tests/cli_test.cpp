// The auvtune binary: outputs and bad-input handling (exit code 2, a message naming
// the offending value). AUVTUNE_BINARY is set by CMake.
#include <gtest/gtest.h>

#include "tests/cli_runner.hpp"
#include "support/atomic_file.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

using auvtune::testing::CliRun;
using auvtune::testing::run;

const std::filesystem::path kScratch = auvtune::testing::scratch_dir("cli_test");

std::filesystem::path temp_file(const std::string& name, const std::string& contents) {
  const auto dir = kScratch;
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << contents;
  return path;
}

TEST(Simulate, JsonHasTheDocumentedShape) {
  const CliRun r = run("simulate --controller smc --params paper-smc --set horizon=2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["controller"], "smc");
  EXPECT_EQ(j["params"].size(), 6u);
  for (const char* c : {"x", "y", "psi"})
    for (const char* i : {"IAE", "ITAE", "ISE", "ITSE", "RMSE"}) EXPECT_TRUE(j["indices"][c][i].is_number()) << c << i;
  const double sum = j["indices"]["x"]["ITAE"].get<double>() + j["indices"]["y"]["ITAE"].get<double>() +
                     j["indices"]["psi"]["ITAE"].get<double>();
  EXPECT_DOUBLE_EQ(j["objective"].get<double>(), sum);
  EXPECT_FALSE(j["nonfinite"].get<bool>());
  EXPECT_TRUE(j["control_effort"].is_number());
  EXPECT_TRUE(j["chattering"].is_number());
  EXPECT_EQ(j["chattering"], j["chattering_samples"]);
  EXPECT_EQ(j["control_effort"], j["control_effort_samples"]);
  EXPECT_TRUE(j["control_effort_stages"].is_number());
  // Every sample is also an evaluation point: the per-stage sum is at least the t_n one.
  EXPECT_GE(j["chattering_stages"].get<double>(), j["chattering_samples"].get<double>());
  for (const char* c : {"surge_N", "sway_N", "yaw_Nm"}) EXPECT_GT(j["peak_abs_tau"][c].get<double>(), 0.0) << c;
}

TEST(Simulate, ScenarioFileGivesTheSameAsTheBuiltInDefaults) {
  const std::string file = std::string(AUVTUNE_TEST_SOURCE_DIR) + "/scenarios/paper.toml";
  const CliRun a = run("simulate --controller sta --params paper-sta-pso --set horizon=2 --json");
  const CliRun b = run("simulate --controller sta --params paper-sta-pso --scenario " + file + " --set horizon=2 --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(a.output, b.output);
}

TEST(Simulate, TraceFileHasOneRowPerSample) {
  const auto path = temp_file("trace.csv", "");
  const CliRun r = run("simulate --controller smc --params paper-smc --set horizon=0.5 --trace " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 1 + 501);
}

struct BadInput {
  const char* name;
  std::string args;
  std::string must_mention;
};

class SimulateRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateRejects, WithExitCode2AndAMessageNamingTheProblem) {
  const BadInput& c = GetParam();
  const CliRun r = run(c.args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.must_mention), std::string::npos) << "output was: " << r.output;
}

const std::string kSmc = "simulate --controller smc --params paper-smc ";

INSTANTIATE_TEST_SUITE_P(
    BadInputs, SimulateRejects,
    ::testing::Values(
        BadInput{"UnknownKey", kSmc + "--set simulation.stepp=0.001", "simulation.stepp"},
        BadInput{"UnknownLeaf", kSmc + "--set bogus=1", "bogus"},
        BadInput{"WrongType", kSmc + "--set step=fast", "fast"},
        BadInput{"WrongEnum", kSmc + "--set mode=hybrid", "hybrid"},
        BadInput{"ZeroStep", kSmc + "--set step=0", "simulation.step"},
        BadInput{"NegativeHorizon", kSmc + "--set horizon=-1", "simulation.horizon"},
        BadInput{"FractionalSteps", kSmc + "--set horizon=1.0005", "whole number of steps"},
        BadInput{"NonFiniteSetting", kSmc + "--set initial.psi=nan", "initial.psi"},
        BadInput{"HugeInteger", kSmc + "--set disturbance.seed=1e30", "disturbance.seed"},
        BadInput{"AmbiguousLeafListsTheKeys", kSmc + "--set seed=3", "is ambiguous (measurement.seed, disturbance.seed)"},
        BadInput{"TooManyCentroidSamples", kSmc + "--set centroid_samples=1e10", "centroid_samples"},
        BadInput{"UnknownController", "simulate --controller lqr --params 1,2", "lqr"},
        BadInput{"UnknownParameterSet", "simulate --controller smc --params paper-foo", "paper-foo"},
        BadInput{"ParameterSetOfOtherFamily", "simulate --controller sta --params paper-smc", "paper-smc"},
        BadInput{"WrongLength", "simulate --controller smc --params 1,2,3", "got 3"},
        BadInput{"NonFiniteParameter", "simulate --controller smc --params 3,3,2,5,inf,3", "k_y"},
        BadInput{"NotANumber", "simulate --controller smc --params 3,3,2,5,x,3", "'x'"},
        BadInput{"MissingScenarioFile", kSmc + "--scenario /nonexistent/s.toml", "/nonexistent/s.toml: the scenario file does not exist"},
        BadInput{"ParamsIsADirectory", "simulate --controller smc --params /tmp", "'/tmp' is a directory, not a parameter file"},
        BadInput{"MissingParamsFile", "simulate --controller smc --params /nonexistent/p.json", "'/nonexistent/p.json' does not exist"}),
    [](const auto& info) { return std::string(info.param.name); });

// Every number is checked where it enters: no bad value becomes a default, wraps or
// saturates. Each case is cheap should it ever run (tiny budget and horizon).
const std::string kTinyCompare = "compare --controllers smc --tuners random_search --seeds 1 --budget 5 --set horizon=0.01 ";
const std::string kTinyTune = "tune --controller smc --tuner random_search --budget 5 --set horizon=0.01 --quiet ";
const std::string kTinyReproduce = "reproduce --quick --budget 5 --horizon 0.01 --seeds 1 --quiet ";

class EveryCommandRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(EveryCommandRejects, WithExitCode2NamingOptionAndValue) {
  const BadInput& c = GetParam();
  const CliRun r = run(c.args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.must_mention), std::string::npos) << "output was: " << r.output;
  EXPECT_LT(r.output.size(), 400u) << r.output;  // one line, no 300-digit bound
}

INSTANTIATE_TEST_SUITE_P(
    BadNumbersAndLists, EveryCommandRejects,
    ::testing::Values(
        BadInput{"CompareNegativeBudget", "compare --controllers smc --tuners random_search --seeds 1 --set horizon=0.01 --budget -2", "--budget: expected an integer >= 1, got '-2'"},
        BadInput{"CompareNegativeSeeds", "compare --controllers smc --tuners random_search --budget 5 --set horizon=0.01 --seeds -5", "--seeds: expected an integer >= 1, got '-5'"},
        BadInput{"CompareNanHorizon", "compare --controllers smc --tuners random_search --seeds 1 --budget 5 --horizon nan",
                 "--horizon: expected a finite number > 0, got 'nan'"},
        BadInput{"CompareZeroThreads", kTinyCompare + "--threads 0", "--threads: expected an integer in [1, 1024], got '0'"},
        BadInput{"CompareDuplicateTuner", "compare --controllers smc --tuners pso,pso --seeds 1 --budget 5 --set horizon=0.01",
                 "--tuners: 'pso' is listed twice"},
        BadInput{"CompareOnlyCommas", "compare --controllers smc --tuners ,,, --seeds 1 --budget 5 --set horizon=0.01",
                 "--tuners: empty entry in ',,,'"},
        BadInput{"CompareEmptyEntry", "compare --controllers smc, --tuners random_search --seeds 1 --budget 5",
                 "--controllers: empty entry in 'smc,'"},
        BadInput{"CompareEmptyTunerList", "compare --controllers smc --tuners '' --seeds 1 --budget 5",
                 "--tuners: empty list"},
        BadInput{"CompareDuplicateController", "compare --controllers sta,sta --tuners random_search --seeds 1 --budget 5",
                 "--controllers: 'sta' is listed twice"},
        BadInput{"CompareHorizonTwice", kTinyCompare + "--quick --horizon 2", "give it once"},
        BadInput{"ReproduceNegativeBudget", "reproduce --quick --horizon 0.01 --seeds 1 --quiet --budget -1",
                 "--budget: expected an integer >= 1, got '-1'"},
        BadInput{"ReproduceNegativeHorizon", "reproduce --quick --budget 5 --seeds 1 --quiet --horizon -1",
                 "--horizon: expected a finite number > 0, got '-1'"},
        BadInput{"ReproduceNanHorizon", "reproduce --quick --budget 5 --seeds 1 --quiet --horizon nan", "got 'nan'"},
        BadInput{"ReproduceNegativeSeed", kTinyReproduce + "--seed -1", "--seed: expected an integer in [0, 2^64), got '-1'"},
        BadInput{"ReproduceZeroTraceEvery", kTinyReproduce + "--trace-every 0", "--trace-every: expected an integer >= 1, got '0'"},
        BadInput{"ReproduceHorizonTwice", kTinyReproduce + "--set horizon=3", "give it once"},
        BadInput{"TuneNegativeSeed", kTinyTune + "--seed -1", "--seed: expected an integer in [0, 2^64), got '-1'"},
        BadInput{"TuneSeedTooLarge", kTinyTune + "--seed 18446744073709551616", "got '18446744073709551616'"},
        BadInput{"TuneSeedWithSign", kTinyTune + "--seed +3", "got '+3'"},
        BadInput{"TuneFractionalBudget", "tune --controller smc --tuner random_search --set horizon=0.01 --budget 1e3",
                 "--budget: expected an integer >= 1, got '1e3'"},
        BadInput{"TuneNegativeBoundaryLayer", kTinyTune + "--gradient-boundary-layer -1",
                 "--gradient-boundary-layer: expected a finite number >= 0, got '-1'"},
        BadInput{"TuneNanBoundaryLayer", kTinyTune + "--gradient-boundary-layer nan", "got 'nan'"},
        BadInput{"TuneInfBoundaryLayer", kTinyTune + "--gradient-boundary-layer inf", "got 'inf'"},
        BadInput{"SimulateNanBoundaryLayer", kSmc + "--gradient --gradient-boundary-layer nan",
                 "--gradient-boundary-layer: expected a finite number >= 0, got 'nan'"},
        BadInput{"SimulateZeroTraceEvery", kSmc + "--trace-every 0", "--trace-every: expected an integer >= 1, got '0'"},
        BadInput{"ScenarioIsADirectory", kSmc + "--scenario /tmp", "/tmp: is a directory, not a scenario file"},
        BadInput{"ScenarioMissing", kSmc + "--scenario /nonexistent/s.toml", "the scenario file does not exist"},
        BadInput{"ZeroStepRollout", kSmc + "--set step=1e10 --set horizon=1", "shorter than one step"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Numbers, TheLargestSeedIsTakenExactly) {
  const auto dir = temp_file("x", "").parent_path() / "largest_seed";
  std::filesystem::remove_all(dir);
  const CliRun r = run(kTinyTune + "--seed 18446744073709551615 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(auvtune::read_file(dir / "summary.json"));
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 18446744073709551615ull);
}

TEST(Numbers, AnExplicitHorizonBeatsQuick) {
  const auto dir = temp_file("x", "").parent_path() / "quick_horizon";
  std::filesystem::remove_all(dir);
  const CliRun r = run("compare --quick --controllers smc --tuners random_search --seeds 1 --budget 5 --set horizon=0.5 "
                       "--quiet --no-plots --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(auvtune::read_file(dir / "runs/smc/random_search/seed-1/summary.json"));
  EXPECT_EQ(j["horizon_s"].get<double>(), 0.5);
}

TEST(Simulate, RejectsMalformedAndUnknownKeysInScenarioFiles) {
  const auto bad_syntax = temp_file("bad.toml", "[simulation\nstep = 0.001\n");
  CliRun r = run(kSmc + "--scenario " + bad_syntax.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("malformed TOML"), std::string::npos) << r.output;

  const auto unknown = temp_file("unknown.toml", "[simulation]\nstep = 0.001\nstpe = 3\n");
  r = run(kSmc + "--scenario " + unknown.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("simulation.stpe"), std::string::npos) << r.output;

  const auto wrong_type = temp_file("type.toml", "[simulation]\nstep = \"small\"\n");
  r = run(kSmc + "--scenario " + wrong_type.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("simulation.step"), std::string::npos) << r.output;
}

TEST(Scripts, BenchRefusesANonEmptyOutWithoutForce) {
  const auto dir = temp_file("x", "").parent_path() / "bench";
  auvtune::write_file_atomically(dir / "summary.md", "committed\n");
  const CliRun r = auvtune::testing::run_shell("bash " + std::string(AUVTUNE_TEST_SOURCE_DIR) +
                                               "/scripts/bench.sh --no-build --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(auvtune::read_file(dir / "summary.md"), "committed\n");
}

TEST(Scripts, RefreshReferenceNeedsToBeToldWhich) {
  const CliRun r = auvtune::testing::run_shell("bash " + std::string(AUVTUNE_TEST_SOURCE_DIR) +
                                               "/scripts/refresh_reference.sh nothing");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("refresh_reference.sh reproduction"), std::string::npos) << r.output;
}

// What --trace does with what it is given: a regular file is replaced whole, everything
// else is written through and keeps its kind.
class TraceTargets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_file("x", "").parent_path() / "targets";
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  std::filesystem::path dir_;
  const std::string half_second_ = kSmc + "--set horizon=0.5 ";
};

int lines_of(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST_F(TraceTargets, ADeviceIsWrittenThroughAndItsErrorNamed) {
  // A private copy of /dev/full when allowed (root), else /dev/full itself.
  std::filesystem::path full = dir_ / "full";
  if (auvtune::testing::run_shell("mknod " + full.string() + " c 1 7").exit_code != 0) full = "/dev/full";
  const CliRun r = run(half_second_ + "--trace " + full.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write " + full.string() + ": No space left on device"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_character_file(full)) << full << " was replaced";
}

TEST_F(TraceTargets, AFifoIsWrittenThrough) {
  const auto fifo = dir_ / "fifo", copy = dir_ / "copy.csv";
  ASSERT_EQ(auvtune::testing::run_shell("mkfifo " + fifo.string()).exit_code, 0);
  const CliRun r = auvtune::testing::run_shell("cat " + fifo.string() + " > " + copy.string() + " & " + AUVTUNE_BINARY +
                                               " " + half_second_ + "--trace " + fifo.string() + "; s=$?; wait; exit $s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_EQ(lines_of(auvtune::read_file(copy)), 1 + 501);
}

TEST_F(TraceTargets, ASymlinkStaysALinkToTheNewTrace) {
  const auto target = dir_ / "target.csv", link = dir_ / "link.csv", dangling = dir_ / "dangling.csv";
  auvtune::write_file_atomically(target, "old\n");
  std::filesystem::create_symlink("target.csv", link);
  std::filesystem::create_symlink("made.csv", dangling);
  ASSERT_EQ(run(half_second_ + "--trace " + link.string()).exit_code, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(lines_of(auvtune::read_file(target)), 1 + 501);
  ASSERT_EQ(run(half_second_ + "--trace " + dangling.string()).exit_code, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(dangling));
  EXPECT_EQ(lines_of(auvtune::read_file(dir_ / "made.csv")), 1 + 501);
}

TEST_F(TraceTargets, AFailedWriteSaysWhyAndLeavesNothingBehind) {
  const auto file = dir_ / "big.csv";
  auvtune::write_file_atomically(file, "old\n");
  // 40 s at every step is megabytes; the limit is 20 KiB.
  const CliRun r = auvtune::testing::run_shell("(ulimit -f 20; " + std::string(AUVTUNE_BINARY) + " " + kSmc +
                                               "--trace " + file.string() + ")");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write " + file.string() + ": File too large"), std::string::npos) << r.output;
  EXPECT_EQ(auvtune::read_file(file), "old\n");
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(TraceTargets, DashIsStdout) {
  std::string command = "(";
  command += AUVTUNE_BINARY;
  command += " " + half_second_ + "--trace - 2>/dev/null)";
  const CliRun r = auvtune::testing::run_shell(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("t_s,x_m,", 0), 0u) << r.output.substr(0, 200);
  EXPECT_EQ(lines_of(r.output), 1 + 501);
  EXPECT_FALSE(std::filesystem::exists("-"));
  const CliRun both = run(half_second_ + "--trace - --json");
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("stdout"), std::string::npos) << both.output;
}

TEST(Simulate, FailedRunLeavesNoTraceFile) {
  const auto dir = temp_file("x", "").parent_path();
  const auto trace = dir / "never.csv";
  std::filesystem::remove(trace);
  const CliRun r = run(kSmc + "--set step=0 --trace " + trace.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(trace));
}

}  // namespace

namespace {

TEST(Cli, VersionPrintsTheProjectVersionAndExitsZero) {
  const auvtune::testing::CliRun r =
      auvtune::testing::run_shell("env -u AUVTUNE_LANES " + std::string(AUVTUNE_BINARY) + " --version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("auvtune 0.2.0"), std::string::npos) << r.output;
  // Which path: read independently from the kernel's CPU flags.
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, flags;
  while (std::getline(cpuinfo, line))
    if (line.rfind("flags", 0) == 0) {
      flags = line + " ";
      break;
    }
  bool wide = !flags.empty();
  for (const char* f : {" avx512f ", " avx512dq ", " avx512vl ", " avx512bw ", " avx512cd "})
    wide = wide && flags.find(f) != std::string::npos;
  const std::string path = wide ? "AVX-512, 16 lanes" : "AVX2, 4 lanes";
  EXPECT_NE(r.output.find("(batched rollout: " + path + ")"), std::string::npos) << r.output;
  // AUVTUNE_LANES=4 is said; a bad value stops any command before work, naming it.
  const auvtune::testing::CliRun narrow = auvtune::testing::run_shell(
      "AUVTUNE_LANES=4 " + std::string(AUVTUNE_BINARY) + " --version");
  EXPECT_EQ(narrow.exit_code, 0) << narrow.output;
  EXPECT_NE(narrow.output.find(wide ? "AVX2, 4 lanes: AUVTUNE_LANES=4" : "AVX2, 4 lanes)"), std::string::npos)
      << narrow.output;
  const auvtune::testing::CliRun bad = auvtune::testing::run_shell(
      "AUVTUNE_LANES=eight " + std::string(AUVTUNE_BINARY) + " simulate --controller smc --params paper-smc");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("AUVTUNE_LANES='eight'"), std::string::npos) << bad.output;
}

// pagmo is a plugin loaded by the first pagmo tuner: a run of any other tuner never
// touches it (so a plugin path that cannot load does not matter there), a pagmo run names
// the bad path and exits 2 before writing anything, and a library that is not the plugin
// is refused as such.
TEST(Cli, PagmoPluginIsLoadedOnlyByPagmoTunersAndABadPathIsNamed) {
  const std::string tune = " " + std::string(AUVTUNE_BINARY) + " tune --controller smc --budget 20 --threads 1 --set horizon=1 ";
  const std::filesystem::path out = kScratch / "plugin_runs";
  std::filesystem::create_directories(out);
  const CliRun pso = auvtune::testing::run_shell("AUVTUNE_PAGMO_PLUGIN=/nonexistent/libauvtune_pagmo.so" + tune +
                                                 "--tuner pso --out " + (out / "pso").string());
  EXPECT_EQ(pso.exit_code, 0) << pso.output;
  const CliRun list = auvtune::testing::run_shell("AUVTUNE_PAGMO_PLUGIN=/nonexistent/libauvtune_pagmo.so " +
                                                  std::string(AUVTUNE_BINARY) + " tune --list-tuners");
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("pagmo:cmaes"), std::string::npos) << list.output;

  const CliRun missing = auvtune::testing::run_shell("AUVTUNE_PAGMO_PLUGIN=/nonexistent/libauvtune_pagmo.so" + tune +
                                                     "--tuner pagmo:de --out " + (out / "de").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("AUVTUNE_PAGMO_PLUGIN='/nonexistent/libauvtune_pagmo.so'"), std::string::npos)
      << missing.output;
  EXPECT_FALSE(std::filesystem::exists(out / "de"));

  // A shared library that every process has loaded, but not the plugin.
  std::string libc;
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (const std::size_t at = line.find("/libc.so"); at != std::string::npos) {
      libc = line.substr(line.find('/'));
      break;
    }
  ASSERT_FALSE(libc.empty());
  const CliRun foreign = auvtune::testing::run_shell("AUVTUNE_PAGMO_PLUGIN=" + libc + tune +
                                                     "--tuner pagmo:de --out " + (out / "de").string());
  EXPECT_EQ(foreign.exit_code, 2) << foreign.output;
  EXPECT_NE(foreign.output.find("not an auvtune pagmo plugin"), std::string::npos) << foreign.output;
  EXPECT_FALSE(std::filesystem::exists(out / "de"));

  // Without the variable, the build tree's plugin beside the binary.
  const CliRun de = auvtune::testing::run_shell("env -u AUVTUNE_PAGMO_PLUGIN" + tune + "--tuner pagmo:de --out " +
                                                (out / "de").string());
  EXPECT_EQ(de.exit_code, 0) << de.output;
  EXPECT_TRUE(std::filesystem::exists(out / "de" / "summary.json"));
}

}  // namespace

namespace {

// `problems --suite S --json`: every problem with its dimension, bounds and instance count,
// and the committed f_ref of each instance exactly as suites/<S>_reference.csv states it
// (read here line by line, not through the library's reader).
TEST(Problems, JsonListsDimensionsBoundsInstancesAndTheCommittedReferenceValues) {
  for (const std::string suite : {"paper", "realistic", "realistic_effort", "robust"}) {
    const auvtune::testing::CliRun r = auvtune::testing::run("problems --suite " + suite + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto all = nlohmann::json::parse(r.output);
    ASSERT_EQ(all.size(), 4u) << suite;
    std::map<std::pair<std::string, int>, std::pair<double, std::string>> csv;  // (id, k) -> (f_ref, status)
    std::ifstream in(std::string(AUVTUNE_TEST_SOURCE_DIR) + "/suites/" + suite + "_reference.csv");
    std::string line;
    std::getline(in, line);  // header: problem,instance,overrides,f_ref,tuner,budget,seed,date,status
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;  // a comment line (allowed in the file)
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
      ASSERT_EQ(cells.size(), 9u) << line;
      if (!cells[2].empty()) continue;  // a row for a tournament with overrides
      csv[{cells[0], std::stoi(cells[1])}] = {std::stod(cells[3]), cells[8]};
    }
    std::size_t listed = 0;
    for (const auto& p : all) {
      const std::string id = p["id"];
      EXPECT_EQ(p["lower_bounds"].size(), p["dimension"].get<std::size_t>()) << id;
      EXPECT_EQ(p["upper_bounds"].size(), p["dimension"].get<std::size_t>()) << id;
      EXPECT_EQ(p["parameter_names"].size(), p["dimension"].get<std::size_t>()) << id;
      EXPECT_EQ(p["instances"], suite == "robust" ? 3 : 15) << id;
      for (const auto& v : p["reference_values"]) {
        const auto it = csv.find({id, v["instance"].get<int>()});
        ASSERT_NE(it, csv.end()) << id << " instance " << v["instance"] << ": listed but not in the file";
        EXPECT_EQ(v["f_ref"].get<double>(), it->second.first) << id << " instance " << v["instance"];
        EXPECT_EQ(v["status"], it->second.second) << id << " instance " << v["instance"];
        ++listed;
      }
    }
    EXPECT_EQ(listed, csv.size()) << suite << ": every row of the file is listed once";
    // The text listing counts them per problem.
    const auvtune::testing::CliRun text = auvtune::testing::run("problems --suite " + suite);
    ASSERT_EQ(text.exit_code, 0) << text.output;
    for (const auto& p : all) {
      const std::string id = p["id"];
      int n = 0;
      for (const auto& [key, value] : csv) n += key.first == id ? 1 : 0;
      const std::size_t at = text.output.find("  " + id + "  ");
      ASSERT_NE(at, std::string::npos) << text.output;
      const std::string row = text.output.substr(at, text.output.find('\n', at) - at);
      EXPECT_NE(row.find("f_ref for " + std::to_string(n) + " of " + std::to_string(p["instances"].get<int>()) +
                         " instances"),
                std::string::npos)
          << row;
    }
  }
  const auvtune::testing::CliRun bad = auvtune::testing::run("problems --suite no_such_suite --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no_such_suite"), std::string::npos) << bad.output;
}

}  // namespace
