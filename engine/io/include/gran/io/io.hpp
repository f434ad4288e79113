// SPDX-License-Identifier: MIT
// Files written by the engine: atomic writes, CSV with '# key: value' metadata, checkpoints.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gran/core/observe.hpp"
#include "gran/core/profiles.hpp"
#include "gran/core/simulation.hpp"

namespace gran {

/// Writes `data` to `path` atomically: a temporary file in the same folder, flushed, then renamed.
/// Throws std::runtime_error naming the path and the system's reason; the old file is untouched.
void writeFileAtomic(const std::string& path, const std::string& data);
void writeFileAtomic(const std::string& path, const std::vector<unsigned char>& data);
/// A file that grows by appends (multi-frame trajectories), with every write and the final flush and close
/// checked (issue 11, class 6). Errors throw std::runtime_error naming `name` (the file's final name).
class AppendFile {
public:
  AppendFile(std::string path, std::string name);  ///< creates or truncates `path`
  ~AppendFile();                                   ///< closes without the checks of finish()
  AppendFile(AppendFile&& o) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  AppendFile& operator=(AppendFile&&) = delete;
  void append(const std::string& data);
  /// fsync and close; throws if either fails.
  void finish();
  const std::string& path() const { return m_path; }

private:
  std::string m_path, m_name;
  int m_fd = -1;
};

/// Reads a whole file; throws std::runtime_error naming the path.
std::vector<unsigned char> readFileBytes(const std::string& path);

/// Escapes &, <, > and " for XML text and attribute values (SVG and VTK exports).
std::string xmlEscape(const std::string& s);

using Metadata = std::vector<std::pair<std::string, std::string>>;
/// Provenance lines for every export: version, preset/scenario, seed, step, time, units, key params.
Metadata provenance(const Simulation& sim, const std::string& scenarioName);

std::string energyCsv(const std::vector<EnergySample>& rows, const Metadata& meta);
std::string profileCsv(const HeightProfile& p, const Metadata& meta, double radius);

/// Checkpoint file: magic, format version, payload size, FNV-1a 64 checksum, payload. Version 2's payload is the
/// provenance (u32 length, JSON text: program, git_commit, build_type) and then the state (Simulation::serialize);
/// version 1's is the state alone, and is still read.
std::vector<unsigned char> checkpointBytes(const Simulation& sim);
void saveCheckpoint(const Simulation& sim, const std::string& path);
/// Throws std::runtime_error ("checkpoint <path>: truncated", "... checksum mismatch", ...). The caller's
/// simulation is untouched because a new one is returned.
Simulation loadCheckpoint(const std::string& path);
Simulation checkpointFromBytes(const std::vector<unsigned char>& bytes, const std::string& what);
/// The provenance JSON of a checkpoint's bytes (the build that wrote it); "" for a version-1 file. Checks the
/// container like checkpointFromBytes (throws std::runtime_error naming `what`), but not the state.
std::string checkpointProvenance(const std::vector<unsigned char>& bytes, const std::string& what);

}  // namespace gran
