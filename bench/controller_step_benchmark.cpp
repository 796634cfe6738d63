// One controller step: begin_step (FSMC's gain scheduler; a no-op for SMC and
// STA) followed by one evaluation of the control law, at points of a nominal closed-loop
// trajectory. One item = one step. (A continuous-mode RK4 step evaluates the law 4 times
// and begin_step once; a sampled-mode step evaluates each once.)
//
//   BM_ControllerStep/<ctrl>         double
//   BM_ControllerStepLanes/<ctrl>    Lanes<kBatchLanes>: kBatchLanes steps per item group
//                                    (items count lane-steps)
//
// The points cycle through 4096 samples of the SMC nominal trajectory (paper-smc gains,
// every 10 ms of 40 s), so the switching branches are not trivially predicted.
#include <benchmark/benchmark.h>

#include <vector>

#include "closed_loop/controller_family.hpp"
#include "controllers/fsmc.hpp"
#include "controllers/fsmc_lanes.hpp"
#include "controllers/smc.hpp"
#include "controllers/super_twisting.hpp"
#include "closed_loop/batch_rollout.hpp"
#include "closed_loop/registered_laws.hpp"
#include "bench/bench_parameters.hpp"

namespace {

using namespace auvtune;

constexpr int kPoints = 4096;  // power of two: cheap cycling

Eigen::VectorXd theta_of(ControllerFamily family) { return bench::representative_theta(family); }

// The (ζ, ν, t) samples of a nominal trajectory.
struct Sample {
  double t_s;
  Vec3<double> pose, nu;
};

const std::vector<Sample>& samples() {
  static const std::vector<Sample> v = [] {
    const Scenario s;
    Trace trace;
    simulate(parse_family("smc"), s, theta_of(parse_family("smc")), &trace, 10);
    std::vector<Sample> out;
    for (int i = 0; i < kPoints; ++i) {
      const TraceRow& row = trace[static_cast<size_t>(i) % trace.size()];
      out.push_back({row.t_s, row.pose, row.nu});
    }
    return out;
  }();
  return v;
}

template <typename S>
ControlPoint<S> make_point(const Scenario& s, double t_s, const Vec3<S>& pose, const Vec3<S>& nu) {
  ControlPoint<S> p;
  p.t_s = t_s;
  p.pose_earth = pose;
  p.nu_body = nu;
  sin_cos(pose[2], &p.sin_psi, &p.cos_psi);
  p.ref = s.reference.at(t_s);
  return p;
}

template <template <typename> class C>
void BM_ControllerStep(benchmark::State& state, ControllerFamily family) {
  const Scenario s;
  const Eigen::VectorXd theta = theta_of(family);
  std::vector<ControlPoint<double>> points;
  for (const Sample& x : samples()) points.push_back(make_point<double>(s, x.t_s, x.pose, x.nu));
  C<double> controller(s.controller_settings(), theta.data());
  double xc[C<double>::kStates > 0 ? C<double>::kStates : 1] = {};
  LawOutput<double, C<double>::kStates> out;
  size_t i = 0;
  for (auto _ : state) {
    const ControlPoint<double>& p = points[i++ & (kPoints - 1)];
    controller.begin_step(p, xc);
    controller.law(p, xc, &out);
    benchmark::DoNotOptimize(out.tau_body.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// The law only, on lane packs: kBatchLanes different points per evaluation.
template <template <typename> class C>
void BM_ControllerStepLanes(benchmark::State& state, ControllerFamily family) {
  using L = Lanes<kBatchLanes>;
  const Scenario s;
  const Eigen::VectorXd theta = theta_of(family);
  std::vector<ControlPoint<L>> points;
  for (int i = 0; i < kPoints; ++i) {
    Vec3<L> pose, nu;
    for (int c = 0; c < 3; ++c) {
      pose[c] = L(0.0);
      nu[c] = L(0.0);
      for (int l = 0; l < kBatchLanes; ++l) {
        const Sample& x = samples()[(i + l * 997) & (kPoints - 1)];
        pose[c].set(l, x.pose[c]);
        nu[c].set(l, x.nu[c]);
      }
    }
    points.push_back(make_point<L>(s, samples()[i].t_s, pose, nu));
  }
  std::vector<L> theta_lanes;
  for (int k = 0; k < theta.size(); ++k) theta_lanes.push_back(L(theta[k]));
  C<L> controller(s.controller_settings(), theta_lanes.data());
  L xc[C<L>::kStates > 0 ? C<L>::kStates : 1];
  for (L& x : xc) x = L(0.0);
  LawOutput<L, C<L>::kStates> out;
  size_t i = 0;
  for (auto _ : state) {
    const ControlPoint<L>& p = points[i++ & (kPoints - 1)];
    controller.begin_step(p, xc);
    controller.law(p, xc, &out);
    benchmark::DoNotOptimize(out.tau_body.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kBatchLanes);
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_ControllerStep/smc", BM_ControllerStep<Smc>, parse_family("smc"));
  benchmark::RegisterBenchmark("BM_ControllerStep/sta", BM_ControllerStep<SuperTwisting>, parse_family("sta"));
  benchmark::RegisterBenchmark("BM_ControllerStep/fsmc", BM_ControllerStep<Fsmc>, parse_family("fsmc"));
  benchmark::RegisterBenchmark("BM_ControllerStepLanes/smc", BM_ControllerStepLanes<Smc>, parse_family("smc"));
  benchmark::RegisterBenchmark("BM_ControllerStepLanes/sta", BM_ControllerStepLanes<SuperTwisting>,
                               parse_family("sta"));
  benchmark::RegisterBenchmark("BM_ControllerStepLanes/fsmc", BM_ControllerStepLanes<Fsmc>,
                               parse_family("fsmc"));
  benchmark::RegisterBenchmark("BM_ControllerStep/pid", BM_ControllerStep<Pid>, parse_family("pid"));
  benchmark::RegisterBenchmark("BM_ControllerStepLanes/pid", BM_ControllerStepLanes<Pid>, parse_family("pid"));
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
