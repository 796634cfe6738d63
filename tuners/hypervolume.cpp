#include "tuners/hypervolume.hpp"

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

}  // namespace auvtune::tuners
