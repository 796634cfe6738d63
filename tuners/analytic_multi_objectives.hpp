// Analytic bi-objective test problems with known fronts — the multi-objective tuners'
// sanity checks (tests), nothing AUV about them.
//
//   ZDT1 (Zitzler, Deb, Thiele 2000), θ ∈ [0, 1]ⁿ, n >= 2:
//     f1 = θ_1,   g = 1 + 9/(n − 1) Σ_{i≥2} θ_i,   f2 = g · (1 − √(f1/g))
//   Pareto front: g = 1 (θ_2 = … = θ_n = 0), f2 = 1 − √f1, f1 ∈ [0, 1]; every point of the
//   box has f2 ≥ 1 − √f1. With scales (1, 1) and reference point (1, 1) the front's
//   hypervolume is ∫₀¹ √f1 df1 = 2/3, so no finite set of points exceeds it.
//
// calls() and batch_calls() count evaluate() calls and evaluate_batch() calls (atomic, so
// the objective stays const and thread-safe), for checking the budget wrapper's count and
// which algorithms use the batch path.
#pragma once

#include <atomic>
#include <cmath>

#include "tuners/multi_objective.hpp"

namespace auvtune::tuners {

class Zdt1 : public MultiObjective {
 public:
  explicit Zdt1(int dimension) : n_(dimension) {}

  int dimension() const override { return n_; }
  int objective_count() const override { return 2; }
  Bounds bounds() const override { return {Eigen::VectorXd::Zero(n_), Eigen::VectorXd::Ones(n_)}; }
  long calls() const { return calls_.load(); }
  long batch_calls() const { return batch_calls_.load(); }

  // The known front's hypervolume against scales (1, 1) and reference point (1, 1).
  static constexpr double kFrontHypervolume = 2.0 / 3.0;

  Eigen::VectorXd evaluate(const Eigen::VectorXd& theta) const override {
    ++calls_;
    double sum = 0.0;
    for (int i = 1; i < n_; ++i) sum += theta[i];
    const double f1 = theta[0];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(n_ - 1);
    return Eigen::Vector2d(f1, g * (1.0 - std::sqrt(f1 / g)));
  }

  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<Eigen::VectorXd>* values,
                      int threads) const override {
    ++batch_calls_;
    MultiObjective::evaluate_batch(population, values, threads);
  }

 private:
  int n_;
  mutable std::atomic<long> calls_{0};
  mutable std::atomic<long> batch_calls_{0};
};

}  // namespace auvtune::tuners
