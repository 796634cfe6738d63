// Runs the auvtune binary (AUVTUNE_BINARY, set by CMake) for the CLI tests, and gives
// each test program a scratch folder in the temp directory that is removed when it ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace auvtune::testing {

struct CliRun {
  int exit_code;       // -1 if the process did not exit normally
  std::string output;  // stdout + stderr
};

// Any shell command line (stdout + stderr).
inline CliRun run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline CliRun run(const std::string& args) { return run_shell(std::string(AUVTUNE_BINARY) + " " + args); }

// The same with `dir` as the working directory.
inline CliRun run_in(const std::string& dir, const std::string& args) {
  return run_shell("cd '" + dir + "' && " + std::string(AUVTUNE_BINARY) + " " + args);
}
inline CliRun run_in(const std::filesystem::path& dir, const std::string& args) { return run_in(dir.string(), args); }

// Removes a folder when the test program ends (a GoogleTest environment's TearDown).
class RemoveWhenDone : public ::testing::Environment {
 public:
  explicit RemoveWhenDone(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

 private:
  std::filesystem::path dir_;
};

// <temp>/auvtune_<name>_<pid>, removed when the test program ends. Call it once at
// namespace scope (before main) so the environment is registered in time.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("auvtune_" + name + "_" + std::to_string(::getpid()));
  ::testing::AddGlobalTestEnvironment(new RemoveWhenDone(dir));
  return dir;
}

}  // namespace auvtune::testing
