// Where the data files the programs read at run time live (the paper's tables): a folder
// `share/auvtune` holding `paper/*.csv`. Nothing about the source tree is baked in.
#pragma once

#include <filesystem>

namespace auvtune {

// The first of, in order:
//   1. $AUVTUNE_DATA_DIR;
//   2. <dir>/share/auvtune and <dir>/../share/auvtune, where <dir> holds the binary (or
//      shared library) this code is linked into: the build tree copies the data to
//      build/share/auvtune, `cmake --install` to <prefix>/share/auvtune; and, for the
//      Python module installed in <prefix>/lib/python3/dist-packages, <dir>/<the path from
//      the module's install folder to the data folder> (AUVTUNE_MODULE_DATA_RELPATH);
//   3. the install prefix's data folder chosen at configure time;
// that contains paper/table4.csv. Throws std::runtime_error listing the places tried.
std::filesystem::path data_dir();

}  // namespace auvtune
