// THE list of controller laws the suite knows. Adding a family = writing its law
// (controllers/<law>.hpp, with the static metadata the ControllerLaw concept asks for)
// and adding it here; the family table (controller_family.cpp) and the Jet gradients
// (objectives/auv_gradient.cpp) are built from this list.
#pragma once

#include <concepts>
#include <string>

#include "controllers/controller_settings.hpp"
#include "controllers/fsmc.hpp"
#include "controllers/fsmc_lanes.hpp"
#include "controllers/parameter_spec.hpp"
#include "controllers/pid.hpp"
#include "controllers/smc.hpp"
#include "controllers/super_twisting.hpp"

namespace auvtune {

// What a law must declare to be registered (checked at compile time, as pagmo's
// has_evolve does for algorithms): its metadata and its parameter vector.
template <template <typename> class Law>
concept ControllerLaw = requires(const ControllerSettings& settings) {
  { Law<double>::kName } -> std::convertible_to<const char*>;
  { Law<double>::kLabel } -> std::convertible_to<const char*>;
  { Law<double>::kDescription } -> std::convertible_to<const char*>;
  { Law<double>::kIohId } -> std::convertible_to<int>;
  { Law<double>::kParameters } -> std::convertible_to<int>;
  { Law<double>::kStates } -> std::convertible_to<int>;
  { Law<double>::parameters(settings) } -> std::same_as<ParameterSpec>;
};

template <template <typename> class... Laws>
struct LawList {
  static_assert((ControllerLaw<Laws> && ...), "a registered law lacks the metadata of ControllerLaw");
};

using RegisteredLaws = LawList<Smc, SuperTwisting, Fsmc, Pid>;

}  // namespace auvtune
