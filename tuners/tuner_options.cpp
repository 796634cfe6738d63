#include "tuners/tuner_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace auvtune::tuners {

OptionMap parse_option_list(const std::vector<std::string>& key_values) {
  OptionMap out;
  for (const std::string& kv : key_values) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--opt: expected key=value, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    if (!out.emplace(key, kv.substr(eq + 1)).second)
      throw std::invalid_argument("--opt: option '" + key + "' given twice");
  }
  return out;
}

const std::string* OptionReader::find(const std::string& key) {
  known_.insert(key);
  auto it = options_.find(key);
  return it == options_.end() ? nullptr : &it->second;
}

void OptionReader::bad_value(const std::string& key, const std::string& text, const char* what) const {
  throw std::invalid_argument("tuner " + tuner_ + ": option " + key + " must be " + what + ", got '" + text + "'");
}

void OptionReader::read(const std::string& key, int* value) {
  const std::string* text = find(key);
  if (!text) return;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text->c_str(), &end, 10);
  if (text->empty() || *end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    bad_value(key, *text, "an integer");
  *value = static_cast<int>(v);
}

void OptionReader::read(const std::string& key, double* value) {
  const std::string* text = find(key);
  if (!text) return;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || !std::isfinite(v)) bad_value(key, *text, "a finite number");
  *value = v;
}

void OptionReader::read(const std::string& key, bool* value) {
  const std::string* text = find(key);
  if (!text) return;
  if (*text == "true" || *text == "1") *value = true;
  else if (*text == "false" || *text == "0") *value = false;
  else bad_value(key, *text, "true or false");
}

void OptionReader::read(const std::string& key, std::string* value) {
  const std::string* text = find(key);
  if (text) *value = *text;
}

void OptionReader::finish() const {
  for (const auto& [key, text] : options_) {
    if (known_.count(key)) continue;
    std::string known;
    for (const std::string& k : known_) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument("tuner " + tuner_ + ": unknown option '" + key + "'; known: " +
                                (known.empty() ? "(none)" : known));
  }
}

}  // namespace auvtune::tuners
