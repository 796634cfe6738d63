// A vector-valued problem the multi-objective tuners see: a box-bounded map ℝⁿ → ℝᵐ,
// m ≥ 2 objectives, every one minimised (pagmo2's multi-objective user problem: fitness
// vector + bounds). tuners/ knows nothing about AUVs; the vehicle's bi-objective problems
// are objectives/auv_multi_objective.hpp.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "support/parallel_for.hpp"
#include "tuners/objective.hpp"

namespace auvtune::tuners {

// Implementations must be const and thread-safe: evaluate() may be called concurrently from
// several threads.
class MultiObjective {
 public:
  virtual ~MultiObjective() = default;

  virtual int dimension() const = 0;
  // m, the length of every value vector; >= 2.
  virtual int objective_count() const = 0;
  virtual Bounds bounds() const = 0;
  // Parameter names, one per dimension; default p0, p1, ...
  virtual std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (int i = 0; i < dimension(); ++i) out.push_back(std::string("p").append(std::to_string(i)));
    return out;
  }
  // Objective names, one per objective (CSV columns); default f0, f1, ...
  virtual std::vector<std::string> objective_names() const {
    std::vector<std::string> out;
    for (int i = 0; i < objective_count(); ++i) out.push_back(std::string("f").append(std::to_string(i)));
    return out;
  }

  // One evaluation: objective_count() values, each finite (a large finite penalty where
  // undefined), all from the same evaluation of θ.
  virtual Eigen::VectorXd evaluate(const Eigen::VectorXd& theta) const = 0;

  // A whole population at once; values->size() == population.size() on return, and
  // (*values)[i] bit-identical to evaluate(population[i]) whatever `threads` is. The default
  // loops over evaluate() on `threads` threads (support/parallel_for.hpp); implementations
  // may batch across SIMD lanes.
  virtual void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<Eigen::VectorXd>* values,
                              int threads) const {
    values->assign(population.size(), Eigen::VectorXd());
    parallel_for(static_cast<int>(population.size()), threads,
                 [&](int i) { (*values)[static_cast<std::size_t>(i)] = evaluate(population[static_cast<std::size_t>(i)]); });
  }
};

}  // namespace auvtune::tuners
