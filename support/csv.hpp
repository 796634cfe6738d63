// The one CSV reader and writer of the project. The small dialect of its files: '#'
// comment lines, a header line, comma-separated
// cells, no quoting (no cell contains a comma), numbers in shortest round-trip form
// (format_double) so a value read back is the double that was written.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/atomic_file.hpp"
#include "support/format.hpp"

namespace auvtune {

class CsvTable {
 public:
  // With `last_column_keeps_commas`, the last column takes the rest of each line (for a
  // free-text last column such as sessions.csv's execution note).
  static CsvTable parse(const std::string& text, const std::string& what = "csv",
                        bool last_column_keeps_commas = false) {
    CsvTable t;
    t.what_ = what;
    std::stringstream in(text);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;  // comment lines (the paper's CSVs)
      std::vector<std::string> cells = split(line);
      if (!header && last_column_keeps_commas && cells.size() > t.header_.size() && !t.header_.empty()) {
        const std::size_t last = t.header_.size() - 1;
        std::string rest = cells[last];
        for (std::size_t i = last + 1; i < cells.size(); ++i) rest += "," + cells[i];
        cells.resize(last);
        cells.push_back(rest);
      }
      if (header) {
        for (std::size_t i = 0; i < cells.size(); ++i) t.columns_[cells[i]] = i;
        t.header_ = std::move(cells);
        header = false;
      } else {
        if (cells.size() != t.header_.size())
          throw std::runtime_error(what + ": a row has " + std::to_string(cells.size()) + " cells, header " +
                                   std::to_string(t.header_.size()));
        t.rows_.push_back(std::move(cells));
      }
    }
    return t;
  }
  static CsvTable read(const std::filesystem::path& path, bool last_column_keeps_commas = false) {
    if (!std::filesystem::exists(path)) throw std::runtime_error("missing file " + path.string());
    return parse(read_file(path), path.string(), last_column_keeps_commas);
  }

  std::size_t size() const { return rows_.size(); }
  const std::vector<std::string>& header() const { return header_; }
  bool has(const std::string& column) const { return columns_.count(column) != 0; }
  const std::string& cell(std::size_t row, const std::string& column) const {
    auto it = columns_.find(column);
    if (it == columns_.end()) throw std::runtime_error(what_ + ": no column '" + column + "'");
    return rows_.at(row)[it->second];
  }
  // NaN for an empty cell.
  double number(std::size_t row, const std::string& column) const {
    const std::string& c = cell(row, column);
    if (c.empty()) return std::numeric_limits<double>::quiet_NaN();
    return std::stod(c);
  }
  // Index of the first row whose cells equal `key` (column → value), or throws.
  std::size_t find(const std::map<std::string, std::string>& key) const {
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      bool ok = true;
      for (const auto& [col, value] : key) ok = ok && cell(r, col) == value;
      if (ok) return r;
    }
    std::string k;
    for (const auto& [col, value] : key) k += col + "=" + value + " ";
    throw std::runtime_error(what_ + ": no row with " + k);
  }

  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  }

 private:
  std::string what_;
  std::vector<std::string> header_;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> rows_;
};

// Builds a CSV text row by row.
class CsvWriter {
 public:
  explicit CsvWriter(const std::vector<std::string>& header) : width_(header.size()) { row(header); }
  CsvWriter& row(const std::vector<std::string>& cells) {
    if (cells.size() != width_) throw std::logic_error("CsvWriter: row width mismatch");
    for (std::size_t i = 0; i < cells.size(); ++i) text_ += (i ? "," : "") + cells[i];
    text_ += "\n";
    return *this;
  }
  const std::string& text() const { return text_; }
  void write(const std::filesystem::path& path) const { write_file_atomically(path, text_); }

 private:
  std::size_t width_;
  std::string text_;
};

// Shortest round-trip form; "" for NaN (a missing value).
inline std::string num(double x) { return format_cell(x); }

}  // namespace auvtune
