#include "support/binary_dir.hpp"

#include <dlfcn.h>

namespace auvtune {
namespace fs = std::filesystem;

fs::path linked_binary_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&linked_binary_dir), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  fs::path p = fs::canonical(fs::path(info.dli_fname), ec);
  if (ec) p = fs::path(info.dli_fname);
  return p.parent_path();
}

}  // namespace auvtune
