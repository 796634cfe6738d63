#include "paper/paper_data.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

#include "support/csv.hpp"
#include "support/data_dir.hpp"

namespace auvtune {
namespace {

const char* kChannels[3] = {"x", "y", "psi"};

CsvTable load(const char* file) { return CsvTable::read(data_dir() / "paper" / file); }

std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Appends the three channels of one CSV row to names/values.
void append_row(const CsvTable& t, std::size_t r, std::vector<std::string>* names, std::vector<double>* values) {
  for (int c = 0; c < 3; ++c) {
    names->push_back(t.cell(r, "parameter") + "_" + kChannels[c]);
    values->push_back(t.number(r, kChannels[c]));
  }
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<PaperParameterSet> load_table3() {
  const CsvTable t = load("table3.csv");
  std::vector<PaperParameterSet> out;
  std::map<std::string, std::vector<double>> values;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string& column = t.cell(r, "controller");
    auto it = std::find_if(out.begin(), out.end(), [&](const PaperParameterSet& s) { return s.column == column; });
    if (it == out.end()) {
      out.push_back({column, "paper-" + lower_case(column), {}, {}});
      it = out.end() - 1;
    }
    append_row(t, r, &it->names, &values[column]);
  }
  for (PaperParameterSet& s : out) s.values = to_vector(values[s.column]);
  return out;
}

std::map<std::string, PaperBounds> load_bounds() {
  const CsvTable t = load("bounds.csv");
  std::map<std::string, PaperBounds> out;
  std::map<std::string, std::vector<double>> lo, hi;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string& column = t.cell(r, "controller");
    const std::string& bound = t.cell(r, "bound");
    std::vector<std::string> names;
    if (bound == "lower") {
      append_row(t, r, &out[column].names, &lo[column]);
    } else if (bound == "upper") {
      append_row(t, r, &names, &hi[column]);
    } else {
      throw std::runtime_error("bounds.csv: bound must be lower or upper, got '" + bound + "'");
    }
  }
  for (auto& [column, b] : out) {
    if (lo[column].size() != hi[column].size())
      throw std::runtime_error("bounds.csv: column " + column + " has unequal lower and upper rows");
    b.lower = to_vector(lo[column]);
    b.upper = to_vector(hi[column]);
  }
  return out;
}

std::map<std::string, double> load_table4() {
  const CsvTable t = load("table4.csv");
  std::map<std::string, double> out;
  for (std::size_t r = 0; r < t.size(); ++r)
    for (int c = 0; c < 3; ++c)
      out[t.cell(r, "controller") + "|" + t.cell(r, "index") + "|" + std::to_string(c)] = t.number(r, kChannels[c]);
  return out;
}

}  // namespace

// Read once per process; immutable afterwards (function-local statics: thread-safe).
const std::vector<PaperParameterSet>& paper_table3() {
  static const std::vector<PaperParameterSet> table = load_table3();
  return table;
}

const PaperBounds& paper_bounds(const std::string& column) {
  static const std::map<std::string, PaperBounds> bounds = load_bounds();
  auto it = bounds.find(column);
  if (it == bounds.end()) throw std::invalid_argument("paper/bounds.csv has no bounds for '" + column + "'");
  return it->second;
}

std::optional<double> paper_table4(const std::string& column, const std::string& index, int channel) {
  static const std::map<std::string, double> table = load_table4();
  auto it = table.find(column + "|" + index + "|" + std::to_string(channel));
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::string table4_column(const std::string& set_name) {
  for (const PaperParameterSet& s : paper_table3())
    if (s.name == set_name) return s.column;
  if (set_name == "paper-fsmc-pso") return "FSMC-PSO";
  return "";
}

}  // namespace auvtune
