#include "problems/problem.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "closed_loop/scenario_file.hpp"
#include "plant/disturbance.hpp"
#include "support/data_dir.hpp"
#include "support/format.hpp"

namespace auvtune {
namespace fs = std::filesystem;

namespace {

fs::path suites_dir() { return data_dir() / "suites"; }

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// Flattens the [scenario] table into "dotted.key=value" overrides.
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::string>* out, const std::string& where) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, key, out, where);
    } else if (auto v = node.value<double>(); v && (node.is_floating_point() || node.is_integer())) {
      out->push_back(key + "=" + format_double(*v));
    } else if (auto s = node.value<std::string>()) {
      out->push_back(key + "=" + *s);
    } else {
      fail(where, "[scenario] key '" + key + "' must be a number or a string");
    }
  }
}

std::array<double, 2> range(const toml::table& t, const char* key, std::array<double, 2> fallback,
                            const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    fail(where, std::string("[instance] ") + key + " must be [low, high]");
  const std::array<double, 2> r{(*a)[0].value<double>().value(), (*a)[1].value<double>().value()};
  if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || r[0] > r[1])
    fail(where, std::string("[instance] ") + key + " must be finite with low <= high, got [" + format_double(r[0]) +
                    ", " + format_double(r[1]) + "]");
  return r;
}

// Uniform in [lo, hi]: draw j of instance k of `suite`, counter-based.
double draw(const std::string& suite, int instance, int j, const std::array<double, 2>& r) {
  std::uint64_t key = 0xcbf29ce484222325ULL;  // FNV-1a of the suite name
  for (char c : suite) key = (key ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  const std::uint64_t bits = splitmix64(splitmix64(key + static_cast<std::uint64_t>(instance)) + static_cast<std::uint64_t>(j));
  return r[0] + (r[1] - r[0]) * unit_open(bits);
}

}  // namespace

std::vector<std::string> suite_names() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(suites_dir(), ec))
    if (e.path().extension() == ".toml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

Suite load_suite(const std::string& name) {
  const fs::path path = suites_dir() / (name + ".toml");
  std::error_code ec;
  if (name.empty() || name.find('/') != std::string::npos || !fs::is_regular_file(path, ec)) {
    std::string known;
    for (const std::string& s : suite_names()) known += (known.empty() ? "" : ", ") + s;
    throw std::invalid_argument("unknown suite '" + name + "'; known: " + known);
  }
  const std::string where = path.string();
  toml::table t;
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    fail(where, std::string("malformed TOML: ") + std::string(e.description()));
  }
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (key != "name" && key != "description" && key != "families" && key != "instances" && key != "scenario" &&
        key != "instance" && key != "base" && key != "objective")
      fail(where, "unknown key '" + key + "'");
  }
  Suite s;
  s.source = where;
  s.name = t["name"].value_or(std::string());
  if (s.name != name) fail(where, "name must be '" + name + "' (the file's name), got '" + s.name + "'");
  s.description = t["description"].value_or(std::string());
  if (const toml::array* fams = t["families"].as_array()) {
    for (const auto& f : *fams) {
      const std::optional<std::string> n = f.value<std::string>();
      if (!n) fail(where, "families must be a list of names");
      s.families.push_back(parse_family(*n));
    }
  } else {
    s.families = controller_families();
  }
  const std::optional<std::int64_t> instances = t["instances"].value<std::int64_t>();
  if (!instances || *instances < 1 || *instances > 10000)
    fail(where, "instances must be an integer in [1, 10000]");
  s.instances = static_cast<int>(*instances);
  if (const toml::table* sc = t["scenario"].as_table()) flatten(*sc, "", &s.scenario, where);
  if (const toml::table* in = t["instance"].as_table()) {
    for (const auto& [k, node] : *in) {
      const std::string key(k.str());
      static const char* known[] = {"initial_half_width", "reference_amplitude_scale", "reference_omega_scale",
                                    "current_direction",  "mass_scale",                "damping_scale",
                                    "seeds"};
      if (std::find_if(std::begin(known), std::end(known), [&](const char* n) { return key == n; }) == std::end(known))
        fail(where, "[instance] unknown key '" + key + "'");
    }
    InstanceVariation& v = s.variation;
    if (const toml::node* n = in->get("initial_half_width")) {
      const toml::array* a = n->as_array();
      if (!a || a->size() != 6) fail(where, "[instance] initial_half_width must list 6 numbers (x, y, psi, u, v, r)");
      for (std::size_t i = 0; i < 6; ++i) {
        const std::optional<double> x = (*a)[i].value<double>();
        if (!x || !(*x >= 0) || !std::isfinite(*x)) fail(where, "[instance] initial_half_width entries must be >= 0");
        v.initial_half_width[i] = *x;
      }
    }
    v.reference_amplitude_scale = range(*in, "reference_amplitude_scale", v.reference_amplitude_scale, where);
    v.reference_omega_scale = range(*in, "reference_omega_scale", v.reference_omega_scale, where);
    v.current_direction_rad = range(*in, "current_direction", v.current_direction_rad, where);
    v.mass_scale = range(*in, "mass_scale", v.mass_scale, where);
    v.damping_scale = range(*in, "damping_scale", v.damping_scale, where);
    v.seeds = (*in)["seeds"].value_or(false);
  }
  if (const toml::node* b = t.get("base")) {
    const std::optional<std::string> base = b->value<std::string>();
    if (!base || base->empty()) fail(where, "base must be the name of another suite");
    if (*base == name) fail(where, "base must be another suite, got its own name '" + name + "'");
    if (t.contains("scenario") || t.contains("instance"))
      fail(where, "a suite with a base takes its scenarios from it: no [scenario] or [instance] table");
    s.base = *base;
  }
  if (const toml::node* o = t.get("objective")) {
    const toml::table* ot = o->as_table();
    if (!ot) fail(where, "[objective] must be a table");
    for (const auto& [k, node] : *ot) {
      const std::string key(k.str());
      if (key != "kind" && key != "effort_weight" && key != "effort_reference" && key != "set_size")
        fail(where, "[objective] unknown key '" + key + "'");
    }
    SuiteObjective& so = s.objective;
    so.kind = (*ot)["kind"].value_or(std::string("itae"));
    so.effort_weight = (*ot)["effort_weight"].value_or(0.0);
    so.effort_reference_n2s = (*ot)["effort_reference"].value_or(1.0);
    ObjectiveSpec check;
    check.kind = so.kind;
    check.effort_weight = so.effort_weight;
    check.effort_reference_n2s = so.effort_reference_n2s;
    try {
      validate_objective_spec(check);
    } catch (const std::invalid_argument& e) {
      fail(where, std::string("[objective] ") + e.what());
    }
    if (const toml::node* k = ot->get("set_size")) {
      const std::optional<std::int64_t> K = k->value<std::int64_t>();
      if (!K || *K < 1 || *K > 100) fail(where, "[objective] set_size must be an integer in [1, 100]");
      if (s.base.empty()) fail(where, "[objective] set_size needs a base suite whose instances make the sets");
      so.set_size = static_cast<int>(*K);
    }
  }
  if (!s.base.empty()) {
    const Suite base = load_suite(s.base);
    if (!base.base.empty()) fail(where, "base suite '" + s.base + "' has a base itself; one level only");
    for (ControllerFamily f : s.families)
      if (std::find(base.families.begin(), base.families.end(), f) == base.families.end())
        fail(where, "base suite '" + s.base + "' has no problem for controller " + f->name);
    const int needed = s.objective.set_size > 0 ? 1 + s.instances * s.objective.set_size : s.instances;
    if (needed > base.instances)
      fail(where, "instances = " + std::to_string(s.instances) + " needs base instances up to " +
                      std::to_string(needed) + ", but '" + s.base + "' has " + std::to_string(base.instances));
    s.scenario = base.scenario;
    s.variation = base.variation;
    return s;
  }
  // The class itself must be a valid scenario (named errors come from the one validator).
  try {
    (void)load_scenario("", s.scenario);
  } catch (const std::invalid_argument& e) {
    fail(where, std::string("[scenario]: ") + e.what());
  }
  return s;
}

Problem make_problem(const std::string& id, int instance, const std::vector<std::string>& overrides) {
  const std::size_t slash = id.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("problem id '" + id + "' must be <suite>/<controller>, e.g. paper/smc");
  const Suite suite = load_suite(id.substr(0, slash));
  const ControllerFamily family = parse_family(id.substr(slash + 1));
  if (std::find(suite.families.begin(), suite.families.end(), family) == suite.families.end())
    throw std::invalid_argument("suite " + suite.name + " has no problem for controller " + family->name);
  if (instance < 1 || instance > suite.instances)
    throw std::invalid_argument("problem " + id + ": instance must be in [1, " + std::to_string(suite.instances) +
                                "], got " + std::to_string(instance));
  ObjectiveSpec objective;
  objective.kind = suite.objective.kind;
  objective.effort_weight = suite.objective.effort_weight;
  objective.effort_reference_n2s = suite.objective.effort_reference_n2s;
  if (!suite.base.empty()) {  // the scenarios are the base suite's instances
    const std::string base_id = suite.base + "/" + family->name;
    Problem p = make_problem(base_id, suite.objective.set_size > 0 ? 2 + (instance - 1) * suite.objective.set_size
                                                                   : instance, overrides);
    if (suite.objective.set_size > 0) {
      for (int j = 0; j < suite.objective.set_size; ++j) {
        const int k = 2 + (instance - 1) * suite.objective.set_size + j;
        p.set_instances.push_back(k);
        objective.scenario_set.push_back(k == p.instance ? p.scenario : make_problem(base_id, k, overrides).scenario);
        objective.part_labels.push_back("instance_" + std::to_string(k));
      }
    }
    validate_objective_spec(objective);
    p.id = suite.name + "/" + family->name;
    p.suite = suite.name;
    p.instance = instance;
    p.objective = objective;
    p.description = family->description + "; " + suite.description;
    return p;
  }
  Scenario s = load_scenario("", suite.scenario);
  if (instance > 1) {
    const InstanceVariation& v = suite.variation;
    int j = 0;
    auto next = [&](const std::array<double, 2>& r) { return draw(suite.name, instance, j++, r); };
    for (int i = 0; i < 3; ++i) s.pose0[i] += next({-v.initial_half_width[i], v.initial_half_width[i]});
    for (int i = 0; i < 3; ++i) s.nu0[i] += next({-v.initial_half_width[3 + i], v.initial_half_width[3 + i]});
    s.reference.y_amplitude_m *= next(v.reference_amplitude_scale);
    s.reference.y_omega_radps *= next(v.reference_omega_scale);
    const double direction = next(v.current_direction_rad);
    if (s.disturbance.current_speed_mps != 0.0) s.disturbance.current_direction_rad = direction;
    s.plant_mass_scale *= next(v.mass_scale);
    s.plant_damping_scale *= next(v.damping_scale);
    if (v.seeds) {
      s.disturbance.seed = 1000 + static_cast<std::uint64_t>(instance);
      s.measurement.seed = 2000 + static_cast<std::uint64_t>(instance);
    }
  }
  if (!overrides.empty()) {
    apply_scenario_overrides(&s, overrides);  // --set on top of the instance, by the one parser
  }
  validate_scenario(s);
  Problem p;
  p.id = suite.name + "/" + family->name;
  p.suite = suite.name;
  p.family = family;
  p.instance = instance;
  p.scenario = s;
  p.parameters = parameter_spec(family, s);
  validate_objective_spec(objective);
  p.objective = objective;
  p.description = family->description + "; " + suite.description;
  return p;
}

std::vector<Problem> suite_problems(const std::string& name) {
  const Suite suite = load_suite(name);
  std::vector<Problem> out;
  for (ControllerFamily f : suite.families) out.push_back(make_problem(suite.name + "/" + f->name, 1));
  return out;
}

}  // namespace auvtune
