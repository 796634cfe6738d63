#include "experiments/run_store.hpp"

#include <cstdint>
#include <cstdio>
#include <set>

#ifndef AUVTUNE_VERSION
#define AUVTUNE_VERSION "unknown"
#endif

namespace auvtune {

using nlohmann::json;

std::string project_version() { return std::string("auvtune ") + AUVTUNE_VERSION; }

namespace {

json vec3(const Vec3<double>& v) { return json::array({v[0], v[1], v[2]}); }

json plant_json(const AuvParameters& p) {
  return json{{"m", p.m_kg},     {"Iz", p.iz_kgm2}, {"X_udot", p.x_udot_kg}, {"Y_vdot", p.y_vdot_kg},
              {"N_rdot", p.n_rdot_kgm2}, {"X_u", p.x_u}, {"Y_v", p.y_v}, {"N_r", p.n_r},
              {"X_uu", p.x_uu},  {"Y_vv", p.y_vv}, {"N_rr", p.n_rr}};
}

void difference(const json& a, const json& b, const std::string& path, std::string* out) {
  if (!out->empty()) return;
  const std::string where = path.empty() ? "(the whole key)" : path;
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
    for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
    for (const std::string& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      if (!a.contains(k) || !b.contains(k)) {
        *out = sub + ": " + (a.contains(k) ? a[k].dump() : std::string("(absent)")) + " on disk, " +
               (b.contains(k) ? b[k].dump() : std::string("(absent)")) + " now";
        return;
      }
      difference(a[k], b[k], sub, out);
      if (!out->empty()) return;
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      difference(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
      if (!out->empty()) return;
    }
    return;
  }
  if (a != b) *out = where + ": " + a.dump() + " on disk, " + b.dump() + " now";
}

}  // namespace

json scenario_to_json(const Scenario& s) {
  json j;
  j["name"] = s.name;
  j["pose0"] = vec3(s.pose0);
  j["nu0"] = vec3(s.nu0);
  j["reference"] = {{"x_speed_mps", s.reference.x_speed_mps}, {"y_amplitude_m", s.reference.y_amplitude_m},
                    {"y_omega_radps", s.reference.y_omega_radps}, {"psi_rad", s.reference.psi_rad}};
  j["step_s"] = s.step_s;
  j["horizon_s"] = s.horizon_s;
  j["mode"] = s.mode == ControllerMode::kSampled ? "sampled" : "continuous";
  j["surface"] = s.surface == SurfaceKind::kIntegral ? "integral" : "proportional";
  j["boundary_layer"] = s.boundary_layer;
  j["plant"] = plant_json(s.plant);
  j["controller_model"] = plant_json(s.controller_model);
  j["plant_mass_scale"] = s.plant_mass_scale;
  j["plant_damping_scale"] = s.plant_damping_scale;
  j["disturbance"] = {{"level", s.disturbance.level}, {"seed", s.disturbance.seed},
                      {"current_speed_mps", s.disturbance.current_speed_mps},
                      {"current_direction_rad", s.disturbance.current_direction_rad},
                      {"tau_max", vec3(s.disturbance.tau_max)}};
  // Written only when on, so the key (and the fingerprint) of every scenario without it is
  // what it was before the option existed.
  if (s.disturbance.shared) j["disturbance"]["shared"] = true;
  j["fuzzy"] = {{"s_range", vec3(s.fuzzy.s_range)}, {"sdot_range", vec3(s.fuzzy.sdot_range)},
                {"lambda_universe", {s.fuzzy.lambda_lo, s.fuzzy.lambda_hi}},
                {"k_universe", {s.fuzzy.k_lo, s.fuzzy.k_hi}},
                {"centroid", s.fuzzy.centroid == CentroidKind::kExact ? "exact" : "sampled"},
                {"centroid_samples", s.fuzzy.centroid_samples}};
  // A scheduler other than the difference form is named (the low-pass default included), so
  // the keys of runs made while the difference form was the default stay what they were and
  // cannot be taken for runs of the low-pass default.
  if (!s.fuzzy.is_difference_scheduler())
    j["fuzzy"]["scheduler"] = {{"sdot", sdot_kind_name(s.fuzzy.sdot)}, {"sdot_tau_s", s.fuzzy.sdot_tau_s},
                               {"lambda_rate_max", s.fuzzy.lambda_rate_max}, {"k_rate_max", s.fuzzy.k_rate_max}};
  return j;
}

json run_key(const TuningRequest& r) {
  json bounds = json::array();
  for (const BoundOverride& b : r.bounds) bounds.push_back({{"name", b.name}, {"lower", b.lower}, {"upper", b.upper}});
  json j;
  j["format"] = kRunFormat;
  j["code_version"] = project_version();
  j["controller"] = family_name(r.family);
  j["tuner"] = r.tuner;
  j["tuner_options"] = r.tuner_options;
  j["budget"] = r.budget;
  j["seed"] = r.seed;
  j["bounds"] = bounds;
  j["gradient_boundary_layer"] = r.gradient_boundary_layer;
  j["scenario"] = scenario_to_json(r.scenario);
  // The scheduler is the FSMC's alone: the other families' keys do not depend on it.
  const bool fsmc = family_name(r.family) == std::string("fsmc");
  if (!fsmc) j["scenario"]["fuzzy"].erase("scheduler");
  // Only a non-default objective is named, so the keys of ITAE-sum runs (the committed
  // references) stay what they were.
  if (!r.objective.is_default()) {
    json o;
    o["kind"] = r.objective.kind;
    o["effort_weight"] = r.objective.effort_weight;
    o["effort_reference_n2s"] = r.objective.effort_reference_n2s;
    json set = json::array();
    for (const Scenario& s : r.objective.scenario_set) {
      set.push_back(scenario_to_json(s));
      if (!fsmc) set.back()["fuzzy"].erase("scheduler");
    }
    o["scenario_set"] = set;
    o["part_labels"] = r.objective.part_labels;
    j["objective"] = o;
  }
  // Named only when on, like the objective: the results are the same, the traces are not.
  if (r.early_abandoning) j["early_abandoning"] = true;
  return j;
}

std::string fingerprint(const json& key) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : key.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string first_difference(const json& on_disk, const json& now) {
  std::string out;
  difference(on_disk, now, "", &out);
  return out;
}

}  // namespace auvtune
