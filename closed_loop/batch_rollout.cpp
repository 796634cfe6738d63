#include "closed_loop/batch_rollout.hpp"

#include "support/parallel_for.hpp"
#include <algorithm>
#include <cstdlib>
#include <utility>
#include <stdexcept>
#include <string>
#include <thread>


// Lane widths. kWideBatchLanes = 16 (two zmm registers per value, AVX-512 only), measured
// with a stand-alone timing of one 40 s chunk on a 2-core Xeon VM (AVX-512), bit-identical:
// 16 lanes 1.4-2.0x the per-rollout rate of 4 lanes (SMC 1.6, STA 1.5, FSMC 1.7-1.9; 1.3-1.5x in
// the Google Benchmark runs, BM_PopulationLanes); 32
// lanes (four zmm per value) spill and lose most of it. kBatchLanes = 4 (one ymm register per
// value): measured with
// bench/rollout_benchmark.cpp BM_BatchChunk on the project's 2-core AMD EPYC (AVX2),
// rollout_lanes flattened: 4 lanes ~24.6 M lane-steps/s, 8 lanes ~18.5 M (SMC; STA
// alike). With 8 lanes (two ymm per value) the loop state no longer fits the 16 ymm
// registers and spills; without flattening both are ~2x slower (values pass through
// memory between the non-inlined law / model / sin-cos functions). On the 2-core EPYC with
// AVX-512, after the 2026-12-18 kernel changes (is_finite, sin/cos, SMC's held states), one
// 40 s chunk through the family table: 16 lanes 2.4x (SMC), 1.8x (STA), 2.1x (FSMC) the
// per-rollout rate of 4 lanes.

namespace auvtune {
namespace {

// Members [0, members) with k wide chunks first (the last one partly filled if 16k > members),
// then full chunks of kBatchLanes, then the tail. `min_width` 2 keeps a lone tail member on
// lanes (the scalar rollout cannot abandon), so whether a member stops early does not depend
// on where in a batch it sits.
std::vector<BatchChunk> plan_with(int members, int min_width, int wide_chunks) {
  std::vector<BatchChunk> chunks;
  int begin = 0;
  for (int k = 0; k < wide_chunks && begin < members; ++k) {
    const int count = std::min(kWideBatchLanes, members - begin);
    chunks.push_back({begin, count, kWideBatchLanes});
    begin += count;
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

// Time of a chunk in units of one 4-lane chunk. Measured on the 2-core EPYC (AVX-512), one
// 40 s chunk of each width through the family table, one core: a 16-lane chunk takes
// 1.7 (SMC), 1.9 (FSMC) or 2.2 (STA) units; a 2-lane chunk or one scalar rollout 0.95-1.07,
// as long as a 4-lane one (both are bound by the latency of one rollout's step).
double chunk_cost(const BatchChunk& c) {
  return c.width == kWideBatchLanes ? 1.9 : 1.0;
}

// Finish time of the plan when `threads` threads take the chunks in order, each the next one
// as it becomes free (parallel_for's dynamic schedule), and the plan's total cost.
std::pair<double, double> makespan_and_total(const std::vector<BatchChunk>& chunks, int threads) {
  std::vector<double> load(static_cast<std::size_t>(threads), 0.0);
  double total = 0.0;
  for (const BatchChunk& c : chunks) {
    *std::min_element(load.begin(), load.end()) += chunk_cost(c);
    total += chunk_cost(c);
  }
  return {*std::max_element(load.begin(), load.end()), total};
}

}  // namespace

std::vector<BatchChunk> plan_batch_chunks(int members, int threads, int lane_width, int min_width) {
  threads = std::max(1, threads);
  std::vector<BatchChunk> best = plan_with(members, min_width, 0);
  if (lane_width != kWideBatchLanes) return best;
  std::pair<double, double> best_cost = makespan_and_total(best, threads);
  const int most = (members + kWideBatchLanes - 1) / kWideBatchLanes;
  for (int k = 1; k <= most; ++k) {
    std::vector<BatchChunk> plan = plan_with(members, min_width, k);
    const std::pair<double, double> cost = makespan_and_total(plan, threads);
    if (cost.first < best_cost.first - 1e-9 ||
        (cost.first < best_cost.first + 1e-9 && cost.second < best_cost.second - 1e-9)) {
      best = std::move(plan);
      best_cost = cost;
    }
  }
  return best;
}

namespace {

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

// Hardware threads (0: unknown). glibc reads the count from /sys on every call, and the
// count is fixed for the process, so it is read once.
unsigned hardware_threads() {
  static const unsigned count = std::thread::hardware_concurrency();
  return count;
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
  throw std::invalid_argument("AUVTUNE_LANES='" + value + "': expected 4" +
                              (wide_lanes_supported() ? " or 16" : " (this CPU has no 16-lane path)") +
                              ", or unset: the widest this CPU runs");
}

std::vector<Indices<double>> simulate_batch(ControllerFamily family, const Scenario& scenario,
                                            const std::vector<Eigen::VectorXd>& population, int threads,
                                            IndexScope scope, const std::vector<double>* abandon_above,
                                            int lane_width, const std::vector<Vec3<double>>* pose0) {
  if (lane_width == 0) lane_width = batch_lane_width();
  if (lane_width != kBatchLanes && !(lane_width == kWideBatchLanes && wide_lanes_supported()))
    throw std::invalid_argument("simulate_batch: lane width " + std::to_string(lane_width) + " is not available here (" +
                                std::to_string(kBatchLanes) + (wide_lanes_supported() ? " or 16" : "") + ")");
  const int widest = wide_lanes_serve(scope) ? lane_width : kBatchLanes;
  for (const Eigen::VectorXd& theta : population) check_parameters(family, scenario, theta);
  if (abandon_above != nullptr && abandon_above->size() != population.size())
    throw std::invalid_argument("simulate_batch: " + std::to_string(abandon_above->size()) + " thresholds for " +
                                std::to_string(population.size()) + " members");
  if (pose0 != nullptr && pose0->size() != population.size())
    throw std::invalid_argument("simulate_batch: " + std::to_string(pose0->size()) + " initial poses for " +
                                std::to_string(population.size()) + " members");
  const int members = static_cast<int>(population.size());
  std::vector<Indices<double>> out(population.size());
  const int min_width = abandon_above != nullptr ? 2 : 1;
  // The plan's cost model takes each thread for a core. With more threads than cores (which
  // then share the cores) it would cut the population into more, narrower chunks than the
  // cores can use, at a lower rate per lane; so it plans for the cores there are. Which chunk
  // a member runs in never changes its result.
  const unsigned cores = hardware_threads();  // 0: unknown
  const int plan_threads = cores > 0 ? std::min(threads, static_cast<int>(cores)) : threads;
  const std::vector<BatchChunk> chunks = has_lanes_path(family)
                                             ? plan_batch_chunks(members, plan_threads, widest, min_width)
                                             : std::vector<BatchChunk>{};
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
      if (pose0 == nullptr)
        out[u] = simulate(family, scenario, population[u], nullptr, 1, scope);
      else
        out[u] = simulate(family, started_from(scenario, (*pose0)[static_cast<size_t>(u)]), population[u], nullptr, 1,
                          scope);
      return;
    }
    const BatchChunk& c = chunks[u];
    const double* theta[kWideBatchLanes];
    for (int l = 0; l < c.count; ++l) theta[l] = population[c.begin + l].data();
    LaneInputs inputs;
    inputs.abandon_above = abandon_above != nullptr ? abandon_above->data() + c.begin : nullptr;
    inputs.disturbance_table = disturbance.empty() ? nullptr : disturbance.data();
    inputs.pose0 = pose0 != nullptr ? pose0->data() + c.begin : nullptr;
    family->simulate_lanes(scenario, theta, c.count, c.width, scope, &out[c.begin], inputs);
  });
  for (Indices<double>& r : out) score_nonfinite_objective(&r);  // as simulate() does
  return out;
}

}  // namespace auvtune
