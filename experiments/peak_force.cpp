#include "experiments/peak_force.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "support/atomic_file.hpp"
#include "support/format.hpp"

namespace auvtune {

void write_peak_forces(const CompareConfig& config) {
  const std::vector<Scenario> scenarios =
      config.objective.scenario_set.empty() ? std::vector<Scenario>{config.scenario} : config.objective.scenario_set;
  const Vec3<double> limit = config.scenario.disturbance.tau_max;
  const std::vector<RunSpec> plan = plan_runs(config);
  for (ControllerFamily family : config.controllers) {
    std::ostringstream os;
    os << "tuner,seed,validated_mean,peak_surge_N,peak_sway_N,peak_yaw_Nm,limit_surge_N,limit_sway_N,limit_yaw_Nm,"
          "within_limits,nonfinite\n";
    for (const std::string& tuner : config.tuners) {
      std::optional<RunRecord> best;
      for (const RunSpec& s : plan) {
        if (s.family != family || s.tuner != tuner) continue;
        std::optional<RunRecord> r = load_run(config, s);
        if (!r || r->failed || r->best_theta.empty()) continue;
        if (!best || r->validated_mean < best->validated_mean) best = std::move(r);
      }
      if (!best) continue;
      const Eigen::VectorXd theta =
          Eigen::Map<const Eigen::VectorXd>(best->best_theta.data(), static_cast<Eigen::Index>(best->best_theta.size()));
      std::array<double, 3> peak = {0.0, 0.0, 0.0};
      bool nonfinite = false;
      for (const Scenario& s : scenarios) {
        const Indices<double> r = simulate(family, s, theta, nullptr, 1, IndexScope::kStages);
        nonfinite = nonfinite || r.nonfinite;
        for (int k = 0; k < 3; ++k) peak[static_cast<size_t>(k)] = std::max(peak[static_cast<size_t>(k)], r.peak_abs_tau[k]);
      }
      bool within = true;
      for (int k = 0; k < 3; ++k) within = within && (limit[k] <= 0.0 || peak[static_cast<size_t>(k)] <= limit[k]);
      os << tuner << ',' << best->spec.seed << ',' << format_cell(best->validated_mean);
      for (double x : peak) os << ',' << format_cell(x);
      for (int k = 0; k < 3; ++k) os << ',' << (limit[k] > 0.0 ? format_cell(limit[k]) : std::string());
      os << ',' << (within ? 1 : 0) << ',' << (nonfinite ? 1 : 0) << '\n';
    }
    write_file_atomically(config.out_dir / "tables" / ("peak_force_" + family_name(family) + ".csv"), os.str());
  }
}

}  // namespace auvtune
