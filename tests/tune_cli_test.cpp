// auvtune tune: outputs, re-simulation of the reported best, determinism, bad input.
#include <gtest/gtest.h>

#include "tests/cli_runner.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

using auvtune::testing::CliRun;
using auvtune::testing::run;

const std::filesystem::path kScratch = auvtune::testing::scratch_dir("tune_test");

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = kScratch / name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kShort = " --set horizon=2 --quiet ";

class TuneReproduces : public ::testing::TestWithParam<std::string> {};

TEST_P(TuneReproduces, TheReportedBestCostExactlyWhenReSimulated) {
  const auto dir = fresh_dir("resim_" + std::to_string(std::hash<std::string>()(GetParam())));
  const CliRun t = run("tune --controller sta --tuner " + GetParam() + " --budget 60 --seed 3 --out " + dir.string() + kShort);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_LE(summary["evaluations_used"].get<int>(), 60);
  const CliRun s = run("simulate --controller sta --params " + (dir / "summary.json").string() + " --set horizon=2 --json");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto sim = nlohmann::json::parse(s.output);
  EXPECT_EQ(sim["objective"].get<double>(), summary["best_cost"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Tuners, TuneReproduces,
                         ::testing::Values("pso", "random_search", "nlopt:LN_BOBYQA", "ceres:lbfgs", "pagmo:cmaes",
                                           "pagmo:pso_gen", "restart:nlopt:LN_NELDERMEAD"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Tune, SameSeedGivesTheSameTraceAndThreadsDoNotMatter) {
  const auto a = fresh_dir("a"), b = fresh_dir("b");
  ASSERT_EQ(run("tune --controller smc --tuner pso --budget 100 --seed 9 --threads 1 --out " + a.string() + kShort).exit_code, 0);
  ASSERT_EQ(run("tune --controller smc --tuner pso --budget 100 --seed 9 --threads 2 --out " + b.string() + kShort).exit_code, 0);
  // Wall times differ; compare every other column.
  auto strip_time = [](const std::string& csv) {
    std::stringstream in(csv), out;
    std::string line;
    while (std::getline(in, line)) {
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      out << line.substr(0, c1) << line.substr(c2) << "\n";
    }
    return out.str();
  };
  EXPECT_EQ(strip_time(slurp(a / "trace.csv")), strip_time(slurp(b / "trace.csv")));
}

// The first line of trace.csv after the header, split at the commas.
std::vector<std::string> first_trace_row(const std::filesystem::path& csv) {
  std::stringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  std::vector<std::string> out;
  std::stringstream fields(line);
  for (std::string f; std::getline(fields, f, ',');) out.push_back(f);
  return out;
}

TEST(Tune, StartsALocalTunerAtX0) {
  const auto dir = fresh_dir("x0");
  const std::string x0 = "1.5,2,0.25,5,30,60";
  const CliRun t = run("tune --controller smc --tuner nlopt:LN_NELDERMEAD --budget 15 --x0 " + x0 + " --out " +
                       dir.string() + kShort);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["x0"], nlohmann::json::parse("[" + x0 + "]"));
  const std::vector<std::string> row = first_trace_row(dir / "trace.csv");
  ASSERT_EQ(row.size(), 4u + 6u);
  EXPECT_EQ(std::vector<std::string>(row.begin() + 4, row.end()),
            (std::vector<std::string>{"1.5", "2", "0.25", "5", "30", "60"}));
  // restart:* starts its first run there too.
  const auto rdir = fresh_dir("x0_restart");
  ASSERT_EQ(run("tune --controller smc --tuner restart:pagmo:compass_search --budget 15 --x0 " + x0 + " --out " +
                rdir.string() + kShort)
                .exit_code,
            0);
  const std::vector<std::string> rrow = first_trace_row(rdir / "trace.csv");
  ASSERT_EQ(rrow.size(), row.size());
  EXPECT_EQ(std::vector<std::string>(rrow.begin() + 4, rrow.end()), std::vector<std::string>(row.begin() + 4, row.end()));
}

TEST(Tune, CountsRolloutsWhoseStateWentNonFinite) {
  // λ_x = 1e200 makes every rollout blow up: each scores the finite penalty and is counted.
  const auto dir = fresh_dir("nonfinite");
  const CliRun t = run("tune --controller smc --tuner random_search --budget 20 --seed 1 --bound lambda_x=1e200:1e200 --out " +
                       dir.string() + kShort);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["nonfinite_rollouts"].get<int>(), 20);
  EXPECT_EQ(summary["best_cost"].get<double>(), 1e10);
}

TEST(Tune, ANonFiniteObjectiveScoresThePenaltyAndIsCounted) {
  // ζ(0) x = 1e308: the state stays finite but ITAE overflows to inf in every rollout.
  const auto dir = fresh_dir("inf_itae");
  const CliRun t = run("tune --controller smc --tuner random_search --budget 10 --seed 1 --set initial.x=1e308 --quiet "
                       "--out " + dir.string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const std::string text = slurp(dir / "summary.json");
  EXPECT_EQ(text.find("null"), std::string::npos) << "no number may be written as null";
  const auto summary = nlohmann::json::parse(text);
  EXPECT_EQ(summary["best_cost"].get<double>(), 1e10);
  EXPECT_EQ(summary["nonfinite_rollouts"].get<int>(), 10);
  // The best point is an evaluated one (the first, all being equal), not the box centre.
  std::stringstream trace(slurp(dir / "trace.csv"));
  std::string header, first;
  std::getline(trace, header);
  std::getline(trace, first);
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
  }(first);
  ASSERT_EQ(cells.size(), 4u + 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(summary["best_theta"][i].get<double>(), std::stod(cells[4 + i])) << i;
  // simulate says the same, and writes the overflowed indices as text, not null.
  const CliRun s = run("simulate --controller smc --params paper-smc --set initial.x=1e308 --json");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_EQ(s.output.find("null"), std::string::npos) << s.output;
  const auto sim = nlohmann::json::parse(s.output);
  EXPECT_EQ(sim["objective"].get<double>(), 1e10);
  EXPECT_TRUE(sim["nonfinite"].get<bool>());
  EXPECT_EQ(sim["indices"]["x"]["ITAE"], "inf");
}

TEST(Tune, EndsWithTheBestCostTheNamedGainsAndWhereItWrote) {
  const auto dir = fresh_dir("ending");
  const CliRun t = run("tune --controller smc --tuner random_search --budget 10 --seed 1 --out " + dir.string() + kShort);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_NE(t.output.find("best cost "), std::string::npos) << t.output;
  for (const auto& name : summary["parameter_names"]) EXPECT_NE(t.output.find(name.get<std::string>() + "="), std::string::npos) << name;
  EXPECT_NE(t.output.find("wrote " + (dir / "summary.json").string() + ", trace.csv"), std::string::npos) << t.output;
}

TEST(Tune, AnExistingRunIsReplacedOnlyWithForce) {
  const auto dir = fresh_dir("existing");
  ASSERT_EQ(run("tune --controller smc --tuner random_search --budget 10 --seed 1 --out " + dir.string() + kShort).exit_code, 0);
  const std::string first = slurp(dir / "summary.json");
  CliRun r = run("tune --controller smc --tuner random_search --budget 10 --seed 2 --out " + dir.string() + kShort);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "summary.json"), first);
  r = run("tune --controller smc --tuner random_search --budget 10 --seed 2 --force --out " + dir.string() + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "summary.json"))["seed"].get<int>(), 2);
  // Nothing but the run's own files is replaced, not even with --force.
  std::ofstream(dir / "notes.txt") << "mine";
  r = run("tune --controller smc --tuner random_search --budget 10 --seed 3 --force --out " + dir.string() + kShort);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("notes.txt"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine");
  // A file in the way of --out.
  r = run("tune --controller smc --tuner random_search --budget 10 --out " + (dir / "notes.txt").string() + kShort);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a directory"), std::string::npos) << r.output;
}

TEST(Tune, RejectsBadInputWithExitCode2) {
  struct Case { std::string args, mention; };
  const Case cases[] = {
      {"tune --tuner nope --budget 10", "nope"},
      {"tune --tuner pso --budget 0", "budget"},
      {"tune --tuner pso --budget -5", "budget"},
      {"tune --tuner pso --budget 10 --bound lambda_x=3:1", "lambda_x"},
      {"tune --tuner pso --budget 10 --bound lambda_q=0:1", "lambda_q"},
      {"tune --tuner pso --budget 10 --controller xyz", "xyz"},
      {"tune --tuner nlopt:LN_BOBYQA --budget 10 --x0 1,2", "--x0 has 2 values; controller smc has 6 parameters"},
      {"tune --tuner nlopt:LN_BOBYQA --budget 10 --x0 1,2,1,5,30,200", "is outside its bounds [0, 150]"},
      {"tune --tuner pso --budget 10 --x0 1,2,1,5,30,60", "tuner 'pso' does not start from a point"},
      {"tune --tuner nlopt:LN_BOBYQA --budget 10 --x0 1,2,x,5,30,60", "--x0"},
      {"tune --tuner pagmo:de --budget 10 --opt variant=11", "variant"},
      {"tune --tuner restart:nlopt:LN_BOBYQA --budget 10 --opt foo=1", "unknown option 'foo'"},
      {"tune --tuner pso --budget 10 --scenario /nonexistent/s.toml", "/nonexistent/s.toml: the scenario file does not exist"},
  };
  for (const Case& c : cases) {
    const auto dir = fresh_dir("bad");
    const CliRun r = run(c.args + " --out " + dir.string() + kShort);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.args;
  }
}

}  // namespace
