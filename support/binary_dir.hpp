// The folder of the binary or shared object (the executable, or the Python module) that the
// calling code is linked into: where the build tree and an install keep what the programs
// read or load at run time beside them (support/data_dir.hpp, tuners/pagmo_plugin.hpp).
#pragma once

#include <filesystem>

namespace auvtune {

// Empty if the loader cannot say.
std::filesystem::path linked_binary_dir();

}  // namespace auvtune
