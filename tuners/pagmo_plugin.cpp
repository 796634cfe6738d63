// The loading side of the pagmo plugin (tuners/pagmo_plugin.hpp): finding and loading
// libauvtune_pagmo.so once, the functions of the pagmo headers as calls into it, and the
// registries' pagmo entries.
#include "tuners/pagmo_plugin.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "support/binary_dir.hpp"
#include "tuners/multi_objective_registry.hpp"
#include "tuners/pagmo_multi_objective.hpp"
#include "tuners/pagmo_tuner.hpp"
#include "tuners/tuner_entry.hpp"

#ifndef AUVTUNE_PLUGIN_BIN_RELPATH
#define AUVTUNE_PLUGIN_BIN_RELPATH ""
#endif
#ifndef AUVTUNE_MODULE_PLUGIN_RELPATH
#define AUVTUNE_MODULE_PLUGIN_RELPATH ""
#endif
#ifndef AUVTUNE_INSTALL_PLUGINDIR
#define AUVTUNE_INSTALL_PLUGINDIR ""
#endif

namespace auvtune::tuners {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPluginFile = "libauvtune_pagmo.so";

// The places of tuners/pagmo_plugin.hpp, in order (without $AUVTUNE_PAGMO_PLUGIN).
std::vector<fs::path> plugin_candidates() {
  std::vector<fs::path> out;
  const fs::path bin = linked_binary_dir();
  if (!bin.empty()) {
    out.push_back(bin / kPluginFile);
    out.push_back(bin.parent_path() / kPluginFile);
    for (const char* rel : {AUVTUNE_PLUGIN_BIN_RELPATH, AUVTUNE_MODULE_PLUGIN_RELPATH})
      if (*rel != '\0') out.push_back((bin / rel / kPluginFile).lexically_normal());
  }
  if (*AUVTUNE_INSTALL_PLUGINDIR != '\0') out.push_back(fs::path(AUVTUNE_INSTALL_PLUGINDIR) / kPluginFile);
  return out;
}

// Loads the plugin at `path` and fills `out`; "" on success, else the reason.
std::string load_from(const fs::path& path, PagmoPlugin* out) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept for the process's lifetime
  if (handle == nullptr) {
    const char* error = dlerror();
    return error != nullptr ? error : "dlopen failed";
  }
  using TagFunction = const char* (*)();
  using FillFunction = void (*)(PagmoPlugin*);
  const auto tag = reinterpret_cast<TagFunction>(dlsym(handle, "auvtune_pagmo_plugin_tag"));
  const auto fill = reinterpret_cast<FillFunction>(dlsym(handle, "auvtune_pagmo_plugin_fill"));
  if (tag == nullptr || fill == nullptr) return "not an auvtune pagmo plugin (no auvtune_pagmo_plugin_tag/fill)";
  const std::string theirs = tag(), ours = pagmo_plugin_tag();
  if (theirs != ours) return "built from other sources: '" + theirs + "', this program is '" + ours + "'";
  fill(out);
  return "";
}

PagmoPlugin load_plugin() {
  PagmoPlugin plugin;
  if (const char* env = std::getenv("AUVTUNE_PAGMO_PLUGIN"); env != nullptr && *env != '\0') {
    const std::string why = load_from(env, &plugin);
    if (!why.empty())  // the user's own value: bad input
      throw std::invalid_argument("AUVTUNE_PAGMO_PLUGIN='" + std::string(env) + "' cannot be loaded: " + why);
    return plugin;
  }
  std::string tried;
  for (const fs::path& path : plugin_candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path.string() + " (absent)";
      continue;
    }
    const std::string why = load_from(path, &plugin);
    if (why.empty()) return plugin;
    tried += (tried.empty() ? "" : ", ") + path.string() + " (" + why + ")";
  }
  throw std::runtime_error("the pagmo tuners need the plugin " + std::string(kPluginFile) + ", not found; tried: " +
                           tried + "; set AUVTUNE_PAGMO_PLUGIN to its path");
}

}  // namespace

const PagmoPlugin& pagmo_plugin() {
  static const PagmoPlugin plugin = load_plugin();
  return plugin;
}

// ---- the pagmo headers' functions, defined in the plugin: here, calls into it ----

PagmoOptions pagmo_options(const std::string& algorithm, const OptionMap& map) {
  return pagmo_plugin().pagmo_options(algorithm, map);
}

Summary run_pagmo(const Objective& objective, const TunerRunOptions& run, const PagmoOptions& options) {
  return pagmo_plugin().run_pagmo(objective, run, options);
}

bool PagmoOptions::IsValid(std::string* why) const { return pagmo_plugin().pagmo_options_valid(*this, why); }

MultiObjectiveSummary run_pagmo_multi_objective(const MultiObjective& objective, const MultiObjectiveRunOptions& run,
                                                const PagmoMultiObjectiveOptions& options) {
  return pagmo_plugin().run_pagmo_multi_objective(objective, run, options);
}

bool PagmoMultiObjectiveOptions::IsValid(std::string* why) const {
  return pagmo_plugin().multi_objective_options_valid(*this, why);
}

const std::vector<PagmoMultiObjectiveAlgorithmInfo>& pagmo_multi_objective_algorithms() {
  return pagmo_plugin().multi_objective_algorithms();
}

double hypervolume(const std::vector<Eigen::VectorXd>& points, const HypervolumeReference& reference) {
  return pagmo_plugin().hypervolume(points, reference);
}

// ---- the registries' entries ----

// From the catalogue, so listing them loads nothing; checking options or running loads the plugin.
std::vector<TunerEntry> pagmo_tuner_entries() {
  std::vector<TunerEntry> out;
  for (const PagmoAlgorithmInfo& a : pagmo_algorithms()) {
    const std::string name = a.name;
    // (A named TunerInfo rather than a braced temporary: g++ 12 -O2 warns falsely,
    // -Wmaybe-uninitialized, about the temporary's strings.)
    TunerInfo info{"pagmo:" + name, "pagmo " + a.description, false, a.stochastic, a.uses_start_point, a.local};
    out.push_back({std::move(info), [name](const OptionMap& m) { pagmo_options(name, m); },
                   [name](const Objective& f, const TunerRunOptions& run, const OptionMap& m) {
                     return run_pagmo(f, run, pagmo_options(name, m));
                   }});
  }
  return out;
}

// Every multi-objective tuner is pagmo's, and only `front` lists them: taken from the plugin.
std::vector<MultiObjectiveTunerEntry> pagmo_multi_objective_tuner_entries() {
  return pagmo_plugin().multi_objective_entries;
}

}  // namespace auvtune::tuners
