// pagmo2 lives in a plugin: libauvtune_pagmo.so, loaded the first time a pagmo tuner runs,
// checks its options, or a hypervolume is computed.
//
// Why. Loading libpagmo runs its static initialisers, which copy its benchmark problems'
// tables: about 50 ms on the machine of the README's benchmark table, in every process
// linked to it, before main(). Most auvtune runs use no pagmo algorithm (`tune --tuner pso`,
// `simulate`, `reproduce`, the tests that call the command line), so only the plugin links
// libpagmo, and the rest of auvtune finds it at run time.
//
// What is where.
// - In the plugin (tuners/pagmo_tuner.cpp, pagmo_es.cpp, pagmo_multi_objective.cpp,
//   pagmo_hypervolume.cpp, pagmo_plugin_exports.cpp): the definitions of pagmo_options,
//   run_pagmo, PagmoOptions::IsValid, run_pagmo_multi_objective,
//   PagmoMultiObjectiveOptions::IsValid, pagmo_multi_objective_algorithms and hypervolume,
//   and the multi-objective tuners' entries. The plugin carries its own private copy of the
//   pagmo-free code it calls (the budget, the trace, option parsing) and exports two C
//   functions.
// - In libauvtune_tuners (tuners/pagmo_plugin.cpp): definitions of the same functions that
//   load the plugin and call its; the "pagmo:<algo>" entries of the tuner registry, built
//   from pagmo_algorithms() (tuners/pagmo_catalog.cpp, plain data, so listing the tuners
//   loads nothing); the multi-objective registry's entries, taken from the plugin (only
//   `front` lists them).
//
// Where the plugin is looked for, the first that exists:
//   1. $AUVTUNE_PAGMO_PLUGIN (the file itself; an error if it cannot be loaded);
//   2. <dir>/libauvtune_pagmo.so and <dir>/../libauvtune_pagmo.so, where <dir> holds the
//      binary (or the Python module) this code is linked into: the build tree;
//   3. <dir>/<the path from the install folder of the binary, or of the Python module, to
//      <libdir>/auvtune>: an installed tree, wherever its prefix;
//   4. <libdir>/auvtune of the install prefix chosen at configure time.
// A plugin built from other sources than the loading binary (another version, or another
// layout of the structures below) is refused. A bad $AUVTUNE_PAGMO_PLUGIN is
// std::invalid_argument naming it; no plugin in the other places is std::runtime_error
// naming every place tried and the loader's reason.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tuners/hypervolume.hpp"
#include "tuners/multi_objective_tuner.hpp"
#include "tuners/objective.hpp"
#include "tuners/pagmo_options.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_options.hpp"

namespace auvtune::tuners {

struct PagmoMultiObjectiveOptions;
struct PagmoMultiObjectiveAlgorithmInfo;

// What the plugin hands over when it is loaded: its functions and its registry entries.
struct PagmoPlugin {
  std::vector<MultiObjectiveTunerEntry> multi_objective_entries;  // nsga2, moead, nspso
  PagmoOptions (*pagmo_options)(const std::string& algorithm, const OptionMap&) = nullptr;
  Summary (*run_pagmo)(const Objective&, const TunerRunOptions&, const PagmoOptions&) = nullptr;
  bool (*pagmo_options_valid)(const PagmoOptions&, std::string* why) = nullptr;
  MultiObjectiveSummary (*run_pagmo_multi_objective)(const MultiObjective&, const MultiObjectiveRunOptions&,
                                                     const PagmoMultiObjectiveOptions&) = nullptr;
  bool (*multi_objective_options_valid)(const PagmoMultiObjectiveOptions&, std::string* why) = nullptr;
  const std::vector<PagmoMultiObjectiveAlgorithmInfo>& (*multi_objective_algorithms)() = nullptr;
  double (*hypervolume)(const std::vector<Eigen::VectorXd>&, const HypervolumeReference&) = nullptr;
};

// The loaded plugin (loaded once per process, on the first call; thread-safe). Throws as
// above if it cannot be found or loaded.
const PagmoPlugin& pagmo_plugin();

// The multi-objective registry's entries, defined in the plugin (pagmo_multi_objective.cpp).
std::vector<MultiObjectiveTunerEntry> pagmo_backend_multi_objective_tuner_entries();

// The tag both sides compare before anything else crosses: the version, and the sizes of
// the structures that cross, as each side was compiled.
#ifndef AUVTUNE_PLUGIN_VERSION
#define AUVTUNE_PLUGIN_VERSION "unversioned"
#endif
inline std::string pagmo_plugin_tag() {
  return std::string("auvtune ") + AUVTUNE_PLUGIN_VERSION + " pagmo plugin " + std::to_string(sizeof(PagmoPlugin)) +
         "/" + std::to_string(sizeof(TunerRunOptions)) + "/" + std::to_string(sizeof(Summary)) + "/" +
         std::to_string(sizeof(PagmoOptions)) + "/" + std::to_string(sizeof(MultiObjectiveRunOptions)) + "/" +
         std::to_string(sizeof(MultiObjectiveSummary));
}

}  // namespace auvtune::tuners

// The plugin's exports (tuners/pagmo_plugin_exports.cpp): its tag, and the filling of a
// PagmoPlugin (called only after the tags matched).
extern "C" {
const char* auvtune_pagmo_plugin_tag();
void auvtune_pagmo_plugin_fill(auvtune::tuners::PagmoPlugin* out);
}
