// Fuzzy inference for one FSMC channel (docs/model.md): both outputs λ and k from one (a, b).
//
//   BM_ScheduleExact            controllers/fuzzy_scheduler.hpp, exact centroid
//   BM_ScheduleSampled/points   the sampled reference mode (101 = MATLAB's default, 1001)
//   BM_Fuzzylite/resolution     fuzzylite 6 on the same system, one engine with two
//                               outputs; 100 = IntegralDefuzzifier::defaultResolution()
//
// The inputs cycle through a pre-generated, fixed-seed array of (a, b) pairs so the
// branches (which rule region, which side of each crossing) are not trivially predicted.
// One item = one channel inference (λ and k).
#include "controllers/fuzzy_scheduler.hpp"

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <vector>

namespace {

using auvtune::ChannelSchedule;
using auvtune::Universe;

// docs/model.md universes; peaks in a plausible tuned configuration (λ peaks deliberately
// unsorted: the scheduler sorts them).
const Universe<double> kLambdaUniverse{0.1, 10.0};
const Universe<double> kKUniverse{0.1, 150.0};
const std::array<double, 3> kLambdaPeaks{4.0, 1.0, 8.0};
const std::array<double, 3> kKPeaks{10.0, 60.0, 120.0};

constexpr std::size_t kInputs = 4096;  // power of two: cheap cycling

struct Input {
  double a, b;
};

const std::vector<Input>& inputs() {
  static const std::vector<Input> v = [] {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Input> out(kInputs);
    for (Input& in : out) in = {unit(rng), unit(rng)};
    return out;
  }();
  return v;
}

void BM_ScheduleExact(benchmark::State& state) {
  const std::vector<Input>& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& x = in[i++ & (kInputs - 1)];
    ChannelSchedule<double> g =
        auvtune::schedule(x.a, x.b, kLambdaPeaks, kKPeaks, kLambdaUniverse, kKUniverse);
    benchmark::DoNotOptimize(g);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScheduleExact);

void BM_ScheduleSampled(benchmark::State& state) {
  const int n_points = static_cast<int>(state.range(0));
  const std::vector<Input>& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& x = in[i++ & (kInputs - 1)];
    ChannelSchedule<double> g = auvtune::schedule_sampled(
        x.a, x.b, kLambdaPeaks, kKPeaks, kLambdaUniverse, kKUniverse, n_points);
    benchmark::DoNotOptimize(g);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScheduleSampled)->ArgName("points")->Arg(101)->Arg(1001);

// The same system in fuzzylite: inputs a, b; outputs lambda and k sharing the rules.
class FuzzyliteChannel {
 public:
  explicit FuzzyliteChannel(int resolution) {
    a_ = new fl::InputVariable("a", 0.0, 1.0);
    b_ = new fl::InputVariable("b", 0.0, 1.0);
    for (fl::InputVariable* v : {a_, b_}) {
      v->addTerm(new fl::Triangle("L", 0.0, 0.0, 0.5));
      v->addTerm(new fl::Triangle("M", 0.0, 0.5, 1.0));
      v->addTerm(new fl::Triangle("H", 0.5, 1.0, 1.0));
      engine_.addInputVariable(v);
    }
    lambda_ = add_output("lambda", kLambdaUniverse, kLambdaPeaks, resolution);
    k_ = add_output("k", kKUniverse, kKPeaks, resolution);
    auto* rules = new fl::RuleBlock("rules");
    rules->setConjunction(new fl::Minimum);
    rules->setDisjunction(new fl::Maximum);
    rules->setImplication(new fl::Minimum);
    rules->setActivation(new fl::General);
    // docs/model.md rule table, the same antecedents for both outputs.
    for (const char* text :
         {"if a is L and b is L then lambda is L and k is L",
          "if a is L and b is M then lambda is L and k is L",
          "if a is L and b is H then lambda is M and k is M",
          "if a is M and b is L then lambda is M and k is M",
          "if a is M and b is M then lambda is M and k is M",
          "if a is M and b is H then lambda is H and k is H",
          "if a is H and b is L then lambda is H and k is H",
          "if a is H and b is M then lambda is H and k is H",
          "if a is H and b is H then lambda is H and k is H"}) {
      rules->addRule(fl::Rule::parse(text, &engine_));
    }
    engine_.addRuleBlock(rules);
  }

  ChannelSchedule<double> evaluate(double a, double b) {
    a_->setValue(a);
    b_->setValue(b);
    engine_.process();
    return {lambda_->getValue(), k_->getValue()};
  }

 private:
  fl::OutputVariable* add_output(const std::string& name, const Universe<double>& u,
                                 std::array<double, 3> p, int resolution) {
    std::sort(p.begin(), p.end());
    auto* out = new fl::OutputVariable(name, u.lo, u.hi);
    out->addTerm(new fl::Triangle("L", u.lo, p[0], p[1]));
    out->addTerm(new fl::Triangle("M", p[0], p[1], p[2]));
    out->addTerm(new fl::Triangle("H", p[1], p[2], u.hi));
    out->setAggregation(new fl::Maximum);
    out->setDefuzzifier(new fl::Centroid(resolution));
    out->setDefaultValue(0.5 * (u.lo + u.hi));
    engine_.addOutputVariable(out);
    return out;
  }

  fl::Engine engine_;
  fl::InputVariable* a_;
  fl::InputVariable* b_;
  fl::OutputVariable* lambda_;
  fl::OutputVariable* k_;
};

void BM_Fuzzylite(benchmark::State& state) {
  FuzzyliteChannel channel(static_cast<int>(state.range(0)));
  const std::vector<Input>& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& x = in[i++ & (kInputs - 1)];
    ChannelSchedule<double> g = channel.evaluate(x.a, x.b);
    benchmark::DoNotOptimize(g);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Fuzzylite)
    ->ArgName("resolution")
    ->Arg(fl::IntegralDefuzzifier::defaultResolution())
    ->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
