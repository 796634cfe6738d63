// The hypervolume of a set of points in objective space (minimisation), after dividing each
// objective by a stated scale, against a stated reference point (docs/tuners.md section 6):
//
//   HV(P) = λ( ∪_{p ∈ P'} [p_1/z_1, r_1] × … × [p_m/z_m, r_m] ),
//   P' = { p ∈ P : p_i/z_i < r_i for every i }                                      (T9)
//
// λ the Lebesgue measure (an area for two objectives), z the scales (> 0, in the
// objectives' units), r the reference point in scaled units. Points that do not strictly
// dominate r add nothing and are left out (pagmo refuses them). Computed by pagmo2's
// pagmo::hypervolume (exact; for two objectives its sweep algorithm), in the pagmo plugin
// (tuners/pagmo_plugin.hpp; defined in pagmo_hypervolume.cpp). HV never decreases
// when points are added, and depends on the non-dominated points of P only.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace auvtune::tuners {

struct HypervolumeReference {
  Eigen::VectorXd scale;  // z_i > 0, finite, in the objectives' units
  Eigen::VectorXd point;  // r_i > 0, finite, in scaled units (objective_i / z_i)

  // Both of the same length m >= 2, every entry finite and > 0.
  bool IsValid(std::string* why) const;
  // The reference point in the objectives' own units: r_i · z_i.
  Eigen::VectorXd point_in_units() const { return point.cwiseProduct(scale); }
};

// (T9). Every point must have reference.scale.size() values. Throws std::invalid_argument for
// an invalid reference or a point of the wrong length.
double hypervolume(const std::vector<Eigen::VectorXd>& points, const HypervolumeReference& reference);

}  // namespace auvtune::tuners
