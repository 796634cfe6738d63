#include "tuners/multi_objective_budget.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tuners/evaluation_budget.hpp"

namespace auvtune::tuners {

MultiObjectiveBudget::MultiObjectiveBudget(const MultiObjective& objective, int budget, int threads,
                                           HypervolumeReference reference, MultiObjectiveProgressCallback progress,
                                           MultiObjectiveTraceOutput trace_output)
    : objective_(objective),
      dimension_(objective.dimension()),
      objectives_(objective.objective_count()),
      bounds_(objective.bounds()),
      budget_(budget),
      threads_(threads),
      reference_(std::move(reference)),
      progress_(std::move(progress)),
      trace_output_(std::move(trace_output)),
      start_(std::chrono::steady_clock::now()) {
  if (budget <= 0) throw std::invalid_argument("budget must be > 0, got " + std::to_string(budget));
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  if (objectives_ < 2)
    throw std::invalid_argument("a multi-objective problem needs >= 2 objectives, got " + std::to_string(objectives_));
  check_bounds(bounds_, dimension_);
  std::string why;
  if (!reference_.IsValid(&why)) throw std::invalid_argument(why);
  if (reference_.scale.size() != objectives_)
    throw std::invalid_argument("the hypervolume reference has " + std::to_string(reference_.scale.size()) +
                                " values, the problem " + std::to_string(objectives_) + " objectives");
  if (trace_output_.keep) trace_.reserve(static_cast<std::size_t>(std::min(budget, 1 << 16)));
}

Eigen::VectorXd MultiObjectiveBudget::project(const Eigen::VectorXd& theta) const {
  if (theta.size() != dimension_)
    throw std::invalid_argument("point has " + std::to_string(theta.size()) + " coordinates, objective dimension is " +
                                std::to_string(dimension_));
  Eigen::VectorXd out(dimension_);
  for (int i = 0; i < dimension_; ++i) {
    const double lo = bounds_.lower[i], hi = bounds_.upper[i], x = theta[i];
    out[i] = std::isnan(x) ? 0.5 * (lo + hi) : (x < lo ? lo : (x > hi ? hi : x));
  }
  return out;
}

double MultiObjectiveBudget::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void MultiObjectiveBudget::check_values(const Eigen::VectorXd& values) const {
  if (values.size() != objectives_)
    throw std::logic_error("MultiObjective returned " + std::to_string(values.size()) + " values for " +
                           std::to_string(objectives_) + " objectives");
}

std::optional<Eigen::VectorXd> MultiObjectiveBudget::evaluate(const Eigen::VectorXd& theta) {
  if (exhausted()) {
    refused_ = true;
    return std::nullopt;
  }
  const Eigen::VectorXd x = project(theta);
  Eigen::VectorXd values = objective_.evaluate(x);
  check_values(values);
  ++used_;
  record(x, values, elapsed_s());
  maybe_report_progress(false);
  return values;
}

int MultiObjectiveBudget::evaluate_batch(const std::vector<Eigen::VectorXd>& population,
                                         std::vector<Eigen::VectorXd>* values) {
  const int k = std::min(static_cast<int>(population.size()), remaining());
  if (k < static_cast<int>(population.size())) refused_ = true;
  values->clear();
  if (k == 0) return 0;
  std::vector<Eigen::VectorXd> projected;
  projected.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) projected.push_back(project(population[static_cast<std::size_t>(i)]));
  objective_.evaluate_batch(projected, values, threads_);
  if (static_cast<int>(values->size()) != k)
    throw std::logic_error("MultiObjective::evaluate_batch returned " + std::to_string(values->size()) +
                           " value vectors for " + std::to_string(k) + " points");
  for (const Eigen::VectorXd& v : *values) check_values(v);
  const double t = elapsed_s();
  for (int i = 0; i < k; ++i) {
    ++used_;
    record(projected[static_cast<std::size_t>(i)], (*values)[static_cast<std::size_t>(i)], t);
  }
  maybe_report_progress(false);
  return k;
}

void MultiObjectiveBudget::record(const Eigen::VectorXd& theta, const Eigen::VectorXd& values, double wall_time_s) {
  if (front_.insert(used_, theta, values)) {
    const double computed = tuners::hypervolume(front_.values(), reference_);
    if (computed < hypervolume_) ++rounding_holds_;  // rounding only: see the header
    hypervolume_ = std::max(computed, hypervolume_);
  }
  if (checkpoint_every_ > 0 && used_ == next_checkpoint_) {
    checkpoints_.push_back({used_, hypervolume_, static_cast<int>(front_.size())});
    last_checkpoint_ = used_;
    next_checkpoint_ += checkpoint_every_;
  }
  if (!trace_output_.keep && !trace_output_.sink) return;
  MultiObjectiveTraceRow row;
  row.eval = used_;
  row.wall_time_s = wall_time_s;
  row.values = values;
  row.hypervolume = hypervolume_;
  row.front_size = static_cast<int>(front_.size());
  row.theta = theta;
  if (trace_output_.sink) trace_output_.sink(row);
  if (trace_output_.keep) trace_.push_back(std::move(row));
}

void MultiObjectiveBudget::set_checkpoints(int first, int every) {
  if (used_ != 0) throw std::logic_error("MultiObjectiveBudget::set_checkpoints after the first evaluation");
  checkpoint_first_ = first;
  checkpoint_every_ = first > 0 && every > 0 ? every : 0;
  next_checkpoint_ = first;
  checkpoints_.clear();
}

std::vector<HypervolumeSample> MultiObjectiveBudget::hypervolume_curve() const {
  std::vector<HypervolumeSample> out = checkpoints_;
  if (used_ > 0 && (checkpoint_every_ == 0 || used_ > last_checkpoint_))
    out.push_back({used_, hypervolume_, static_cast<int>(front_.size())});
  return out;
}

void MultiObjectiveBudget::maybe_report_progress(bool finished) {
  if (!progress_) return;
  const double now = elapsed_s();
  if (!finished && now - last_progress_s_ < kProgressInterval_s) return;
  last_progress_s_ = now;
  MultiObjectiveProgress p;
  p.evaluations = used_;
  p.budget = budget_;
  p.hypervolume = hypervolume_;
  p.front_size = static_cast<int>(front_.size());
  p.elapsed_s = now;
  p.evaluations_per_s = now > 0.0 ? used_ / now : 0.0;
  p.remaining_s = p.evaluations_per_s > 0.0 ? (budget_ - used_) / p.evaluations_per_s : 0.0;
  p.finished = finished;
  progress_(p);
}

void MultiObjectiveBudget::finish() {
  if (finished_) return;
  finished_ = true;
  maybe_report_progress(true);
}

}  // namespace auvtune::tuners
