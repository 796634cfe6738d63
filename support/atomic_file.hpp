// Complete files only: results are written to a temporary name beside the target and
// renamed into place, so an interrupted run never leaves a half-written result.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace auvtune {

inline void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp =
      path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << contents;
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

// A directory written under a temporary name beside `target` (.<name>.tmp.<pid>) and
// renamed into place by commit(), so that a run directory is either the complete new one
// or what was there before — never a new trace.csv beside an old summary.json. An
// existing target is moved aside, replaced, then removed. Destroyed before commit() (an
// exception), the temporary directory is removed.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target) : target_(std::move(target)) {
    const std::filesystem::path parent = target_.has_parent_path() ? target_.parent_path() : ".";
    std::filesystem::create_directories(parent);
    const std::string name = target_.filename().string();
    const std::string pid = std::to_string(static_cast<long>(::getpid()));
    staging_ = parent / ("." + name + ".tmp." + pid);
    aside_ = parent / ("." + name + ".old." + pid);
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
    std::filesystem::create_directory(staging_);
  }
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory() {
    if (committed_) return;
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }

  // Where to write the directory's files.
  const std::filesystem::path& path() const { return staging_; }

  void commit() {
    std::error_code ec;
    const bool replace = std::filesystem::exists(std::filesystem::symlink_status(target_, ec));
    if (replace) {
      std::filesystem::remove_all(aside_, ec);
      std::filesystem::rename(target_, aside_);
    }
    std::filesystem::rename(staging_, target_);
    committed_ = true;
    if (replace) std::filesystem::remove_all(aside_, ec);
  }

 private:
  std::filesystem::path target_, staging_, aside_;
  bool committed_ = false;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read file '" + path.string() + "'");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace auvtune
