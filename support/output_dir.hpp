// Where commands write, and the rule that keeps them from clobbering results:
// - without --out, reproduce and compare write into a new folder runs/<command>-<UTC time>
//   under the working directory (runs/ is git-ignored), named at the end of the run;
// - an --out that is missing or empty is used as it is; a non-empty one needs --resume
//   (continue what is there) or --force (replace what this command wrote there);
// - a file in the way is an error.
// All errors are std::invalid_argument (exit code 2), thrown before any work.
#pragma once

#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace auvtune {

// Entries of a directory that do not count as content (the lock of support/dir_lock.hpp).
inline bool is_bookkeeping_entry(const std::filesystem::path& name) { return name == ".lock"; }

// Whether `dir` is a directory holding anything but bookkeeping entries.
inline bool directory_has_content(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return false;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (!is_bookkeeping_entry(e.path().filename())) return true;
  return false;
}

// Creates and returns runs/<command>-<yyyymmdd-HHMMSS> (UTC), or the same with -2, -3, ...
// if that exists: the directory is claimed by creating it, so two commands started in the
// same second get different ones.
inline std::filesystem::path claim_default_output_dir(const std::string& command) {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&t));
  std::filesystem::create_directories("runs");
  for (int n = 1;; ++n) {
    std::string name = command;
    name += '-';
    name += stamp;
    if (n > 1) {
      name += '-';
      name += std::to_string(n);
    }
    const std::filesystem::path dir = std::filesystem::path("runs") / name;
    std::error_code ec;
    if (std::filesystem::create_directory(dir, ec)) return dir;
    if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  }
}

// The --out rule above. `option` names the option in the message.
inline void check_output_dir(const std::filesystem::path& dir, bool resume, bool force,
                             const std::string& option = "--out") {
  if (resume && force) throw std::invalid_argument("--resume and --force exclude each other");
  std::error_code ec;
  const auto status = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    throw std::invalid_argument(option + " '" + dir.string() + "' is not a directory");
  if (!resume && !force && directory_has_content(dir))
    throw std::invalid_argument(option + " '" + dir.string() +
                                "' is not empty: add --resume to continue what is there, or --force to replace it "
                                "(or give another " + option + ")");
}

// --force: removes the entries `names` (what the command writes) from `dir`; other
// entries are left alone.
inline void remove_owned_entries(const std::filesystem::path& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    std::error_code ec;
    std::filesystem::remove_all(dir / name, ec);
    if (ec) throw std::runtime_error("--force: cannot remove " + (dir / name).string() + ": " + ec.message());
  }
}

}  // namespace auvtune
