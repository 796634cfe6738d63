// Reading a parameter vector from the command line: a named set of the paper
// ("paper-smc"), a comma-separated list, or a JSON file written by `tune`/`reproduce`
// ({"controller": "fsmc", "params": [...]}, or a summary.json with "best_theta").
#pragma once

#include <Eigen/Core>
#include <string>

#include "closed_loop/controller_family.hpp"

namespace auvtune {

struct ParsedParameters {
  Eigen::VectorXd theta;
  std::string set_name;  // the named set, or "" for values / files
};

// Throws std::invalid_argument naming the problem (unknown set, bad number, wrong length,
// non-finite entry, unreadable or malformed file, controller mismatch).
ParsedParameters parse_parameters(ControllerFamily family, const Scenario& scenario, const std::string& text);

}  // namespace auvtune
