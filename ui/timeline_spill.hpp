// SPDX-License-Identifier: MIT
// Where the timeline keeps its older frames when "keep older frames on disk" is on (timeline.hpp,
// docs/GUI.md "Timeline"): one file per frame (frame_file.hpp) in a folder of its own under the temp folder
// (QDir::tempPath(): TMPDIR on Linux). The folder goes when its FrameSpill does (the app exits); after a crash
// the next start removes it: each folder holds a lock file of the process that made it, and a folder whose
// process is gone is stale (removeStale).
#pragma once

#include <QDir>
#include <QLockFile>
#include <QString>

#include <cstdint>
#include <memory>
#include <string>

#include "gran/core/frame.hpp"

namespace ui {

class FrameSpill {
public:
  /// The folder prefix under the temp folder.
  static constexpr const char* kPrefix = "chute-timeline-";
  /// Makes a new folder under `root`; error() says why when it could not.
  explicit FrameSpill(const QString& root = QDir::tempPath());
  /// Removes the folder and every frame in it.
  ~FrameSpill();
  FrameSpill(const FrameSpill&) = delete;
  FrameSpill& operator=(const FrameSpill&) = delete;

  bool ok() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }
  QString path() const { return m_path; }
  /// Writes frame `key` (atomically: a temp file, then a rename); returns its size on disk, or 0 when it could
  /// not be written (a full disk): then nothing is left behind and error() says why.
  std::size_t write(const gran::Frame& f, std::uint64_t key);
  /// Frame `key` as written, or nullptr (never written, removed, or unreadable).
  std::shared_ptr<const gran::Frame> read(std::uint64_t key) const;
  void remove(std::uint64_t key);

  /// Removes the folders under `root` left by processes that are gone (their lock is stale); returns how many.
  static int removeStale(const QString& root = QDir::tempPath());

private:
  QString fileOf(std::uint64_t key) const;
  QString m_path;
  std::unique_ptr<QLockFile> m_lock;
  std::string m_error;
};

}  // namespace ui
