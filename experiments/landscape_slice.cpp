#include "experiments/landscape_slice.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "objectives/auv_objective.hpp"
#include "support/atomic_file.hpp"
#include "support/format.hpp"

namespace auvtune {

void write_landscape_slices(const CompareConfig& config, int threads) {
  const std::vector<RunSpec> plan = plan_runs(config);
  for (ControllerFamily family : config.controllers) {
    const std::filesystem::path csv = config.out_dir / "tables" / ("slice_" + family_name(family) + ".csv");
    const std::filesystem::path meta = config.out_dir / "tables" / ("slice_" + family_name(family) + ".json");
    std::optional<RunRecord> best;
    for (const RunSpec& s : plan) {
      if (s.family != family) continue;
      std::optional<RunRecord> r = load_run(config, s);
      if (r && !r->failed && (!best || r->validated_mean < best->validated_mean)) best = std::move(r);
    }
    if (!best) {
      std::filesystem::remove(csv);
      std::filesystem::remove(meta);
      continue;
    }
    const AuvObjective objective(family, config.scenario);
    const std::vector<std::string> names = objective.names();
    const tuners::Bounds b = objective.bounds();
    Eigen::VectorXd theta(static_cast<Eigen::Index>(best->best_theta.size()));
    for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] = best->best_theta[static_cast<std::size_t>(i)];
    std::vector<Eigen::VectorXd> population{theta};
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      for (int j = 0; j < kSlicePoints; ++j) {
        const double delta = -kSliceHalfWidth + 2 * kSliceHalfWidth * j / (kSlicePoints - 1);
        Eigen::VectorXd p = theta;
        p[i] = theta[i] != 0 ? theta[i] * (1 + delta) : theta[i] + delta * (b.upper[i] - b.lower[i]);
        population.push_back(p);
      }
    std::vector<double> values;
    objective.evaluate_batch(population, &values, threads);
    const double c0 = values[0];
    std::ostringstream os;
    os << "parameter,index,rel_offset,theta,cost,cost_rel_change\n";
    std::size_t k = 1;
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      for (int j = 0; j < kSlicePoints; ++j, ++k) {
        const double delta = -kSliceHalfWidth + 2 * kSliceHalfWidth * j / (kSlicePoints - 1);
        os << names[static_cast<std::size_t>(i)] << ',' << i << ',' << format_cell(delta) << ',' << format_cell(population[k][i])
           << ',' << format_cell(values[k]) << ',' << format_cell(values[k] / c0 - 1) << '\n';
      }
    std::filesystem::create_directories(csv.parent_path());
    write_file_atomically(csv, os.str());
    nlohmann::json j;
    j["from"] = best->spec.tuner + " seed " + std::to_string(best->spec.seed);
    j["centre_cost"] = c0;
    write_file_atomically(meta, j.dump(2) + "\n");
  }
}

}  // namespace auvtune
