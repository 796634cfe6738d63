// JSON has no inf or NaN, and nlohmann::json writes them as null, which reads back as no
// number at all. Files of this project write them as the strings "inf", "-inf" and "nan"
// instead (nonfinite_as_text) and read numbers back with number_of.
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "support/format.hpp"

namespace auvtune {

// Every non-finite number in `j` (recursively) becomes "inf", "-inf" or "nan".
inline void nonfinite_as_text(nlohmann::json* j) {
  if (j->is_number_float()) {
    const double v = j->get<double>();
    if (!std::isfinite(v)) *j = format_double(v);
  } else if (j->is_array() || j->is_object()) {
    for (auto& element : *j) nonfinite_as_text(&element);
  }
}

// A number, or one written by nonfinite_as_text; throws std::runtime_error otherwise.
inline double number_of(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw std::runtime_error("expected a number, got " + j.dump());
}

}  // namespace auvtune
