// Progress of a long run on a terminal: one self-overwriting line on stderr with the
// evaluations, best cost, evaluations per second and time left. Silent when stderr is
// not a terminal or when asked (--quiet).
#pragma once

#include <cstdio>
#include <string>
#include <unistd.h>

#include "tuners/evaluation_budget.hpp"
#include "tuners/multi_objective_budget.hpp"

namespace auvtune {

class ProgressLine {
 public:
  ProgressLine(std::string label, bool quiet) : label_(std::move(label)), enabled_(!quiet && ::isatty(2)) {}
  bool enabled() const { return enabled_; }

  void operator()(const tuners::Progress& p) const {
    if (!enabled_) return;
    std::fprintf(stderr, "\r\033[K%s  eval %d/%d  best %.6g  %.0f eval/s  %s left", label_.c_str(), p.evaluations,
                 p.budget, p.best_so_far, p.evaluations_per_s, format_seconds(p.remaining_s).c_str());
    if (p.finished) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

  tuners::ProgressCallback callback() const {
    if (!enabled_) return {};
    return [this](const tuners::Progress& p) { (*this)(p); };
  }

  // A multi-objective run: the hypervolume so far and the size of the non-dominated set.
  void operator()(const tuners::MultiObjectiveProgress& p) const {
    if (!enabled_) return;
    std::fprintf(stderr, "\r\033[K%s  eval %d/%d  hypervolume %.6g  front %d  %.0f eval/s  %s left", label_.c_str(),
                 p.evaluations, p.budget, p.hypervolume, p.front_size, p.evaluations_per_s,
                 format_seconds(p.remaining_s).c_str());
    if (p.finished) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

  tuners::MultiObjectiveProgressCallback multi_objective_callback() const {
    if (!enabled_) return {};
    return [this](const tuners::MultiObjectiveProgress& p) { (*this)(p); };
  }

  static std::string format_seconds(double s) {
    char buf[32];
    if (!(s >= 0) || s > 1e7) return "?";
    if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", s);
    else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
    else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
    return buf;
  }

 private:
  std::string label_;
  bool enabled_;
};

}  // namespace auvtune
