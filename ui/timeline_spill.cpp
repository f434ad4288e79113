// SPDX-License-Identifier: MIT
#include "timeline_spill.hpp"

#include <QFile>
#include <QSaveFile>
#include <QTemporaryDir>

#include "frame_file.hpp"

namespace ui {
namespace {

constexpr const char* kLockName = "owner.lock";

}  // namespace

FrameSpill::FrameSpill(const QString& root) {
  QTemporaryDir dir(QDir(root).filePath(QString(kPrefix) + "XXXXXX"));
  if (!dir.isValid()) {
    m_error = "cannot make a folder for the timeline's frames under " + root.toStdString() + ": " +
              dir.errorString().toStdString();
    return;
  }
  dir.setAutoRemove(false);  // removed by the destructor, after the lock is released
  m_path = dir.path();
  m_lock = std::make_unique<QLockFile>(QDir(m_path).filePath(kLockName));
  m_lock->setStaleLockTime(0);  // the lock lives as long as the app: only a dead owner makes it stale
  if (!m_lock->tryLock(0)) {
    m_error = "cannot lock the timeline's frame folder " + m_path.toStdString();
    QDir(m_path).removeRecursively();
    m_path.clear();
  }
}

FrameSpill::~FrameSpill() {
  if (m_path.isEmpty()) return;
  m_lock->unlock();
  QDir(m_path).removeRecursively();
}

QString FrameSpill::fileOf(std::uint64_t key) const {
  return QDir(m_path).filePath(QString("frame-%1.bin").arg(key, 12, 10, QChar('0')));
}

std::size_t FrameSpill::write(const gran::Frame& f, std::uint64_t key) {
  if (m_path.isEmpty()) return 0;
  const std::vector<unsigned char> bytes = frameBytes(f);
  QSaveFile out(fileOf(key));
  if (!out.open(QIODevice::WriteOnly) ||
      out.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size())) != qint64(bytes.size()) ||
      !out.commit()) {
    m_error = "cannot write " + fileOf(key).toStdString() + ": " + out.errorString().toStdString();
    out.cancelWriting();
    QFile::remove(fileOf(key));
    return 0;
  }
  return bytes.size();
}

std::shared_ptr<const gran::Frame> FrameSpill::read(std::uint64_t key) const {
  QFile in(fileOf(key));
  if (m_path.isEmpty() || !in.open(QIODevice::ReadOnly)) return nullptr;
  const QByteArray raw = in.readAll();
  try {
    return std::make_shared<const gran::Frame>(frameFromBytes(std::vector<unsigned char>(raw.begin(), raw.end())));
  } catch (const std::exception&) {
    return nullptr;
  }
}

void FrameSpill::remove(std::uint64_t key) {
  if (!m_path.isEmpty()) QFile::remove(fileOf(key));
}

int FrameSpill::removeStale(const QString& root) {
  int removed = 0;
  const QDir base(root);
  for (const QString& name : base.entryList({QString(kPrefix) + "*"}, QDir::Dirs | QDir::NoDotAndDotDot)) {
    const QString path = base.filePath(name);
    QLockFile lock(QDir(path).filePath(kLockName));
    lock.setStaleLockTime(0);  // a live app's lock is never stale by age, only when its process has gone
    // tryLock takes a stale lock over (its process is gone) and fails on a live one. A folder without a lock
    // file (a crash between making it and locking it) is locked here at once: it has no owner either.
    if (!lock.tryLock(0)) continue;
    lock.unlock();
    if (QDir(path).removeRecursively()) ++removed;
  }
  return removed;
}

}  // namespace ui
