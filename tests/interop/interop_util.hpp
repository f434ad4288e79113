// SPDX-License-Identifier: MIT
// Helpers for the interoperability tests: temporary folders and running LAMMPS.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace interop {

inline std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("chute_interop_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

/// Runs `lmp -in in.chute` in dir; returns the exit status (the log is dir/lmp.out).
inline int runLammps(const std::string& dir, const std::string& input = "in.chute") {
  const std::string cmd = "cd '" + dir + "' && lmp -in " + input + " -log none > lmp.out 2>&1";
  return std::system(cmd.c_str());
}

}  // namespace interop
