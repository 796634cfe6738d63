#include "experiments/trace_recorder.hpp"

#include <limits>
#include <sstream>

#include "closed_loop/indices.hpp"

namespace auvtune {
namespace {

std::string best_so_far_line(const tuners::TraceRow& row) {
  return std::to_string(row.eval) + ',' + format_double(row.wall_time_s) + ',' + format_double(row.value) + ',' +
         format_double(row.best_so_far) + '\n';
}

}  // namespace

TraceRecorder::TraceRecorder(const std::filesystem::path& dir, int dimension, bool best_so_far_csv,
                             std::vector<std::string> part_names, bool lower_bound_column)
    : trace_(std::make_unique<AtomicFileWriter>(dir / "trace.csv")),
      part_columns_(part_names.size()),
      lower_bound_column_(lower_bound_column) {
  std::ostringstream header;
  tuners::write_trace_csv_header(header, dimension, part_names, lower_bound_column);
  trace_->write(header.str());
  if (best_so_far_csv) {
    best_ = std::make_unique<AtomicFileWriter>(dir / "best_so_far.csv");
    best_->write("eval,wall_time_s,value,best_so_far\n");
  }
  last_best_written_ = std::numeric_limits<double>::infinity();
}

tuners::TraceOutput TraceRecorder::output() {
  tuners::TraceOutput out;
  out.keep = false;
  out.sink = [this](const tuners::TraceRow& row) { add(row); };
  return out;
}

void TraceRecorder::add(const tuners::TraceRow& row) {
  ++rows_;
  if (row.value == kNonFinitePenalty) ++nonfinite_;
  if (trace_) {
    std::ostringstream os;
    tuners::write_trace_csv_row(os, row, part_columns_, lower_bound_column_);
    trace_->write(os.str());
  }
  if (best_) {
    // Only the rows that improve the best so far, plus the last one (written by close()).
    if (row.best_so_far < last_best_written_) {
      best_->write(best_so_far_line(row));
      last_best_written_ = row.best_so_far;
      last_.reset();
    } else {
      last_ = row;
    }
  }
}

void TraceRecorder::close() {
  if (best_) {
    if (last_) best_->write(best_so_far_line(*last_));
    best_->commit();
    best_.reset();
  }
  if (trace_) {
    trace_->commit();
    trace_.reset();
  }
}

}  // namespace auvtune
