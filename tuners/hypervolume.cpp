#include "tuners/hypervolume.hpp"

#include <pagmo/types.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include <cmath>
#include <stdexcept>

#include "support/format.hpp"

namespace auvtune::tuners {

bool HypervolumeReference::IsValid(std::string* why) const {
  if (scale.size() < 2 || point.size() != scale.size()) {
    *why = "the hypervolume reference needs one scale and one reference value per objective (>= 2), got " +
           std::to_string(scale.size()) + " scales and " + std::to_string(point.size()) + " reference values";
    return false;
  }
  for (Eigen::Index i = 0; i < scale.size(); ++i) {
    if (!(std::isfinite(scale[i]) && scale[i] > 0.0)) {
      *why = "hypervolume scale " + std::to_string(i) + " must be finite and > 0, got " + format_double(scale[i]);
      return false;
    }
    if (!(std::isfinite(point[i]) && point[i] > 0.0)) {
      *why = "hypervolume reference point " + std::to_string(i) + " must be finite and > 0, got " +
             format_double(point[i]);
      return false;
    }
  }
  return true;
}

double hypervolume(const std::vector<Eigen::VectorXd>& points, const HypervolumeReference& reference) {
  std::string why;
  if (!reference.IsValid(&why)) throw std::invalid_argument(why);
  const Eigen::Index m = reference.scale.size();
  std::vector<pagmo::vector_double> inside;
  for (const Eigen::VectorXd& p : points) {
    if (p.size() != m)
      throw std::invalid_argument("hypervolume: a point has " + std::to_string(p.size()) + " values, the reference " +
                                  std::to_string(m));
    pagmo::vector_double scaled(static_cast<std::size_t>(m));
    bool dominates_reference = true;
    for (Eigen::Index i = 0; i < m; ++i) {
      scaled[static_cast<std::size_t>(i)] = p[i] / reference.scale[i];
      if (!(scaled[static_cast<std::size_t>(i)] < reference.point[i])) dominates_reference = false;
    }
    if (dominates_reference) inside.push_back(std::move(scaled));
  }
  if (inside.empty()) return 0.0;
  const pagmo::hypervolume hv(inside, /*verify=*/true);
  return hv.compute(pagmo::vector_double(reference.point.data(), reference.point.data() + m));
}

}  // namespace auvtune::tuners
