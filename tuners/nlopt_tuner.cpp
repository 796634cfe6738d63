#include "tuners/nlopt_tuner.hpp"
#include "tuners/tuner_entry.hpp"

#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <optional>
#include <stdexcept>

namespace auvtune::tuners {

namespace {

const NloptAlgorithmInfo* find_algorithm(const std::string& name) {
  for (const NloptAlgorithmInfo& info : nlopt_algorithms())
    if (info.name == name) return &info;
  return nullptr;
}

std::string known_algorithms() {
  std::string out;
  for (const NloptAlgorithmInfo& info : nlopt_algorithms())
    out += (out.empty() ? "" : ", ") + info.name;
  return out;
}

nlopt::algorithm to_nlopt(const std::string& name) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0) throw std::invalid_argument("NLopt does not know algorithm '" + name + "'");
  return static_cast<nlopt::algorithm>(a);
}

bool is_mlsl(const std::string& name) { return name == "GN_MLSL_LDS"; }

bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

// State shared between run_nlopt and the C-style callback (passed as void*).
struct CallbackData {
  EvaluationBudget* budget = nullptr;
  nlopt::opt* opt = nullptr;
  bool gradient = false;
  std::exception_ptr error;
  Eigen::VectorXd theta;
  Eigen::VectorXd grad;
};

// nlopt::vfunc. `grad` is empty when NLopt does not want a gradient. Never throws: this is
// the exception barrier (nlopt.hpp's own barrier would replace the exception by a generic
// one).
double objective_callback(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* d = static_cast<CallbackData*>(data);
  try {
    for (size_t i = 0; i < x.size(); ++i) d->theta[static_cast<Eigen::Index>(i)] = x[i];
    std::optional<double> value;
    if (d->gradient) {
      value = d->budget->evaluate_with_gradient(d->theta, &d->grad);
      if (value)
        for (size_t i = 0; i < grad.size(); ++i) grad[i] = d->grad[static_cast<Eigen::Index>(i)];
    } else {
      value = d->budget->evaluate(d->theta);
    }
    if (value) return *value;
    // Budget spent: stop cleanly. The value is never used for the result (the summary takes
    // its best from the EvaluationBudget).
  } catch (...) {
    d->error = std::current_exception();
  }
  for (double& g : grad) g = 0.0;
  d->opt->force_stop();
  return HUGE_VAL;
}

TerminationReason to_reason(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return TerminationReason::kConverged;
    case nlopt::MAXEVAL_REACHED:
      return TerminationReason::kBudgetExhausted;
    case nlopt::MAXTIME_REACHED:
      return TerminationReason::kIterationLimit;
    default:
      return TerminationReason::kSolverFailure;
  }
}

}  // namespace

const std::vector<NloptAlgorithmInfo>& nlopt_algorithms() {
  static const std::vector<NloptAlgorithmInfo> table = {
      {"GN_DIRECT_L", false, true,
       "DIRECT-L (Gablonsky-Kelley): deterministic global search dividing the box into rectangles"},
      {"GN_CRS2_LM", false, true,
       "controlled random search with local mutation (Kaelo-Ali): stochastic global"},
      {"GN_ISRES", false, true,
       "improved stochastic ranking evolution strategy (Runarsson-Yao): stochastic global"},
      {"GN_ESCH", false, true, "ESCH evolutionary algorithm (da Silva Santos): stochastic global"},
      {"GN_MLSL_LDS", false, true,
       "multi-level single-linkage from a Sobol sequence, local searches by LN_BOBYQA "
       "(configurable)"},
      {"LN_BOBYQA", false, false,
       "BOBYQA (Powell): derivative-free local search on quadratic models, from x0 (default the box centre)"},
      {"LN_NELDERMEAD", false, false,
       "Nelder-Mead simplex: derivative-free local, from x0 (default the box centre)"},
      {"LN_SBPLX", false, false,
       "Subplex (Rowan): Nelder-Mead on subspaces, derivative-free local, from x0 (default the box centre)"},
      {"LN_COBYLA", false, false,
       "COBYLA (Powell): derivative-free local on linear models, from x0 (default the box centre)"},
      {"LD_LBFGS", true, false,
       "low-storage BFGS (Luksan): gradient-based local, from x0 (default the box centre); needs a gradient"},
      {"LD_MMA", true, false,
       "method of moving asymptotes (Svanberg): gradient-based local, from x0 (default the box "
       "centre); needs a gradient"},
  };
  return table;
}

bool NloptOptions::IsValid(std::string* why) const {
  const NloptAlgorithmInfo* main = find_algorithm(algorithm);
  if (!main) {
    *why = "unknown NLopt algorithm '" + algorithm + "'; supported: " + known_algorithms();
    return false;
  }
  if (is_mlsl(algorithm)) {
    const NloptAlgorithmInfo* local = find_algorithm(local_algorithm);
    if (!local || local->global) {
      *why = "local_algorithm must be a local (LN_/LD_) algorithm of the table, got '" +
             local_algorithm + "'";
      return false;
    }
  }
  const std::pair<const char*, double> tolerances[] = {
      {"xtol_rel", xtol_rel},
      {"ftol_rel", ftol_rel},
      {"ftol_abs", ftol_abs},
      {"local_xtol_rel", local_xtol_rel},
      {"local_ftol_rel", local_ftol_rel},
      {"initial_step_fraction", initial_step_fraction}};
  for (const auto& [name, value] : tolerances) {
    if (!non_negative(value)) {
      *why = std::string(name) + " must be finite and >= 0, got " + format_double(value);
      return false;
    }
  }
  if (population < 0) {
    *why = "population must be >= 0, got " + std::to_string(population);
    return false;
  }
  return true;
}

bool NloptOptions::uses_gradient() const {
  const NloptAlgorithmInfo* main = find_algorithm(algorithm);
  if (main && main->uses_gradient) return true;
  if (is_mlsl(algorithm)) {
    const NloptAlgorithmInfo* local = find_algorithm(local_algorithm);
    return local && local->uses_gradient;
  }
  return false;
}

Summary run_nlopt(const Objective& objective, const TunerRunOptions& run,
                  const NloptOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "nlopt options");
  const std::string tuner = "nlopt:" + options.algorithm;
  if (options.uses_gradient() && !objective.has_gradient())
    throw std::invalid_argument("tuner '" + tuner +
                                "' needs a gradient, but the objective has none");
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);
  const int n = budget.dimension();
  const Bounds& bounds = budget.bounds();

  nlopt::opt opt(to_nlopt(options.algorithm), static_cast<unsigned>(n));
  CallbackData data;
  data.budget = &budget;
  data.opt = &opt;
  data.gradient = options.uses_gradient();
  data.theta.resize(n);
  data.grad.resize(n);

  const std::vector<double> lower(bounds.lower.data(), bounds.lower.data() + n);
  const std::vector<double> upper(bounds.upper.data(), bounds.upper.data() + n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(objective_callback, &data);
  opt.set_maxeval(run.budget);
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_ftol_abs(options.ftol_abs);
  if (options.population > 0) opt.set_population(static_cast<unsigned>(options.population));
  if (options.initial_step_fraction > 0.0) {
    std::vector<double> step(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      step[static_cast<size_t>(i)] = options.initial_step_fraction * (upper[i] - lower[i]);
    opt.set_initial_step(step);
  }
  if (is_mlsl(options.algorithm)) {
    nlopt::opt local(to_nlopt(options.local_algorithm), static_cast<unsigned>(n));
    local.set_xtol_rel(options.local_xtol_rel);
    local.set_ftol_rel(options.local_ftol_rel);
    opt.set_local_optimizer(local);
  }

  // Start at x0, default the centre of the box.
  const Eigen::VectorXd start = detail::start_point(budget, run);
  std::vector<double> x(start.data(), start.data() + n);
  double f = 0.0;
  std::string failure;
  {
    nlopt::srand(static_cast<unsigned long>(run.seed));
    try {
      opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      // Our callback stopped the run (budget spent or an exception, handled below).
    } catch (const nlopt::roundoff_limited&) {
      // An outcome, not an error: reported through last_optimize_result().
    } catch (const std::invalid_argument& e) {
      if (!data.error)
        throw std::invalid_argument("NLopt rejected the problem for '" + tuner + "': " + e.what());
    } catch (const std::runtime_error& e) {
      failure = e.what();  // NLOPT_FAILURE: an outcome
    }
  }
  if (data.error) std::rethrow_exception(data.error);

  const nlopt::result result = opt.last_optimize_result();
  TerminationReason reason = to_reason(result);
  if (budget.refused() || (result == nlopt::FORCED_STOP && budget.exhausted()))
    reason = TerminationReason::kBudgetExhausted;
  std::string message =
      std::string("NLopt ") + nlopt_result_to_string(static_cast<nlopt_result>(result));
  if (result == nlopt::FORCED_STOP && budget.refused()) message += " (by the evaluation budget)";
  if (!failure.empty()) message += " (" + failure + ")";
  if (is_mlsl(options.algorithm)) message += ", local " + options.local_algorithm;

  const double initial_cost = budget.first_value();
  return detail::finish_summary(budget, run, tuner, reason, message, initial_cost, {});
}

}  // namespace auvtune::tuners

namespace auvtune::tuners {
namespace {
NloptOptions nlopt_options(const std::string& algorithm, const OptionMap& map) {
  NloptOptions o;
  o.algorithm = algorithm;
  OptionReader r("nlopt:" + algorithm, map);
  r.read("local_algorithm", &o.local_algorithm);
  r.read("xtol_rel", &o.xtol_rel);
  r.read("ftol_rel", &o.ftol_rel);
  r.read("ftol_abs", &o.ftol_abs);
  r.read("local_xtol_rel", &o.local_xtol_rel);
  r.read("local_ftol_rel", &o.local_ftol_rel);
  r.read("population", &o.population);
  r.read("initial_step_fraction", &o.initial_step_fraction);
  r.finish();
  detail::require_valid(o, "nlopt options");
  return o;
}
}  // namespace

std::vector<TunerEntry> nlopt_tuner_entries() {
  std::vector<TunerEntry> out;
  for (const NloptAlgorithmInfo& a : nlopt_algorithms()) {
    const std::string name = a.name;
    out.push_back({{"nlopt:" + name,
                    "NLopt " + a.description +
                        " (--opt xtol_rel, ftol_rel, ftol_abs, population, initial_step_fraction, local_*)",
                    a.uses_gradient, a.global && name != "GN_DIRECT_L", name != "GN_DIRECT_L", !a.global},
                   [name](const OptionMap& m) { nlopt_options(name, m); },
                   [name](const Objective& f, const TunerRunOptions& run, const OptionMap& m) {
                     return run_nlopt(f, run, nlopt_options(name, m));
                   }});
  }
  return out;
}

}  // namespace auvtune::tuners
