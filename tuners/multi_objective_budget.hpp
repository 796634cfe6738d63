// The wrapper every multi-objective tuner calls instead of the MultiObjective itself: the
// same rules as the single-objective EvaluationBudget (tuners/evaluation_budget.hpp), for
// vector values.
//
// - Budget. Every θ evaluated costs one evaluation. Once `budget` are spent, evaluate()
//   returns std::nullopt without calling the objective and evaluate_batch() evaluates only
//   the first remaining() points (refused() becomes true): the tuner adapter turns that into
//   a stop, so a run spends the budget exactly, never more.
// - Bounds. Every point is clamped into the box before it is evaluated (a NaN coordinate goes
//   to the interval centre); the trace records the projected point.
// - Front. Every evaluated point is offered to the non-dominated set of everything evaluated
//   so far (tuners/non_dominated_set.hpp), and its hypervolume (tuners/hypervolume.hpp) is
//   recomputed whenever that set changes. The set only gains dominated area, so the exact
//   hypervolume never decreases; the computed one of a changed set can differ from the exact
//   by rounding, so the value kept is max(computed, previous) and the number of times the
//   previous value was kept is counted (rounding_holds()).
// - Trace. One row per evaluation, in evaluation order (a batch's rows in population order,
//   all with the batch's completion time): θ, the values, and the hypervolume and front
//   size after it. Kept and/or streamed (MultiObjectiveTraceOutput).
//
// Not thread-safe: one tuner drives one budget from one thread; parallelism happens inside
// MultiObjective::evaluate_batch.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "tuners/hypervolume.hpp"
#include "tuners/multi_objective.hpp"
#include "tuners/non_dominated_set.hpp"

namespace auvtune::tuners {

struct MultiObjectiveTraceRow {
  int eval = 0;              // 1-based
  double wall_time_s = 0.0;  // since the budget was created
  Eigen::VectorXd values;    // what the objective returned
  double hypervolume = 0.0;  // of the non-dominated set of rows 1..eval
  int front_size = 0;        // its size
  Eigen::VectorXd theta;     // the point evaluated (projected into the box)
};
using MultiObjectiveTraceSink = std::function<void(const MultiObjectiveTraceRow&)>;
struct MultiObjectiveTraceOutput {
  MultiObjectiveTraceSink sink;
  bool keep = true;  // into the summary's trace
};

// What a progress observer gets (at most every kProgressInterval_s seconds, plus a final call).
struct MultiObjectiveProgress {
  int evaluations = 0;
  int budget = 0;
  double hypervolume = 0.0;
  int front_size = 0;
  double elapsed_s = 0.0;
  double evaluations_per_s = 0.0;
  double remaining_s = 0.0;
  bool finished = false;
};
using MultiObjectiveProgressCallback = std::function<void(const MultiObjectiveProgress&)>;

// One point of the convergence curve.
struct HypervolumeSample {
  int evaluations = 0;
  double hypervolume = 0.0;
  int front_size = 0;
};

class MultiObjectiveBudget {
 public:
  static constexpr double kProgressInterval_s = 0.1;

  // Throws std::invalid_argument for budget <= 0, threads < 1, bad bounds (check_bounds), an
  // objective with fewer than 2 objectives, or a reference of another length or invalid.
  // `objective` must outlive this object.
  MultiObjectiveBudget(const MultiObjective& objective, int budget, int threads, HypervolumeReference reference,
                       MultiObjectiveProgressCallback progress = {}, MultiObjectiveTraceOutput trace_output = {});

  const MultiObjective& objective() const { return objective_; }
  int dimension() const { return dimension_; }
  int objective_count() const { return objectives_; }
  const Bounds& bounds() const { return bounds_; }
  const HypervolumeReference& reference() const { return reference_; }
  int budget() const { return budget_; }
  int evaluations_used() const { return used_; }
  int remaining() const { return budget_ - used_; }
  bool exhausted() const { return used_ >= budget_; }
  bool refused() const { return refused_; }

  Eigen::VectorXd project(const Eigen::VectorXd& theta) const;

  // One evaluation of project(theta); std::nullopt once the budget is spent. The objective's
  // exceptions propagate (the evaluation is then neither counted nor traced).
  std::optional<Eigen::VectorXd> evaluate(const Eigen::VectorXd& theta);
  // The projections of population[0 .. k−1], k = min(size, remaining()), in one
  // MultiObjective::evaluate_batch call; values->size() == k; returns k.
  int evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<Eigen::VectorXd>* values);

  const NonDominatedSet& front() const { return front_; }
  double hypervolume() const { return hypervolume_; }
  int rounding_holds() const { return rounding_holds_; }

  // Samples of the curve after evaluation `first`, then after every `every` more (a
  // generation), and — read by hypervolume_curve() — after the last one if it falls between
  // two. Call before the first evaluation.
  void set_checkpoints(int first, int every);
  std::vector<HypervolumeSample> hypervolume_curve() const;

  const std::vector<MultiObjectiveTraceRow>& trace() const { return trace_; }
  std::vector<MultiObjectiveTraceRow> take_trace() { return std::move(trace_); }

  double elapsed_s() const;
  // Final progress report (finished = true); idempotent.
  void finish();

 private:
  void record(const Eigen::VectorXd& theta, const Eigen::VectorXd& values, double wall_time_s);
  void check_values(const Eigen::VectorXd& values) const;
  void maybe_report_progress(bool finished);

  const MultiObjective& objective_;
  const int dimension_;
  const int objectives_;
  const Bounds bounds_;
  const int budget_;
  const int threads_;
  const HypervolumeReference reference_;
  MultiObjectiveProgressCallback progress_;
  MultiObjectiveTraceOutput trace_output_;
  std::chrono::steady_clock::time_point start_;
  double last_progress_s_ = 0.0;
  bool finished_ = false;

  int used_ = 0;
  bool refused_ = false;
  NonDominatedSet front_;
  double hypervolume_ = 0.0;
  int rounding_holds_ = 0;
  std::vector<MultiObjectiveTraceRow> trace_;
  int checkpoint_first_ = 0, checkpoint_every_ = 0, next_checkpoint_ = 0, last_checkpoint_ = 0;
  std::vector<HypervolumeSample> checkpoints_;
};

}  // namespace auvtune::tuners
