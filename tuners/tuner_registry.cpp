#include "tuners/tuner_registry.hpp"

#include <stdexcept>

#include "tuners/restart_tuner.hpp"

namespace auvtune::tuners {

namespace {

// THE list of tuner files; adding a tuner = one file exporting its entries + one line here.
const std::vector<TunerEntry>& entries() {
  static const std::vector<TunerEntry> all = [] {
    std::vector<TunerEntry> out;
    for (auto exporter : {&pso_tuner_entries, &random_search_tuner_entries, &nlopt_tuner_entries,
                          &ceres_tuner_entries, &pagmo_tuner_entries})
      for (TunerEntry& e : exporter()) out.push_back(std::move(e));
    // Combinators over the tuners above: restart:<local tuner>.
    for (TunerEntry& e : restart_tuner_entries(out)) out.push_back(std::move(e));
    for (std::size_t i = 0; i < out.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (out[i].info.name == out[j].info.name)
          throw std::logic_error("two tuners are registered as '" + out[i].info.name + "'");
    return out;
  }();
  return all;
}

std::string known_names() {
  std::string out;
  for (const TunerEntry& e : entries()) out += (out.empty() ? "" : ", ") + e.info.name;
  return out;
}

const TunerEntry& entry(const std::string& name) {
  for (const TunerEntry& e : entries())
    if (e.info.name == name) return e;
  throw std::invalid_argument("unknown tuner '" + name + "'; known: " + known_names());
}

}  // namespace

const std::vector<TunerInfo>& tuner_catalog() {
  static const std::vector<TunerInfo> catalog = [] {
    std::vector<TunerInfo> out;
    for (const TunerEntry& e : entries()) out.push_back(e.info);
    return out;
  }();
  return catalog;
}

std::vector<std::string> tuner_names() {
  std::vector<std::string> out;
  for (const TunerInfo& info : tuner_catalog()) out.push_back(info.name);
  return out;
}

const TunerInfo& tuner_info(const std::string& name) { return entry(name).info; }

Summary run_tuner(const std::string& name, const Objective& objective, const TunerRunOptions& run,
                  const OptionMap& options) {
  Summary s = entry(name).run(objective, run, options);
  s.tuner = name;
  return s;
}

void check_tuner_options(const std::string& name, const OptionMap& options) {
  entry(name).check_options(options);
}

}  // namespace auvtune::tuners
