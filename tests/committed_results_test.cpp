// Every committed reference result still re-simulates bit for bit with today's code:
// the reproduction's parameter sets (results/reproduction/sets.csv, params/*.json) give
// their committed ITAE sums, and every finished run of the committed tournament
// (results/compare/runs/**/summary.json) gives its best_cost at its best_theta, and every
// point of the committed front (results/fronts/*/front.csv) its two values; every run of a
// committed suite tournament (results/suite_*/) its best_cost, within the thrust envelope.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <nlohmann/json.hpp>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_multi_objective.hpp"
#include "objectives/auv_objective.hpp"
#include "problems/problem.hpp"
#include "support/atomic_file.hpp"
#include "support/csv.hpp"

namespace auvtune {
namespace {
namespace fs = std::filesystem;

const fs::path kResults = fs::path(AUVTUNE_TEST_SOURCE_DIR) / "results";

Eigen::VectorXd to_vector(const nlohmann::json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

TEST(CommittedResults, ReproductionSetsResimulateToTheirTableRows) {
  const fs::path dir = kResults / "reproduction";
  const CsvTable sets = CsvTable::read(dir / "sets.csv");
  ASSERT_GE(sets.size(), 6u);
  for (std::size_t r = 0; r < sets.size(); ++r) {
    const nlohmann::json p = nlohmann::json::parse(read_file(dir / sets.cell(r, "params_file")));
    const ControllerFamily family = parse_family(sets.cell(r, "controller"));
    const Indices<double> got = simulate(family, Scenario{}, to_vector(p.at("params")));
    EXPECT_EQ(got.objective, sets.number(r, "itae_sum")) << sets.cell(r, "set");
    EXPECT_EQ(got.chattering_samples, sets.number(r, "chattering_samples_N")) << sets.cell(r, "set");
    EXPECT_EQ(got.chattering_stages, sets.number(r, "chattering_stages_N")) << sets.cell(r, "set");
    EXPECT_EQ(got.control_effort_stages, sets.number(r, "control_effort_stages_N2s")) << sets.cell(r, "set");
    EXPECT_EQ(got.peak_abs_tau[0], sets.number(r, "peak_tau_surge_N")) << sets.cell(r, "set");
    EXPECT_EQ(got.peak_abs_tau[1], sets.number(r, "peak_tau_sway_N")) << sets.cell(r, "set");
    EXPECT_EQ(got.peak_abs_tau[2], sets.number(r, "peak_tau_yaw_Nm")) << sets.cell(r, "set");
  }
}

// The disturbed runs (per-channel noise, the default) re-simulate too: seed 1 of every
// level for the Table 3 SMC set.
TEST(CommittedResults, ReproductionRobustnessRunsResimulate) {
  const fs::path dir = kResults / "reproduction";
  const CsvTable runs = CsvTable::read(dir / "robustness_runs.csv");
  const nlohmann::json p = nlohmann::json::parse(read_file(dir / "params" / "paper-smc.json"));
  int checked = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs.cell(r, "set") != "paper-smc" || runs.cell(r, "seed") != "1") continue;
    Scenario s;
    s.disturbance.level = runs.number(r, "level");
    s.disturbance.seed = 1;
    const Indices<double> got = simulate(parse_family("smc"), s, to_vector(p.at("params")));
    EXPECT_EQ(got.objective, runs.number(r, "itae_sum")) << "level " << runs.cell(r, "level");
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

// The thrust-envelope rows (once the committed reproduction has them): each θ re-simulates
// under the envelope it records to its ITAE sum and peaks.
TEST(CommittedResults, ReproductionThrustEnvelopeRowsResimulate) {
  const fs::path dir = kResults / "reproduction";
  if (!fs::exists(dir / "thrust_envelope.csv")) GTEST_SKIP() << "committed reproduction predates the thrust study";
  const CsvTable t = CsvTable::read(dir / "thrust_envelope.csv");
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t r = 0; r < t.size(); ++r) {
    const fs::path source = dir / t.cell(r, "source");
    const nlohmann::json p =
        nlohmann::json::parse(read_file(t.cell(r, "theta") == "retuned" ? source / "summary.json" : source));
    Scenario s;
    s.disturbance.tau_max << t.number(r, "tau_max_surge_N"), t.number(r, "tau_max_sway_N"),
        t.number(r, "tau_max_yaw_Nm");
    const Indices<double> got = simulate(parse_family(t.cell(r, "controller")), s, to_vector(p.at("params")));
    EXPECT_EQ(got.objective, t.number(r, "itae_sum")) << t.cell(r, "row");
    EXPECT_EQ(got.peak_abs_tau[1], t.number(r, "peak_tau_sway_N")) << t.cell(r, "row");
  }
}

TEST(CommittedResults, TournamentRunsResimulateToTheirBestCost) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(kResults / "compare" / "runs")) {
    if (e.path().filename() != "summary.json") continue;
    const nlohmann::json j = nlohmann::json::parse(read_file(e.path()));
    Scenario scenario;
    scenario.horizon_s = j.at("horizon_s").get<double>();
    scenario.step_s = j.at("step_s").get<double>();
    const ControllerFamily family = parse_family(j.at("controller").get<std::string>());
    const Indices<double> got = simulate(family, scenario, to_vector(j.at("best_theta")));
    EXPECT_EQ(got.objective, j.at("best_cost").get<double>()) << e.path();
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

// The committed suite tournaments (results/suite_<suite>/problems/<p>/instance-<k>/runs):
// every finished run's best θ gives its best_cost on its (problem, instance), and — traced
// sample by sample on each of the instance's scenarios — never applies more than the
// problem's thrust envelope.
TEST(CommittedResults, SuiteTournamentRunsResimulateAndStayInTheEnvelope) {
  int checked = 0;
  for (const auto& suite : fs::directory_iterator(kResults)) {
    if (suite.path().filename().string().rfind("suite_", 0) != 0) continue;
    for (const auto& e : fs::recursive_directory_iterator(suite.path() / "problems")) {
      if (e.path().filename() != "summary.json") continue;
      const nlohmann::json j = nlohmann::json::parse(read_file(e.path()));
      const Problem p = make_problem(j.at("problem").get<std::string>(), j.at("instance").get<int>());
      ASSERT_EQ(j.at("horizon_s").get<double>(), p.scenario.horizon_s) << e.path();
      const AuvObjective objective(p.family, p.scenario, {}, p.objective);
      const Eigen::VectorXd theta = to_vector(j.at("best_theta"));
      EXPECT_EQ(objective.evaluate(theta), j.at("best_cost").get<double>()) << e.path();
      // A set problem (robust) is checked on each of its K scenarios.
      const std::vector<Scenario> scenarios =
          p.objective.scenario_set.empty() ? std::vector<Scenario>{p.scenario} : p.objective.scenario_set;
      for (const Scenario& scenario : scenarios) {
        const Vec3<double> limit = scenario.disturbance.tau_max;  // 0: unlimited (the paper suite)
        Trace trace;
        simulate(p.family, scenario, theta, &trace, 1);
        double peak = 0.0;
        for (const TraceRow& row : trace)
          for (int c = 0; c < 3; ++c) {
            if (limit[c] > 0.0) {
              EXPECT_LE(std::abs(row.tau[c]), limit[c]) << e.path() << " t = " << row.t_s;
            }
            peak = std::max(peak, std::abs(row.tau[c]));
          }
        EXPECT_GT(peak, 0.0) << e.path();
      }
      ++checked;
    }
  }
  if (checked == 0) GTEST_SKIP() << "no committed suite tournament";
  EXPECT_GE(checked, 100);
}

// The committed reference values (suites/<suite>_reference.csv) are the best *known*
// values: no committed run of a suite tournament — nor, for `paper` instance 1 (the nominal
// problem, bit for bit), of the plain tournament in results/compare — is below its f_ref,
// and a row that names a committed run (scripts/reference_from_runs.py) re-simulates that
// run's best θ on the row's (problem, instance) to f_ref exactly.
TEST(CommittedResults, ReferenceValuesAreTheBestKnownAndTheNamedRunsResimulate) {
  const fs::path root = fs::path(AUVTUNE_TEST_SOURCE_DIR);
  std::map<std::pair<std::string, int>, double> f_ref;
  int named = 0;
  for (const auto& e : fs::directory_iterator(root / "suites")) {
    const std::string name = e.path().filename().string();
    if (name.size() < 14 || name.substr(name.size() - 14) != "_reference.csv") continue;
    const CsvTable rows = CsvTable::read(e.path());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (!rows.cell(r, "overrides").empty()) continue;
      const std::string id = rows.cell(r, "problem");
      const int instance = static_cast<int>(rows.number(r, "instance"));
      EXPECT_TRUE(f_ref.emplace(std::make_pair(id, instance), rows.number(r, "f_ref")).second)
          << e.path() << ": two rows for " << id << " instance " << instance;
      const std::string how = rows.cell(r, "tuner");
      const std::size_t at = how.find("results/");
      if (at == std::string::npos) continue;
      const std::string dir = how.substr(at, how.find(':', at) - at);
      const nlohmann::json j = nlohmann::json::parse(read_file(root / dir / "summary.json"));
      const Problem p = make_problem(id, instance);
      const AuvObjective objective(p.family, p.scenario, {}, p.objective);
      EXPECT_EQ(objective.evaluate(to_vector(j.at("best_theta"))), rows.number(r, "f_ref")) << e.path() << " " << dir;
      ++named;
    }
  }
  ASSERT_FALSE(f_ref.empty());
  EXPECT_GE(named, 4);
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(kResults)) {
    const std::string path = e.path().string();
    if (e.path().filename() != "summary.json" ||
        (path.find("/runs/") == std::string::npos && path.find("/reference_runs/") == std::string::npos))
      continue;
    const nlohmann::json j = nlohmann::json::parse(read_file(e.path()));
    if (!j.contains("best_cost") || !j.contains("controller")) continue;
    std::pair<std::string, int> key;
    if (j.contains("problem")) key = {j.at("problem").get<std::string>(), j.at("instance").get<int>()};
    else if (path.find("/results/compare/") != std::string::npos) key = {"paper/" + j.at("controller").get<std::string>(), 1};
    else continue;
    const auto it = f_ref.find(key);
    if (it == f_ref.end()) continue;
    EXPECT_GE(j.at("best_cost").get<double>(), it->second) << e.path() << ": a committed run below f_ref";
    ++compared;
  }
  EXPECT_GE(compared, 400);
}

// Each committed front run (auvtune front, nominal scenario): every front point and every
// mark re-simulates to the values written, bit for bit.
TEST(CommittedResults, FrontPointsAndMarksResimulate) {
  int runs = 0;
  for (const auto& e : fs::directory_iterator(kResults / "fronts")) {
    if (!e.is_directory()) continue;
    ++runs;
    const nlohmann::json s = nlohmann::json::parse(read_file(e.path() / "summary.json"));
    ASSERT_EQ(s.at("scenario"), "paper") << e.path();
    const ControllerFamily family = parse_family(s.at("controller").get<std::string>());
    const std::string pair = s.at("objectives").at("pair").get<std::string>();
    const std::vector<std::string> columns = s.at("objectives").at("names").get<std::vector<std::string>>();
    const std::vector<std::string> names = s.at("parameter_names").get<std::vector<std::string>>();
    const CsvTable front = CsvTable::read(e.path() / "front.csv");
    ASSERT_EQ(front.size(), s.at("front_size").get<std::size_t>()) << e.path();
    const AuvMultiObjective objective(family, {Scenario{}}, pair);
    for (std::size_t r = 0; r < front.size(); ++r) {
      Eigen::VectorXd theta(static_cast<Eigen::Index>(names.size()));
      for (std::size_t i = 0; i < names.size(); ++i) theta[static_cast<Eigen::Index>(i)] = front.number(r, names[i]);
      const Eigen::VectorXd v = objective.evaluate(theta);
      EXPECT_EQ(v[0], front.number(r, columns[0])) << e.path() << " row " << r;
      EXPECT_EQ(v[1], front.number(r, columns[1])) << e.path() << " row " << r;
    }
    for (const nlohmann::json& m : s.at("marks")) {
      const AuvMultiObjective on_same(parse_family(m.at("controller").get<std::string>()), {Scenario{}}, pair);
      const Eigen::VectorXd v = on_same.evaluate(to_vector(m.at("params")));
      EXPECT_EQ(v[0], m.at("values").at(columns[0]).get<double>()) << m.at("set");
      EXPECT_EQ(v[1], m.at("values").at(columns[1]).get<double>()) << m.at("set");
    }
  }
  EXPECT_GE(runs, 1);
}

}  // namespace
}  // namespace auvtune
