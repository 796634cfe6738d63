// The tournament over the problems of a suite (`auvtune compare --suite S`, or one problem
// with --problem): each (problem, instance) is a tournament of its own in
// DIR/problems/<suite>_<family>/instance-<k>/ (compare_plan.hpp's layout, its own tables,
// IOHprofiler logs and compare.md), and this report aggregates them:
//   DIR/tables/suite_ecdf.csv     COCO-style runtime ECDF over every (problem, target, run)
//                                 triple: targets f_ref · (1 + ε), ε = 10 … 1e-3 (9, log-spaced),
//                                 per tuner the fraction reached within e evaluations
//   DIR/tables/suite_problems.csv per problem and tuner: f_ref and where it came from,
//                                 median and best found, success and ERT at 1.1 and 1.01 f_ref
//   DIR/tables/suite_peak_force.csv per problem its best run and that run's peak applied force
//   DIR/plots/suite_ecdf.png      the ECDF (gnuplot)
//   DIR/compare.md                the per-problem tables and the ECDF
// f_ref is the committed reference value (problems/reference_value.hpp); a problem without
// one uses the best found in this tournament, flagged "best found (no f_ref)" everywhere.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/compare_plan.hpp"
#include "reports/compare_report.hpp"

namespace auvtune {

struct SuiteTournament {
  std::string label;                  // "suite robust" or "problem robust/smc"
  std::filesystem::path out_dir;
  std::vector<CompareConfig> problems;  // one per (problem, instance), out_dir under out_dir/problems
};

// The ε of the targets f_ref · (1 + ε).
std::vector<double> suite_target_epsilons();

// Writes the files above; returns the number of runs found on disk.
int build_suite_report(const SuiteTournament& suite, const ReportSetup& setup);

}  // namespace auvtune
