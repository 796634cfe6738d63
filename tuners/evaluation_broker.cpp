#include "tuners/evaluation_broker.hpp"

#include <limits>
#include <stdexcept>

namespace auvtune::tuners {

EvaluationBroker::EvaluationBroker(int members, std::chrono::microseconds max_wait)
    : active_(members), max_wait_(max_wait) {
  if (members < 1) throw std::invalid_argument("EvaluationBroker: members must be >= 1, got " + std::to_string(members));
}

void EvaluationBroker::Member::evaluate(const Objective& objective, const std::vector<Eigen::VectorXd>& points,
                                        std::vector<double>* values, std::vector<std::vector<double>>* parts) {
  activate();
  Request request{&objective, &points, values, parts, nullptr, nullptr, nullptr};
  broker_->submit(&request);
}

void EvaluationBroker::Member::evaluate_bounded(const Objective& objective, const std::vector<Eigen::VectorXd>& points,
                                                const std::vector<double>& abandon_above, std::vector<double>* values,
                                                std::vector<char>* abandoned) {
  activate();
  Request request{&objective, &points, values, nullptr, &abandon_above, abandoned, nullptr};
  broker_->submit(&request);
}

void EvaluationBroker::Member::activate() {
  if (active_) return;
  broker_->change_active(+1);
  active_ = true;
}

void EvaluationBroker::Member::pause() {
  if (!active_) return;
  active_ = false;
  broker_->change_active(-1);
}

void EvaluationBroker::submit(Request* r) {
  if (r->points->empty()) {
    r->values->clear();
    if (r->parts) r->parts->clear();
    if (r->abandoned) r->abandoned->clear();
    return;
  }
  Request& request = *r;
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
  bool bounded = false;  // some request abandons: the batch goes through evaluate_batch_bounded
  for (const Request* r : batch) {
    all.insert(all.end(), r->points->begin(), r->points->end());
    bounded = bounded || r->abandon_above != nullptr;
  }
  std::vector<double> values;
  std::vector<std::vector<double>> parts;
  std::vector<char> abandoned;
  bool ok = true;
  try {
    if (bounded) {
      // Only objectives without parts get thresholds (EvaluationBudget), and a batch's
      // requests share one function: no request of this batch wants parts.
      std::vector<double> thresholds;
      for (const Request* r : batch) {
        if (r->abandon_above) thresholds.insert(thresholds.end(), r->abandon_above->begin(), r->abandon_above->end());
        else thresholds.insert(thresholds.end(), r->points->size(), std::numeric_limits<double>::infinity());
      }
      batch.front()->objective->evaluate_batch_bounded(all, thresholds, &values, &abandoned, 1);
      parts.assign(all.size(), {});
      ok = values.size() == all.size() && abandoned.size() == all.size();
    } else {
      batch.front()->objective->evaluate_batch_parts(all, &values, &parts, 1);
      abandoned.assign(all.size(), 0);
      ok = values.size() == all.size() && parts.size() == all.size();
    }
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    // A point threw (or the objective broke its contract): each request alone, on its own
    // objective, so every client sees what it would have seen without the broker.
    for (Request* r : batch) {
      try {
        if (r->abandon_above) {
          r->objective->evaluate_batch_bounded(*r->points, *r->abandon_above, r->values, r->abandoned, 1);
          continue;
        }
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
    const auto from = static_cast<std::ptrdiff_t>(offset), to = static_cast<std::ptrdiff_t>(offset + n);
    r->values->assign(values.begin() + from, values.begin() + to);
    if (r->parts) r->parts->assign(parts.begin() + from, parts.begin() + to);
    if (r->abandoned) r->abandoned->assign(abandoned.begin() + from, abandoned.begin() + to);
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

void BrokeredObjective::evaluate_batch_bounded(const std::vector<Eigen::VectorXd>& population,
                                               const std::vector<double>& abandon_above, std::vector<double>* values,
                                               std::vector<char>* abandoned, int /*threads*/) const {
  member_->evaluate_bounded(inner_, population, abandon_above, values, abandoned);
}

}  // namespace auvtune::tuners
