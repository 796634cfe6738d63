// The pagmo plugin's export (tuners/pagmo_plugin.hpp): its tag, and its functions and
// entries. Compiled into libauvtune_pagmo.so only, where every other symbol is hidden.
#include "tuners/pagmo_multi_objective.hpp"
#include "tuners/pagmo_plugin.hpp"
#include "tuners/pagmo_tuner.hpp"

extern "C" {

__attribute__((visibility("default"))) const char* auvtune_pagmo_plugin_tag() {
  static const std::string tag = auvtune::tuners::pagmo_plugin_tag();
  return tag.c_str();
}

__attribute__((visibility("default"))) void auvtune_pagmo_plugin_fill(auvtune::tuners::PagmoPlugin* out) {
  using namespace auvtune::tuners;
  out->multi_objective_entries = pagmo_backend_multi_objective_tuner_entries();
  out->pagmo_options = &pagmo_options;
  out->run_pagmo = &run_pagmo;
  out->pagmo_options_valid = [](const PagmoOptions& o, std::string* why) { return o.IsValid(why); };
  out->run_pagmo_multi_objective = &run_pagmo_multi_objective;
  out->multi_objective_options_valid = [](const PagmoMultiObjectiveOptions& o, std::string* why) {
    return o.IsValid(why);
  };
  out->multi_objective_algorithms = &pagmo_multi_objective_algorithms;
  out->hypervolume = &hypervolume;
}

}  // extern "C"
