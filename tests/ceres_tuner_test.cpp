// Ceres Solver as a tuner (docs/tuners.md): the four variants on analytic functions, bounds,
// budget, the exception barrier, and the O ≥ c assumption of the trust region.
#include "tuners/ceres_tuner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "closed_loop/controller_family.hpp"
#include "objectives/auv_objective.hpp"
#include "tuners/analytic_objectives.hpp"

namespace auvtune::tuners {
namespace {

using ::testing::HasSubstr;
using Kind = AnalyticObjective::Kind;

TunerRunOptions RunWith(int budget) {
  TunerRunOptions run;
  run.budget = budget;
  return run;
}

CeresOptions Variant(CeresMethod method, bool numeric) {
  CeresOptions o;
  o.method = method;
  o.numeric_derivatives = numeric;
  return o;
}

class EveryVariant : public ::testing::TestWithParam<std::tuple<CeresMethod, bool>> {
 protected:
  CeresOptions options() const { return Variant(std::get<0>(GetParam()), std::get<1>(GetParam())); }
};

TEST_P(EveryVariant, ConvergesOnTheSphere) {
  const AnalyticObjective f(Kind::kSphere, Eigen::Vector4d(1.0, -2.0, 3.5, 0.25), -5.0, 5.0);
  const Summary s = run_ceres(f, RunWith(1000), options());
  EXPECT_LT(s.best_cost, 1e-6) << s.BriefReport() << " | " << s.message;
  EXPECT_LT((s.best_theta - f.optimum()).norm(), 1e-3);
  EXPECT_EQ(s.termination_reason, TerminationReason::kConverged) << s.message;
  EXPECT_EQ(s.tuner, options().tuner_name());
  if (options().numeric_derivatives) {
    EXPECT_EQ(s.gradient_evaluations, 0);
  } else {
    EXPECT_EQ(s.gradient_evaluations, s.evaluations_used);
  }
  EXPECT_EQ(s.trace.front().theta, Eigen::Vector4d::Zero());  // starts at the box centre
  ASSERT_FALSE(s.iteration_best_cost.empty());
  // Iteration 0 includes the start's finite-difference probes, which may already improve.
  EXPECT_LE(s.iteration_best_cost.front(), s.initial_cost);
  EXPECT_TRUE(std::is_sorted(s.iteration_best_cost.rbegin(), s.iteration_best_cost.rend()));
}

TEST_P(EveryVariant, FindsTheOptimumOnTheBoundary) {
  const AnalyticObjective f(Kind::kSphere, Eigen::Vector3d(7.0, -2.0, -9.0), -5.0, 5.0);
  const Summary s = run_ceres(f, RunWith(2000), options());
  EXPECT_NEAR(s.best_theta[0], 5.0, 1e-4) << s.message;
  EXPECT_NEAR(s.best_theta[1], -2.0, 1e-4) << s.message;
  EXPECT_NEAR(s.best_theta[2], -5.0, 1e-4) << s.message;
  EXPECT_NEAR(s.best_cost, 20.0, 1e-6);
}

TEST_P(EveryVariant, StopsAtTheBudgetWithoutFailing) {
  const AnalyticObjective f(Kind::kRosenbrock, Eigen::Vector4d(0.5, -0.5, 0.25, 0.0), -2.0, 2.0);
  const Summary s = run_ceres(f, RunWith(40), options());
  EXPECT_EQ(s.evaluations_used, 40);
  EXPECT_EQ(s.termination_reason, TerminationReason::kBudgetExhausted) << s.message;
  EXPECT_LT(s.best_cost, s.initial_cost);
}

INSTANTIATE_TEST_SUITE_P(ceres_tuner, EveryVariant,
                         ::testing::Combine(::testing::Values(CeresMethod::kTrustRegion,
                                                              CeresMethod::kLbfgs),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) == CeresMethod::kTrustRegion
                                                  ? "TrustRegion"
                                                  : "Lbfgs") +
                                  (std::get<1>(info.param) ? "Numeric" : "Analytic");
                         });

TEST(ceres_tuner, LbfgsSolvesRosenbrock) {
  const AnalyticObjective f(Kind::kRosenbrock, Eigen::Vector4d(0.5, -0.5, 0.25, 0.0), -2.0, 2.0);
  const Summary s = run_ceres(f, RunWith(2000), Variant(CeresMethod::kLbfgs, false));
  EXPECT_LT(s.best_cost, 1e-8) << s.message;
}

TEST(ceres_tuner, TrustRegionRevisitsNoPointForItsJacobian) {
  // The accepted point's Jacobian comes from the cache: on the sphere the trust region
  // needs one evaluation per iteration (start + 1 exact step + 1 to confirm).
  const AnalyticObjective f(Kind::kSphere, Eigen::Vector3d(1.0, -2.0, 3.5), -5.0, 5.0);
  const Summary s = run_ceres(f, RunWith(100), Variant(CeresMethod::kTrustRegion, false));
  EXPECT_LE(s.evaluations_used, 4) << s.message;
  EXPECT_EQ(f.calls(), s.evaluations_used + 1);  // + validation
}

// Records the size of every batched call.
class BatchSizes : public AnalyticObjective {
 public:
  BatchSizes() : AnalyticObjective(Kind::kSphere, Eigen::Vector3d(0.5, -1.0, 2.0), -5.0, 5.0, false) {}
  void evaluate_batch(const std::vector<Eigen::VectorXd>& population, std::vector<double>* values,
                      int threads) const override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sizes_.push_back(static_cast<int>(population.size()));
    }
    Objective::evaluate_batch(population, values, threads);
  }
  std::vector<int> sizes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return sizes_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<int> sizes_;
};

TEST(ceres_tuner, CentralDifferencesProbeEveryCoordinateInOneBatch) {
  for (const CeresMethod method : {CeresMethod::kTrustRegion, CeresMethod::kLbfgs}) {
    const BatchSizes f;
    const Summary s = run_ceres(f, RunWith(200), Variant(method, true));
    const std::vector<int> sizes = f.sizes();
    ASSERT_FALSE(sizes.empty());
    int batched = 0;
    for (int k : sizes) {
      EXPECT_LE(k, 6);  // at most 2 probes per coordinate
      EXPECT_GE(k, 3);  // at least one per coordinate
      batched += k;
    }
    // Every evaluation is either a probe of a batch or a single value of the method.
    EXPECT_LT(batched, s.evaluations_used);
    EXPECT_GT(batched, s.evaluations_used / 2);
    EXPECT_LT(s.best_cost, 1e-6) << s.message;
  }
}

TEST(ceres_tuner, BatchedProbesOfTheAuvObjectiveEqualItsScalarRollouts) {
  Scenario scenario;
  scenario.horizon_s = 0.5;
  const AuvObjective objective(parse_family("smc"), scenario);
  const Summary s = run_ceres(objective, RunWith(40), Variant(CeresMethod::kTrustRegion, true));
  ASSERT_EQ(s.trace.size(), 40u);
  for (const TraceRow& row : s.trace) EXPECT_EQ(row.value, objective.evaluate(row.theta));
}

// Sphere shifted down by 1: O < 0 near the optimum.
class NegativeSphere : public AnalyticObjective {
 public:
  NegativeSphere() : AnalyticObjective(Kind::kSphere, Eigen::Vector2d(1.0, 2.0), -5.0, 5.0) {}
  double evaluate(const Eigen::VectorXd& t) const override {
    return AnalyticObjective::evaluate(t) - 1.0;
  }
  double evaluate_with_gradient(const Eigen::VectorXd& t, Eigen::VectorXd* g) const override {
    return AnalyticObjective::evaluate_with_gradient(t, g) - 1.0;
  }
};

TEST(ceres_tuner, TrustRegionReportsValuesBelowTheAssumedLowerBound) {
  const NegativeSphere f;
  const Summary below = run_ceres(f, RunWith(200), Variant(CeresMethod::kTrustRegion, false));
  EXPECT_THAT(below.message, HasSubstr("O < objective_lower_bound 0"));
  EXPECT_LT(below.best_cost, 0.0);
  CeresOptions shifted = Variant(CeresMethod::kTrustRegion, false);
  shifted.objective_lower_bound = -1.0;
  const Summary s = run_ceres(f, RunWith(200), shifted);
  EXPECT_NEAR(s.best_cost, -1.0, 1e-9) << s.message;
  EXPECT_THAT(s.message, ::testing::Not(HasSubstr("objective_lower_bound")));
}

class ThrowingSphere : public AnalyticObjective {
 public:
  ThrowingSphere()
      : AnalyticObjective(Kind::kRosenbrock, Eigen::Vector3d(0.5, 0.5, 0.5), -2.0, 2.0) {}
  double evaluate(const Eigen::VectorXd& t) const override {
    maybe_throw();
    return AnalyticObjective::evaluate(t);
  }
  double evaluate_with_gradient(const Eigen::VectorXd& t, Eigen::VectorXd* g) const override {
    maybe_throw();
    return AnalyticObjective::evaluate_with_gradient(t, g);
  }

 private:
  void maybe_throw() const {
    if (++count_ == 9) throw std::out_of_range("simulated failure");
  }
  mutable std::atomic<int> count_{0};
};

TEST(ceres_tuner, ObjectiveExceptionPropagates) {
  for (CeresMethod method : {CeresMethod::kTrustRegion, CeresMethod::kLbfgs}) {
    for (bool numeric : {false, true}) {
      const ThrowingSphere f;
      EXPECT_THROW(run_ceres(f, RunWith(500), Variant(method, numeric)), std::out_of_range);
    }
  }
}

TEST(ceres_tuner, RunsSilently) {
  const AnalyticObjective f(Kind::kRosenbrock, Eigen::Vector3d(0.5, 0.5, 0.5), -2.0, 2.0);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  for (CeresMethod method : {CeresMethod::kTrustRegion, CeresMethod::kLbfgs})
    for (bool numeric : {false, true}) run_ceres(f, RunWith(30), Variant(method, numeric));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(ceres_tuner, RejectsBadOptionsAndMissingGradient) {
  const AnalyticObjective no_gradient(Kind::kSphere, Eigen::Vector2d(1.0, 2.0), -5.0, 5.0, false);
  auto message = [&](const CeresOptions& o) -> std::string {
    try {
      run_ceres(no_gradient, RunWith(10), o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "<no exception>";
  };
  EXPECT_THAT(message(Variant(CeresMethod::kLbfgs, false)),
              HasSubstr("tuner 'ceres:lbfgs' needs a gradient, but the objective has none"));
  CeresOptions o = Variant(CeresMethod::kTrustRegion, true);
  o.numeric_relative_step = 0.0;
  EXPECT_THAT(message(o), HasSubstr("numeric_relative_step must be finite and > 0, got 0"));
  o = Variant(CeresMethod::kTrustRegion, true);
  o.max_iterations = 0;
  EXPECT_THAT(message(o), HasSubstr("max_iterations must be >= 1, got 0"));
}

}  // namespace
}  // namespace auvtune::tuners
