// The paper's printed numbers, read from the CSV files of paper/ (installed to
// <data dir>/paper, support/data_dir.hpp). No printed number is written in C++: the
// tables below are the only way code reaches them.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace auvtune {

// A column of Table 3 (final controller parameters): "SMC", "SMC-PSO", "STA-PSO".
struct PaperParameterSet {
  std::string column;               // the paper's label, also Table 4's column
  std::string name;                 // "paper-" + lower-case column: "paper-smc-pso"
  std::vector<std::string> names;   // "<parameter>_<channel>": lambda_x, ..., k2_psi
  Eigen::VectorXd values;
};
const std::vector<PaperParameterSet>& paper_table3();

// The printed PSO search box of a Table 3 column (bounds.csv): "SMC-PSO", "STA-PSO".
struct PaperBounds {
  std::vector<std::string> names;  // "<parameter>_<channel>"
  Eigen::VectorXd lower, upper;
};
// Throws std::invalid_argument naming the column if bounds.csv has none for it.
const PaperBounds& paper_bounds(const std::string& column);

// Table 4: value of (column "SMC"|"SMC-PSO"|"STA-PSO"|"FSMC-PSO", index
// "IAE"|"ITAE"|"ISE"|"ITSE"|"RMSE", channel 0..2), if printed.
std::optional<double> paper_table4(const std::string& column, const std::string& index, int channel);

// The Table 4 column of a named parameter set ("paper-smc" → "SMC"), or "" if none:
// also "paper-fsmc-pso" → "FSMC-PSO", the paper's FSMC whose parameters are not printed.
std::string table4_column(const std::string& set_name);

}  // namespace auvtune
