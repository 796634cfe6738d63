#include "tuners/pagmo_multi_objective.hpp"

#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <exception>
#include <functional>
#include <stdexcept>
#include <utility>

#include "tuners/pagmo_plugin.hpp"
#include "tuners/tuner_options.hpp"
#include "tuners/pagmo_common.hpp"
#include "tuners/uniform_rng.hpp"

namespace auvtune::tuners {

namespace {

using pagmo_common::ceil_div;
using pagmo_common::pagmo_reason;
using pagmo_common::pagmo_seed;
using pagmo_common::uniform_points;

// The private stop signal of the fitness (not a std::exception, so pagmo never mistakes it
// for one of its own errors).
struct StopEvolve {};

// What the pagmo problem shares with the run (pagmo copies the problem; the copies point
// here). One thread only (thread_safety::none).
struct RunContext {
  MultiObjectiveBudget* budget = nullptr;
  std::exception_ptr error;  // the objective's first exception, rethrown after evolve()
};

class BudgetedMultiProblem {
 public:
  BudgetedMultiProblem() = default;  // pagmo requires one
  explicit BudgetedMultiProblem(RunContext* context) : context_(context) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    RunContext& c = *context_;
    std::optional<Eigen::VectorXd> values;
    try {
      values = c.budget->evaluate(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())));
    } catch (...) {
      if (!c.error) c.error = std::current_exception();
      throw StopEvolve{};
    }
    if (!values) throw StopEvolve{};
    return pagmo::vector_double(values->data(), values->data() + values->size());
  }

  // Decision vectors one after the other; one MultiObjectiveBudget::evaluate_batch call.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const {
    RunContext& c = *context_;
    const std::size_t n = static_cast<std::size_t>(c.budget->dimension());
    const std::size_t count = xs.size() / n;
    std::vector<Eigen::VectorXd> values;
    int evaluated = 0;
    try {
      std::vector<Eigen::VectorXd> batch(count, Eigen::VectorXd(static_cast<Eigen::Index>(n)));
      for (std::size_t p = 0; p < count; ++p)
        for (std::size_t i = 0; i < n; ++i) batch[p][static_cast<Eigen::Index>(i)] = xs[p * n + i];
      evaluated = c.budget->evaluate_batch(batch, &values);
    } catch (...) {
      if (!c.error) c.error = std::current_exception();
      throw StopEvolve{};
    }
    if (static_cast<std::size_t>(evaluated) < count) throw StopEvolve{};
    pagmo::vector_double out;
    out.reserve(count * static_cast<std::size_t>(c.budget->objective_count()));
    for (const Eigen::VectorXd& v : values) out.insert(out.end(), v.data(), v.data() + v.size());
    return out;
  }

  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Bounds& b = context_->budget->bounds();
    return {pagmo::vector_double(b.lower.data(), b.lower.data() + b.lower.size()),
            pagmo::vector_double(b.upper.data(), b.upper.data() + b.upper.size())};
  }
  pagmo::vector_double::size_type get_nobj() const {
    return static_cast<pagmo::vector_double::size_type>(context_->budget->objective_count());
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "auvtune budgeted multi-objective problem"; }

 private:
  RunContext* context_ = nullptr;
};

using Options = PagmoMultiObjectiveOptions;
// The evolve step of one configured pagmo algorithm object.
using Evolve = std::function<pagmo::population(pagmo::population)>;

// One registered algorithm: everything that differs between them, so nothing below switches
// on the name.
struct Algorithm {
  const char* name;
  const char* description;
  bool batch;
  // Smallest population pagmo's evolve() accepts with these options.
  int (*minimum_population)(const Options&);
  // Whether pagmo accepts this population size (beyond the minimum); `why` says what it needs.
  bool (*accepts_population)(int size, std::string* why);
  // The largest acceptable size <= `size` (used when the size comes from the budget).
  int (*round_population)(int size);
  void (*read)(OptionReader&, Options*);
  // Builds the pagmo algorithm (its constructor throws for a value it rejects).
  Evolve (*make)(const Options&, unsigned generations, unsigned seed, bool batch_evaluator);
};

bool any_size(int, std::string*) { return true; }
int same_size(int size) { return size; }

template <typename Uda>
Evolve evolve_of(Uda algo) {
  return [algo = std::move(algo)](pagmo::population pop) { return algo.evolve(std::move(pop)); };
}

// For the algorithms with set_bfe.
template <typename Uda>
Evolve evolve_with(Uda algo, bool batch_evaluator) {
  if (batch_evaluator) algo.set_bfe(pagmo::bfe{pagmo::member_bfe{}});  // the problem's batch_fitness
  return evolve_of(std::move(algo));
}

const Algorithm kAlgorithms[] = {
    {"nsga2",
     "NSGA-II (Deb et al.): non-dominated sorting and crowding distance, SBX crossover and polynomial mutation; "
     "each generation's offspring as one parallel batch (--opt population: default 100, a multiple of 4 >= 8; cr "
     "0.95, eta_c 10, m 0.01, eta_m 50; generations)",
     true, [](const Options&) { return 8; },
     [](int size, std::string* why) {
       if (size % 4 == 0) return true;
       *why = "a multiple of 4";
       return false;
     },
     [](int size) { return size - size % 4; },
     [](OptionReader& r, Options* o) {
       r.read("cr", &o->nsga2.cr);
       r.read("eta_c", &o->nsga2.eta_c);
       r.read("m", &o->nsga2.m);
       r.read("eta_m", &o->nsga2.eta_m);
     },
     [](const Options& o, unsigned generations, unsigned seed, bool batch_evaluator) {
       const auto& c = o.nsga2;
       return evolve_with(pagmo::nsga2(generations, c.cr, c.eta_c, c.m, c.eta_m, seed), batch_evaluator);
     }},
    {"moead",
     "MOEA/D-DE (Zhang-Li): decomposition into scalar subproblems with DE and polynomial mutation; one point at "
     "a time (--opt population: default 100, >= neighbours + 1; weight_generation grid (low discrepancy, "
     "random), decomposition tchebycheff (weighted, bi), neighbours 20, CR 1, F 0.5, eta_m 20, realb 0.9, limit "
     "2, preserve_diversity true; generations)",
     false, [](const Options& o) { return std::max(3, o.moead.neighbours + 1); }, &any_size, &same_size,
     [](OptionReader& r, Options* o) {
       r.read("weight_generation", &o->moead.weight_generation);
       r.read("decomposition", &o->moead.decomposition);
       r.read("neighbours", &o->moead.neighbours);
       r.read("CR", &o->moead.CR);
       r.read("F", &o->moead.F);
       r.read("eta_m", &o->moead.eta_m);
       r.read("realb", &o->moead.realb);
       r.read("limit", &o->moead.limit);
       r.read("preserve_diversity", &o->moead.preserve_diversity);
     },
     [](const Options& o, unsigned generations, unsigned seed, bool) {
       const auto& c = o.moead;
       // No set_bfe in pagmo 2.18: one point at a time.
       return evolve_of(pagmo::moead(generations, c.weight_generation, c.decomposition,
                                     static_cast<pagmo::population::size_type>(c.neighbours), c.CR, c.F, c.eta_m,
                                     c.realb, static_cast<unsigned>(c.limit), c.preserve_diversity, seed));
     }},
    {"nspso",
     "NSPSO (Li): non-dominated sorting particle swarm; the moved swarm as one parallel batch per generation "
     "(--opt population: swarm, default 100, >= 2; omega 0.6, c1 2, c2 2, chi 1, v_coeff 0.5, "
     "leader_selection_range 60, diversity_mechanism crowding distance (niche count, max min), memory false; "
     "generations)",
     true, [](const Options&) { return 2; }, &any_size, &same_size,
     [](OptionReader& r, Options* o) {
       r.read("omega", &o->nspso.omega);
       r.read("c1", &o->nspso.c1);
       r.read("c2", &o->nspso.c2);
       r.read("chi", &o->nspso.chi);
       r.read("v_coeff", &o->nspso.v_coeff);
       r.read("leader_selection_range", &o->nspso.leader_selection_range);
       r.read("diversity_mechanism", &o->nspso.diversity_mechanism);
       r.read("memory", &o->nspso.memory);
     },
     [](const Options& o, unsigned generations, unsigned seed, bool batch_evaluator) {
       const auto& c = o.nspso;
       return evolve_with(pagmo::nspso(generations, c.omega, c.c1, c.c2, c.chi, c.v_coeff,
                                       static_cast<unsigned>(c.leader_selection_range), c.diversity_mechanism,
                                       c.memory, seed),
                          batch_evaluator);
     }},
};

const Algorithm* find_algorithm(const std::string& name) {
  for (const Algorithm& a : kAlgorithms)
    if (name == a.name) return &a;
  return nullptr;
}

std::string known_algorithms() {
  std::string out;
  for (const Algorithm& a : kAlgorithms) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

// What pagmo's algorithms and batch evaluator need from one run; 0 = not set.
constexpr int kUsualPopulation = 100;

// A given population (> 0) the algorithm cannot evolve: why, else "".
std::string population_problem(const Algorithm& a, const Options& o) {
  if (o.population <= 0) return "";
  const int minimum = a.minimum_population(o);
  if (o.population < minimum)
    return "population must be >= " + std::to_string(minimum) + ", got " + std::to_string(o.population);
  std::string needs;
  if (!a.accepts_population(o.population, &needs))
    return "population must be " + needs + ", got " + std::to_string(o.population);
  return "";
}

// The given population (checked by IsValid), or the one from the budget.
int population_size(const Algorithm& a, const Options& o, int budget) {
  if (o.population > 0) return o.population;
  return std::max(a.minimum_population(o), a.round_population(std::min(kUsualPopulation, budget / 20)));
}





// Evaluates `points` as one batch and makes them the pagmo population; false if the budget
// cut the batch.
bool seed_population(const std::vector<Eigen::VectorXd>& points, MultiObjectiveBudget& budget,
                     pagmo::population* pop) {
  std::vector<Eigen::VectorXd> values;
  const int evaluated = budget.evaluate_batch(points, &values);
  for (int i = 0; i < evaluated; ++i) {
    const Eigen::VectorXd x = budget.project(points[static_cast<std::size_t>(i)]);
    const Eigen::VectorXd& f = values[static_cast<std::size_t>(i)];
    pop->push_back(pagmo::vector_double(x.data(), x.data() + x.size()),
                   pagmo::vector_double(f.data(), f.data() + f.size()));
  }
  return evaluated == static_cast<int>(points.size());
}

Options read_options(const Algorithm& a, const OptionMap& map) {
  Options o;
  o.algorithm = a.name;
  OptionReader r(a.name, map);
  r.read("population", &o.population);
  r.read("generations", &o.generations);
  a.read(r, &o);
  r.finish();
  detail::require_valid(o, (std::string("tuner ") + a.name + " options").c_str());
  return o;
}

}  // namespace

const std::vector<PagmoMultiObjectiveAlgorithmInfo>& pagmo_multi_objective_algorithms() {
  static const std::vector<PagmoMultiObjectiveAlgorithmInfo> table = [] {
    std::vector<PagmoMultiObjectiveAlgorithmInfo> out;
    for (const Algorithm& a : kAlgorithms) out.push_back({a.name, a.description, a.batch});
    return out;
  }();
  return table;
}

bool PagmoMultiObjectiveOptions::IsValid(std::string* why) const {
  const Algorithm* a = find_algorithm(algorithm);
  if (!a) {
    *why = "unknown pagmo multi-objective algorithm '" + algorithm + "'; supported: " + known_algorithms();
    return false;
  }
  // The integers pagmo takes as unsigned: negative ones would wrap around.
  const std::pair<const char*, int> counts[] = {{"population", population},
                                                {"generations", generations},
                                                {"neighbours", moead.neighbours},
                                                {"limit", moead.limit},
                                                {"leader_selection_range", nspso.leader_selection_range}};
  for (const auto& [name, value] : counts) {
    if (value < 0) {
      *why = std::string(name) + " must be >= 0, got " + std::to_string(value);
      return false;
    }
  }
  try {
    a->make(*this, 1u, 0u, false);  // pagmo's constructor checks the rest
  } catch (const std::exception& e) {
    *why = pagmo_reason(e);
    return false;
  }
  *why = population_problem(*a, *this);
  return why->empty();
}

MultiObjectiveSummary run_pagmo_multi_objective(const MultiObjective& objective, const MultiObjectiveRunOptions& run,
                                                const PagmoMultiObjectiveOptions& options) {
  detail::require_valid(run, "run options");
  detail::require_valid(options, "pagmo multi-objective options");
  const Algorithm& a = *find_algorithm(options.algorithm);
  const int size = population_size(a, options, run.budget);

  MultiObjectiveBudget budget(objective, run.budget, run.threads, run.reference, run.progress, run.trace_output);
  RunContext context{&budget, nullptr};
  const pagmo::problem problem{BudgetedMultiProblem(&context)};
  pagmo::population pop(problem, 0u, pagmo_seed(run.seed, 1));

  budget.set_checkpoints(size, size);  // after the initial population and after each generation
  const std::vector<Eigen::VectorXd> points = uniform_points(budget.bounds(), size, derive_seed(run.seed, 2));
  const bool complete = seed_population(points, budget, &pop);

  TerminationReason reason = TerminationReason::kBudgetExhausted;
  std::string message;
  unsigned generations = 0;
  if (complete && !budget.exhausted()) {
    generations = options.generations > 0 ? static_cast<unsigned>(options.generations)
                                          : ceil_div(budget.remaining(), size);
    const Evolve evolve = a.make(options, generations, pagmo_seed(run.seed, 0), a.batch);
    const int before = budget.evaluations_used();
    bool finished = true;
    try {
      pop = evolve(pop);
    } catch (const StopEvolve&) {
      if (context.error) std::rethrow_exception(context.error);
      finished = false;
    }
    const long long spent = budget.evaluations_used() - before;
    if (!finished || budget.exhausted())
      reason = TerminationReason::kBudgetExhausted;
    else
      reason = TerminationReason::kIterationLimit;  // the given generations ran out
    message = std::string("pagmo ") + a.name + ": population " + std::to_string(size) + ", " +
              std::to_string(ceil_div(spent, size)) + " of " + std::to_string(generations) + " generations" +
              (finished ? "" : " (stopped by the evaluation budget)");
  } else {
    message = std::string("pagmo ") + a.name + ": the budget ended within the initial population of " +
              std::to_string(size);
  }
  return detail::finish_multi_objective_summary(budget, a.name, reason, message, size, static_cast<int>(generations));
}

std::vector<MultiObjectiveTunerEntry> pagmo_backend_multi_objective_tuner_entries() {
  std::vector<MultiObjectiveTunerEntry> out;
  for (const Algorithm& a : kAlgorithms) {
    const Algorithm* algorithm = &a;
    MultiObjectiveTunerInfo info{a.name, a.description, true, a.batch};
    out.push_back({std::move(info), [algorithm](const OptionMap& m) { read_options(*algorithm, m); },
                   [algorithm](const MultiObjective& f, const MultiObjectiveRunOptions& run, const OptionMap& m) {
                     return run_pagmo_multi_objective(f, run, read_options(*algorithm, m));
                   }});
  }
  return out;
}

}  // namespace auvtune::tuners
