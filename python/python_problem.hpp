// The problem behind auvtune.Problem: a suite problem (problems/problem.hpp) at one instance
// with scenario overrides, its objective (objectives/auv_objective.hpp, the O(θ) every C++
// tuner minimises) and the checks every point from Python passes first. Knows nothing of
// pybind11: python/module.cpp converts numpy arrays to and from these types.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "closed_loop/indices.hpp"
#include "closed_loop/rollout.hpp"
#include "objectives/auv_objective.hpp"
#include "problems/problem.hpp"

namespace auvtune::python {

class PythonProblem {
 public:
  // `overrides` are scenario assignments "key=value" (the keys of `--set`). Throws
  // std::invalid_argument naming the problem for an unknown id, suite, family, instance or key.
  PythonProblem(const std::string& id, int instance, const std::vector<std::string>& overrides);

  const Problem& problem() const { return problem_; }
  const AuvObjective& objective() const { return *objective_; }
  const std::vector<std::string>& overrides() const { return overrides_; }
  int dimension() const { return problem_.dimension(); }
  // "auvtune.Problem('paper/smc', instance=1)": how every error message names the problem.
  std::string label() const;

  // Throws std::invalid_argument naming the problem and the value unless `x` has
  // dimension() entries, all finite and within the bounds (inclusive). `what` names x in
  // the message ("x", "X[3]").
  void check_point(const double* x, Eigen::Index size, const std::string& what) const;

  // O(θ) of one rollout (AuvObjective::evaluate). Checks x first.
  double evaluate(const Eigen::VectorXd& x) const;
  // O(θ) of each row (AuvObjective::evaluate_batch: SIMD lanes over `threads` threads,
  // each value bit-identical to evaluate(row)). Checks every row before evaluating any.
  std::vector<double> evaluate_batch(const std::vector<Eigen::VectorXd>& rows, int threads) const;
  // The validated cost (docs/indices.md), as `tune` reports it.
  tuners::ValidatedCost validate(const Eigen::VectorXd& x) const;
  // One rollout with its trace (every `trace_every`-th step).
  Indices<double> simulate(const Eigen::VectorXd& x, Trace* trace, int trace_every) const;

 private:
  Problem problem_;
  std::vector<std::string> overrides_;
  std::unique_ptr<AuvObjective> objective_;
};

// The cores of this machine (at least 1): the default thread count of evaluate_batch.
int default_threads();

// Throws std::invalid_argument naming `what` unless 1 <= threads <= 1024.
void check_threads(int threads, const std::string& what);

}  // namespace auvtune::python
