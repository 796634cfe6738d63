#include "tuners/non_dominated_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace auvtune::tuners {

bool dominates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("dominates: value vectors of length " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()));
  bool strictly = false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) strictly = true;
  }
  return strictly;
}

bool NonDominatedSet::insert(int eval, const Eigen::VectorXd& theta, const Eigen::VectorXd& values) {
  if (!values.allFinite()) return false;
  for (const FrontPoint& m : members_)
    if (m.values == values || dominates(m.values, values)) return false;
  members_.erase(std::remove_if(members_.begin(), members_.end(),
                                [&](const FrontPoint& m) { return dominates(values, m.values); }),
                 members_.end());
  members_.push_back({eval, theta, values});
  return true;
}

std::vector<FrontPoint> NonDominatedSet::sorted() const {
  std::vector<FrontPoint> out = members_;
  std::sort(out.begin(), out.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return std::lexicographical_compare(a.values.begin(), a.values.end(), b.values.begin(), b.values.end());
  });
  return out;
}

std::vector<Eigen::VectorXd> NonDominatedSet::values() const {
  std::vector<Eigen::VectorXd> out;
  out.reserve(members_.size());
  for (const FrontPoint& m : members_) out.push_back(m.values);
  return out;
}

std::vector<std::size_t> non_dominated_indices(const std::vector<Eigen::VectorXd>& values) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!values[i].allFinite()) continue;
    bool keep = true;
    for (std::size_t j = 0; j < values.size() && keep; ++j) {
      if (j == i || !values[j].allFinite()) continue;
      if (dominates(values[j], values[i]) || (j < i && values[j] == values[i])) keep = false;
    }
    if (keep) out.push_back(i);
  }
  return out;
}

}  // namespace auvtune::tuners
