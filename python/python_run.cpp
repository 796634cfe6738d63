#include "python/python_run.hpp"

#include <algorithm>
#include <cctype>

#include "support/atomic_file.hpp"
#include "support/output_dir.hpp"
#include "tuners/tuner.hpp"
#include "tuners/tuner_registry.hpp"

namespace auvtune::python {

namespace {

// The files a run directory may hold (what write_tuning_outputs and compare write).
bool is_run_file(const std::string& name) {
  return name == "summary.json" || name == "trace.csv" || name == "best_so_far.csv" || name == "failed.json";
}

void check_algorithm(const std::string& name) {
  if (name.empty()) throw std::invalid_argument("auvtune.Run: algorithm must not be empty");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '.' || c == '-'))
      throw std::invalid_argument("auvtune.Run: algorithm '" + name +
                                  "' may hold only letters, digits and _ : . - (it names a folder of compare's tree)");
  const std::vector<std::string> known = tuners::tuner_names();
  if (std::find(known.begin(), known.end(), name) != known.end())
    throw std::invalid_argument("auvtune.Run: algorithm '" + name +
                                "' is the name of one of auvtune's tuners; give the Python optimiser its own name "
                                "(e.g. 'scipy:" + name + "')");
}

void check_out_dir(const std::filesystem::path& dir, bool force) {
  std::error_code ec;
  const auto status = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    throw std::invalid_argument("auvtune.Run: out_dir '" + dir.string() + "' is not a directory");
  if (!directory_has_content(dir)) return;
  if (!force)
    throw std::invalid_argument("auvtune.Run: out_dir '" + dir.string() +
                                "' is not empty: pass force=True to replace the run there, or give another out_dir");
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (is_run_file(name) || is_bookkeeping_entry(name)) continue;
    throw std::invalid_argument("auvtune.Run: force=True: out_dir '" + dir.string() + "' holds '" + name +
                                "', which is not part of a tuning run; refusing to replace that directory");
  }
}

}  // namespace

TuningRequest request_of(const PythonProblem& problem, const RunOptions& options) {
  TuningRequest r;
  r.family = problem.problem().family;
  r.scenario = problem.problem().scenario;
  r.problem = problem.problem().id;
  r.instance = problem.problem().instance;
  r.objective = problem.problem().objective;
  r.tuner = options.algorithm;
  r.budget = options.budget;
  r.seed = options.seed;
  r.threads = options.threads;
  r.validate = options.validate;
  return r;
}

PythonRun::PythonRun(std::shared_ptr<const PythonProblem> problem, RunOptions options)
    : problem_(std::move(problem)), options_(std::move(options)) {
  if (options_.budget < 1)
    throw std::invalid_argument("auvtune.Run: budget = " + std::to_string(options_.budget) + " must be >= 1");
  check_algorithm(options_.algorithm);
  check_threads(options_.threads, "auvtune.Run: threads");
  check_out_dir(options_.out_dir, options_.force);
  budget_ = std::make_unique<tuners::EvaluationBudget>(problem_->objective(), options_.budget, options_.threads);
}

const std::vector<tuners::TraceRow>& PythonRun::trace() const { return closed_ ? final_trace_ : budget_->trace(); }

void PythonRun::check_open() const {
  if (closed_) throw std::runtime_error("auvtune.Run (" + options_.algorithm + "): the run is closed");
}

void PythonRun::after_call() {
  if (!has_initial_ && budget_->has_best()) {
    initial_cost_ = budget_->best_value();
    has_initial_ = true;
  }
  iteration_best_.push_back(budget_->has_best() ? budget_->best_value() : std::numeric_limits<double>::infinity());
}

double PythonRun::evaluate(const Eigen::VectorXd& x) {
  const std::lock_guard<std::mutex> lock(mutex_);
  check_open();
  problem_->check_point(x.data(), x.size(), "x");
  if (budget_->exhausted()) {
    refused_ = true;
    throw BudgetExhausted("auvtune.Run (" + options_.algorithm + " on " + problem_->problem().id + "): the budget of " +
                          std::to_string(options_.budget) + " evaluations is spent");
  }
  const std::optional<double> v = budget_->evaluate(x);
  after_call();
  return *v;
}

std::vector<double> PythonRun::evaluate_batch(const std::vector<Eigen::VectorXd>& rows) {
  const std::lock_guard<std::mutex> lock(mutex_);
  check_open();
  for (std::size_t i = 0; i < rows.size(); ++i)
    problem_->check_point(rows[i].data(), rows[i].size(), "X[" + std::to_string(i) + "]");
  if (static_cast<long>(rows.size()) > budget_->remaining()) {
    refused_ = true;
    throw BudgetExhausted("auvtune.Run (" + options_.algorithm + " on " + problem_->problem().id + "): a batch of " +
                          std::to_string(rows.size()) + " points does not fit in the " +
                          std::to_string(budget_->remaining()) + " evaluations left of the budget of " +
                          std::to_string(options_.budget) + " (nothing was evaluated; Run.remaining says how many fit)");
  }
  std::vector<double> values;
  if (rows.empty()) return values;
  budget_->evaluate_batch(rows, &values);
  after_call();
  return values;
}

std::string PythonRun::close(bool write) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (closed_) return summary_json_;
  if (budget_->evaluations_used() == 0)
    throw std::runtime_error("auvtune.Run (" + options_.algorithm + "): nothing was evaluated; no run to write");
  const bool spent = refused_ || budget_->exhausted();
  tuners::TunerRunOptions run;
  run.budget = options_.budget;
  run.seed = options_.seed;
  run.threads = options_.threads;
  run.validate = options_.validate;
  const tuners::Summary s = tuners::detail::finish_summary(
      *budget_, run, options_.algorithm,
      spent ? tuners::TerminationReason::kBudgetExhausted : tuners::TerminationReason::kConverged,
      spent ? "python optimiser: budget spent" : "python optimiser: stopped by itself", initial_cost_,
      iteration_best_);
  const TuningRequest request = request_of(*problem_, options_);
  if (write) {  // the whole directory at once, as `tune --out` does
    StagedDirectory staged(options_.out_dir);
    write_tuning_outputs(staged.path(), s, request);
    staged.commit();
  }
  summary_json_ = summary_to_json(s, request).dump(2);
  final_trace_ = s.trace;
  closed_ = true;
  return summary_json_;
}

}  // namespace auvtune::python
