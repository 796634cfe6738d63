// The minimal problem a tuner sees (pagmo2's user problem: fitness + bounds).
// tuners/ knows nothing about AUVs: an Objective is a box-bounded map R^n -> R.
#pragma once

#include "support/parallel_for.hpp"

#include <Eigen/Core>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvtune::tuners {

struct Bounds {
  Eigen::VectorXd lower;  // inclusive, same length as upper
  Eigen::VectorXd upper;
};

// Mean and spread of the objective re-evaluated under tiny perturbations of what the
// objective considers "the same problem" (docs/indices.md). Not counted against any budget.
struct ValidatedCost {
  double mean = 0.0;
  double stddev = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::vector<double> values;
};

// Implementations must be const and thread-safe: evaluate() may be called concurrently
// from several OpenMP threads, each with its own workspace.
class Objective {
 public:
  virtual ~Objective() = default;

  virtual int dimension() const = 0;
  virtual Bounds bounds() const = 0;
  // Parameter names, one per dimension (for reports); default p0, p1, ...
  virtual std::vector<std::string> names() const {
    std::vector<std::string> out;
    // (Appending rather than "p" + std::to_string(i): g++ 12 -O2 emits a false -Wrestrict
    // warning, GCC bug 105329, for the latter in every file that includes this header.)
    for (int i = 0; i < dimension(); ++i) out.push_back(std::string("p").append(std::to_string(i)));
    return out;
  }

  // One evaluation. Must return a finite value (a large finite penalty where undefined).
  virtual double evaluate(const Eigen::VectorXd& theta) const = 0;

  // A whole population at once (PSO, random search call this once per iteration).
  // values->size() == population.size() on return. The default loops over evaluate()
  // with OpenMP; implementations may batch across SIMD lanes. The result must not depend
  // on `threads`.
  virtual void evaluate_batch(const std::vector<Eigen::VectorXd>& population,
                              std::vector<double>* values, int threads) const;

  // Early abandoning (opt-in: TunerRunOptions::early_abandoning, docs/tuners.md): like
  // evaluate_batch, but the evaluation of population[i] may stop once its value is known to
  // exceed abandon_above[i]. Then (*values)[i] is a lower bound of the value, strictly above
  // abandon_above[i], and (*abandoned)[i] is 1; a member not abandoned gets exactly
  // evaluate_batch's value. The default abandons nothing.
  virtual void evaluate_batch_bounded(const std::vector<Eigen::VectorXd>& population,
                                      const std::vector<double>& abandon_above, std::vector<double>* values,
                                      std::vector<char>* abandoned, int threads) const {
    evaluate_batch(population, values, threads);
    abandoned->assign(population.size(), 0);
  }

  // Gradient, where the objective can provide one (autodiff or analytic).
  virtual bool has_gradient() const { return false; }
  // Returns the value that the gradient belongs to (which may be of a smoothed surrogate,
  // see the objective's documentation) and writes the gradient.
  virtual double evaluate_with_gradient(const Eigen::VectorXd& theta,
                                        Eigen::VectorXd* gradient) const {
    throw std::logic_error("this objective has no gradient");
  }

  // Optional breakdown of a value into named parts (e.g. the value on each scenario of a
  // mean over scenarios), recorded in the trace beside the value. Empty (the default): none.
  virtual std::vector<std::string> part_names() const { return {}; }
  // The value and, in *parts, one number per part_names() entry, from the same rollouts
  // (no extra cost). Defaults: evaluate() / evaluate_batch() with no parts.
  virtual double evaluate_parts(const Eigen::VectorXd& theta, std::vector<double>* parts) const {
    parts->clear();
    return evaluate(theta);
  }
  virtual void evaluate_batch_parts(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                                    std::vector<std::vector<double>>* parts, int threads) const {
    evaluate_batch(population, values, threads);
    parts->assign(population.size(), {});
  }
  // Both at once (an objective with parts under early abandoning): evaluate_batch_bounded's
  // contract for the values; a member not abandoned gets evaluate_batch_parts' parts, an
  // abandoned one the parts computed before it stopped (exact ones, then perhaps one partial
  // value: fewer or lower than its full parts). The default abandons nothing.
  virtual void evaluate_batch_parts_bounded(const std::vector<Eigen::VectorXd>& population,
                                            const std::vector<double>& abandon_above, std::vector<double>* values,
                                            std::vector<std::vector<double>>* parts, std::vector<char>* abandoned,
                                            int threads) const {
    evaluate_batch_parts(population, values, parts, threads);
    abandoned->assign(population.size(), 0);
  }

  // Validated cost of a point (docs/indices.md), its evaluations spread over `threads`
  // threads (the values do not depend on it); default: the single value, zero spread.
  virtual ValidatedCost validate(const Eigen::VectorXd& theta, int threads) const {
    ValidatedCost v;
    v.mean = v.min = v.max = evaluate(theta);
    v.values = {v.mean};
    return v;
  }
};

// An exception must not leave an OpenMP region (that is std::terminate): each iteration
// catches, and after the loop the exception of the lowest-indexed failing point is
// rethrown, so which exception surfaces does not depend on `threads` either.
inline void Objective::evaluate_batch(const std::vector<Eigen::VectorXd>& population,
                                      std::vector<double>* values, int threads) const {
  values->assign(population.size(), 0.0);
  const int n = static_cast<int>(population.size());
  parallel_for(n, threads, [&](int i) { (*values)[i] = evaluate(population[i]); });
}

}  // namespace auvtune::tuners
