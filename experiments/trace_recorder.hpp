// A tuning run's trace on its way to disk: rows are written to trace.csv (and, for
// `compare`, the compact best_so_far.csv) as the tuner records them, and the counts that
// summary.json reports from the trace are kept, so a run's memory does not grow with its
// budget. The files are complete at close() or absent (support/atomic_file.hpp).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "support/atomic_file.hpp"
#include "tuners/trace.hpp"

namespace auvtune {

class TraceRecorder {
 public:
  // Only counts (no files): what `tune` without --out needs.
  TraceRecorder() = default;
  // Streams DIR/trace.csv for `dimension` coordinates, and DIR/best_so_far.csv if asked.
  // `part_names`: the objective's parts (Objective::part_names()), written as extra
  // value_<name> columns after the theta columns (tuners/trace.hpp).
  // `lower_bound_column`: the run uses early abandoning; trace.csv gets the `lower_bound` column.
  TraceRecorder(const std::filesystem::path& dir, int dimension, bool best_so_far_csv,
                std::vector<std::string> part_names = {}, bool lower_bound_column = false);

  // For TunerRunOptions::trace_output: rows go here only (Summary::trace stays empty).
  tuners::TraceOutput output();

  int rows() const { return rows_; }
  // Rows whose value is the non-finite penalty (closed_loop/indices.hpp).
  int nonfinite_rollouts() const { return nonfinite_; }

  // Completes the files (best_so_far.csv gets its last row); throws std::runtime_error
  // naming a file that could not be written.
  void close();

 private:
  void add(const tuners::TraceRow& row);

  std::unique_ptr<AtomicFileWriter> trace_, best_;
  std::size_t part_columns_ = 0;
  bool lower_bound_column_ = false;
  int rows_ = 0;
  int nonfinite_ = 0;
  double last_best_written_ = 0.0;
  std::optional<tuners::TraceRow> last_;  // the last row, for best_so_far.csv's final line
};

}  // namespace auvtune
