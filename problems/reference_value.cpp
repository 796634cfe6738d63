#include "problems/reference_value.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "support/csv.hpp"
#include "support/data_dir.hpp"

namespace auvtune {

std::optional<ReferenceValue> find_reference_value(const std::string& problem, int instance,
                                                   const std::string& overrides, const std::string& file) {
  const std::string suite = problem.substr(0, problem.find('/'));
  const std::filesystem::path path =
      file.empty() ? data_dir() / "suites" / (suite + "_reference.csv") : std::filesystem::path(file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (!file.empty()) throw std::invalid_argument("--reference '" + file + "': no such file");
    return std::nullopt;
  }
  const CsvTable t = CsvTable::read(path);
  for (const char* column : {"problem", "instance", "overrides", "f_ref", "tuner", "budget", "seed", "date", "status"})
    if (!t.has(column)) throw std::invalid_argument(path.string() + ": no column '" + column + "'");
  for (std::size_t row = 0; row < t.size(); ++row) {
    if (t.cell(row, "problem") != problem || t.number(row, "instance") != instance ||
        t.cell(row, "overrides") != overrides)
      continue;
    ReferenceValue v;
    v.f_ref = t.number(row, "f_ref");
    if (!std::isfinite(v.f_ref) || !(v.f_ref > 0.0))
      throw std::invalid_argument(path.string() + ": f_ref of " + problem + " instance " + std::to_string(instance) +
                                  " must be finite and > 0, got '" + t.cell(row, "f_ref") + "'");
    const std::string status = t.cell(row, "status");
    if (status != "final" && status != "provisional")
      throw std::invalid_argument(path.string() + ": status must be final or provisional, got '" + status + "'");
    v.provisional = status == "provisional";
    v.source = "best of " + t.cell(row, "tuner") + " at budget " + t.cell(row, "budget") + ", seed " +
               t.cell(row, "seed") + ", " + t.cell(row, "date") + ", " + status + "; " + path.filename().string();
    return v;
  }
  return std::nullopt;
}

}  // namespace auvtune
