// hypervolume() (tuners/hypervolume.hpp) by pagmo's exact algorithms: in the pagmo plugin
// (tuners/pagmo_plugin.hpp).
#include "tuners/hypervolume.hpp"

#include <pagmo/types.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include <stdexcept>

namespace auvtune::tuners {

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
