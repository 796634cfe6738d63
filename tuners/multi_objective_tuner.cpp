#include "tuners/multi_objective_tuner.hpp"

#include <sstream>

namespace auvtune::tuners {

bool MultiObjectiveRunOptions::IsValid(std::string* why) const {
  if (budget <= 0) {
    *why = "budget must be > 0, got " + std::to_string(budget);
    return false;
  }
  if (threads < 1) {
    *why = "threads must be >= 1, got " + std::to_string(threads);
    return false;
  }
  return reference.IsValid(why);
}

std::string MultiObjectiveSummary::BriefReport() const {
  std::ostringstream out;
  out << tuner << ": " << to_string(termination_reason) << ", " << front.size() << " points on the front, hypervolume "
      << format_double(hypervolume) << ", " << evaluations_used << " evals, " << wall_time_s << " s";
  return out.str();
}

namespace detail {

MultiObjectiveSummary finish_multi_objective_summary(MultiObjectiveBudget& budget, std::string tuner,
                                                     TerminationReason reason, std::string message, int population,
                                                     int generations) {
  MultiObjectiveSummary s;
  s.tuner = std::move(tuner);
  s.termination_reason = reason;
  s.message = std::move(message);
  s.population = population;
  s.generations = generations;
  s.wall_time_s = budget.elapsed_s();
  s.front = budget.front().sorted();
  s.hypervolume = budget.hypervolume();
  s.hypervolume_curve = budget.hypervolume_curve();
  s.hypervolume_rounding_holds = budget.rounding_holds();
  s.evaluations_used = budget.evaluations_used();
  s.trace = budget.take_trace();
  budget.finish();
  return s;
}

}  // namespace detail

}  // namespace auvtune::tuners
