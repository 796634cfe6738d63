// The committed reference value f_ref of a (problem, instance): the best objective value
// known for it, found by a stated long run, so that the tournament's targets
// (f_ref · (1 + ε)) and ERTs stay fixed when tuners are added. Read from
// suites/<suite>_reference.csv (columns problem, instance, overrides, f_ref, tuner, budget,
// seed, date, status; status "final" or "provisional"), rewritten only by
// scripts/refresh_reference.sh suite_<suite> (scripts/suite_reference.sh computes it).
// `overrides` is the tournament's --set list joined by ';' (empty: the problem as the suite
// defines it): a value found for another horizon or scenario never applies.
#pragma once

#include <optional>
#include <string>

namespace auvtune {

struct ReferenceValue {
  double f_ref = 0.0;
  std::string source;  // "pso budget 5000 seed 1, 2026-01-01, provisional"
  bool provisional = false;
};

// std::nullopt if the suite has no reference file or the file has no row for the pair.
// Throws std::invalid_argument naming the file and row of a malformed entry.
// `file`: another reference file instead of the suite's (`compare --reference FILE`).
std::optional<ReferenceValue> find_reference_value(const std::string& problem, int instance,
                                                   const std::string& overrides = "",
                                                   const std::string& file = "");

}  // namespace auvtune
