#include "experiments/parameters_io.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "support/atomic_file.hpp"

namespace auvtune {

ParsedParameters parse_parameters(ControllerFamily family, const Scenario& scenario, const std::string& text) {
  ParsedParameters out;
  const bool looks_like_file = text.size() > 5 && text.substr(text.size() - 5) == ".json";
  std::error_code ec;  // a long value list is not a file name: never throw "File name too long"
  if (std::filesystem::is_directory(text, ec))
    throw std::invalid_argument("--params: '" + text + "' is a directory, not a parameter file (give its summary.json)");
  if (looks_like_file && !std::filesystem::exists(text, ec))
    throw std::invalid_argument("--params: parameter file '" + text + "' does not exist");
  if (looks_like_file || std::filesystem::is_regular_file(text, ec)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(text));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("parameter file '" + text + "' is not valid JSON: " + e.what());
    }
    if (j.contains("controller") && j["controller"].is_string() &&
        j["controller"].get<std::string>() != family_name(family))
      throw std::invalid_argument("parameter file '" + text + "' is for controller '" +
                                  j["controller"].get<std::string>() + "', not '" + family_name(family) + "'");
    const char* key = j.contains("params") ? "params" : (j.contains("best_theta") ? "best_theta" : nullptr);
    if (!key || !j[key].is_array())
      throw std::invalid_argument("parameter file '" + text + "' has no \"params\" (or \"best_theta\") array");
    out.theta.resize(static_cast<int>(j[key].size()));
    for (std::size_t i = 0; i < j[key].size(); ++i) {
      if (!j[key][i].is_number())
        throw std::invalid_argument("parameter file '" + text + "': entry " + std::to_string(i) + " is not a number");
      out.theta[static_cast<int>(i)] = j[key][i].get<double>();
    }
  } else if (text == "centre") {
    const ParameterSpec spec = parameter_spec(family, scenario);
    out.theta = 0.5 * (spec.lower + spec.upper);
    out.set_name = text;
  } else if (text.rfind("paper-", 0) == 0) {
    out.theta = named_parameters(family, text);
    out.set_name = text;
  } else {
    std::vector<double> values;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      // std::stod accepts "nan"/"inf": those are caught by check_parameters below.
      if (used == 0 || used != cell.size())
        throw std::invalid_argument("--params: '" + cell + "' is not a number (in '" + text + "')");
      values.push_back(v);
    }
    out.theta = Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<int>(values.size()));
  }
  check_parameters(family, scenario, out.theta);
  return out;
}

}  // namespace auvtune
