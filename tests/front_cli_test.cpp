// auvtune front: the files it writes, the front non-dominated and equal to the
// non-dominated subset of its own trace, every front point re-simulated by `simulate` to
// the values written, the hypervolume curve, the paper's controllers on the same
// objectives, determinism over seeds and threads, and bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_objective.hpp"
#include "support/csv.hpp"
#include "tests/cli_runner.hpp"

namespace {

using auvtune::AuvObjective;
using auvtune::CsvTable;
using auvtune::Scenario;
using auvtune::parse_family;
namespace tuners = auvtune::tuners;
using auvtune::testing::CliRun;
using auvtune::testing::run;

const std::filesystem::path kScratch = auvtune::testing::scratch_dir("front_test");
const std::string kShort = " --set horizon=2 --quiet ";

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = kScratch / name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool dominates(double a0, double a1, double b0, double b1) { return a0 <= b0 && a1 <= b1 && (a0 < b0 || a1 < b1); }

// One run shared by several tests (cheap: 2 s horizon, 64 evaluations).
struct SmcRun {
  std::filesystem::path dir;
  CliRun result;
};
const SmcRun& smc_run() {
  static const SmcRun r = [] {
    SmcRun out{fresh_dir("smc_nsga2"), {}};
    out.result = run("front --controller smc --objectives itae,effort --tuner nsga2 --budget 64 --seed 1 --threads 2 "
                     "--out " + out.dir.string() + kShort);
    return out;
  }();
  return r;
}

TEST(FrontCli, WritesEveryFileWithTheBudgetSpentExactly) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  for (const char* f : {"summary.json", "front.csv", "hypervolume.csv", "marks.csv", "trace.csv", "front.gp",
                        "hypervolume.gp"})
    EXPECT_TRUE(std::filesystem::is_regular_file(r.dir / f)) << f;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* f : {"front.png", "hypervolume.png"}) EXPECT_EQ(slurp(r.dir / f).substr(1, 3), "PNG") << f;
  }
  const auto s = nlohmann::json::parse(slurp(r.dir / "summary.json"));
  EXPECT_EQ(s["evaluations_used"].get<int>(), 64);
  EXPECT_EQ(s["budget"].get<int>(), 64);
  EXPECT_EQ(s["termination_reason"], "budget exhausted");
  EXPECT_EQ(s["population"].get<int>(), 8);  // budget/20 = 3, raised to nsga2's 8
  EXPECT_EQ(s["objectives"]["names"], (nlohmann::json{"itae_sum", "effort_stages_N2s"}));
  EXPECT_TRUE(s["batch_evaluation"].get<bool>());
  EXPECT_EQ(CsvTable::read(r.dir / "trace.csv").size(), 64u);
  // Every θ of the trace inside the SMC box.
  const CsvTable trace = CsvTable::read(r.dir / "trace.csv");
  const std::vector<std::string> names = s["parameter_names"].get<std::vector<std::string>>();
  for (std::size_t row = 0; row < trace.size(); ++row)
    for (std::size_t i = 0; i < names.size(); ++i) {
      EXPECT_GE(trace.number(row, names[i]), s["lower"][i].get<double>());
      EXPECT_LE(trace.number(row, names[i]), s["upper"][i].get<double>());
    }
  // No temporaries left beside the run.
  for (const auto& e : std::filesystem::directory_iterator(r.dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(FrontCli, TheFrontIsTheNonDominatedSubsetOfTheTrace) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const CsvTable trace = CsvTable::read(r.dir / "trace.csv");
  const CsvTable front = CsvTable::read(r.dir / "front.csv");
  std::vector<std::size_t> expected;  // brute force, first of equal values kept
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double a0 = trace.number(i, "itae_sum"), a1 = trace.number(i, "effort_stages_N2s");
    bool keep = true;
    for (std::size_t j = 0; j < trace.size() && keep; ++j) {
      const double b0 = trace.number(j, "itae_sum"), b1 = trace.number(j, "effort_stages_N2s");
      if (dominates(b0, b1, a0, a1) || (j < i && b0 == a0 && b1 == a1)) keep = false;
    }
    if (keep) expected.push_back(i + 1);
  }
  ASSERT_EQ(front.size(), expected.size());
  std::vector<std::size_t> got;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const std::size_t eval = std::stoul(front.cell(k, "eval"));
    got.push_back(eval);
    EXPECT_EQ(front.cell(k, "itae_sum"), trace.cell(eval - 1, "itae_sum"));
    EXPECT_EQ(front.cell(k, "effort_stages_N2s"), trace.cell(eval - 1, "effort_stages_N2s"));
    for (std::size_t m = 0; m < front.size(); ++m)
      EXPECT_FALSE(dominates(front.number(m, "itae_sum"), front.number(m, "effort_stages_N2s"),
                             front.number(k, "itae_sum"), front.number(k, "effort_stages_N2s")));
    if (k > 0) {
      EXPECT_LT(front.number(k - 1, "itae_sum"), front.number(k, "itae_sum"));
    }
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
}

// Each front point's ITAE sum validated exactly as a tuning run's best point is.
TEST(FrontCli, EveryFrontPointCarriesItsValidatedItae) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const auto s = nlohmann::json::parse(slurp(r.dir / "summary.json"));
  const std::vector<std::string> names = s["parameter_names"].get<std::vector<std::string>>();
  const CsvTable front = CsvTable::read(r.dir / "front.csv");
  ASSERT_GT(front.size(), 0u);
  Scenario scenario;
  scenario.horizon_s = 2.0;
  const AuvObjective itae(parse_family("smc"), scenario);
  int within = 0;
  for (std::size_t k = 0; k < front.size(); ++k) {
    Eigen::VectorXd theta(static_cast<Eigen::Index>(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i) theta[static_cast<Eigen::Index>(i)] = front.number(k, names[i]);
    const tuners::ValidatedCost v = itae.validate(theta, 1);
    EXPECT_EQ(front.number(k, "itae_validated_mean"), v.mean) << "point " << k;
    EXPECT_EQ(front.number(k, "itae_validated_stddev"), v.stddev) << "point " << k;
    EXPECT_EQ(v.values[0], front.number(k, "itae_sum")) << "the unperturbed rollout is the front's own";
    within += std::abs(v.mean - front.number(k, "itae_sum")) <= 0.05 * front.number(k, "itae_sum") ? 1 : 0;
  }
  EXPECT_EQ(s["itae_validation"]["points"].get<int>(), static_cast<int>(front.size()));
  EXPECT_EQ(s["itae_validation"]["within_5_percent"].get<int>(), within);
}

TEST(FrontCli, EveryFrontPointReSimulatesToItsValuesBitForBit) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const auto s = nlohmann::json::parse(slurp(r.dir / "summary.json"));
  const std::vector<std::string> names = s["parameter_names"].get<std::vector<std::string>>();
  const CsvTable front = CsvTable::read(r.dir / "front.csv");
  ASSERT_GT(front.size(), 0u);
  EXPECT_EQ(s["resimulation"]["points"].get<int>(), static_cast<int>(front.size()));
  for (std::size_t k = 0; k < front.size(); ++k) {
    std::string params;
    for (const std::string& n : names) params += (params.empty() ? "" : ",") + front.cell(k, n);
    const CliRun sim = run("simulate --controller smc --params " + params + " --set horizon=2 --json");
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    const auto j = nlohmann::json::parse(sim.output);
    EXPECT_EQ(j["objective"].get<double>(), front.number(k, "itae_sum")) << "point " << k;
    EXPECT_EQ(j["control_effort_stages"].get<double>(), front.number(k, "effort_stages_N2s")) << "point " << k;
  }
}

TEST(FrontCli, TheHypervolumeCurveIsPerGenerationNonDecreasingAndItsReferenceStated) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const auto s = nlohmann::json::parse(slurp(r.dir / "summary.json"));
  const CsvTable curve = CsvTable::read(r.dir / "hypervolume.csv");
  ASSERT_EQ(curve.size(), 8u);  // the initial 8, then 7 generations of 8
  for (std::size_t i = 0; i < curve.size(); ++i) {
    EXPECT_EQ(curve.number(i, "evaluations"), 8.0 * static_cast<double>(i + 1));
    if (i > 0) {
      EXPECT_GE(curve.number(i, "hypervolume"), curve.number(i - 1, "hypervolume"));
    }
  }
  EXPECT_EQ(curve.number(curve.size() - 1, "hypervolume"), s["hypervolume"].get<double>());
  const CsvTable trace = CsvTable::read(r.dir / "trace.csv");
  for (std::size_t i = 1; i < trace.size(); ++i)
    EXPECT_GE(trace.number(i, "hypervolume"), trace.number(i - 1, "hypervolume"));
  // The reference: paper-smc's values as scales, 1.1 × the nadir of the three printed sets.
  const auto& ref = s["reference"];
  EXPECT_EQ(ref["scale_set"], "paper-smc");
  EXPECT_FALSE(ref["given"].get<bool>());
  const auto& marks = s["marks"];
  ASSERT_EQ(marks.size(), 4u);
  EXPECT_EQ(ref["scale"]["itae_sum"].get<double>(), marks[0]["values"]["itae_sum"].get<double>());
  for (const char* col : {"itae_sum", "effort_stages_N2s"}) {
    double nadir = 0.0;
    for (int m = 0; m < 3; ++m) nadir = std::max(nadir, marks[m]["values"][col].get<double>());
    EXPECT_DOUBLE_EQ(ref["point"][col].get<double>(), 1.1 * nadir) << col;
  }
  EXPECT_GE(s["hypervolume"].get<double>(), 0.0);
}

TEST(FrontCli, ThePapersControllersAreEvaluatedOnTheSameObjectives) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const CsvTable marks = CsvTable::read(r.dir / "marks.csv");
  ASSERT_EQ(marks.size(), 4u);
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"paper-smc", "smc"}, {"paper-smc-pso", "smc"}, {"paper-sta-pso", "sta"}, {"fsmc-pso", "fsmc"}};
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(marks.cell(i, "set"), sets[i].first);
    const std::string params = sets[i].first == "fsmc-pso"
                                   ? std::string(AUVTUNE_TEST_SOURCE_DIR) + "/results/reproduction/params/fsmc-pso.json"
                                   : sets[i].first;
    const CliRun sim = run("simulate --controller " + sets[i].second + " --params " + params + " --set horizon=2 --json");
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    const auto j = nlohmann::json::parse(sim.output);
    EXPECT_EQ(j["objective"].get<double>(), marks.number(i, "itae_sum")) << sets[i].first;
    EXPECT_EQ(j["control_effort_stages"].get<double>(), marks.number(i, "effort_stages_N2s")) << sets[i].first;
  }
}

TEST(FrontCli, OneSeedOneFrontWhateverTheThreadsAnotherSeedAnother) {
  const SmcRun& r = smc_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  const auto again = fresh_dir("smc_nsga2_again");
  const CliRun a = run("front --controller smc --objectives itae,effort --tuner nsga2 --budget 64 --seed 1 --threads 1 "
                       "--out " + again.string() + kShort);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(slurp(again / "front.csv"), slurp(r.dir / "front.csv"));
  EXPECT_EQ(slurp(again / "hypervolume.csv"), slurp(r.dir / "hypervolume.csv"));
  const auto other = fresh_dir("smc_nsga2_seed2");
  const CliRun b = run("front --controller smc --objectives itae,effort --tuner nsga2 --budget 64 --seed 2 --out " +
                       other.string() + kShort);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(slurp(other / "front.csv"), slurp(r.dir / "front.csv"));
}

TEST(FrontCli, ChatteringWithTheOtherTwoTunersAndAGivenReferencePoint) {
  for (const std::string tuner : {"moead", "nspso"}) {
    const auto dir = fresh_dir("sta_" + tuner);
    const CliRun c = run("front --controller sta --objectives itae,chattering --tuner " + tuner +
                         " --budget 50 --seed 4 --reference-point 50,1e9 --out " + dir.string() + kShort);
    ASSERT_EQ(c.exit_code, 0) << c.output;
    const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
    EXPECT_EQ(s["evaluations_used"].get<int>(), 50);
    EXPECT_EQ(s["objectives"]["names"][1], "chattering_stages_N");
    EXPECT_TRUE(s["reference"]["given"].get<bool>());
    EXPECT_DOUBLE_EQ(s["reference"]["point"]["itae_sum"].get<double>(), 50.0);
    EXPECT_DOUBLE_EQ(s["reference"]["point"]["chattering_stages_N"].get<double>(), 1e9);
    EXPECT_EQ(s["batch_evaluation"].get<bool>(), tuner == "nspso");
    EXPECT_GE(CsvTable::read(dir / "front.csv").size(), 1u);
  }
}

TEST(FrontCli, ASuiteProblemWorksToo) {
  const auto dir = fresh_dir("problem");
  const CliRun c = run("front --problem realistic/pid --objectives itae,effort --budget 24 --out " + dir.string() + kShort);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(s["problem"], "realistic/pid");
  EXPECT_EQ(s["controller"], "pid");
}

TEST(FrontCli, BadInputExitsTwoNamingTheValueAndWritesNothing) {
  const auto dir = fresh_dir("bad");
  const std::string base = "front --out " + dir.string() + kShort;  // smc, the default budget (never spent here)
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--tuner nsga3", "'nsga3'"},
      {"--tuner pagmo:cmaes", "'pagmo:cmaes'"},
      {"--objectives itae,rmse", "'itae,rmse'"},
      {"--opt colour=red", "'colour'"},
      {"--opt cr=nan", "'nan'"},
      {"--opt population=10", "multiple of 4, got 10"},
      {"--budget 0", "--budget: expected an integer >= 1, got '0'"},
      {"--budget -5", "'-5'"},
      {"--budget 1.5", "'1.5'"},
      {"--seed -1", "'-1'"},
      {"--threads 0", "'0'"},
      {"--reference-point nan,1", "'nan'"},
      {"--reference-point 1", "two values"},
      {"--reference-point 1,-2", "'-2'"},
      {"--set horizon=inf", "inf"},
      {"--controller nope", "'nope'"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun c = run(base + args);
    EXPECT_EQ(c.exit_code, 2) << args << ": " << c.output;
    EXPECT_NE(c.output.find(expected), std::string::npos) << args << ": " << c.output;
    EXPECT_FALSE(std::filesystem::exists(dir)) << args;
  }
  // An --out that holds something: refused, left as it was.
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "notes.txt") << "mine\n"; }
  const CliRun c = run(base + "--budget 16");
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_NE(c.output.find(dir.string()), std::string::npos) << c.output;
  const CliRun forced = run(base + "--budget 16 --force");
  EXPECT_EQ(forced.exit_code, 2) << forced.output;
  EXPECT_NE(forced.output.find("notes.txt"), std::string::npos) << forced.output;
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(FrontCli, AnExistingRunIsReplacedOnlyWithForce) {
  const auto dir = fresh_dir("force");
  const std::string args = "front --controller smc --budget 16 --out " + dir.string() + kShort;
  ASSERT_EQ(run(args).exit_code, 0);
  const std::string before = slurp(dir / "summary.json");
  const CliRun refused = run(args + "--seed 9");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(slurp(dir / "summary.json"), before);
  const CliRun replaced = run(args + "--seed 9 --force");
  EXPECT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_NE(slurp(dir / "summary.json"), before);
}

TEST(FrontCli, ListsItsTunersAndPrintsJson) {
  const CliRun list = run("front --list-tuners");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  for (const char* t : {"nsga2\t", "moead\t", "nspso\t"}) EXPECT_NE(list.output.find(t), std::string::npos) << t;
  const auto dir = fresh_dir("json");
  // stdout only (the list of files written goes to stderr).
  std::string command = "(";
  command.append(AUVTUNE_BINARY).append(" front --controller smc --budget 16 --json --out ").append(dir.string());
  command.append(" --set horizon=2 2>/dev/null)");
  const CliRun j = auvtune::testing::run_shell(command);
  ASSERT_EQ(j.exit_code, 0) << j.output;
  const auto s = nlohmann::json::parse(j.output);
  EXPECT_EQ(s["evaluations_used"].get<int>(), 16);
}

}  // namespace
