// A tuner's settings from the command line: `--opt key=value` pairs, read into the tuner's
// typed Options struct by that tuner's entry (each tuner file says which keys it knows).
// Every key must be used: an unknown key is an error naming it and the known ones.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace auvtune::tuners {

using OptionMap = std::map<std::string, std::string>;

// "key=value" texts → map; throws std::invalid_argument for a text without '=', an empty
// key, or a key given twice.
OptionMap parse_option_list(const std::vector<std::string>& key_values);

// Reads typed values out of an OptionMap for one tuner; `finish()` throws for the keys no
// read() asked for. Values are parsed strictly (the whole text must be the number).
class OptionReader {
 public:
  OptionReader(std::string tuner, const OptionMap& options) : tuner_(std::move(tuner)), options_(options) {}

  void read(const std::string& key, int* value);
  void read(const std::string& key, double* value);
  void read(const std::string& key, bool* value);
  void read(const std::string& key, std::string* value);
  // Throws std::invalid_argument("tuner pso: unknown option 'foo'; known: ...").
  void finish() const;

 private:
  const std::string* find(const std::string& key);
  [[noreturn]] void bad_value(const std::string& key, const std::string& text, const char* what) const;

  std::string tuner_;
  const OptionMap& options_;
  std::set<std::string> known_;
};

}  // namespace auvtune::tuners
