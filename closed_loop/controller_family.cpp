#include "closed_loop/controller_family.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/registered_laws.hpp"
#include "paper/paper_data.hpp"

namespace auvtune {
namespace {

template <template <typename> class Law>
Indices<double> simulate_law(const Scenario& scenario, const double* theta, const SampleSink* sink, int trace_every,
                             IndexScope scope) {
  return rollout_to<double, Law>(scenario, theta, sink, trace_every, scope);
}

template <template <typename> class Law>
void simulate_law_lanes(const Scenario& scenario, const double* const* theta, int count, int width,
                        IndexScope scope, Indices<double>* out, const LaneInputs& inputs) {
#if AUVTUNE_WIDE_LANES
  if (width == kWideBatchLanes && wide_lanes_serve(scope))  // simulate_batch plans it only where wide_lanes_supported()
    return rollout_lanes_wide<Law>(scenario, theta, count, out, inputs);
#endif
  if (width == 4) return rollout_lanes<4, Law>(scenario, theta, count, out, scope, inputs);
  if (width == 2) return rollout_lanes<2, Law>(scenario, theta, count, out, scope, inputs);
  if (width == 1) {
    if (inputs.pose0 == nullptr)
      out[0] = rollout<double, Law>(scenario, theta[0], nullptr, 1, scope);
    else
      out[0] = rollout<double, Law>(started_from(scenario, inputs.pose0[0]), theta[0], nullptr, 1, scope);
    return;
  }
  throw std::logic_error("simulate_batch: no chunk of width " + std::to_string(width));
}

template <template <typename> class Law>
ControllerFamilyInfo make_family() {
  using D = Law<double>;
  return ControllerFamilyInfo{D::kName,     D::kLabel,         D::kDescription,         D::kIohId,
                              D::kParameters, &D::parameters, &simulate_law<Law>, &simulate_law_lanes<Law>};
}

template <template <typename> class... Laws>
std::vector<ControllerFamilyInfo> make_table(LawList<Laws...>) {
  return {make_family<Laws>()...};
}

// Built once; immutable afterwards.
const std::vector<ControllerFamilyInfo>& table() {
  static const std::vector<ControllerFamilyInfo> families = [] {
    std::vector<ControllerFamilyInfo> t = make_table(RegisteredLaws{});
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (t[i].name == t[j].name || t[i].ioh_id == t[j].ioh_id)
          throw std::logic_error("controller families " + t[j].name + " and " + t[i].name +
                                 " share a name or an IOH id");
    return t;
  }();
  return families;
}

}  // namespace

ControllerFamily::ControllerFamily() : info_(&table().front()) {}

std::vector<ControllerFamily> controller_families() {
  std::vector<ControllerFamily> out;
  for (const ControllerFamilyInfo& info : table()) out.emplace_back(&info);
  return out;
}

std::string controller_family_names() {
  std::string out;
  for (const ControllerFamilyInfo& info : table()) out += (out.empty() ? "" : ", ") + info.name;
  return out;
}

ControllerFamily parse_family(const std::string& name) {
  for (const ControllerFamilyInfo& info : table())
    if (info.name == name) return ControllerFamily(&info);
  throw std::invalid_argument("unknown controller '" + name + "'; known: " + controller_family_names());
}

std::string family_name(ControllerFamily family) { return family->name; }
std::string family_label(ControllerFamily family) { return family->label; }

ParameterSpec parameter_spec(ControllerFamily family, const Scenario& scenario) {
  ParameterSpec spec = family->parameters(scenario.controller_settings());
  if (spec.dimension() != family->dimension || spec.lower.size() != spec.dimension() ||
      spec.upper.size() != spec.dimension())
    throw std::logic_error("controller " + family->name + ": parameter spec does not match kParameters");
  return spec;
}

std::vector<std::string> named_parameter_sets(ControllerFamily family) {
  const std::vector<std::string> names = parameter_spec(family, Scenario{}).names;
  std::vector<std::string> out;
  for (const PaperParameterSet& set : paper_table3())
    if (set.names == names) out.push_back(set.name);
  return out;
}

Eigen::VectorXd named_parameters(ControllerFamily family, const std::string& name) {
  const std::vector<std::string> names = parameter_spec(family, Scenario{}).names;
  for (const PaperParameterSet& set : paper_table3())
    if (set.name == name && set.names == names) return set.values;
  std::string known;
  for (const auto& s : named_parameter_sets(family)) known += (known.empty() ? "" : ", ") + s;
  throw std::invalid_argument("unknown parameter set '" + name + "' for controller " + family->name +
                              "; known: " + (known.empty() ? "(none; pass values or a JSON file)" : known));
}

void check_parameters(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta) {
  if (theta.size() != family->dimension) {
    const ParameterSpec spec = parameter_spec(family, scenario);
    std::ostringstream os;
    os << "controller " << family->name << " takes " << spec.dimension() << " parameters (";
    for (int i = 0; i < spec.dimension(); ++i) os << (i ? "," : "") << spec.names[i];
    os << "), got " << theta.size();
    throw std::invalid_argument(os.str());
  }
  for (int i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta[i])) {
      const ParameterSpec spec = parameter_spec(family, scenario);
      std::ostringstream os;
      os << "parameter " << spec.names[i] << " (entry " << i << ") is not finite: " << theta[i];
      throw std::invalid_argument(os.str());
    }
  }
}

Indices<double> simulate(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                         Trace* trace, int trace_every, IndexScope scope) {
  if (!trace) return simulate_to(family, scenario, theta, nullptr, trace_every, scope);
  const SampleSink keep = [trace](const TraceRow& row) { trace->push_back(row); };
  return simulate_to(family, scenario, theta, &keep, trace_every, scope);
}

Indices<double> simulate_to(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                            const SampleSink* sink, int trace_every, IndexScope scope) {
  check_parameters(family, scenario, theta);
  Indices<double> r = family->simulate(scenario, theta.data(), sink, trace_every, scope);
  score_nonfinite_objective(&r);
  return r;
}

}  // namespace auvtune
