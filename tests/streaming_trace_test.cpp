// Traces that stream to disk instead of growing in memory: the evaluation budget's sink,
// the tuning run's TraceRecorder (trace.csv, best_so_far.csv), the streamed file writer,
// and `simulate --trace`. Each streamed result must equal the one kept in memory.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "cli_runner.hpp"
#include "closed_loop/controller_family.hpp"
#include "experiments/indices_io.hpp"
#include "experiments/trace_recorder.hpp"
#include "experiments/tuning_run.hpp"
#include "support/atomic_file.hpp"
#include "support/csv.hpp"
#include "tuners/analytic_objectives.hpp"
#include "tuners/evaluation_budget.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune {
namespace {

namespace fs = std::filesystem;
using tuners::AnalyticObjective;
using tuners::TraceRow;

const fs::path kScratch = testing::scratch_dir("streaming_trace");

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The trace CSV without its wall-time column (the only column that differs between two
// runs of the same seed).
std::string without_wall_time(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    out += line.substr(0, a) + line.substr(b) + "\n";
  }
  return out;
}

TEST(StreamingTrace, BudgetSinkSeesExactlyTheRowsItWouldKeep) {
  const AnalyticObjective f(AnalyticObjective::Kind::kRastrigin, Eigen::Vector3d(0.5, -1.0, 2.0), -5.0, 5.0, false);
  tuners::TunerRunOptions kept, streamed;
  kept.budget = streamed.budget = 300;
  kept.seed = streamed.seed = 7;
  std::vector<TraceRow> rows;
  streamed.trace_output.keep = false;
  streamed.trace_output.sink = [&rows](const TraceRow& r) { rows.push_back(r); };
  for (const std::string tuner : {"pso", "random_search", "nlopt:LN_NELDERMEAD", "pagmo:de", "restart:nlopt:LN_BOBYQA"}) {
    SCOPED_TRACE(tuner);
    rows.clear();
    const tuners::Summary a = tuners::run_tuner(tuner, f, kept, {});
    const tuners::Summary b = tuners::run_tuner(tuner, f, streamed, {});
    EXPECT_TRUE(b.trace.empty());
    ASSERT_EQ(rows.size(), a.trace.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].eval, a.trace[i].eval);
      EXPECT_EQ(rows[i].value, a.trace[i].value);
      EXPECT_EQ(rows[i].best_so_far, a.trace[i].best_so_far);
      EXPECT_EQ(rows[i].theta, a.trace[i].theta);
    }
    // What the tuners used to read from the kept trace: the start cost and the curve.
    EXPECT_EQ(b.initial_cost, a.initial_cost);
    EXPECT_EQ(b.iteration_best_cost, a.iteration_best_cost);
    EXPECT_EQ(b.best_cost, a.best_cost);
  }
}

TEST(StreamingTrace, CheckpointBestsFollowTheGenerations) {
  const AnalyticObjective f(AnalyticObjective::Kind::kSphere, Eigen::Vector2d(1.0, -2.0), -5.0, 5.0, false);
  tuners::EvaluationBudget budget(f, 23);
  budget.set_best_checkpoints(5, 4);  // after 5, 9, 13, 17, 21 and the last, 23
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 23; ++i) points.push_back(Eigen::Vector2d(4.0 - 0.15 * i, 0.1 * (i % 3)));
  std::vector<double> values;
  budget.evaluate_batch(points, &values);
  const std::vector<TraceRow>& t = budget.trace();
  const std::vector<double> expected = {t[4].best_so_far, t[8].best_so_far, t[12].best_so_far,
                                        t[16].best_so_far, t[20].best_so_far, t[22].best_so_far};
  EXPECT_EQ(budget.checkpoint_bests(), expected);
}

TEST(StreamingTrace, RecorderFilesEqualTheKeptTrace) {
  TuningRequest r;
  r.family = parse_family("smc");
  r.scenario.horizon_s = 1.0;
  r.tuner = "random_search";
  r.budget = 120;
  r.seed = 3;
  r.validate = false;
  const tuners::Summary kept = run_tuning(r);
  const fs::path dir = kScratch / "recorder";
  fs::create_directories(dir);
  TraceRecorder recorder(dir, 6, /*best_so_far_csv=*/true);
  const tuners::Summary streamed = run_tuning(r, {}, &recorder);
  recorder.close();
  EXPECT_TRUE(streamed.trace.empty());
  EXPECT_EQ(recorder.rows(), kept.evaluations_used);
  std::ostringstream expected;
  tuners::write_trace_csv(expected, kept.trace);
  EXPECT_EQ(without_wall_time(slurp(dir / "trace.csv")), without_wall_time(expected.str()));
  // best_so_far.csv: the rows that improve the best, and the last row.
  const CsvTable best = CsvTable::read(dir / "best_so_far.csv");
  double last = std::numeric_limits<double>::infinity();
  std::vector<int> evals;
  for (std::size_t i = 0; i < kept.trace.size(); ++i)
    if (kept.trace[i].best_so_far < last || i + 1 == kept.trace.size()) {
      evals.push_back(kept.trace[i].eval);
      last = kept.trace[i].best_so_far;
    }
  ASSERT_EQ(best.size(), evals.size());
  for (std::size_t i = 0; i < evals.size(); ++i) EXPECT_EQ(best.number(i, "eval"), evals[i]);
  // No temporaries left beside the files.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos);
}

TEST(StreamingTrace, FileWriterIsAllOrNothing) {
  const fs::path path = kScratch / "writer" / "f.csv";
  {
    AtomicFileWriter w(path);
    w.write(std::string(200000, 'a'));  // more than one buffer: some of it is on disk already
    EXPECT_FALSE(fs::exists(path));
  }  // destroyed without commit: neither the file nor a temporary
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(path.parent_path()));
  {
    AtomicFileWriter w(path);
    w.write("x\n");
    w.write(std::string(100000, 'b'));
    w.commit();
  }
  EXPECT_EQ(slurp(path), "x\n" + std::string(100000, 'b'));
  if (fs::exists("/dev/full")) {
    AtomicFileWriter w("/dev/full");  // written through, and the failure says why
    try {
      w.write(std::string(1 << 17, 'c'));
      w.commit();
      ADD_FAILURE() << "writing to /dev/full succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
    }
  }
}

TEST(StreamingTrace, SimulateStreamsTheSameTraceToAFileAndToStdout) {
  const fs::path file = kScratch / "simulate" / "trace.csv";
  fs::create_directories(file.parent_path());
  const auto a = testing::run("simulate --controller fsmc --params centre --set horizon=3 --trace-every 7 --trace " +
                              file.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  // In memory: the same rollout through simulate() with a kept trace.
  Scenario s;
  s.horizon_s = 3.0;
  const ControllerFamily fsmc = parse_family("fsmc");
  const ParameterSpec spec = parameter_spec(fsmc, s);
  Eigen::VectorXd centre(spec.dimension());
  for (int i = 0; i < spec.dimension(); ++i) centre[i] = 0.5 * (spec.lower[i] + spec.upper[i]);
  Trace trace;
  simulate(fsmc, s, centre, &trace, 7);
  EXPECT_EQ(slurp(file), trace_to_csv(trace));
  const auto b = testing::run_shell("(" + std::string(AUVTUNE_BINARY) +
                                    " simulate --controller fsmc --params centre --set horizon=3 --trace-every 7 "
                                    "--trace - 2>/dev/null)");
  ASSERT_EQ(b.exit_code, 0);
  EXPECT_EQ(b.output, trace_to_csv(trace));
}

}  // namespace
}  // namespace auvtune
