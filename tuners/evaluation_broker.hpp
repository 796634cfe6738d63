// Packs the evaluations of concurrent tuning runs into shared batched calls.
//
// A sequential tuner (Nelder–Mead, BOBYQA, CMA-ES as pagmo runs it, ...) asks for one point
// at a time, so on its own it runs at the speed of the scalar rollout. Several such runs on
// one objective, each in its own thread, each blocked on its pending point, together have
// enough points to fill the SIMD lanes of Objective::evaluate_batch. The broker collects
// what the runs of a group ask for and evaluates it in one evaluate_batch_parts call.
//
// Exactness. Every value an objective returns from evaluate_batch must be bit-identical to
// evaluate() of that point alone, whatever else is in the batch (objective.hpp; the AUV
// objective's batched rollout guarantees it). So a run gets exactly the values it would get
// alone: which points share a batch changes the speed, never a result.
//
// Dispatch. A batch goes out as soon as every member of the group that is not paused has a
// request pending (the last one to ask evaluates the batch in its own thread). A member
// pauses while it works outside the broker for a while — validating its result, a gradient
// evaluation, writing its files — and is active again at its next request; a member whose
// thread ends leaves for good. As a safety net, a waiting member that has waited
// `max_wait` sends what is pending without the others.
//
// Precondition: every client submits to an objective that evaluates the same function (the
// group's runs share controller family, scenario and objective; only bounds or the tuner
// differ). A batch is evaluated with the objective of one of its requests.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <vector>

#include "tuners/objective.hpp"

namespace auvtune::tuners {

class EvaluationBroker {
 public:
  // `members`: how many threads share the broker, each through one Member.
  explicit EvaluationBroker(int members, std::chrono::microseconds max_wait = std::chrono::milliseconds(50));
  EvaluationBroker(const EvaluationBroker&) = delete;
  EvaluationBroker& operator=(const EvaluationBroker&) = delete;

  // One run's seat in the group, used by that run's thread only. Active from the start
  // (the group's first batch waits for every member); leaves when destroyed.
  class Member {
   public:
    explicit Member(EvaluationBroker* broker) : broker_(broker) {}
    ~Member() { pause(); }
    Member(const Member&) = delete;
    Member& operator=(const Member&) = delete;

    // Evaluates `points` with `objective` (as objective.evaluate_batch_parts would) together
    // with the pending requests of the other members; blocks until done. `parts` may be
    // null. An exception of a point is rethrown to the member that asked for it, as its own
    // objective would have thrown it. Makes a paused member active again.
    void evaluate(const Objective& objective, const std::vector<Eigen::VectorXd>& points, std::vector<double>* values,
                  std::vector<std::vector<double>>* parts);
    // The same with early abandoning (Objective::evaluate_batch_bounded): one threshold per
    // point; the batch it shares then gives the others' points a threshold of +inf.
    void evaluate_bounded(const Objective& objective, const std::vector<Eigen::VectorXd>& points,
                          const std::vector<double>& abandon_above, std::vector<double>* values,
                          std::vector<char>* abandoned);
    // Work outside the broker follows: the others do not wait for this member until its
    // next evaluate().
    void pause();

   private:
    void activate();  // a paused member is counted again (its next request is due)
    EvaluationBroker* broker_;
    bool active_ = true;
  };

  struct Statistics {
    std::int64_t batches = 0;    // evaluate_batch_parts calls made
    std::int64_t points = 0;     // points evaluated in them
    std::int64_t timed_out = 0;  // batches sent because a member waited max_wait
  };
  Statistics statistics() const;

 private:
  struct Request {
    const Objective* objective;
    const std::vector<Eigen::VectorXd>* points;
    std::vector<double>* values;
    std::vector<std::vector<double>>* parts;
    const std::vector<double>* abandon_above;  // early abandoning: thresholds, or null
    std::vector<char>* abandoned;              // with abandon_above: which values are bounds
    std::exception_ptr error;
    bool taken = false, done = false;
  };
  void submit(Request* request);
  void change_active(int delta);
  static void run_batch(const std::vector<Request*>& batch);

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Request*> pending_;
  int active_;
  std::chrono::microseconds max_wait_;
  Statistics statistics_;
};

// An objective whose point evaluations go through a broker member; everything else
// (bounds, names) is the wrapped objective's own, and what runs outside the broker
// (gradients, validation) pauses the member first.
class BrokeredObjective : public Objective {
 public:
  BrokeredObjective(const Objective& inner, EvaluationBroker::Member* member) : inner_(inner), member_(member) {}

  int dimension() const override { return inner_.dimension(); }
  Bounds bounds() const override { return inner_.bounds(); }
  std::vector<std::string> names() const override { return inner_.names(); }
  std::vector<std::string> part_names() const override { return inner_.part_names(); }
  bool has_gradient() const override { return inner_.has_gradient(); }
  double evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const override {
    member_->pause();
    return inner_.evaluate_with_gradient(theta, gradient);
  }
  ValidatedCost validate(const Eigen::VectorXd& theta, int threads) const override {
    member_->pause();
    return inner_.validate(theta, threads);
  }

  double evaluate(const Eigen::VectorXd& theta) const override;
  double evaluate_parts(const Eigen::VectorXd& theta, std::vector<double>* parts) const override;
  // `threads` is the group's business: the broker evaluates on the calling thread.
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override;
  void evaluate_batch_parts(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                            std::vector<std::vector<double>>* parts, int threads) const override;
  void evaluate_batch_bounded(const std::vector<Eigen::VectorXd>& population, const std::vector<double>& abandon_above,
                              std::vector<double>* values, std::vector<char>* abandoned, int threads) const override;

 private:
  const Objective& inner_;
  EvaluationBroker::Member* member_;
};

}  // namespace auvtune::tuners
