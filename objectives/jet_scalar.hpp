// ceres::Jet as a scalar of the model and the controllers: the one place that tells the
// Ceres-free lower layers (plant/scalar_math.hpp) that a Jet is a dual number. Include it
// before instantiating a rollout, a law or a model function with a Jet.
#pragma once

#include <ceres/jet.h>

#include "plant/scalar_math.hpp"

namespace auvtune {

template <typename T, int N>
struct IsJet<ceres::Jet<T, N>> : std::true_type {};

}  // namespace auvtune
