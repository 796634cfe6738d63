#include "tuners/multi_objective_registry.hpp"

#include <stdexcept>

namespace auvtune::tuners {

namespace {

// THE list of multi-objective tuner files: adding one = one file exporting its entries + one line here.
const std::vector<MultiObjectiveTunerEntry>& entries() {
  static const std::vector<MultiObjectiveTunerEntry> all = [] {
    std::vector<MultiObjectiveTunerEntry> out;
    for (auto exporter : {&pagmo_multi_objective_tuner_entries})
      for (MultiObjectiveTunerEntry& e : exporter()) out.push_back(std::move(e));
    for (std::size_t i = 0; i < out.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (out[i].info.name == out[j].info.name)
          throw std::logic_error("two multi-objective tuners are registered as '" + out[i].info.name + "'");
    return out;
  }();
  return all;
}

const MultiObjectiveTunerEntry& entry(const std::string& name) {
  for (const MultiObjectiveTunerEntry& e : entries())
    if (e.info.name == name) return e;
  std::string known;
  for (const MultiObjectiveTunerEntry& e : entries()) known += (known.empty() ? "" : ", ") + e.info.name;
  throw std::invalid_argument("unknown multi-objective tuner '" + name + "'; known: " + known);
}

}  // namespace

const std::vector<MultiObjectiveTunerInfo>& multi_objective_tuner_catalog() {
  static const std::vector<MultiObjectiveTunerInfo> catalog = [] {
    std::vector<MultiObjectiveTunerInfo> out;
    for (const MultiObjectiveTunerEntry& e : entries()) out.push_back(e.info);
    return out;
  }();
  return catalog;
}

std::vector<std::string> multi_objective_tuner_names() {
  std::vector<std::string> out;
  for (const MultiObjectiveTunerInfo& info : multi_objective_tuner_catalog()) out.push_back(info.name);
  return out;
}

const MultiObjectiveTunerInfo& multi_objective_tuner_info(const std::string& name) { return entry(name).info; }

MultiObjectiveSummary run_multi_objective_tuner(const std::string& name, const MultiObjective& objective,
                                                const MultiObjectiveRunOptions& run, const OptionMap& options) {
  MultiObjectiveSummary s = entry(name).run(objective, run, options);
  s.tuner = name;
  return s;
}

void check_multi_objective_tuner_options(const std::string& name, const OptionMap& options) {
  entry(name).check_options(options);
}

}  // namespace auvtune::tuners
