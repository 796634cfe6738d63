// The one number formatter of the project: every CSV, JSON-adjacent and markdown number
// that must read back to the same double goes through format_double.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace auvtune {

// Shortest round-trip decimal form of x (std::to_chars, locale-independent); "inf",
// "-inf", "nan" for non-finite values.
inline std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

}  // namespace auvtune
