// The project's number formatters, all here: format_double / format_cell for numbers that
// must read back to the same double (CSV, traces), format_printf / format_significant for
// numbers people read (markdown).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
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

// A CSV cell: format_double, or empty for NaN ("no value").
inline std::string format_cell(double x) { return std::isnan(x) ? std::string() : format_double(x); }

// For people (markdown, tables): printf format `f` with one double (e.g. "%.4f"), or
// `nan_text` for NaN.
inline std::string format_printf(const char* f, double x, const char* nan_text = "–") {
  if (std::isnan(x)) return nan_text;
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// For people: `digits` significant digits ("%.*g"); "n/a", "inf", "-inf" when not finite.
inline std::string format_significant(double x, int digits = 4) {
  if (!std::isfinite(x)) return std::isnan(x) ? "n/a" : (x > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace auvtune
