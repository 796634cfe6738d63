// Numbers from the command line, parsed where they enter: the whole text must be the
// number, in range, finite. Every failure is std::invalid_argument naming the option and
// the text as given ("--budget: expected an integer >= 1, got '-2'"), so that no bad value
// silently becomes a default, wraps around (CLI11 turns "-1" into 2^64 - 1 for an unsigned
// option) or saturates.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

namespace auvtune {

namespace parse_detail {

[[noreturn]] inline void fail(const std::string& option, const std::string& expected, const std::string& text) {
  throw std::invalid_argument(option + ": expected " + expected + ", got '" + text + "'");
}

}  // namespace parse_detail

// A decimal integer in [lo, hi] (digits with an optional leading '-').
inline long long parse_integer(const std::string& option, const std::string& text, long long lo,
                               long long hi = std::numeric_limits<int>::max()) {
  const std::string expected = hi == std::numeric_limits<int>::max()
                                   ? "an integer >= " + std::to_string(lo)
                                   : "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || v < lo || v > hi)
    parse_detail::fail(option, expected, text);
  return v;
}

// A seed: every value in [0, 2^64) exactly, anything else refused (no sign, no wrap).
inline std::uint64_t parse_seed(const std::string& option, const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || text[0] == '-' || text[0] == '+' || r.ec != std::errc() || r.ptr != end)
    parse_detail::fail(option, "an integer in [0, 2^64)", text);
  return v;
}

enum class Sign { kPositive, kNonNegative };

// A finite decimal number, > 0 (kPositive) or >= 0 (kNonNegative).
inline double parse_real(const std::string& option, const std::string& text, Sign sign) {
  const std::string expected = sign == Sign::kPositive ? "a finite number > 0" : "a finite number >= 0";
  double v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) ||
      (sign == Sign::kPositive ? !(v > 0) : !(v >= 0)))
    parse_detail::fail(option, expected, text);
  return v + 0.0;  // -0 becomes +0
}

}  // namespace auvtune
