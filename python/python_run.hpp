// The run behind auvtune.Run: an optimiser written in Python, measured exactly as a C++
// tuner is. The evaluations go through tuners::EvaluationBudget (the wrapper every tuner
// calls: counts, best-so-far, the trace), and close() writes the same run directory as
// `auvtune tune --out` with the same writers (experiments/tuning_run.hpp: summary.json with
// its run key, trace.csv), so `auvtune compare --include DIR` can rank it beside the tuners.
//
// Rules (docs/python.md):
// - A point must be valid for the problem (PythonProblem::check_point): no projection,
//   an invalid point is an error and costs nothing.
// - The budget is hard: a call that would go past it evaluates nothing and throws
//   BudgetExhausted; a batch is evaluated whole or not at all.
// - One "iteration" (Summary::iteration_best_cost) is one call: the best-so-far after each
//   __call__ or evaluate_batch.
// - Calls come with the GIL released, so two Python threads may call one run at once: they
//   are serialised (a mutex), the trace stays in call order.
// - The summary's termination reason is "budget exhausted" if the budget was spent or a
//   call was refused, "converged" (the optimiser stopped by itself) otherwise.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/tuning_run.hpp"
#include "python/python_problem.hpp"
#include "tuners/evaluation_budget.hpp"

namespace auvtune::python {

// auvtune.BudgetExhausted (a RuntimeError in Python).
class BudgetExhausted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  int budget = 0;
  std::filesystem::path out_dir;
  std::string algorithm;  // the run's "tuner" name in summary.json and compare's tables
  std::uint64_t seed = 0;
  int threads = 1;        // of evaluate_batch (results do not depend on it)
  bool validate = true;   // the validated cost of the best point, at close()
  bool force = false;     // replace a run already in out_dir
};

class PythonRun {
 public:
  // Throws std::invalid_argument for budget < 1, a bad algorithm name (empty, characters
  // other than letters, digits and _ : . -, or the name of one of auvtune's tuners), bad
  // threads, an out_dir that is a file or not empty (without force), or (with force) one
  // that holds anything but a run.
  PythonRun(std::shared_ptr<const PythonProblem> problem, RunOptions options);

  const PythonProblem& problem() const { return *problem_; }
  const RunOptions& options() const { return options_; }
  int evaluations() const { return budget_->evaluations_used(); }
  int remaining() const { return budget_->remaining(); }
  bool closed() const { return closed_; }
  bool has_best() const { return budget_->has_best(); }
  double best_value() const { return budget_->best_value(); }
  const Eigen::VectorXd& best_x() const { return budget_->best_theta(); }
  const std::vector<tuners::TraceRow>& trace() const;

  // One evaluation; throws BudgetExhausted past the budget, std::invalid_argument for a bad x.
  double evaluate(const Eigen::VectorXd& x);
  // All rows or none (BudgetExhausted if they do not fit in what remains).
  std::vector<double> evaluate_batch(const std::vector<Eigen::VectorXd>& rows);

  // Ends the run: builds the Summary (validating the best point if asked) and, if `write`,
  // writes out_dir (staged, all at once). Returns summary.json's content. A second close()
  // returns the same text. Throws std::runtime_error if nothing was evaluated.
  std::string close(bool write);

 private:
  void check_open() const;
  void after_call();

  std::mutex mutex_;  // evaluate, evaluate_batch and close, one at a time
  std::shared_ptr<const PythonProblem> problem_;
  RunOptions options_;
  std::unique_ptr<tuners::EvaluationBudget> budget_;
  bool refused_ = false;
  bool closed_ = false;
  double initial_cost_ = 0.0;
  bool has_initial_ = false;
  std::vector<double> iteration_best_;
  std::vector<tuners::TraceRow> final_trace_;
  std::string summary_json_;
};

// The tuning request a run's files describe (what summary.json and its run key record).
TuningRequest request_of(const PythonProblem& problem, const RunOptions& options);

}  // namespace auvtune::python
