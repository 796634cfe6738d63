// Pareto dominance (minimisation) and the non-dominated set of everything evaluated so far
// (docs/tuners.md section 6, docs/glossary.md).
//
//   a dominates b  ⇔  a_i ≤ b_i for every objective i and a_j < b_j for at least one j   (T8)
//
// The non-dominated set of points P is { p ∈ P : no q ∈ P dominates p }. Points with equal
// values (neither dominates the other) are one point for this set: the one evaluated first
// is kept, later copies are not added, so each value vector appears once.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace auvtune::tuners {

// (T8). Both vectors must have the same length.
bool dominates(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// One member: the evaluation it came from (1-based, as TraceRow::eval), where, and its values.
struct FrontPoint {
  int eval = 0;
  Eigen::VectorXd theta;
  Eigen::VectorXd values;
};

class NonDominatedSet {
 public:
  // Offers a point. It is added if no member dominates it or has exactly its values; the
  // members it dominates are removed. Returns whether the set changed. A point with a
  // non-finite value is never added.
  bool insert(int eval, const Eigen::VectorXd& theta, const Eigen::VectorXd& values);

  // The members sorted by their values, lexicographically (first objective first); for two
  // objectives that is ascending in the first and descending in the second.
  std::vector<FrontPoint> sorted() const;
  const std::vector<FrontPoint>& members() const { return members_; }  // in no particular order
  std::vector<Eigen::VectorXd> values() const;
  std::size_t size() const { return members_.size(); }
  bool empty() const { return members_.empty(); }

 private:
  std::vector<FrontPoint> members_;
};

// The indices (into `values`, ascending) of the non-dominated points of `values`, with the
// same rule for equal values (the lowest index is kept). O(n²): for tests and small sets.
std::vector<std::size_t> non_dominated_indices(const std::vector<Eigen::VectorXd>& values);

}  // namespace auvtune::tuners
