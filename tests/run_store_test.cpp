// The run key (experiments/run_store.hpp): every field of the Scenario struct and every
// setting of a tuning request changes the fingerprint; the resolved scenario survives
// scenario_assignments → load_scenario bit for bit; differences are named by their path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "closed_loop/scenario_file.hpp"
#include "experiments/run_store.hpp"

namespace {

using namespace auvtune;

struct Mutation {
  const char* what;
  std::function<void(Scenario&)> apply;
  bool representable = true;  // settable through the scenario keys
};

// One entry per member of Scenario and its nested structs. A member added to the struct
// must be added here and to scenario_to_json.
std::vector<Mutation> mutations() {
  std::vector<Mutation> m = {
      {"name", [](Scenario& s) { s.name = "other"; }},
      {"reference.x_speed", [](Scenario& s) { s.reference.x_speed_mps += 0.25; }},
      {"reference.y_amplitude", [](Scenario& s) { s.reference.y_amplitude_m += 0.25; }},
      {"reference.y_omega", [](Scenario& s) { s.reference.y_omega_radps += 0.25; }},
      {"reference.psi", [](Scenario& s) { s.reference.psi_rad += 0.25; }},
      {"step", [](Scenario& s) { s.step_s = 5e-4; }},
      {"horizon", [](Scenario& s) { s.horizon_s = 2.0; }},
      {"mode", [](Scenario& s) { s.mode = ControllerMode::kSampled; }},
      {"mass_scale", [](Scenario& s) { s.plant_mass_scale = 1.1; }},
      {"damping_scale", [](Scenario& s) { s.plant_damping_scale = 0.9; }},
      {"disturbance.level", [](Scenario& s) { s.disturbance.level = 50; }},
      {"disturbance.seed", [](Scenario& s) { s.disturbance.seed = 7; }},
      {"disturbance.shared", [](Scenario& s) { s.disturbance.shared = true; }},
      {"current_speed", [](Scenario& s) { s.disturbance.current_speed_mps = 0.1 + 0.2; }},
      {"current_direction", [](Scenario& s) { s.disturbance.current_direction_rad = -0.0 - 1e-300; }},
      {"surface", [](Scenario& s) { s.surface = SurfaceKind::kIntegral; }},
      {"boundary_layer", [](Scenario& s) { s.boundary_layer = 0.01; }},
      {"lambda_lo", [](Scenario& s) { s.fuzzy.lambda_lo = 0.2; }},
      {"lambda_hi", [](Scenario& s) { s.fuzzy.lambda_hi = 9.0; }},
      {"k_lo", [](Scenario& s) { s.fuzzy.k_lo = 0.2; }},
      {"k_hi", [](Scenario& s) { s.fuzzy.k_hi = 140.0; }},
      {"centroid", [](Scenario& s) { s.fuzzy.centroid = CentroidKind::kSampled; }},
      {"centroid_samples", [](Scenario& s) { s.fuzzy.centroid_samples = 1001; }},
      {"sdot", [](Scenario& s) { s.fuzzy.sdot = SdotKind::kFixedLambda; }},
      {"sdot difference", [](Scenario& s) { s.fuzzy.sdot = SdotKind::kDifference; }},
      {"sdot_tau", [](Scenario& s) { s.fuzzy.sdot_tau_s = 0.02; }},
      {"lambda_rate_max", [](Scenario& s) { s.fuzzy.lambda_rate_max = 20.0; }},
      {"k_rate_max", [](Scenario& s) { s.fuzzy.k_rate_max = 300.0; }},
  };
  for (int i = 0; i < 3; ++i) {
    m.push_back({"pose0", [i](Scenario& s) { s.pose0[i] += 1.0 / 3.0; }});
    m.push_back({"nu0", [i](Scenario& s) { s.nu0[i] += 1.0 / 3.0; }});
    m.push_back({"tau_max", [i](Scenario& s) { s.disturbance.tau_max[i] = 100.0 + i; }});
    m.push_back({"s_range", [i](Scenario& s) { s.fuzzy.s_range[i] *= 1.5; }});
    m.push_back({"sdot_range", [i](Scenario& s) { s.fuzzy.sdot_range[i] *= 1.5; }});
  }
  double AuvParameters::*members[] = {&AuvParameters::m_kg, &AuvParameters::iz_kgm2, &AuvParameters::x_udot_kg,
                                      &AuvParameters::y_vdot_kg, &AuvParameters::n_rdot_kgm2, &AuvParameters::x_u,
                                      &AuvParameters::y_v, &AuvParameters::n_r, &AuvParameters::x_uu,
                                      &AuvParameters::y_vv, &AuvParameters::n_rr};
  for (auto member : members) {
    // The plant keys set the vehicle and the controller's model together.
    m.push_back({"plant", [member](Scenario& s) { s.plant.*member *= 1.01; s.controller_model.*member *= 1.01; }});
    m.push_back({"plant only", [member](Scenario& s) { s.plant.*member *= 1.01; }, false});
    m.push_back({"controller_model only", [member](Scenario& s) { s.controller_model.*member *= 1.01; }, false});
  }
  return m;
}

TEST(RunStore, EveryScenarioFieldChangesTheFingerprint) {
  TuningRequest base;
  base.family = parse_family("fsmc");  // the family that reads every field, the scheduler's too
  const std::string f0 = fingerprint(run_key(base));
  int index = 0;
  for (const Mutation& mu : mutations()) {
    TuningRequest r = base;
    mu.apply(r.scenario);
    EXPECT_NE(fingerprint(run_key(r)), f0) << mu.what << " #" << index;
    EXPECT_FALSE(first_difference(run_key(base), run_key(r)).empty()) << mu.what;
    ++index;
  }
}

TEST(RunStore, TheSchedulerKeysOnlyTheFsmcAndTheDifferenceFormKeepsTheOlderKeys) {
  // The FSMC scheduler's settings do not change the key of another family's run.
  for (const char* family : {"smc", "sta", "pid"}) {
    TuningRequest base, r;
    base.family = r.family = parse_family(family);
    r.scenario.fuzzy.sdot = SdotKind::kDifference;
    r.scenario.fuzzy.lambda_rate_max = 20.0;
    EXPECT_EQ(run_key(r), run_key(base)) << family;
    EXPECT_FALSE(run_key(base)["scenario"]["fuzzy"].contains("scheduler")) << family;
  }
  // An FSMC run with the difference form (the default before the low-pass) is keyed without
  // a scheduler entry, as runs made then were; the low-pass default names itself.
  TuningRequest difference, lowpass;
  difference.family = lowpass.family = parse_family("fsmc");
  difference.scenario.fuzzy.sdot = SdotKind::kDifference;
  EXPECT_FALSE(run_key(difference)["scenario"]["fuzzy"].contains("scheduler"));
  ASSERT_TRUE(run_key(lowpass)["scenario"]["fuzzy"].contains("scheduler"));
  EXPECT_EQ(run_key(lowpass)["scenario"]["fuzzy"]["scheduler"]["sdot"], "lowpass");
}

TEST(RunStore, ResolvedScenarioSurvivesTheAssignmentsBitForBit) {
  const Scenario defaults;
  EXPECT_EQ(scenario_to_json(load_scenario("", scenario_assignments(defaults))), scenario_to_json(defaults));
  for (const Mutation& mu : mutations()) {
    if (!mu.representable) continue;
    Scenario s;
    mu.apply(s);
    const Scenario back = load_scenario("", scenario_assignments(s));
    EXPECT_EQ(scenario_to_json(back), scenario_to_json(s)) << mu.what;
    EXPECT_EQ(std::signbit(back.disturbance.current_direction_rad), std::signbit(s.disturbance.current_direction_rad));
  }
}

TEST(RunStore, EveryRequestSettingChangesTheFingerprint) {
  const TuningRequest base;
  const std::string f0 = fingerprint(run_key(base));
  std::vector<std::pair<const char*, std::function<void(TuningRequest&)>>> changes = {
      {"controller", [](TuningRequest& r) { r.family = parse_family("sta"); }},
      {"tuner", [](TuningRequest& r) { r.tuner = "random_search"; }},
      {"tuner_options", [](TuningRequest& r) { r.tuner_options["swarm_size"] = "20"; }},
      {"budget", [](TuningRequest& r) { r.budget = 4999; }},
      {"seed", [](TuningRequest& r) { r.seed = 2; }},
      {"bounds", [](TuningRequest& r) { r.bounds.push_back({"lambda_x", 0.5, 1.0}); }},
      {"gradient_boundary_layer", [](TuningRequest& r) { r.gradient_boundary_layer = 0.1; }},
  };
  for (const auto& [what, change] : changes) {
    TuningRequest r = base;
    change(r);
    EXPECT_NE(fingerprint(run_key(r)), f0) << what;
    EXPECT_NE(first_difference(run_key(base), run_key(r)).find(what), std::string::npos)
        << what << ": " << first_difference(run_key(base), run_key(r));
  }
  // Threads and validation do not decide the result.
  TuningRequest t = base;
  t.threads = 7;
  EXPECT_EQ(fingerprint(run_key(t)), f0);
}

TEST(RunStore, FirstDifferenceNamesThePathAndBothValues) {
  TuningRequest a, b;
  b.scenario.disturbance.level = 50;
  EXPECT_EQ(first_difference(run_key(a), run_key(b)), "scenario.disturbance.level: 0.0 on disk, 50.0 now");
  b = a;
  b.scenario.disturbance.tau_max[2] = 3;
  EXPECT_EQ(first_difference(run_key(a), run_key(b)), "scenario.disturbance.tau_max[2]: 0.0 on disk, 3.0 now");
  EXPECT_EQ(first_difference(run_key(a), run_key(a)), "");
  nlohmann::json old = run_key(a);
  old.erase("code_version");
  EXPECT_EQ(first_difference(old, run_key(a)).rfind("code_version: (absent) on disk", 0), 0u);
}

}  // namespace
