// A digital controller slower than the integrator (simulation.control_period) and noise on
// the state fed to the controller (measurement.*): their defaults change nothing, the
// batched rollout stays bit-identical to the scalar one with them on, and they do what
// they say on a trace.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/controller_family.hpp"
#include "closed_loop/scenario_file.hpp"

namespace auvtune {
namespace {

Eigen::VectorXd centre(ControllerFamily f, const Scenario& s) {
  const ParameterSpec spec = parameter_spec(f, s);
  return 0.5 * (spec.lower + spec.upper);
}

Scenario short_scenario() {
  Scenario s;
  s.horizon_s = 3.0;
  return s;
}

TEST(ControlSampling, ExplicitDefaultsGiveTheSameBitsAsTheBuiltInScenario) {
  const Scenario plain = short_scenario();
  Scenario explicit_defaults = plain;
  explicit_defaults.control_period_s = plain.step_s;  // one step: the same as 0
  explicit_defaults.measurement.seed = 99;             // no noise: the seed is unused
  for (ControllerFamily f : controller_families()) {
    const Eigen::VectorXd theta = centre(f, plain);
    EXPECT_EQ(simulate(f, plain, theta).objective, simulate(f, explicit_defaults, theta).objective) << f->name;
  }
}

TEST(ControlSampling, TauIsHeldOverEachControlPeriod) {
  Scenario s = short_scenario();
  s.mode = ControllerMode::kSampled;
  s.control_period_s = 0.02;  // 50 Hz, 20 steps
  Trace trace;
  simulate(parse_family("smc"), s, named_parameters(parse_family("smc"), "paper-smc"), &trace, 1);
  ASSERT_EQ(trace.size(), 3001u);
  int changes = 0;
  for (std::size_t n = 1; n < trace.size(); ++n) {
    const bool changed = trace[n].tau != trace[n - 1].tau;
    if (n % 20 != 0) {
      EXPECT_FALSE(changed) << "tau changed inside a control period at step " << n;
    }
    changes += changed;
  }
  EXPECT_GT(changes, 100);  // and it does change at the control instants
}

TEST(ControlSampling, MeasurementNoiseChangesTheCostDeterministically) {
  Scenario s = short_scenario();
  const ControllerFamily smc = parse_family("smc");
  const Eigen::VectorXd theta = named_parameters(smc, "paper-smc");
  const double clean = simulate(smc, s, theta).objective;
  s.measurement.pose_std = Vec3<double>(0.05, 0.05, 0.01);
  s.measurement.nu_std = Vec3<double>(0.02, 0.02, 0.005);
  const double noisy = simulate(smc, s, theta).objective;
  EXPECT_NE(clean, noisy);
  EXPECT_EQ(noisy, simulate(smc, s, theta).objective);
  s.measurement.seed = 3;
  EXPECT_NE(noisy, simulate(smc, s, theta).objective);
}

TEST(ControlSampling, BatchedRolloutIsBitIdenticalWithNoiseAndAControlPeriod) {
  for (const bool sampled : {false, true}) {
    Scenario s = short_scenario();
    s.measurement.pose_std = Vec3<double>(0.05, 0.05, 0.01);
    s.measurement.nu_std = Vec3<double>(0.02, 0.02, 0.005);
    if (sampled) {
      s.mode = ControllerMode::kSampled;
      s.control_period_s = 0.01;
    }
    for (ControllerFamily f : controller_families()) {
      const ParameterSpec spec = parameter_spec(f, s);
      std::vector<Eigen::VectorXd> population;
      for (int m = 0; m < 6; ++m)
        population.push_back(spec.lower + (spec.upper - spec.lower) * (0.15 + 0.13 * m));
      const std::vector<Indices<double>> batch = simulate_batch(f, s, population, 2);
      for (int m = 0; m < 6; ++m) {
        const Indices<double> one = simulate(f, s, population[m]);
        EXPECT_EQ(one.objective, batch[m].objective) << f->name << " member " << m << " sampled " << sampled;
        EXPECT_EQ(one.chattering_samples, batch[m].chattering_samples) << f->name << " member " << m;
        EXPECT_EQ(one.chattering_stages, batch[m].chattering_stages) << f->name << " member " << m;
        EXPECT_EQ(one.control_effort_stages, batch[m].control_effort_stages) << f->name << " member " << m;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(one.peak_abs_tau[c], batch[m].peak_abs_tau[c]) << f->name << " " << c;
        // With a control period τ is held over 10 steps: the stage path adds no variation.
        if (sampled) {
          EXPECT_EQ(one.chattering_stages, one.chattering_samples) << f->name << " member " << m;
        }
      }
    }
  }
}

TEST(ControlSampling, BadSettingsAreRefusedNamingTheKey) {
  auto message = [](const std::vector<std::string>& sets) {
    try {
      load_scenario("", sets);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message({"control_period=0.02"}).find("needs simulation.mode"), std::string::npos);
  EXPECT_NE(message({"mode=sampled", "control_period=0.0015"}).find("not a whole number of steps"), std::string::npos);
  EXPECT_NE(message({"pose_std_x=-1"}).find("measurement noise"), std::string::npos);
  EXPECT_NE(message({"step=1e10", "horizon=1"}).find("shorter than one step"), std::string::npos);
  EXPECT_EQ(message({"mode=sampled", "control_period=0.02", "pose_std_x=0.1"}), "(accepted)");
}

}  // namespace
}  // namespace auvtune
