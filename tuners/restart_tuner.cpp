#include "tuners/restart_tuner.hpp"

#include <stdexcept>

#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {

namespace {

// The start points in order (restart_start_points() and run_restarts() share it).
class StartPoints {
 public:
  StartPoints(const Bounds& bounds, std::uint64_t seed, Eigen::VectorXd first)
      : bounds_(bounds), rng_(derive_seed(seed, 0)), first_(std::move(first)) {}

  Eigen::VectorXd next() {
    if (count_++ == 0) return first_;
    Eigen::VectorXd x(bounds_.lower.size());
    for (Eigen::Index d = 0; d < x.size(); ++d) x[d] = rng_.uniform(bounds_.lower[d], bounds_.upper[d]);
    return x;
  }

 private:
  const Bounds& bounds_;
  UniformRng rng_;
  Eigen::VectorXd first_;
  int count_ = 0;
};

// The Objective a local run sees: every call goes to the restart run's EvaluationBudget
// (counted, clamped, traced there). The local run's own EvaluationBudget is never larger
// than what is left of the outer one, so the outer budget never refuses; if it did, that
// would be a bug, reported as std::logic_error. Used by one tuner from one thread, like the
// EvaluationBudget it forwards to (population parallelism happens inside evaluate_batch).
class ForwardingObjective : public Objective {
 public:
  explicit ForwardingObjective(EvaluationBudget* budget) : budget_(budget) {}

  int dimension() const override { return budget_->dimension(); }
  Bounds bounds() const override { return budget_->bounds(); }
  std::vector<std::string> names() const override { return budget_->objective().names(); }

  double evaluate(const Eigen::VectorXd& theta) const override {
    const std::optional<double> value = budget_->evaluate(theta);
    if (!value) throw std::logic_error("restart: a local run exceeded the restart run's budget");
    return *value;
  }
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override {
    if (budget_->evaluate_batch(population, values) < static_cast<int>(population.size()))
      throw std::logic_error("restart: a local run exceeded the restart run's budget");
  }
  bool has_gradient() const override { return budget_->objective().has_gradient(); }
  double evaluate_with_gradient(const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) const override {
    const std::optional<double> value = budget_->evaluate_with_gradient(theta, gradient);
    if (!value) throw std::logic_error("restart: a local run exceeded the restart run's budget");
    return *value;
  }
  // Not counted and not traced; the local runs do not validate (validate = false).
  ValidatedCost validate(const Eigen::VectorXd& theta, int threads) const override {
    return budget_->objective().validate(theta, threads);
  }

 private:
  EvaluationBudget* budget_;
};

}  // namespace

std::vector<Eigen::VectorXd> restart_start_points(const Bounds& bounds, std::uint64_t seed, int count,
                                                  const std::optional<Eigen::VectorXd>& x0) {
  StartPoints points(bounds, seed, x0 ? *x0 : Eigen::VectorXd(0.5 * (bounds.lower + bounds.upper)));
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < count; ++i) out.push_back(points.next());
  return out;
}

Summary run_restarts(const Objective& objective, const TunerRunOptions& run, const std::string& local_name,
                     const TunerRunFunction& local, const OptionMap& options) {
  detail::require_valid(run, "run options");
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);
  StartPoints starts(budget.bounds(), run.seed, detail::start_point(budget, run));
  const ForwardingObjective forwarding(&budget);

  TerminationReason reason = TerminationReason::kBudgetExhausted;
  double initial_cost = 0.0;
  std::vector<double> run_bests;
  std::string last_message;
  while (!budget.exhausted()) {
    TunerRunOptions local_run;
    local_run.budget = budget.remaining();
    local_run.seed = derive_seed(run.seed, run_bests.size() + 1);
    local_run.threads = run.threads;
    local_run.validate = false;
    local_run.trace_output.keep = false;  // the rows are this budget's (kept or streamed as `run` says)
    local_run.x0 = starts.next();
    const int before = budget.evaluations_used();
    const Summary s = local(forwarding, local_run, options);
    if (run_bests.empty()) initial_cost = s.initial_cost;
    run_bests.push_back(budget.best_value());
    last_message = s.message;
    if (budget.evaluations_used() == before) {  // cannot happen with the registered tuners
      reason = TerminationReason::kSolverFailure;
      break;
    }
  }
  const std::string message = std::to_string(run_bests.size()) + " run(s) of " + local_name +
                              " from restart start points; the last: " + last_message;
  return detail::finish_summary(budget, run, "restart:" + local_name, reason, message, initial_cost,
                                std::move(run_bests));
}

std::vector<TunerEntry> restart_tuner_entries(const std::vector<TunerEntry>& tuners) {
  std::vector<TunerEntry> out;
  for (const TunerEntry& e : tuners) {
    if (!e.info.local) continue;
    const std::string local_name = e.info.name;
    const std::string name = "restart:" + local_name;
    // The local tuner reads the options; its errors say whose they are.
    auto check = [name, local_name, check_local = e.check_options](const OptionMap& m) {
      try {
        check_local(m);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument("tuner " + name + " (its options are " + local_name + "'s): " + error.what());
      }
    };
    TunerInfo info{name,
                   "restarts of " + local_name +
                       " until the budget is spent: first from x0 (default the box centre), then from uniform "
                       "random points (--opt: those of " +
                       local_name + ")",
                   e.info.uses_gradient, true, true, false};
    out.push_back({std::move(info), check,
                   [check, local_name, run_local = e.run](const Objective& f, const TunerRunOptions& run,
                                                          const OptionMap& m) {
                     check(m);
                     return run_restarts(f, run, local_name, run_local, m);
                   }});
  }
  return out;
}

}  // namespace auvtune::tuners
