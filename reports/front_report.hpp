// The plots of a front run (experiments/front_run.hpp), drawn from the files it wrote —
// summary.json, front.csv, marks.csv, trace.csv, hypervolume.csv — never from memory:
//
//   front.png        every evaluation (grey), the non-dominated set, the paper's four tuned
//                    controllers (one marker each, "dominated" in the legend when a front
//                    point dominates them) and the hypervolume reference point with the box
//                    it bounds; log axes with the objectives' names and units
//   hypervolume.png  the hypervolume of the non-dominated set against evaluations, beside the
//                    hypervolume of the four controllers as one set
//
// Each with its gnuplot script beside it (reports/gnuplot.hpp).
#pragma once

#include <filesystem>

namespace auvtune {

// Returns false (with a warning on stderr) if gnuplot is missing or fails; throws
// std::runtime_error if a file of the run is missing or malformed.
bool plot_front(const std::filesystem::path& run_dir);

}  // namespace auvtune
