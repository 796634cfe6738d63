// Plots as PNG through gnuplot (Debian gnuplot-nox, pngcairo terminal). Plots are drawn
// from CSV files that runs wrote, never from in-memory state, so any figure can be rebuilt
// from results/ alone: each plot's script is saved beside its PNG (NAME.gp).
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "support/atomic_file.hpp"

namespace auvtune {

// Writes `script` to png_path with extension .gp, prefixed by the terminal and output
// settings, and runs gnuplot on it in png_path's directory (so the script can name CSV
// files relative to it). The PNG appears atomically (drawn to a temporary, then renamed).
// Returns false (and prints a warning) if gnuplot is not installed or fails.
inline bool render_png(const std::filesystem::path& png_path, const std::string& script,
                       int width_px = 900, int height_px = 560) {
  const std::filesystem::path dir = png_path.parent_path().empty() ? "." : png_path.parent_path();
  std::filesystem::create_directories(dir);
  const std::string tmp_name = png_path.filename().string() + ".tmp.png";
  const std::string full = "set terminal pngcairo size " + std::to_string(width_px) + "," +
                           std::to_string(height_px) + " font 'Sans,10'\nset output '" + tmp_name +
                           "'\nset datafile separator ','\nset key noautotitle\n" + script + "\nunset output\n";
  std::filesystem::path gp = png_path;
  gp.replace_extension(".gp");
  write_file_atomically(gp, full);
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + gp.filename().string() + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return false;
  std::string out;
  char buf[512];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  const std::filesystem::path tmp = dir / tmp_name;
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::fprintf(stderr, "auvtune: warning: gnuplot failed for %s: %s\n", png_path.string().c_str(), out.c_str());
    std::filesystem::remove(tmp);
    return false;
  }
  std::filesystem::rename(tmp, png_path);
  return true;
}

}  // namespace auvtune
