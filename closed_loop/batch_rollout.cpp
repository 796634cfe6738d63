#include "closed_loop/batch_rollout.hpp"

#include "support/parallel_for.hpp"
#include <cstdlib>
#include <stdexcept>
#include <string>


// Lane widths. kWideBatchLanes = 16 (two zmm registers per value, AVX-512 only), measured
// with a stand-alone timing of one 40 s chunk on a 2-core Xeon VM (AVX-512), bit-identical:
// 16 lanes 1.5-2.0x the per-rollout rate of 4 lanes (SMC 1.6, STA 1.5, FSMC 1.7-1.9); 32
// lanes (four zmm per value) spill and lose most of it. kBatchLanes = 4 (one ymm register per
// value): measured with
// bench/rollout_benchmark.cpp BM_BatchChunk on the project's 2-core AMD EPYC (AVX2),
// rollout_lanes flattened: 4 lanes ~24.6 M lane-steps/s, 8 lanes ~18.5 M (SMC; STA
// alike). With 8 lanes (two ymm per value) the loop state no longer fits the 16 ymm
// registers and spills; without flattening both are ~2x slower (values pass through
// memory between the non-inlined law / model / sin-cos functions).

namespace auvtune {
namespace {

// One unit of work: members [begin, begin + count) run in one chunk of `width` lanes.
struct Chunk {
  int begin;
  int count;
  int width;  // kWideBatchLanes, kBatchLanes, 2, or 1 (= the scalar rollout)
};

// Full chunks of `widest`; a remainder of more than 8 members in one more, partly filled,
// wide chunk (one 16-lane chunk takes about the time of 2.5 chunks of 4: measured 1.5-2x the
// rate per lane); then full chunks of kBatchLanes, then the tail. Largest first, so that the
// dynamic schedule of parallel_for ends with the small ones. `min_width` 2 keeps a lone tail
// member on lanes (the scalar rollout cannot abandon), so whether a member stops early does
// not depend on where in a batch it sits. Which chunk a member lands in never changes its bits.
std::vector<Chunk> plan_chunks(int members, int min_width, int widest) {
  std::vector<Chunk> chunks;
  int begin = 0;
  for (; begin + widest <= members; begin += widest) chunks.push_back({begin, widest, widest});
  if (widest > kBatchLanes && members - begin > 2 * kBatchLanes) {
    chunks.push_back({begin, members - begin, widest});
    begin = members;
  }
  for (; begin + kBatchLanes <= members; begin += kBatchLanes) chunks.push_back({begin, kBatchLanes, kBatchLanes});
  const int tail = members - begin;
  if (tail > 0) {
    int width = min_width;
    while (width < tail) width *= 2;
    chunks.push_back({begin, tail, width});
  }
  return chunks;
}

bool cpu_has_wide_lanes() {
#if AUVTUNE_WIDE_LANES
  // libgcc's CPU model also checks that the OS saves the 512-bit state (XCR0).
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512cd");
#else
  return false;
#endif
}

}  // namespace

bool has_lanes_path(ControllerFamily family) { return family->simulate_lanes != nullptr; }

bool wide_lanes_supported() {
  static const bool supported = cpu_has_wide_lanes();  // a property of the machine, fixed
  return supported;
}

int batch_lane_width() {
  const char* env = std::getenv("AUVTUNE_LANES");
  if (env == nullptr || *env == '\0') return wide_lanes_supported() ? kWideBatchLanes : kBatchLanes;
  const std::string value(env);
  if (value == std::to_string(kBatchLanes)) return kBatchLanes;
  if (value == std::to_string(kWideBatchLanes)) {
    if (!wide_lanes_supported())
      throw std::invalid_argument("AUVTUNE_LANES=16: this CPU or build has no AVX-512 path (use 4, or unset it)");
    return kWideBatchLanes;
  }
  throw std::invalid_argument("AUVTUNE_LANES='" + value + "': expected 4 or 16 (or unset: the widest this CPU runs)");
}

std::vector<Indices<double>> simulate_batch(ControllerFamily family, const Scenario& scenario,
                                            const std::vector<Eigen::VectorXd>& population, int threads,
                                            IndexScope scope, const std::vector<double>* abandon_above,
                                            int lane_width) {
  if (lane_width == 0) lane_width = batch_lane_width();
  if (lane_width != kBatchLanes && !(lane_width == kWideBatchLanes && wide_lanes_supported()))
    throw std::invalid_argument("simulate_batch: lane width " + std::to_string(lane_width) + " is not available here (" +
                                std::to_string(kBatchLanes) + (wide_lanes_supported() ? " or 16" : "") + ")");
  // The wide path serves the sample scope (batch_rollout.hpp).
  const int widest = scope == IndexScope::kSamples ? lane_width : kBatchLanes;
  for (const Eigen::VectorXd& theta : population) check_parameters(family, scenario, theta);
  if (abandon_above != nullptr && abandon_above->size() != population.size())
    throw std::invalid_argument("simulate_batch: " + std::to_string(abandon_above->size()) + " thresholds for " +
                                std::to_string(population.size()) + " members");
  const int members = static_cast<int>(population.size());
  std::vector<Indices<double>> out(population.size());
  const int min_width = abandon_above != nullptr ? 2 : 1;
  const std::vector<Chunk> chunks = has_lanes_path(family) ? plan_chunks(members, min_width, widest) : std::vector<Chunk>{};
  const int units = has_lanes_path(family) ? static_cast<int>(chunks.size()) : members;
  // E(t_n) depends on the scenario and n only: with more than one chunk, computed once here
  // (the same values each chunk would compute; measured: the draws and the current's
  // sin/cos were half of a realistic-suite rollout).
  std::vector<Vec3<double>> disturbance;
  if (chunks.size() > 1 && scenario.disturbance.level != 0.0) {
    disturbance.resize(static_cast<size_t>(scenario.steps()));
    for (long n = 0; n < scenario.steps(); ++n) disturbance[static_cast<size_t>(n)] = process_disturbance(scenario.disturbance, n);
  }
  // Each unit writes only its own members' results (support/parallel_for.hpp).
  parallel_for(units, threads, [&](int u) {
    if (!has_lanes_path(family)) {
      out[u] = simulate(family, scenario, population[u], nullptr, 1, scope);
      return;
    }
    const Chunk& c = chunks[u];
    const double* theta[kWideBatchLanes];
    for (int l = 0; l < c.count; ++l) theta[l] = population[c.begin + l].data();
    LaneInputs inputs;
    inputs.abandon_above = abandon_above != nullptr ? abandon_above->data() + c.begin : nullptr;
    inputs.disturbance_table = disturbance.empty() ? nullptr : disturbance.data();
    family->simulate_lanes(scenario, theta, c.count, c.width, scope, &out[c.begin], inputs);
  });
  for (Indices<double>& r : out) score_nonfinite_objective(&r);  // as simulate() does
  return out;
}

}  // namespace auvtune
