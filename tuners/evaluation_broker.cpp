#include "tuners/evaluation_broker.hpp"

#include <stdexcept>

namespace auvtune::tuners {

EvaluationBroker::EvaluationBroker(int members, std::chrono::microseconds max_wait)
    : active_(members), max_wait_(max_wait) {
  if (members < 1) throw std::invalid_argument("EvaluationBroker: members must be >= 1, got " + std::to_string(members));
}

void EvaluationBroker::Member::evaluate(const Objective& objective, const std::vector<Eigen::VectorXd>& points,
                                        std::vector<double>* values, std::vector<std::vector<double>>* parts) {
  if (!active_) {
    broker_->change_active(+1);
    active_ = true;
  }
  broker_->evaluate(objective, points, values, parts);
}

void EvaluationBroker::Member::pause() {
  if (!active_) return;
  active_ = false;
  broker_->change_active(-1);
}

void EvaluationBroker::evaluate(const Objective& objective, const std::vector<Eigen::VectorXd>& points,
                                std::vector<double>* values, std::vector<std::vector<double>>* parts) {
  if (points.empty()) {
    values->clear();
    if (parts) parts->clear();
    return;
  }
  Request request{&objective, &points, values, parts, nullptr};
  std::unique_lock<std::mutex> lock(mutex_);
  pending_.push_back(&request);
  bool waited_out = false;
  while (!request.done) {
    if (!request.taken && (static_cast<int>(pending_.size()) >= active_ || waited_out)) {
      std::vector<Request*> batch;
      batch.swap(pending_);
      for (Request* r : batch) {
        r->taken = true;
        statistics_.points += static_cast<std::int64_t>(r->points->size());
      }
      ++statistics_.batches;
      if (static_cast<int>(batch.size()) < active_) ++statistics_.timed_out;
      lock.unlock();
      run_batch(batch);
      lock.lock();
      for (Request* r : batch) r->done = true;
      changed_.notify_all();
      continue;
    }
    if (request.taken) {
      changed_.wait(lock);  // another client is evaluating it
      continue;
    }
    waited_out = changed_.wait_for(lock, max_wait_) == std::cv_status::timeout;
  }
  lock.unlock();
  if (request.error) std::rethrow_exception(request.error);
}

void EvaluationBroker::change_active(int delta) {
  std::lock_guard<std::mutex> lock(mutex_);
  active_ += delta;
  changed_.notify_all();  // after a pause, a waiter may now be the last one a batch waited for
}

EvaluationBroker::Statistics EvaluationBroker::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return statistics_;
}

void EvaluationBroker::run_batch(const std::vector<Request*>& batch) {
  std::vector<Eigen::VectorXd> all;
  for (const Request* r : batch) all.insert(all.end(), r->points->begin(), r->points->end());
  std::vector<double> values;
  std::vector<std::vector<double>> parts;
  bool ok = true;
  try {
    batch.front()->objective->evaluate_batch_parts(all, &values, &parts, 1);
    ok = values.size() == all.size() && parts.size() == all.size();
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    // A point threw (or the objective broke its contract): each request alone, on its own
    // objective, so every client sees what it would have seen without the broker.
    for (Request* r : batch) {
      try {
        std::vector<std::vector<double>> own_parts;
        r->objective->evaluate_batch_parts(*r->points, r->values, &own_parts, 1);
        if (r->parts) *r->parts = std::move(own_parts);
      } catch (...) {
        r->error = std::current_exception();
      }
    }
    return;
  }
  std::size_t offset = 0;
  for (Request* r : batch) {
    const std::size_t n = r->points->size();
    r->values->assign(values.begin() + static_cast<std::ptrdiff_t>(offset),
                      values.begin() + static_cast<std::ptrdiff_t>(offset + n));
    if (r->parts)
      r->parts->assign(parts.begin() + static_cast<std::ptrdiff_t>(offset),
                       parts.begin() + static_cast<std::ptrdiff_t>(offset + n));
    offset += n;
  }
}

double BrokeredObjective::evaluate(const Eigen::VectorXd& theta) const {
  const std::vector<Eigen::VectorXd> points{theta};
  std::vector<double> values;
  member_->evaluate(inner_, points, &values, nullptr);
  return values.at(0);
}

double BrokeredObjective::evaluate_parts(const Eigen::VectorXd& theta, std::vector<double>* parts) const {
  const std::vector<Eigen::VectorXd> points{theta};
  std::vector<double> values;
  std::vector<std::vector<double>> all_parts;
  member_->evaluate(inner_, points, &values, &all_parts);
  *parts = all_parts.at(0);
  return values.at(0);
}

void BrokeredObjective::evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                                       int /*threads*/) const {
  member_->evaluate(inner_, population, values, nullptr);
}

void BrokeredObjective::evaluate_batch_parts(const std::vector<Eigen::VectorXd>& population,
                                             std::vector<double>* values, std::vector<std::vector<double>>* parts,
                                             int /*threads*/) const {
  member_->evaluate(inner_, population, values, parts);
}

}  // namespace auvtune::tuners
