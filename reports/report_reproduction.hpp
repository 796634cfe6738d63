// Stage 2 of `auvtune reproduce`: figures (gnuplot PNG, each drawn from CSV files in DIR,
// script saved beside it) and DIR/reproduction.md, built only from the CSV/JSON that
// stage 1 wrote into DIR — so `auvtune reproduce --report-only --out DIR` rebuilds both
// from the files alone.
#pragma once

#include <filesystem>

namespace auvtune {

// Throws std::runtime_error if a file of stage 1 is missing or malformed.
// `render_plots` false: only rewrite reproduction.md (the figures are already there).
void build_reproduction_report(const std::filesystem::path& dir, bool render_plots);

}  // namespace auvtune
