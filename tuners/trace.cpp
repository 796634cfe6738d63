#include "tuners/trace.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace auvtune::tuners {

void write_trace_csv_header(std::ostream& out, Eigen::Index dimension, const std::vector<std::string>& part_names,
                            bool lower_bound_column) {
  out << "eval,wall_time_s,value,best_so_far";
  for (Eigen::Index i = 0; i < dimension; ++i) out << ",theta_" << i;
  for (const std::string& name : part_names) out << ",value_" << name;
  if (lower_bound_column) out << ",lower_bound";
  out << '\n';
}

void write_trace_csv_row(std::ostream& out, const TraceRow& row, std::size_t part_columns, bool lower_bound_column) {
  out << row.eval << ',' << format_double(row.wall_time_s) << ',' << format_double(row.value)
      << ',' << format_double(row.best_so_far);
  for (Eigen::Index i = 0; i < row.theta.size(); ++i) out << ',' << format_double(row.theta[i]);
  for (std::size_t i = 0; i < part_columns; ++i) {
    out << ',';
    if (i < row.parts.size()) out << format_double(row.parts[i]);
  }
  if (lower_bound_column) out << ',' << (row.lower_bound ? 1 : 0);
  out << '\n';
}

void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& trace) {
  write_trace_csv_header(out, trace.empty() ? 0 : trace.front().theta.size());
  for (const TraceRow& row : trace) write_trace_csv_row(out, row);
}

void write_trace_csv(const std::string& path, const std::vector<TraceRow>& trace) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open trace file '" + path + "' for writing");
  write_trace_csv(out, trace);
  if (!out) throw std::runtime_error("error writing trace file '" + path + "'");
}

void write_best_theta_csv(std::ostream& out, const Eigen::VectorXd& theta,
                          const std::vector<std::string>& names) {
  if (!names.empty() && static_cast<Eigen::Index>(names.size()) != theta.size())
    throw std::invalid_argument("write_best_theta_csv: " + std::to_string(names.size()) +
                                " names for " + std::to_string(theta.size()) + " values");
  out << "name,value\n";
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    out << (names.empty() ? "theta_" + std::to_string(i) : names[i]) << ','
        << format_double(theta[i]) << '\n';
  }
}

void write_best_theta_csv(const std::string& path, const Eigen::VectorXd& theta,
                          const std::vector<std::string>& names) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open best-theta file '" + path + "' for writing");
  write_best_theta_csv(out, theta, names);
  if (!out) throw std::runtime_error("error writing best-theta file '" + path + "'");
}

}  // namespace auvtune::tuners
