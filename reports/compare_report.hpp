// The tournament's tables, plots, IOHprofiler logs and compare.md, built only from the run
// directories on disk (compare_plan.hpp), so that --resume and a rebuild from results/
// give the same output. Layout and determinism rules: compare_plan.hpp.
#pragma once

#include <string>

#include "experiments/compare_plan.hpp"

namespace auvtune {

struct ReportSetup {
  std::string execution;  // how the runs were executed, e.g. "2 worker processes"
  int threads = 1;        // threads for the slice evaluations (results do not depend on it)
  bool plots = true;      // render PNGs (needs gnuplot)
  bool quiet = false;
};

// Writes DIR/tables, DIR/wall, DIR/ioh, DIR/plots and DIR/compare.md. Runs still pending
// are reported as missing. Returns the number of runs found on disk (finished or failed).
int build_report(const CompareConfig& config, const ReportSetup& setup);

// Appends one line to DIR/wall/sessions.csv (started_utc, elapsed_s, runs_executed,
// execution) — the tournament's total wall time is the sum over its sessions.
void append_session(const CompareConfig& config, const std::string& started_utc, double elapsed_s, int runs_executed,
                    const std::string& execution);

}  // namespace auvtune
