#include "closed_loop/scenario_file.hpp"

#include "support/format.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "support/format.hpp"

namespace auvtune {
namespace {

enum class Kind { kNumber, kInteger, kText, kBool };

struct Field {
  std::string key;
  Kind kind;
  std::string help;
  std::function<void(Scenario&, double)> set_number;           // kNumber, kInteger
  std::function<void(Scenario&, const std::string&)> set_text;  // kText, kBool ("true" / "false")
  std::function<std::string(const Scenario&)> get;             // the value as --set would take it
};

std::string fmt(double v) { return format_double(v); }

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// Each field is written once: its setter and its getter (a double read back in the
// shortest round-trip form, so get → --set reproduces the value bit for bit).
Field number(std::string key, std::string help, std::function<void(Scenario&, double)> set,
             std::function<double(const Scenario&)> get) {
  return Field{std::move(key), Kind::kNumber, std::move(help), std::move(set), nullptr,
               [get](const Scenario& s) { return format_double(get(s)); }};
}
Field integer(std::string key, std::string help, std::function<void(Scenario&, double)> set,
              std::function<std::uint64_t(const Scenario&)> get) {
  return Field{std::move(key), Kind::kInteger, std::move(help), std::move(set), nullptr,
               [get](const Scenario& s) { return std::to_string(get(s)); }};
}
Field text(std::string key, std::string help, std::function<void(Scenario&, const std::string&)> set,
           std::function<std::string(const Scenario&)> get) {
  return Field{std::move(key), Kind::kText, std::move(help), nullptr, std::move(set), std::move(get)};
}

// A TOML boolean; on --set exactly "true" or "false".
Field boolean(std::string key, std::string help, std::function<void(Scenario&, bool)> set,
              std::function<bool(const Scenario&)> get) {
  auto set_text = [set](Scenario& s, const std::string& v) {
    if (v == "true") set(s, true);
    else if (v == "false") set(s, false);
    else throw std::invalid_argument("must be 'true' or 'false', got '" + v + "'");
  };
  return Field{std::move(key), Kind::kBool, std::move(help), nullptr, set_text,
               [get](const Scenario& s) { return std::string(get(s) ? "true" : "false"); }};
}

const std::vector<Field>& schema() {
  static const std::vector<Field> fields = [] {
    std::vector<Field> f;
    const char* ch[3] = {"x", "y", "psi"};
    f.push_back(text("name", "scenario name (reports)", [](Scenario& s, const std::string& v) { s.name = v; },
                       [](const Scenario& s) { return s.name; }));
    // Initial state (docs/scenario.md).
    for (int i = 0; i < 3; ++i) {
      const std::string unit = i < 2 ? "m" : "rad";
      f.push_back(number(std::string("initial.") + ch[i], "ζ(0) " + std::string(ch[i]) + " (" + unit + ")",
                         [i](Scenario& s, double v) { s.pose0[i] = v; }, [i](const Scenario& s) { return s.pose0[i]; }));
    }
    const char* nu[3] = {"u", "v", "r"};
    for (int i = 0; i < 3; ++i) {
      const std::string unit = i < 2 ? "m/s" : "rad/s";
      f.push_back(number(std::string("initial.") + nu[i], "ν(0) " + std::string(nu[i]) + " (" + unit + ")",
                         [i](Scenario& s, double v) { s.nu0[i] = v; }, [i](const Scenario& s) { return s.nu0[i]; }));
    }
    // Reference (docs/scenario.md).
    f.push_back(number("reference.x_speed", "x_d = x_speed·t (m/s)", [](Scenario& s, double v) { s.reference.x_speed_mps = v; }, [](const Scenario& s) { return s.reference.x_speed_mps; }));
    f.push_back(number("reference.y_amplitude", "y_d = A sin(ωt): A (m)", [](Scenario& s, double v) { s.reference.y_amplitude_m = v; }, [](const Scenario& s) { return s.reference.y_amplitude_m; }));
    f.push_back(number("reference.y_omega", "y_d = A sin(ωt): ω (rad/s)", [](Scenario& s, double v) { s.reference.y_omega_radps = v; }, [](const Scenario& s) { return s.reference.y_omega_radps; }));
    f.push_back(number("reference.psi", "ψ_d (rad)", [](Scenario& s, double v) { s.reference.psi_rad = v; }, [](const Scenario& s) { return s.reference.psi_rad; }));
    // Simulation.
    f.push_back(number("simulation.step", "RK4 step h (s)", [](Scenario& s, double v) { s.step_s = v; }, [](const Scenario& s) { return s.step_s; }));
    f.push_back(number("simulation.horizon", "horizon T (s), a whole number of steps", [](Scenario& s, double v) { s.horizon_s = v; }, [](const Scenario& s) { return s.horizon_s; }));
    f.push_back(text("simulation.mode", "continuous | sampled", [](Scenario& s, const std::string& v) {
      if (v == "continuous") s.mode = ControllerMode::kContinuous;
      else if (v == "sampled") s.mode = ControllerMode::kSampled;
      else throw std::invalid_argument("must be 'continuous' or 'sampled', got '" + v + "'");
    }, [](const Scenario& s) { return std::string(s.mode == ControllerMode::kSampled ? "sampled" : "continuous"); }));
    f.push_back(number("simulation.control_period", "sampled mode: τ recomputed every this many s (a whole number of steps) and held; 0 = every step",
                       [](Scenario& s, double v) { s.control_period_s = v; }, [](const Scenario& s) { return s.control_period_s; }));
    // Measurement noise on the state fed to the controller (docs/model.md).
    for (int i = 0; i < 3; ++i) {
      const std::string unit = i < 2 ? "m" : "rad";
      f.push_back(number(std::string("measurement.pose_std_") + ch[i], "std of the noise on the measured " + std::string(ch[i]) + " (" + unit + ")",
                         [i](Scenario& s, double v) { s.measurement.pose_std[i] = v; },
                         [i](const Scenario& s) { return s.measurement.pose_std[i]; }));
    }
    for (int i = 0; i < 3; ++i) {
      const std::string unit = i < 2 ? "m/s" : "rad/s";
      f.push_back(number(std::string("measurement.nu_std_") + nu[i], "std of the noise on the measured " + std::string(nu[i]) + " (" + unit + ")",
                         [i](Scenario& s, double v) { s.measurement.nu_std[i] = v; },
                         [i](const Scenario& s) { return s.measurement.nu_std[i]; }));
    }
    f.push_back(integer("measurement.seed", "seed of the measurement noise", [](Scenario& s, double v) {
      s.measurement.seed = static_cast<std::uint64_t>(v);
    }, [](const Scenario& s) { return s.measurement.seed; }));
    // Plant (Table 2 with Fossen's signs) and model mismatch.
    struct P { const char* key; double AuvParameters::*member; const char* help; };
    const P params[] = {
        {"m", &AuvParameters::m_kg, "mass (kg)"}, {"Iz", &AuvParameters::iz_kgm2, "yaw inertia (kg m²)"},
        {"X_udot", &AuvParameters::x_udot_kg, "added mass (kg)"}, {"Y_vdot", &AuvParameters::y_vdot_kg, "added mass (kg)"},
        {"N_rdot", &AuvParameters::n_rdot_kgm2, "added inertia (kg m²)"}, {"X_u", &AuvParameters::x_u, "linear damping (kg/s)"},
        {"Y_v", &AuvParameters::y_v, "linear damping (kg/s)"}, {"N_r", &AuvParameters::n_r, "linear damping (kg m²/s)"},
        {"X_uu", &AuvParameters::x_uu, "quadratic damping (kg/m)"}, {"Y_vv", &AuvParameters::y_vv, "quadratic damping (kg/m)"},
        {"N_rr", &AuvParameters::n_rr, "quadratic damping (kg m²)"}};
    for (const P& p : params) {
      auto member = p.member;
      f.push_back(number(std::string("plant.") + p.key, std::string("vehicle ") + p.help + "; also the controller's model",
                         [member](Scenario& s, double v) { s.plant.*member = v; s.controller_model.*member = v; },
                         [member](const Scenario& s) { return s.plant.*member; }));
    }
    f.push_back(number("plant.mass_scale", "model mismatch: simulated inertia × this, controller keeps nominal",
                       [](Scenario& s, double v) { s.plant_mass_scale = v; }, [](const Scenario& s) { return s.plant_mass_scale; }));
    f.push_back(number("plant.damping_scale", "model mismatch: simulated damping × this, controller keeps nominal",
                       [](Scenario& s, double v) { s.plant_damping_scale = v; }, [](const Scenario& s) { return s.plant_damping_scale; }));
    // Disturbances (docs/model.md).
    f.push_back(number("disturbance.level", "E = level · N(0, I) per step (N, N, N·m); 0 = none",
                       [](Scenario& s, double v) { s.disturbance.level = v; }, [](const Scenario& s) { return s.disturbance.level; }));
    f.push_back(integer("disturbance.seed", "seed of the disturbance noise", [](Scenario& s, double v) {
      s.disturbance.seed = static_cast<std::uint64_t>(v);
    }, [](const Scenario& s) { return s.disturbance.seed; }));
    f.push_back(boolean("disturbance.shared", "true: one normal draw per step shared by the three channels (the paper's d·randn); false: one per channel",
                        [](Scenario& s, bool v) { s.disturbance.shared = v; }, [](const Scenario& s) { return s.disturbance.shared; }));
    f.push_back(number("disturbance.current_speed", "constant ocean current (m/s)", [](Scenario& s, double v) { s.disturbance.current_speed_mps = v; }, [](const Scenario& s) { return s.disturbance.current_speed_mps; }));
    f.push_back(number("disturbance.current_direction", "current direction, earth frame (rad)", [](Scenario& s, double v) { s.disturbance.current_direction_rad = v; }, [](const Scenario& s) { return s.disturbance.current_direction_rad; }));
    const char* tau[3] = {"tau_max_surge", "tau_max_sway", "tau_max_yaw"};
    for (int i = 0; i < 3; ++i)
      f.push_back(number(std::string("actuator.") + tau[i], "actuator saturation |τ| ≤ this (N or N·m); 0 = none",
                         [i](Scenario& s, double v) { s.disturbance.tau_max[i] = v; }, [i](const Scenario& s) { return s.disturbance.tau_max[i]; }));
    // Controller options (docs/model.md).
    f.push_back(text("controller.surface", "proportional (s = ė + Λe) | integral (s = ė + Λ∫e, as printed; SMC only)",
                     [](Scenario& s, const std::string& v) {
      if (v == "proportional") s.surface = SurfaceKind::kProportional;
      else if (v == "integral") s.surface = SurfaceKind::kIntegral;
      else throw std::invalid_argument("must be 'proportional' or 'integral', got '" + v + "'");
    }, [](const Scenario& s) { return std::string(s.surface == SurfaceKind::kIntegral ? "integral" : "proportional"); }));
    f.push_back(number("controller.boundary_layer", "φ: 0 = sign(s) (paper); > 0 = sat(s/φ), smoothed law for gradient tuners",
                       [](Scenario& s, double v) { s.boundary_layer = v; }, [](const Scenario& s) { return s.boundary_layer; }));
    // Fuzzy scheduler (docs/model.md).
    for (int i = 0; i < 3; ++i) {
      f.push_back(number(std::string("fuzzy.s_range_") + ch[i], "S: a = min(|s|/S, 1)", [i](Scenario& s, double v) { s.fuzzy.s_range[i] = v; }, [i](const Scenario& s) { return s.fuzzy.s_range[i]; }));
      f.push_back(number(std::string("fuzzy.sdot_range_") + ch[i], "Ṡ: b = min(|ṡ|/Ṡ, 1)", [i](Scenario& s, double v) { s.fuzzy.sdot_range[i] = v; }, [i](const Scenario& s) { return s.fuzzy.sdot_range[i]; }));
    }
    f.push_back(number("fuzzy.lambda_min", "λ output universe, lower", [](Scenario& s, double v) { s.fuzzy.lambda_lo = v; }, [](const Scenario& s) { return s.fuzzy.lambda_lo; }));
    f.push_back(number("fuzzy.lambda_max", "λ output universe, upper", [](Scenario& s, double v) { s.fuzzy.lambda_hi = v; }, [](const Scenario& s) { return s.fuzzy.lambda_hi; }));
    f.push_back(number("fuzzy.k_min", "k output universe, lower", [](Scenario& s, double v) { s.fuzzy.k_lo = v; }, [](const Scenario& s) { return s.fuzzy.k_lo; }));
    f.push_back(number("fuzzy.k_max", "k output universe, upper", [](Scenario& s, double v) { s.fuzzy.k_hi = v; }, [](const Scenario& s) { return s.fuzzy.k_hi; }));
    f.push_back(text("fuzzy.centroid", "exact (analytic) | sampled (reference mode)", [](Scenario& s, const std::string& v) {
      if (v == "exact") s.fuzzy.centroid = CentroidKind::kExact;
      else if (v == "sampled") s.fuzzy.centroid = CentroidKind::kSampled;
      else throw std::invalid_argument("must be 'exact' or 'sampled', got '" + v + "'");
    }, [](const Scenario& s) { return std::string(s.fuzzy.centroid == CentroidKind::kSampled ? "sampled" : "exact"); }));
    f.push_back(integer("fuzzy.centroid_samples", "points of the sampled centroid (MATLAB: 101)",
                        [](Scenario& s, double v) {
                          // Clamped before the cast (no overflow); validate_scenario rejects > 10^7.
                          s.fuzzy.centroid_samples = static_cast<int>(std::min(v, 1e9));
                        },
                        [](const Scenario& s) { return static_cast<std::uint64_t>(s.fuzzy.centroid_samples); }));
    // Scheduler variants of the FSMC (docs/model.md, "Scheduler variants").
    f.push_back(text("fuzzy.sdot", "FSMC's ṡ input: lowpass (default) | difference (the paper's reading) | fixed_lambda",
                     [](Scenario& s, const std::string& v) {
      std::string names;
      for (const SdotKindName& e : kSdotKinds) {
        if (v == e.name) {
          s.fuzzy.sdot = e.kind;
          return;
        }
        names += std::string(names.empty() ? "'" : ", '") + e.name + "'";
      }
      throw std::invalid_argument("must be one of " + names + ", got '" + v + "'");
    }, [](const Scenario& s) { return std::string(sdot_kind_name(s.fuzzy.sdot)); }));
    f.push_back(number("fuzzy.sdot_tau", "time constant of the lowpass ṡ (s), > 0; default 0.05",
                       [](Scenario& s, double v) { s.fuzzy.sdot_tau_s = v; }, [](const Scenario& s) { return s.fuzzy.sdot_tau_s; }));
    f.push_back(number("fuzzy.lambda_rate_max", "max |dλ/dt| of the scheduled λ (1/s per s); 0 = no limit",
                       [](Scenario& s, double v) { s.fuzzy.lambda_rate_max = v; }, [](const Scenario& s) { return s.fuzzy.lambda_rate_max; }));
    f.push_back(number("fuzzy.k_rate_max", "max |dk/dt| of the scheduled k (k's unit per s); 0 = no limit",
                       [](Scenario& s, double v) { s.fuzzy.k_rate_max = v; }, [](const Scenario& s) { return s.fuzzy.k_rate_max; }));
    return f;
  }();
  return fields;
}

const Field& find_field(const std::string& key, const std::string& where) {
  for (const Field& f : schema())
    if (f.key == key) return f;
  // A leaf name unique across sections ("surface" for "controller.surface").
  const Field* match = nullptr;
  int count = 0;
  for (const Field& f : schema()) {
    const auto dot = f.key.rfind('.');
    const std::string leaf = dot == std::string::npos ? f.key : f.key.substr(dot + 1);
    if (leaf == key) { match = &f; ++count; }
  }
  if (count == 1) return *match;
  if (count > 1) {
    std::string candidates;
    for (const Field& f : schema()) {
      const auto dot = f.key.rfind('.');
      if ((dot == std::string::npos ? f.key : f.key.substr(dot + 1)) == key)
        candidates += (candidates.empty() ? "" : ", ") + f.key;
    }
    fail(where, "key '" + key + "' is ambiguous (" + candidates + "); use its full dotted name");
  }
  fail(where, "unknown key '" + key + "' (see scenarios/paper.toml for the known keys)");
}

void apply_number(const Field& f, Scenario& s, double v, const std::string& where) {
  if (!std::isfinite(v)) fail(where, "key '" + f.key + "' must be finite, got " + fmt(v));
  if (f.kind == Kind::kInteger && (v != std::floor(v) || v < 0 || v > 9007199254740992.0))
    fail(where, "key '" + f.key + "' must be an integer in [0, 2^53], got " + fmt(v));
  f.set_number(s, v);
}

void apply_text(const Field& f, Scenario& s, const std::string& v, const std::string& where) {
  try {
    f.set_text(s, v);
  } catch (const std::invalid_argument& e) {
    fail(where, "key '" + f.key + "' " + e.what());
  }
}

const char* kind_name(Kind k) {
  if (k == Kind::kBool) return "a boolean (true or false)";
  return k == Kind::kNumber ? "a number" : (k == Kind::kInteger ? "an integer" : "a string");
}

void apply_toml(const toml::table& table, const std::string& prefix, Scenario& s, const std::string& file) {
  for (auto&& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      apply_toml(*sub, key, s, file);
      continue;
    }
    const std::string where = file + ": key '" + key + "'";
    const Field* field = nullptr;
    for (const Field& f : schema())
      if (f.key == key) field = &f;
    if (!field) fail(file, "unknown key '" + key + "'");
    if (field->kind == Kind::kText) {
      if (!node.is_string()) fail(file, "key '" + key + "' must be " + kind_name(field->kind));
      apply_text(*field, s, *node.value<std::string>(), file);
    } else if (field->kind == Kind::kBool) {
      if (!node.is_boolean()) fail(file, "key '" + key + "' must be " + kind_name(field->kind));
      apply_text(*field, s, *node.value<bool>() ? "true" : "false", file);
    } else if (node.is_integer()) {
      apply_number(*field, s, static_cast<double>(*node.value<int64_t>()), file);
    } else if (node.is_floating_point() && field->kind == Kind::kNumber) {
      apply_number(*field, s, *node.value<double>(), file);
    } else {
      fail(file, "key '" + key + "' must be " + kind_name(field->kind));
    }
  }
}

void apply_override(const std::string& assignment, Scenario& s) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) fail(where, "expected key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const Field& f = find_field(key, where);
  if (f.kind == Kind::kText || f.kind == Kind::kBool) {
    apply_text(f, s, value, where);
    return;
  }
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    fail(where, "key '" + f.key + "' must be " + kind_name(f.kind) + ", got '" + value + "'");
  apply_number(f, s, v, where);
}

}  // namespace

void validate_scenario(const Scenario& s) {
  const std::string w = "scenario '" + s.name + "'";
  if (!(s.step_s > 0.0)) fail(w, "simulation.step must be > 0, got " + fmt(s.step_s));
  if (!(s.horizon_s > 0.0)) fail(w, "simulation.horizon must be > 0, got " + fmt(s.horizon_s));
  const double n = s.horizon_s / s.step_s;
  if (!(n >= 0.5))
    fail(w, "simulation.horizon " + fmt(s.horizon_s) + " is shorter than one step of " + fmt(s.step_s) +
                " (a rollout needs at least one step)");
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    fail(w, "simulation.horizon " + fmt(s.horizon_s) + " is not a whole number of steps of " + fmt(s.step_s) +
                " (" + fmt(n) + " steps)");
  if (n > 1e9) fail(w, "simulation.horizon / step = " + fmt(n) + " steps is too many");
  if (s.control_period_s < 0 || !std::isfinite(s.control_period_s))
    fail(w, "simulation.control_period must be >= 0, got " + fmt(s.control_period_s));
  if (s.control_period_s > 0) {
    const double k = s.control_period_s / s.step_s;
    if (std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k) || std::round(k) < 1)
      fail(w, "simulation.control_period " + fmt(s.control_period_s) + " is not a whole number of steps of " + fmt(s.step_s));
    if (std::round(k) > 1 && s.mode != ControllerMode::kSampled)
      fail(w, "simulation.control_period " + fmt(s.control_period_s) + " > step needs simulation.mode = \"sampled\"");
  }
  for (int i = 0; i < 3; ++i)
    if (!(s.measurement.pose_std[i] >= 0) || !(s.measurement.nu_std[i] >= 0))
      fail(w, "measurement noise standard deviations must be >= 0");
  const AuvParameters p = s.simulated_plant();
  if (!(p.m_u() > 0 && p.m_v() > 0 && p.m_r() > 0))
    fail(w, "the plant's inertia M must be positive definite (check plant.m, plant.Iz, added masses, mass_scale)");
  if (s.plant_mass_scale <= 0) fail(w, "plant.mass_scale must be > 0, got " + fmt(s.plant_mass_scale));
  if (s.plant_damping_scale < 0) fail(w, "plant.damping_scale must be >= 0, got " + fmt(s.plant_damping_scale));
  if (s.disturbance.level < 0) fail(w, "disturbance.level must be >= 0, got " + fmt(s.disturbance.level));
  for (int i = 0; i < 3; ++i) {
    if (s.disturbance.tau_max[i] < 0) fail(w, "actuator.tau_max must be >= 0, got " + fmt(s.disturbance.tau_max[i]));
    if (!(s.fuzzy.s_range[i] > 0)) fail(w, "fuzzy.s_range must be > 0, got " + fmt(s.fuzzy.s_range[i]));
    if (!(s.fuzzy.sdot_range[i] > 0)) fail(w, "fuzzy.sdot_range must be > 0, got " + fmt(s.fuzzy.sdot_range[i]));
  }
  if (s.boundary_layer < 0) fail(w, "controller.boundary_layer must be >= 0, got " + fmt(s.boundary_layer));
  if (!(s.fuzzy.lambda_lo < s.fuzzy.lambda_hi))
    fail(w, "fuzzy.lambda_min " + fmt(s.fuzzy.lambda_lo) + " must be < fuzzy.lambda_max " + fmt(s.fuzzy.lambda_hi));
  if (!(s.fuzzy.k_lo < s.fuzzy.k_hi))
    fail(w, "fuzzy.k_min " + fmt(s.fuzzy.k_lo) + " must be < fuzzy.k_max " + fmt(s.fuzzy.k_hi));
  if (!(s.fuzzy.sdot_tau_s > 0))
    fail(w, "fuzzy.sdot_tau must be > 0, got " + fmt(s.fuzzy.sdot_tau_s));
  if (!(s.fuzzy.lambda_rate_max >= 0))
    fail(w, "fuzzy.lambda_rate_max must be >= 0, got " + fmt(s.fuzzy.lambda_rate_max));
  if (!(s.fuzzy.k_rate_max >= 0))
    fail(w, "fuzzy.k_rate_max must be >= 0, got " + fmt(s.fuzzy.k_rate_max));
  if (s.fuzzy.centroid_samples < 2 || s.fuzzy.centroid_samples > 10000000)
    fail(w, "fuzzy.centroid_samples must be in [2, 10^7], got " + std::to_string(s.fuzzy.centroid_samples));
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  Scenario s;
  if (!path.empty()) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) fail(path, "the scenario file does not exist");
    if (std::filesystem::is_directory(status)) fail(path, "is a directory, not a scenario file");
    if (std::FILE* f = std::fopen(path.c_str(), "r")) std::fclose(f);
    else fail(path, std::string("the scenario file cannot be read: ") + std::strerror(errno));
    toml::table table;
    try {
      table = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
      std::ostringstream os;
      os << "malformed TOML: " << e.description() << " (line " << e.source().begin.line << ", column "
         << e.source().begin.column << ")";
      fail(path, os.str());
    }
    apply_toml(table, "", s, path);
  }
  for (const std::string& o : overrides) apply_override(o, s);
  validate_scenario(s);
  return s;
}

void apply_scenario_overrides(Scenario* scenario, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) apply_override(o, *scenario);
  validate_scenario(*scenario);
}

std::vector<std::string> scenario_assignments(const Scenario& s) {
  std::vector<std::string> out;
  for (const Field& f : schema()) out.push_back(f.key + "=" + f.get(s));
  return out;
}

std::string resolve_scenario_key(const std::string& key) { return find_field(key, "scenario key").key; }

std::vector<std::pair<std::string, std::string>> scenario_keys() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Field& f : schema()) out.emplace_back(f.key, f.help);
  return out;
}

}  // namespace auvtune
