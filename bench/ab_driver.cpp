// The driver of the in-process A/B comparison (scripts/bench_ab_inprocess.sh). Two builds of
// the rollout in one process — the base's headers and the candidate's, each compiled from
// bench/ab_variant.cpp under its own namespace — and the straightforward scalar baseline
// (bench/straightforward_rollout.hpp, the candidate's, compiled in bench/ab_baseline.cpp). It
// runs them in turn, round after round, in an order that rotates each round, so a machine that
// changes speed within seconds (a VM that moves between a fast and a slow state) slows every
// side alike; whole benchmark processes run one after another (scripts/bench_ab.sh) see such
// changes as differences between the versions.
//
//   ab_driver --controllers smc,sta,fsmc --path scalar|lanes|wide [--rounds N] [--allow-different]
//
// Every round runs every controller's sides once (base, new, and on the scalar path the
// baseline of SMC and STA; it has no FSMC). Reports per controller and side the minimum and
// the median time of one call (one 40 s rollout; on the lanes path one 4-lane chunk, 4
// rollouts; on the wide path one 16-lane AVX-512 chunk where the CPU has it, exit 3 where
// not), the ratio of the minima, the median and quartiles of the per-round ratios new/base
// (paired: the two ran milliseconds apart), each side against the baseline, and with SMC in
// the list each side's minimum per controller relative to its SMC's (FSMC/SMC, measured side
// by side). Checks that both sides compute the same objective bits: exit 1 if not (unless
// --allow-different, for a change meant to move results), 2 on bad usage, 0 otherwise.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

double ab_baseline(int controller, const double* theta);
double ab_base_scalar(int controller, const double* theta);
void ab_base_chunk(int controller, int lanes, const double* theta, double* objectives);
double ab_new_scalar(int controller, const double* theta);
void ab_new_chunk(int controller, int lanes, const double* theta, double* objectives);

namespace {

// The θ bench/bench_parameters.hpp runs each family with: the paper's Table 3 (paper/table3.csv)
// for SMC and STA, the fixed FSMC θ of the committed benchmark results.
const double kThetaSmc[6] = {3, 3, 2, 5, 40, 3};
const double kThetaSta[9] = {7.9688, 8.1531, 4.1587, 134.0524, 121.8453, 13.9245, 29.4296, 12.2544, 7.2159};
const double kThetaFsmc[18] = {1, 3, 6, 1, 3, 6, 1, 2, 4, 5, 20, 60, 10, 40, 140, 1, 5, 20};

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr,
               "ab_driver: %s\nusage: ab_driver --controllers smc,sta,fsmc --path scalar|lanes|wide [--rounds N] "
               "[--allow-different]\n",
               message.c_str());
  std::exit(2);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double frac = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] + frac * (v[i + 1] - v[i]) : v[i];
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

// One controller's comparison: its θ, and per side (base, new, baseline) the times and the
// objective bits (one per lane of a chunk).
struct Comparison {
  std::string name;
  int controller = 0;  // bench/ab_variant.cpp's order: 0 SMC, 1 STA, 2 FSMC
  const double* theta = nullptr;
  bool with_baseline = false;
  std::vector<double> ms[3];
  std::vector<double> paired;  // new / base of the same round
  double objective[3][16] = {};
  double min_of(int side) const { return *std::min_element(ms[side].begin(), ms[side].end()); }
};

int main(int argc, char** argv) {
  std::string controllers, path;
  int rounds = 30;
  bool allow_different = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--controllers") controllers = value();
    else if (arg == "--path") path = value();
    else if (arg == "--rounds") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 100000) usage("--rounds " + v + ": not an integer in 1..100000");
      rounds = static_cast<int>(n);
    } else if (arg == "--allow-different") allow_different = true;
    else usage("unknown argument '" + arg + "'");
  }
  if (path != "scalar" && path != "lanes" && path != "wide")
    usage("--path '" + path + "': not one of scalar, lanes, wide");
  const bool lanes = path != "scalar";
  const int lane_count = path == "scalar" ? 1 : path == "lanes" ? 4 : 16;
  // The test of closed_loop/batch_rollout.cpp's cpu_has_wide_lanes (libgcc also checks that the
  // OS saves the 512-bit state).
  if (path == "wide" && !(__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512cd"))) {
    std::printf("in-process A/B, wide path: skipped, this CPU has no AVX-512\n");
    return 3;
  }
  std::vector<Comparison> comparisons;
  std::size_t from = 0;
  while (from <= controllers.size()) {
    const std::size_t comma = std::min(controllers.find(',', from), controllers.size());
    Comparison c;
    c.name = controllers.substr(from, comma - from);
    if (c.name == "smc") c.controller = 0, c.theta = kThetaSmc;
    else if (c.name == "sta") c.controller = 1, c.theta = kThetaSta;
    else if (c.name == "fsmc") c.controller = 2, c.theta = kThetaFsmc;
    else usage("--controllers: '" + c.name + "' is not one of smc, sta, fsmc");
    c.with_baseline = !lanes && c.controller != 2;
    comparisons.push_back(c);
    from = comma + 1;
  }

  const auto run = [&](Comparison& c, int side) {
    if (side == 2) {
      c.objective[2][0] = ab_baseline(c.controller, c.theta);
    } else if (lanes) {
      (side == 0 ? ab_base_chunk : ab_new_chunk)(c.controller, lane_count, c.theta, c.objective[side]);
    } else {
      c.objective[side][0] = (side == 0 ? ab_base_scalar : ab_new_scalar)(c.controller, c.theta);
    }
  };
  const bool progress = isatty(2);
  for (int r = 0; r < rounds; ++r) {
    for (Comparison& c : comparisons) {
      const int sides = c.with_baseline ? 3 : 2;
      double this_round[3] = {};
      for (int j = 0; j < sides; ++j) {
        const int side = (r + j) % sides;  // the order rotates: no side always runs first
        const auto t0 = std::chrono::steady_clock::now();
        run(c, side);
        const auto t1 = std::chrono::steady_clock::now();
        this_round[side] = std::chrono::duration<double, std::milli>(t1 - t0).count();
        c.ms[side].push_back(this_round[side]);
      }
      c.paired.push_back(this_round[1] / this_round[0]);
    }
    if (progress) std::fprintf(stderr, "\rround %d/%d", r + 1, rounds);
  }
  if (progress) std::fprintf(stderr, "\r\033[K");

  const char* names[3] = {"base", "new", "baseline"};
  bool all_same = true;
  std::printf("in-process A/B, %s path (%s), %d rounds\n", path.c_str(),
              lane_count == 16 ? "one 16-lane chunk of 40 s rollouts per call"
              : lanes          ? "one 4-lane chunk of 40 s rollouts per call"
                               : "one 40 s rollout per call",
              rounds);
  for (const Comparison& c : comparisons) {
    const int sides = c.with_baseline ? 3 : 2;
    std::printf(" %s\n  %-9s %10s %10s %10s%s\n", c.name.c_str(), "side", "min ms", "median ms", "min/base",
                c.with_baseline ? "  min/baseline" : "");
    for (int side = 0; side < sides; ++side) {
      std::printf("  %-9s %10.3f %10.3f %10.3f", names[side], c.min_of(side), quantile(c.ms[side], 0.5),
                  c.min_of(side) / c.min_of(0));
      if (c.with_baseline) std::printf("  %13.3f", c.min_of(side) / c.min_of(2));
      std::printf("\n");
    }
    std::printf("  new/base, paired by round: median %.3f, quartiles %.3f-%.3f\n", quantile(c.paired, 0.5),
                quantile(c.paired, 0.25), quantile(c.paired, 0.75));
    bool same = true;
    for (int l = 0; l < lane_count; ++l) same = same && bits(c.objective[0][l]) == bits(c.objective[1][l]);
    all_same = all_same && same;
    std::printf("  objective: base %.17g, new %.17g: %s\n", c.objective[0][0], c.objective[1][0],
                same ? "the same bits" : "DIFFERENT");
    if (c.with_baseline)
      std::printf("  baseline objective %.17g (libm's sin/cos: not the same bits, see straightforward_rollout.hpp)\n",
                  c.objective[2][0]);
  }
  const auto smc =
      std::find_if(comparisons.begin(), comparisons.end(), [](const Comparison& c) { return c.controller == 0; });
  if (smc != comparisons.end() && comparisons.size() > 1)
    for (int side = 0; side < 2; ++side) {
      std::printf(" %s, minimum relative to its SMC's:", names[side]);
      for (const Comparison& c : comparisons)
        if (c.controller != 0) std::printf(" %s %.3f", c.name.c_str(), c.min_of(side) / smc->min_of(side));
      std::printf("\n");
    }
  if (!all_same && !allow_different) {
    std::fprintf(stderr, "ab_driver: the two versions compute different objectives (--allow-different if intended)\n");
    return 1;
  }
  return 0;
}
