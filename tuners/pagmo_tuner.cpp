#include "tuners/pagmo_tuner.hpp"

// CMA-ES and xNES only through tuners/pagmo_es.hpp: never include their pagmo headers here.
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "tuners/pagmo_es.hpp"
#include "tuners/pagmo_common.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {

namespace {

using pagmo_common::ceil_div;
using pagmo_common::pagmo_reason;
using pagmo_common::pagmo_seed;
using pagmo_common::uniform_points;

enum class Algo {
  kCmaes,
  kXnes,
  kDe,
  kSade,
  kDe1220,
  kPsoGen,
  kSga,
  kBeeColony,
  kGwo,
  kSea,
  kSimulatedAnnealing,
  kCompassSearch,
  kIhs,
  kIpopCmaes,
};

const std::pair<const char*, Algo> kAlgorithms[] = {
    {"cmaes", Algo::kCmaes},
    {"xnes", Algo::kXnes},
    {"de", Algo::kDe},
    {"sade", Algo::kSade},
    {"de1220", Algo::kDe1220},
    {"pso_gen", Algo::kPsoGen},
    {"sga", Algo::kSga},
    {"bee_colony", Algo::kBeeColony},
    {"gwo", Algo::kGwo},
    {"sea", Algo::kSea},
    {"simulated_annealing", Algo::kSimulatedAnnealing},
    {"compass_search", Algo::kCompassSearch},
    {"ihs", Algo::kIhs},
    {"ipop_cmaes", Algo::kIpopCmaes},
};

std::optional<Algo> find_algo(const std::string& name) {
  for (const auto& [n, a] : kAlgorithms)
    if (name == n) return a;
  return std::nullopt;
}

std::string known_algorithms() {
  std::string out;
  for (const auto& [n, a] : kAlgorithms) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// The one-point methods: their "population" is the start point.
bool single_point(Algo a) { return a == Algo::kSimulatedAnnealing || a == Algo::kCompassSearch; }

// What pagmo's evolve() requires (it throws below that, or for pso_gen's ring topology reads
// outside its neighbour table).
int min_population(Algo a, const PagmoOptions& o) {
  switch (a) {
    case Algo::kCmaes:
    case Algo::kIpopCmaes:
    case Algo::kDe:
      return 5;
    case Algo::kXnes:
      return 4;
    case Algo::kSade:
    case Algo::kDe1220:
      return 7;
    case Algo::kPsoGen:
      return std::max(2, o.pso_gen.neighb_param / 2);
    case Algo::kSga:
      return std::max(2, o.sga.param_s);
    case Algo::kBeeColony:
      return 2;
    case Algo::kGwo:
      return 3;
    case Algo::kSea:
    case Algo::kIhs:
    case Algo::kSimulatedAnnealing:
    case Algo::kCompassSearch:
      return 1;
  }
  return 1;
}

// The algorithm's usual population for dimension n (see the header).
int usual_population(Algo a, int n) {
  switch (a) {
    case Algo::kCmaes:
    case Algo::kIpopCmaes:
    case Algo::kXnes:
      return 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n))));
    case Algo::kDe:
    case Algo::kSade:
    case Algo::kDe1220:
      return 5 * n;
    case Algo::kPsoGen:
    case Algo::kSga:
      return 50;
    case Algo::kBeeColony:
      return 25;
    case Algo::kGwo:
      return 30;
    case Algo::kSea:
    case Algo::kIhs:
      return 10;
    case Algo::kSimulatedAnnealing:
    case Algo::kCompassSearch:
      return 1;
  }
  return 1;
}

// Evaluations per generation of pagmo's evolve() for a population of `size` (0: not
// generational).
int evaluations_per_generation(Algo a, int size) {
  switch (a) {
    case Algo::kBeeColony:
      return 2 * size;  // employed bees (+ one scout in place of one) and onlookers
    case Algo::kSea:
    case Algo::kIhs:
      return 1;
    case Algo::kSimulatedAnnealing:
    case Algo::kCompassSearch:
      return 0;
    default:
      return size;
  }
}

int population_size(Algo a, const PagmoOptions& o, int n, int budget, const std::string& tuner) {
  if (single_point(a)) return 1;
  const int minimum = min_population(a, o);
  if (o.population > 0) {
    if (o.population < minimum)
      throw std::invalid_argument("tuner " + tuner + ": population must be >= " + std::to_string(minimum) +
                                  ", got " + std::to_string(o.population));
    return o.population;
  }
  return std::max(minimum, std::min(usual_population(a, n), budget / 20));
}



// "2,3,7" → {2, 3, 7}; false for anything else (empty items, signs, non-digits).
bool parse_variants(const std::string& text, std::vector<unsigned>* out) {
  out->clear();
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    if (item.empty() || item.size() > 3 || item.find_first_not_of("0123456789") != std::string::npos) return false;
    out->push_back(static_cast<unsigned>(std::stoul(item)));
    begin = end + 1;
  }
  return !out->empty();
}

// The private stop signal thrown by the problem's fitness once the budget is spent (or the
// objective threw). Not a std::exception: nothing in pagmo mistakes it for an error of its own.
struct StopEvolve {};

// What the pagmo problem shares with run_pagmo (pagmo copies the problem; the copies point
// here). Only one thread uses it (thread_safety::none).
struct RunContext {
  EvaluationBudget* budget = nullptr;
  std::exception_ptr error;  // the objective's first exception, rethrown after evolve()
  Eigen::VectorXd theta;
  std::vector<Eigen::VectorXd> batch;
  std::vector<double> values;
};

// The pagmo user-defined problem: the EvaluationBudget as a fitness (see the header).
class BudgetedProblem {
 public:
  BudgetedProblem() = default;  // pagmo requires one
  explicit BudgetedProblem(RunContext* context) : context_(context) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    RunContext& c = *context_;
    std::optional<double> value;
    try {
      for (std::size_t i = 0; i < x.size(); ++i) c.theta[static_cast<Eigen::Index>(i)] = x[i];
      value = c.budget->evaluate(c.theta);
    } catch (...) {
      if (!c.error) c.error = std::current_exception();
      throw StopEvolve{};
    }
    if (!value) throw StopEvolve{};
    return {*value};
  }

  // Decision vectors stored one after the other; one EvaluationBudget::evaluate_batch call.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const {
    RunContext& c = *context_;
    const std::size_t n = static_cast<std::size_t>(c.theta.size());
    const std::size_t count = xs.size() / n;
    int evaluated = 0;
    try {
      c.batch.assign(count, Eigen::VectorXd(static_cast<Eigen::Index>(n)));
      for (std::size_t p = 0; p < count; ++p)
        for (std::size_t i = 0; i < n; ++i) c.batch[p][static_cast<Eigen::Index>(i)] = xs[p * n + i];
      evaluated = c.budget->evaluate_batch(c.batch, &c.values);
    } catch (...) {
      if (!c.error) c.error = std::current_exception();
      throw StopEvolve{};
    }
    if (static_cast<std::size_t>(evaluated) < count) throw StopEvolve{};
    return pagmo::vector_double(c.values.begin(), c.values.end());
  }

  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Bounds& b = context_->budget->bounds();
    return {pagmo::vector_double(b.lower.data(), b.lower.data() + b.lower.size()),
            pagmo::vector_double(b.upper.data(), b.upper.data() + b.upper.size())};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "auvtune budgeted objective"; }

 private:
  RunContext* context_ = nullptr;
};

// CMA-ES or xNES, built, evolved and destroyed by tuners/pagmo_es.cpp, with the interface of
// the pagmo algorithm objects that with_algorithm() uses.
struct EvolutionStrategy {
  const PagmoOptions* options;
  unsigned generations;
  unsigned seed;
  bool cmaes;  // else xNES

  pagmo::population evolve(pagmo::population pop) const {
    if (cmaes)
      pagmo_es::evolve_cmaes(options->cmaes, generations, seed, &pop);
    else
      pagmo_es::evolve_xnes(options->xnes, generations, seed, &pop);
    return pop;
  }
  std::string get_name() const { return cmaes ? pagmo_es::cmaes_name() : pagmo_es::xnes_name(); }
};

// Builds the pagmo algorithm for `options` and passes it to f. `generations`: pagmo's gen;
// `max_fevals`: compass_search's; `bin_size`: simulated_annealing's (0: the options').
template <typename F>
decltype(auto) with_algorithm(Algo a, const PagmoOptions& o, unsigned generations, unsigned seed,
                              unsigned max_fevals, unsigned bin_size, F&& f) {
  switch (a) {
    case Algo::kCmaes:
    case Algo::kIpopCmaes: {
      pagmo_es::check_cmaes(o.cmaes);
      return f(EvolutionStrategy{&o, generations, seed, true});
    }
    case Algo::kXnes: {
      pagmo_es::check_xnes(o.xnes);
      return f(EvolutionStrategy{&o, generations, seed, false});
    }
    case Algo::kDe: {
      const auto& c = o.de;
      pagmo::de algo(generations, c.F, c.CR, static_cast<unsigned>(c.variant), c.ftol, c.xtol, seed);
      return f(algo);
    }
    case Algo::kSade: {
      const auto& c = o.sade;
      pagmo::sade algo(generations, static_cast<unsigned>(c.variant), static_cast<unsigned>(c.variant_adptv), c.ftol,
                       c.xtol, /*memory=*/false, seed);
      return f(algo);
    }
    case Algo::kDe1220: {
      const auto& c = o.de1220;
      std::vector<unsigned> variants;
      if (!parse_variants(c.allowed_variants, &variants))
        throw std::invalid_argument("allowed_variants must be a comma-separated list of integers, got '" +
                                    c.allowed_variants + "'");
      pagmo::de1220 algo(generations, variants, static_cast<unsigned>(c.variant_adptv), c.ftol, c.xtol,
                         /*memory=*/false, seed);
      return f(algo);
    }
    case Algo::kPsoGen: {
      const auto& c = o.pso_gen;
      pagmo::pso_gen algo(generations, c.omega, c.eta1, c.eta2, c.max_vel, static_cast<unsigned>(c.variant),
                          static_cast<unsigned>(c.neighb_type), static_cast<unsigned>(c.neighb_param),
                          /*memory=*/false, seed);
      algo.set_bfe(pagmo::bfe{pagmo::member_bfe{}});  // the problem's batch_fitness
      return f(algo);
    }
    case Algo::kSga: {
      const auto& c = o.sga;
      pagmo::sga algo(generations, c.cr, c.eta_c, c.m, c.param_m, static_cast<unsigned>(c.param_s), c.crossover,
                      c.mutation, c.selection, seed);
      return f(algo);
    }
    case Algo::kBeeColony: {
      pagmo::bee_colony algo(generations, static_cast<unsigned>(o.bee_colony.limit), seed);
      return f(algo);
    }
    case Algo::kGwo: {
      pagmo::gwo algo(generations, seed);
      return f(algo);
    }
    case Algo::kSea: {
      pagmo::sea algo(generations, seed);
      return f(algo);
    }
    case Algo::kSimulatedAnnealing: {
      const auto& c = o.simulated_annealing;
      pagmo::simulated_annealing algo(c.Ts, c.Tf, static_cast<unsigned>(c.n_T_adj),
                                      static_cast<unsigned>(c.n_range_adj),
                                      bin_size > 0 ? bin_size : static_cast<unsigned>(std::max(c.bin_size, 1)),
                                      c.start_range, seed);
      return f(algo);
    }
    case Algo::kCompassSearch: {
      const auto& c = o.compass_search;
      pagmo::compass_search algo(max_fevals, c.start_range, c.stop_range, c.reduction_coeff);
      return f(algo);
    }
    case Algo::kIhs: {
      const auto& c = o.ihs;
      pagmo::ihs algo(generations, c.phmcr, c.ppar_min, c.ppar_max, c.bw_min, c.bw_max, seed);
      return f(algo);
    }
  }
  throw std::logic_error("unreachable");
}

// Runs evolve() inside the exception barrier. Returns false if the budget stopped it;
// rethrows the objective's exception. `pop` becomes the evolved population if it finished.
template <typename Uda>
bool evolve(const Uda& algo, pagmo::population* pop, RunContext& context) {
  try {
    *pop = algo.evolve(*pop);
  } catch (const StopEvolve&) {
    if (context.error) std::rethrow_exception(context.error);
    return false;
  }
  return true;
}



// Evaluates `points` as one batch and makes them the pagmo population (with their values).
// Returns false if the budget cut the batch. *best: the best value of those evaluated.
bool seed_population(const std::vector<Eigen::VectorXd>& points, EvaluationBudget& budget,
                     pagmo::population* pop, double* best) {
  std::vector<double> values;
  const int evaluated = budget.evaluate_batch(points, &values);
  *best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < evaluated; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    if (v < *best) *best = v;
    const Eigen::VectorXd x = budget.project(points[static_cast<std::size_t>(i)]);
    pop->push_back(pagmo::vector_double(x.data(), x.data() + x.size()), pagmo::vector_double{v});
  }
  return evaluated == static_cast<int>(points.size());
}

Summary run_ipop_cmaes(const Objective& objective, const TunerRunOptions& run, const PagmoOptions& options) {
  const std::string tuner = "pagmo:ipop_cmaes";
  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);
  const int lambda0 = population_size(Algo::kIpopCmaes, options, budget.dimension(), run.budget, tuner);
  RunContext context{&budget, nullptr, Eigen::VectorXd(budget.dimension()), {}, {}};
  const pagmo::problem problem{BudgetedProblem(&context)};

  double initial_cost = 0.0;
  std::vector<double> run_bests;
  std::string lambdas;
  long long lambda = lambda0;
  for (int k = 0; !budget.exhausted(); ++k, lambda *= 2) {
    // A population larger than the rest of the budget is cut anyway (and λ cannot overflow).
    lambda = std::min(lambda, static_cast<long long>(budget.remaining()) + 1);
    pagmo::population pop(problem, 0u, pagmo_seed(run.seed, 1));
    double first_best = 0.0;
    const std::uint64_t stream = 100 + 2 * static_cast<std::uint64_t>(k);
    const bool complete = seed_population(
        uniform_points(budget.bounds(), static_cast<int>(lambda), derive_seed(run.seed, stream)), budget, &pop,
        &first_best);
    if (k == 0) initial_cost = first_best;
    lambdas += (lambdas.empty() ? "" : ", ") + std::to_string(lambda);
    if (complete && !budget.exhausted()) {
      const int lam = static_cast<int>(lambda);
      const unsigned generations = options.generations > 0 ? static_cast<unsigned>(options.generations)
                                                           : ceil_div(budget.remaining(), lam);
      with_algorithm(Algo::kIpopCmaes, options, generations, pagmo_seed(run.seed, stream + 1), 0, 0,
                     [&](const auto& algo) { return evolve(algo, &pop, context); });
    }
    run_bests.push_back(budget.best_value());
  }
  const std::string message = "IPOP-CMA-ES: " + std::to_string(run_bests.size()) + " CMA-ES run(s), lambda " +
                              lambdas + " (the last one cut by the budget)";
  return detail::finish_summary(budget, run, tuner, TerminationReason::kBudgetExhausted, message, initial_cost,
                                std::move(run_bests));
}

}  // namespace

bool PagmoOptions::IsValid(std::string* why) const {
  const std::optional<Algo> a = find_algo(algorithm);
  if (!a) {
    *why = "unknown pagmo algorithm '" + algorithm + "'; supported: " + known_algorithms();
    return false;
  }
  // The integers pagmo takes as unsigned: negative ones would wrap around.
  std::vector<std::pair<const char*, int>> counts = {{"population", population}, {"generations", generations}};
  switch (*a) {
    case Algo::kDe:
      counts.push_back({"variant", de.variant});
      break;
    case Algo::kSade:
      counts.push_back({"variant", sade.variant});
      counts.push_back({"variant_adptv", sade.variant_adptv});
      break;
    case Algo::kDe1220:
      counts.push_back({"variant_adptv", de1220.variant_adptv});
      break;
    case Algo::kPsoGen:
      counts.push_back({"variant", pso_gen.variant});
      counts.push_back({"neighb_type", pso_gen.neighb_type});
      counts.push_back({"neighb_param", pso_gen.neighb_param});
      break;
    case Algo::kSga:
      counts.push_back({"param_s", sga.param_s});
      break;
    case Algo::kBeeColony:
      counts.push_back({"limit", bee_colony.limit});
      break;
    case Algo::kSimulatedAnnealing:
      counts.push_back({"n_T_adj", simulated_annealing.n_T_adj});
      counts.push_back({"n_range_adj", simulated_annealing.n_range_adj});
      counts.push_back({"bin_size", simulated_annealing.bin_size});
      break;
    default:
      break;
  }
  for (const auto& [name, value] : counts) {
    if (value < 0) {
      *why = std::string(name) + " must be >= 0, got " + std::to_string(value);
      return false;
    }
  }
  // Everything else as pagmo's constructor checks it.
  try {
    with_algorithm(*a, *this, 1u, 0u, 1u, 1u, [](const auto&) { return 0; });
  } catch (const std::exception& e) {
    *why = pagmo_reason(e);
    return false;
  }
  return true;
}

Summary run_pagmo(const Objective& objective, const TunerRunOptions& run, const PagmoOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "pagmo options");
  const Algo a = *find_algo(options.algorithm);
  if (a == Algo::kIpopCmaes) return run_ipop_cmaes(objective, run, options);
  const std::string tuner = "pagmo:" + options.algorithm;

  EvaluationBudget budget(objective, run.budget, run.threads, run.progress, run.trace_output);
  const int n = budget.dimension();
  const Eigen::VectorXd start = detail::start_point(budget, run);
  const int size = population_size(a, options, n, run.budget, tuner);
  const int per_generation = evaluations_per_generation(a, size);

  RunContext context{&budget, nullptr, Eigen::VectorXd(n), {}, {}};
  const pagmo::problem problem{BudgetedProblem(&context)};
  pagmo::population pop(problem, 0u, pagmo_seed(run.seed, 1));

  std::vector<Eigen::VectorXd> points;
  if (a == Algo::kCompassSearch || (a == Algo::kSimulatedAnnealing && run.x0))
    points = {start};
  else
    points = uniform_points(budget.bounds(), size, derive_seed(run.seed, 2));
  // Best so far after the initial population and after each generation.
  budget.set_best_checkpoints(static_cast<int>(points.size()), per_generation);
  double initial_cost = 0.0;
  const bool complete = seed_population(points, budget, &pop, &initial_cost);

  TerminationReason reason = TerminationReason::kBudgetExhausted;
  std::string message;
  const unsigned seed = pagmo_seed(run.seed, 0);
  if (complete && !budget.exhausted()) {
    const int before = budget.evaluations_used();
    if (a == Algo::kSimulatedAnnealing) {
      // One schedule sized to the budget (bin_size 0), then reheats from the best point.
      const auto& sa = options.simulated_annealing;
      const long long per_bin = static_cast<long long>(sa.n_T_adj) * sa.n_range_adj * n;
      const unsigned bin = sa.bin_size > 0 ? static_cast<unsigned>(sa.bin_size)
                                           : static_cast<unsigned>(std::max(1LL, budget.remaining() / per_bin));
      int schedules = 0;
      with_algorithm(a, options, 0u, seed, 0u, bin, [&](const auto& algo) {
        for (int used = -1; !budget.exhausted() && budget.evaluations_used() > used;) {
          used = budget.evaluations_used();
          ++schedules;
          if (!evolve(algo, &pop, context)) break;
        }
        return 0;
      });
      message = "pagmo simulated annealing: " + std::to_string(schedules) +
                " schedule(s) of " + std::to_string(per_bin * bin) + " evaluations (bin_size " +
                std::to_string(bin) + ")";
    } else {
      const unsigned generations = options.generations > 0 ? static_cast<unsigned>(options.generations)
                                   : per_generation > 0    ? ceil_div(budget.remaining(), per_generation)
                                                           : 0u;
      const unsigned max_fevals = static_cast<unsigned>(budget.remaining());
      std::string name;
      const bool finished = with_algorithm(a, options, generations, seed, max_fevals, 0u, [&](const auto& algo) {
        name = algo.get_name();
        return evolve(algo, &pop, context);
      });
      const long long spent = budget.evaluations_used() - before;
      if (!finished || budget.exhausted())
        reason = TerminationReason::kBudgetExhausted;
      else if (options.generations > 0 && spent >= static_cast<long long>(generations) * per_generation)
        reason = TerminationReason::kIterationLimit;
      else
        reason = TerminationReason::kConverged;
      message = "pagmo " + name;
      if (per_generation > 0)
        message += ": population " + std::to_string(size) + ", " +
                   std::to_string(ceil_div(static_cast<int>(spent), per_generation)) + " of " +
                   std::to_string(generations) + " generations";
      if (!finished) message += " (stopped by the evaluation budget)";
    }
  } else {
    message = "pagmo " + options.algorithm + ": the budget ended within the initial population of " +
              std::to_string(points.size());
  }
  std::vector<double> iteration_best = budget.checkpoint_bests();
  return detail::finish_summary(budget, run, tuner, reason, message, initial_cost, std::move(iteration_best));
}

}  // namespace auvtune::tuners

namespace auvtune::tuners {

// The --opt keys of each algorithm: its pagmo constructor arguments.
PagmoOptions pagmo_options(const std::string& algorithm, const OptionMap& map) {
  PagmoOptions o;
  o.algorithm = algorithm;
  const Algo a = *find_algo(algorithm);
  OptionReader r("pagmo:" + algorithm, map);
  if (!single_point(a)) {
    r.read("population", &o.population);
    r.read("generations", &o.generations);
  }
  switch (a) {
    case Algo::kCmaes:
    case Algo::kIpopCmaes:
      r.read("cc", &o.cmaes.cc);
      r.read("cs", &o.cmaes.cs);
      r.read("c1", &o.cmaes.c1);
      r.read("cmu", &o.cmaes.cmu);
      r.read("sigma0", &o.cmaes.sigma0);
      r.read("ftol", &o.cmaes.ftol);
      r.read("xtol", &o.cmaes.xtol);
      r.read("force_bounds", &o.cmaes.force_bounds);
      break;
    case Algo::kXnes:
      r.read("eta_mu", &o.xnes.eta_mu);
      r.read("eta_sigma", &o.xnes.eta_sigma);
      r.read("eta_b", &o.xnes.eta_b);
      r.read("sigma0", &o.xnes.sigma0);
      r.read("ftol", &o.xnes.ftol);
      r.read("xtol", &o.xnes.xtol);
      r.read("force_bounds", &o.xnes.force_bounds);
      break;
    case Algo::kDe:
      r.read("F", &o.de.F);
      r.read("CR", &o.de.CR);
      r.read("variant", &o.de.variant);
      r.read("ftol", &o.de.ftol);
      r.read("xtol", &o.de.xtol);
      break;
    case Algo::kSade:
      r.read("variant", &o.sade.variant);
      r.read("variant_adptv", &o.sade.variant_adptv);
      r.read("ftol", &o.sade.ftol);
      r.read("xtol", &o.sade.xtol);
      break;
    case Algo::kDe1220:
      r.read("allowed_variants", &o.de1220.allowed_variants);
      r.read("variant_adptv", &o.de1220.variant_adptv);
      r.read("ftol", &o.de1220.ftol);
      r.read("xtol", &o.de1220.xtol);
      break;
    case Algo::kPsoGen:
      r.read("omega", &o.pso_gen.omega);
      r.read("eta1", &o.pso_gen.eta1);
      r.read("eta2", &o.pso_gen.eta2);
      r.read("max_vel", &o.pso_gen.max_vel);
      r.read("variant", &o.pso_gen.variant);
      r.read("neighb_type", &o.pso_gen.neighb_type);
      r.read("neighb_param", &o.pso_gen.neighb_param);
      break;
    case Algo::kSga:
      r.read("cr", &o.sga.cr);
      r.read("eta_c", &o.sga.eta_c);
      r.read("m", &o.sga.m);
      r.read("param_m", &o.sga.param_m);
      r.read("param_s", &o.sga.param_s);
      r.read("crossover", &o.sga.crossover);
      r.read("mutation", &o.sga.mutation);
      r.read("selection", &o.sga.selection);
      break;
    case Algo::kBeeColony:
      r.read("limit", &o.bee_colony.limit);
      break;
    case Algo::kGwo:
    case Algo::kSea:
      break;
    case Algo::kSimulatedAnnealing:
      r.read("Ts", &o.simulated_annealing.Ts);
      r.read("Tf", &o.simulated_annealing.Tf);
      r.read("n_T_adj", &o.simulated_annealing.n_T_adj);
      r.read("n_range_adj", &o.simulated_annealing.n_range_adj);
      r.read("bin_size", &o.simulated_annealing.bin_size);
      r.read("start_range", &o.simulated_annealing.start_range);
      break;
    case Algo::kCompassSearch:
      r.read("start_range", &o.compass_search.start_range);
      r.read("stop_range", &o.compass_search.stop_range);
      r.read("reduction_coeff", &o.compass_search.reduction_coeff);
      break;
    case Algo::kIhs:
      r.read("phmcr", &o.ihs.phmcr);
      r.read("ppar_min", &o.ihs.ppar_min);
      r.read("ppar_max", &o.ihs.ppar_max);
      r.read("bw_min", &o.ihs.bw_min);
      r.read("bw_max", &o.ihs.bw_max);
      break;
  }
  r.finish();
  detail::require_valid(o, ("tuner pagmo:" + algorithm + " options").c_str());
  return o;
}

}  // namespace auvtune::tuners
