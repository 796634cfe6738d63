#include "support/data_dir.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/binary_dir.hpp"

#ifndef AUVTUNE_MODULE_DATA_RELPATH
#define AUVTUNE_MODULE_DATA_RELPATH ""
#endif
#ifndef AUVTUNE_INSTALL_DATADIR
#define AUVTUNE_INSTALL_DATADIR ""
#endif

namespace auvtune {
namespace fs = std::filesystem;

namespace {

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "paper" / "table4.csv", ec);
}

}  // namespace

fs::path data_dir() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("AUVTUNE_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path dir(env);
    if (holds_data(dir)) return dir;
    throw std::runtime_error("AUVTUNE_DATA_DIR='" + dir.string() + "' holds no paper/table4.csv");
  }
  const fs::path bin = linked_binary_dir();
  if (!bin.empty()) {
    tried.push_back(bin / "share" / "auvtune");
    tried.push_back(bin.parent_path() / "share" / "auvtune");
    if (std::string(AUVTUNE_MODULE_DATA_RELPATH).size() > 0)
      tried.push_back((bin / AUVTUNE_MODULE_DATA_RELPATH).lexically_normal());
  }
  if (std::string(AUVTUNE_INSTALL_DATADIR).size() > 0) tried.emplace_back(AUVTUNE_INSTALL_DATADIR);
  for (const fs::path& dir : tried)
    if (holds_data(dir)) return dir;
  std::string list;
  for (const fs::path& dir : tried) list += (list.empty() ? "" : ", ") + dir.string();
  throw std::runtime_error("cannot find the auvtune data folder (paper/table4.csv); tried: " + list +
                           "; set AUVTUNE_DATA_DIR");
}

}  // namespace auvtune
