#include "tuners/evaluation_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace auvtune::tuners {

namespace {


}  // namespace

void check_bounds(const Bounds& bounds, int dimension) {
  if (dimension <= 0)
    throw std::invalid_argument("objective dimension must be > 0, got " +
                                std::to_string(dimension));
  if (bounds.lower.size() != dimension || bounds.upper.size() != dimension)
    throw std::invalid_argument("bounds have " + std::to_string(bounds.lower.size()) +
                                " lower and " + std::to_string(bounds.upper.size()) +
                                " upper values for dimension " + std::to_string(dimension));
  for (int i = 0; i < dimension; ++i) {
    const double lo = bounds.lower[i], hi = bounds.upper[i];
    if (!std::isfinite(lo))
      throw std::invalid_argument("bound " + std::to_string(i) + ": lower " + format_double(lo) +
                                  " is not finite");
    if (!std::isfinite(hi))
      throw std::invalid_argument("bound " + std::to_string(i) + ": upper " + format_double(hi) +
                                  " is not finite");
    if (lo > hi)
      throw std::invalid_argument("bound " + std::to_string(i) + ": lower " + format_double(lo) +
                                  " > upper " + format_double(hi));
  }
}

EvaluationBudget::EvaluationBudget(const Objective& objective, int budget, int threads,
                                   ProgressCallback progress, TraceOutput trace_output)
    : objective_(objective),
      dimension_(objective.dimension()),
      bounds_(objective.bounds()),
      budget_(budget),
      threads_(threads),
      parts_(!objective.part_names().empty()),
      progress_(std::move(progress)),
      start_(std::chrono::steady_clock::now()),
      best_value_(std::numeric_limits<double>::infinity()),
      trace_output_(std::move(trace_output)) {
  if (budget <= 0) throw std::invalid_argument("budget must be > 0, got " + std::to_string(budget));
  if (threads < 1)
    throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  check_bounds(bounds_, dimension_);
  if (trace_output_.keep)
    trace_.reserve(static_cast<size_t>(std::min(budget, 1 << 16)));  // a huge budget may stop early
}

Eigen::VectorXd EvaluationBudget::centre() const { return 0.5 * (bounds_.lower + bounds_.upper); }

Eigen::VectorXd EvaluationBudget::project(const Eigen::VectorXd& theta) const {
  if (theta.size() != dimension_)
    throw std::invalid_argument("point has " + std::to_string(theta.size()) +
                                " coordinates, objective dimension is " +
                                std::to_string(dimension_));
  Eigen::VectorXd out(dimension_);
  for (int i = 0; i < dimension_; ++i) {
    const double lo = bounds_.lower[i], hi = bounds_.upper[i];
    const double x = theta[i];
    out[i] = std::isnan(x) ? 0.5 * (lo + hi) : (x < lo ? lo : (x > hi ? hi : x));
  }
  return out;
}

double EvaluationBudget::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::optional<double> EvaluationBudget::evaluate(const Eigen::VectorXd& theta) {
  if (exhausted()) {
    refused_ = true;
    return std::nullopt;
  }
  Eigen::VectorXd x = project(theta);
  std::vector<double> parts;
  const double value = parts_ ? objective_.evaluate_parts(x, &parts) : objective_.evaluate(x);
  ++used_;
  record(x, value, /*gradient=*/false, elapsed_s(), std::move(parts));
  maybe_report_progress(false);
  return value;
}

std::optional<double> EvaluationBudget::evaluate_with_gradient(const Eigen::VectorXd& theta,
                                                               Eigen::VectorXd* gradient) {
  if (!objective_.has_gradient())
    throw std::logic_error(
        "EvaluationBudget::evaluate_with_gradient: the objective has no gradient");
  if (exhausted()) {
    refused_ = true;
    return std::nullopt;
  }
  Eigen::VectorXd x = project(theta);
  gradient->resize(dimension_);
  const double value = objective_.evaluate_with_gradient(x, gradient);
  if (gradient->size() != dimension_)
    throw std::logic_error("objective returned a gradient of size " +
                           std::to_string(gradient->size()) + " for dimension " +
                           std::to_string(dimension_));
  ++used_;
  ++gradient_evaluations_;
  record(x, value, /*gradient=*/true, elapsed_s());
  maybe_report_progress(false);
  return value;
}

int EvaluationBudget::evaluate_batch(const std::vector<Eigen::VectorXd>& population,
                                     std::vector<double>* values, const std::vector<double>* abandon_above) {
  if (abandon_above != nullptr && abandon_above->size() != population.size())
    throw std::logic_error("EvaluationBudget::evaluate_batch: " + std::to_string(abandon_above->size()) +
                           " thresholds for " + std::to_string(population.size()) + " points");
  const int k = std::min(static_cast<int>(population.size()), remaining());
  if (k < static_cast<int>(population.size())) refused_ = true;
  values->clear();
  if (k == 0) return 0;
  std::vector<Eigen::VectorXd> projected;
  projected.reserve(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) projected.push_back(project(population[static_cast<size_t>(i)]));
  std::vector<std::vector<double>> parts;
  std::vector<char> abandoned;
  if (parts_ && abandon_above != nullptr) {
    const std::vector<double> thresholds(abandon_above->begin(), abandon_above->begin() + k);
    objective_.evaluate_batch_parts_bounded(projected, thresholds, values, &parts, &abandoned, threads_);
  } else if (parts_) {
    objective_.evaluate_batch_parts(projected, values, &parts, threads_);
  } else if (abandon_above != nullptr) {
    const std::vector<double> thresholds(abandon_above->begin(), abandon_above->begin() + k);
    objective_.evaluate_batch_bounded(projected, thresholds, values, &abandoned, threads_);
  } else {
    objective_.evaluate_batch(projected, values, threads_);
  }
  if (static_cast<int>(values->size()) != k)
    throw std::logic_error("Objective::evaluate_batch returned " + std::to_string(values->size()) +
                           " values for " + std::to_string(k) + " points");
  const double t = elapsed_s();
  for (int i = 0; i < k; ++i) {
    ++used_;
    const bool lower_bound = !abandoned.empty() && abandoned[static_cast<size_t>(i)] != 0;
    if (lower_bound) {
      ++abandoned_;
      // What the tuner relies on: the bound is above its threshold, so it decides alike.
      if (!((*values)[static_cast<size_t>(i)] > (*abandon_above)[static_cast<size_t>(i)]))
        throw std::logic_error("Objective::evaluate_batch_bounded abandoned point " + std::to_string(i) +
                               " with a bound not above its threshold");
    }
    record(projected[static_cast<size_t>(i)], (*values)[static_cast<size_t>(i)], false, t,
           parts_ && i < static_cast<int>(parts.size()) ? std::move(parts[static_cast<size_t>(i)]) : std::vector<double>{},
           lower_bound);
  }
  maybe_report_progress(false);
  return k;
}

void EvaluationBudget::record(const Eigen::VectorXd& theta, double value, bool gradient,
                              double wall_time_s, std::vector<double> parts, bool lower_bound) {
  // A lower bound is never a best point: its threshold was at least some value seen before
  // (PSO: the particle's best; random search: the run's best), and the bound is above it.
  if (lower_bound && value <= best_value_)
    throw std::logic_error("EvaluationBudget: an abandoned evaluation's bound " + format_double(value) +
                           " is not above the best so far " + format_double(best_value_));
  if (!lower_bound && std::isfinite(value) && value < best_value_) {
    best_value_ = value;
    best_theta_ = theta;
  }
  if (used_ == 1) first_value_ = value;
  if (checkpoint_every_ > 0 && used_ == next_checkpoint_) {
    checkpoints_.push_back(best_value_);
    last_checkpoint_ = used_;
    next_checkpoint_ += checkpoint_every_;
  }
  if (!trace_output_.keep && !trace_output_.sink) return;
  TraceRow row;
  row.eval = used_;
  row.wall_time_s = wall_time_s;
  row.value = value;
  row.best_so_far = best_value_;
  row.gradient = gradient;
  row.theta = theta;
  row.parts = std::move(parts);
  row.lower_bound = lower_bound;
  if (trace_output_.sink) trace_output_.sink(row);
  if (trace_output_.keep) trace_.push_back(std::move(row));
}

void EvaluationBudget::set_best_checkpoints(int first, int every) {
  if (used_ != 0) throw std::logic_error("EvaluationBudget::set_best_checkpoints after the first evaluation");
  checkpoint_first_ = first;
  checkpoint_every_ = first > 0 && every > 0 ? every : 0;
  next_checkpoint_ = first;
  checkpoints_.clear();
}

std::vector<double> EvaluationBudget::checkpoint_bests() const {
  std::vector<double> out = checkpoints_;
  if (checkpoint_every_ > 0 && used_ >= checkpoint_first_ && used_ > last_checkpoint_) out.push_back(best_value_);
  return out;
}

void EvaluationBudget::maybe_report_progress(bool finished) {
  if (!progress_) return;
  const double now = elapsed_s();
  if (!finished && now - last_progress_s_ < kProgressInterval_s) return;
  last_progress_s_ = now;
  Progress p;
  p.evaluations = used_;
  p.budget = budget_;
  p.best_so_far = best_value_;
  p.elapsed_s = now;
  p.evaluations_per_s = now > 0.0 ? used_ / now : 0.0;
  p.remaining_s = p.evaluations_per_s > 0.0 ? (budget_ - used_) / p.evaluations_per_s : 0.0;
  p.finished = finished;
  progress_(p);
}

void EvaluationBudget::finish() {
  if (finished_) return;
  finished_ = true;
  maybe_report_progress(true);
}

}  // namespace auvtune::tuners
