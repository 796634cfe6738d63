// The objective wrapper every tuner calls instead of the Objective itself (docs/tuners.md: "The
// objective wrapper — not the tuner — counts evaluations, enforces the budget and the
// bounds, so every tuner is measured the same way").
//
// Rules, identical for all tuners:
// - Budget. Every call of Objective::evaluate or Objective::evaluate_with_gradient costs
//   one evaluation. Once `budget` evaluations are spent, evaluate() and
//   evaluate_with_gradient() return std::nullopt without calling the objective, and
//   evaluate_batch() evaluates only the first remaining() points. That is the hard stop:
//   NLopt's maxeval is soft and Ceres counts iterations, so each tuner adapter turns a
//   refused evaluation into a clean stop (NLopt force_stop, a Ceres cost function that
//   returns false plus an iteration callback), and the Summary says "budget exhausted".
// - Gradients. A gradient evaluation (value + gradient in one call) counts as ONE
//   evaluation against the budget — the budget measures objective calls ("rollouts"), and
//   an autodiff rollout is one rollout — and is counted again, separately, in
//   gradient_evaluations(), so reports can show how many of the calls were the (dearer)
//   gradient kind.
// - Bounds. Every point is projected into the box before it is evaluated: each coordinate
//   is clamped to [lower_i, upper_i], and a NaN coordinate is replaced by the centre of its
//   interval. The trace records the projected point, i.e. what was really evaluated.
// - Trace. One TraceRow per evaluation, in evaluation order (kept and/or streamed). A batch's rows are in
//   population order and all carry the batch's completion time, so the trace does not
//   depend on the thread count. Best-so-far ignores non-finite values.
//
// Not thread-safe: one tuner drives one EvaluationBudget from one thread. Parallelism
// happens inside evaluate_batch (Objective::evaluate_batch with `threads`).
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "tuners/objective.hpp"
#include "tuners/trace.hpp"

namespace auvtune::tuners {

// What a progress observer (the CLI's terminal line) gets.
struct Progress {
  int evaluations = 0;  // spent so far
  int budget = 0;
  double best_so_far = 0.0;  // +inf before the first finite value
  double elapsed_s = 0.0;
  double evaluations_per_s = 0.0;
  double remaining_s = 0.0;  // (budget - evaluations) / rate: an upper estimate, since
                             // a tuner may converge before the budget is spent
  bool finished = false;     // the last call of a run
};
using ProgressCallback = std::function<void(const Progress&)>;

// Checks that `bounds` describe a finite box of `dimension` coordinates with
// lower <= upper; throws std::invalid_argument naming the offending value, e.g.
// "bound 2: lower 5 > upper 1".
void check_bounds(const Bounds& bounds, int dimension);

class EvaluationBudget {
 public:
  // Progress is reported at most every kProgressInterval_s seconds, plus once by finish().
  static constexpr double kProgressInterval_s = 0.1;

  // Throws std::invalid_argument for budget <= 0, threads < 1 or bad bounds (check_bounds).
  // `objective` must outlive this object.
  // `trace_output` says where the rows go (trace.hpp: kept, streamed, or both).
  EvaluationBudget(const Objective& objective, int budget, int threads = 1,
                   ProgressCallback progress = {}, TraceOutput trace_output = {});

  const Objective& objective() const { return objective_; }
  int dimension() const { return dimension_; }
  const Bounds& bounds() const { return bounds_; }
  // Centre of the box, (lower + upper) / 2: the start point of the local tuners.
  Eigen::VectorXd centre() const;

  int budget() const { return budget_; }
  int evaluations_used() const { return used_; }
  int remaining() const { return budget_ - used_; }
  bool exhausted() const { return used_ >= budget_; }
  // True once a tuner asked for more evaluations than the budget allowed (a refused call
  // or a truncated batch): the run ended because of the budget.
  bool refused() const { return refused_; }
  int gradient_evaluations() const { return gradient_evaluations_; }

  // The projection described above.
  Eigen::VectorXd project(const Eigen::VectorXd& theta) const;

  // One evaluation of project(theta); std::nullopt if the budget is spent. Exceptions of
  // the objective propagate (the evaluation is then neither counted nor traced).
  std::optional<double> evaluate(const Eigen::VectorXd& theta);
  // Value and gradient at project(theta) (the gradient is w.r.t. θ at the projected point);
  // std::nullopt if the budget is spent. Throws std::logic_error if the objective has no
  // gradient (tuners check has_gradient() first and throw std::invalid_argument).
  std::optional<double> evaluate_with_gradient(const Eigen::VectorXd& theta,
                                               Eigen::VectorXd* gradient);
  // Evaluates the projections of population[0 .. k-1], k = min(size, remaining()), with one
  // call of Objective::evaluate_batch(..., threads). On return values->size() == k; returns
  // k. If k < population.size(), refused() becomes true.
  // With `abandon_above` (one threshold per point; early abandoning, docs/tuners.md): the
  // objective may return, for point i, a lower bound above abandon_above[i] instead of the
  // value (Objective::evaluate_batch_bounded); such rows are marked TraceRow::lower_bound,
  // counted in abandoned(), and never become the best. A tuner may pass a threshold only if
  // it decides alike for every value above it (and the threshold must not be below the
  // best value seen so far).
  int evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                     const std::vector<double>* abandon_above = nullptr);
  // Evaluations whose value is a lower bound (early abandoning).
  int abandoned() const { return abandoned_; }

  // Best finite value seen and its (projected) point; has_best() is false until then.
  bool has_best() const { return best_theta_.size() > 0; }
  double best_value() const { return best_value_; }
  const Eigen::VectorXd& best_theta() const { return best_theta_; }

  // The rows kept (all of them, unless the TraceOutput said keep = false: then none).
  const std::vector<TraceRow>& trace() const { return trace_; }
  std::vector<TraceRow> take_trace() { return std::move(trace_); }
  // The value of the first evaluation (0 before it): a local method's start cost.
  double first_value() const { return first_value_; }

  // Best-so-far checkpoints, kept without the trace: after evaluation `first`, then after
  // every `every` more, and — read by checkpoint_bests() — after the last one if it falls
  // between two (pagmo's per-generation curve). Call before the first evaluation.
  void set_best_checkpoints(int first, int every);
  std::vector<double> checkpoint_bests() const;

  double elapsed_s() const;
  // Reports final progress (finished = true) if there is an observer. Idempotent.
  void finish();

 private:
  void record(const Eigen::VectorXd& theta, double value, bool gradient, double wall_time_s,
              std::vector<double> parts = {}, bool lower_bound = false);
  void maybe_report_progress(bool finished);

  const Objective& objective_;
  const int dimension_;
  const Bounds bounds_;
  const int budget_;
  const int threads_;
  const bool parts_;  // the objective has parts (Objective::part_names())
  ProgressCallback progress_;
  std::chrono::steady_clock::time_point start_;
  double last_progress_s_ = 0.0;
  bool finished_ = false;

  int used_ = 0;
  int gradient_evaluations_ = 0;
  int abandoned_ = 0;
  bool refused_ = false;
  double best_value_;
  Eigen::VectorXd best_theta_;
  TraceOutput trace_output_;
  std::vector<TraceRow> trace_;
  double first_value_ = 0.0;
  int checkpoint_first_ = 0, checkpoint_every_ = 0, next_checkpoint_ = 0, last_checkpoint_ = 0;
  std::vector<double> checkpoints_;
};

}  // namespace auvtune::tuners
