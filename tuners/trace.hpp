// The evaluation trace: one record per objective evaluation, in evaluation order
// (docs/tuners.md: "an observer that records every evaluation (index, wall time, value, best so
// far)"). Logs are data (pagmo's get_log(), Ceres' Summary::iterations): tuners return
// the trace, and the writers below are the separate concern of printing it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "support/format.hpp"

namespace auvtune::tuners {

struct TraceRow {
  int eval = 0;              // 1-based index of the evaluation within the run
  double wall_time_s = 0.0;  // seconds since the run's EvaluationBudget was created
  double value = 0.0;        // what the objective returned (see `gradient`)
  double best_so_far = 0.0;  // min over the finite values of rows 1..eval (+inf if none)
  bool gradient = false;     // evaluated by Objective::evaluate_with_gradient
  Eigen::VectorXd theta;     // the point actually evaluated (already clamped to bounds)
  // Objective::evaluate_parts' parts, when the objective has parts (empty otherwise, and for
  // gradient evaluations, which return the value only).
  std::vector<double> parts;
  // Early abandoning: `value` is a lower bound of the value (above the tuner's threshold),
  // not the value itself; `parts` are then those computed before it stopped (exact ones,
  // then perhaps one partial sum), so there may be fewer than the part names.
  bool lower_bound = false;
};

// Receives each row as it is recorded (e.g. a CSV writer streaming to disk).
using TraceSink = std::function<void(const TraceRow&)>;

// Where a run's rows go: into Summary::trace (keep = true, the default) and/or, as they
// are recorded, to `sink`. With keep = false and a sink, a run's memory does not grow with
// its budget (what `tune --out` uses).
struct TraceOutput {
  TraceSink sink;
  bool keep = true;
};

// CSV with header `eval,wall_time_s,value,best_so_far,theta_0,...,theta_{n-1}`, one line
// per row. Numbers are written in the shortest form that reads back to the same double
// (std::to_chars), independent of the locale. The `gradient` flag is not written.
void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& trace);
// The same CSV in pieces, for streaming: the header for `dimension` coordinates, then rows.
// With `part_names` (Objective::part_names()), the header gets one more column per part,
// `value_<name>`, after the theta columns, and each row its parts there (empty cells for a
// row without parts); without, the format is exactly the one above. With
// `lower_bound_column` (a run with early abandoning), a last column `lower_bound`: 1 where
// the value is a lower bound, 0 where it is the value.
void write_trace_csv_header(std::ostream& out, Eigen::Index dimension,
                            const std::vector<std::string>& part_names = {}, bool lower_bound_column = false);
void write_trace_csv_row(std::ostream& out, const TraceRow& row, std::size_t part_columns = 0,
                         bool lower_bound_column = false);
// Same, to a file; throws std::runtime_error if the file cannot be written.
void write_trace_csv(const std::string& path, const std::vector<TraceRow>& trace);

// CSV `name,value`, one line per parameter. `names` may be empty (then theta_0, ...);
// otherwise it must have theta.size() entries (std::invalid_argument if not).
void write_best_theta_csv(std::ostream& out, const Eigen::VectorXd& theta,
                          const std::vector<std::string>& names = {});
void write_best_theta_csv(const std::string& path, const Eigen::VectorXd& theta,
                          const std::vector<std::string>& names = {});

// The project's number formatter (support/format.hpp), also under this namespace.
using auvtune::format_double;

}  // namespace auvtune::tuners
