// SPDX-License-Identifier: MIT
// Every export of the app, without dialogs (MainWindow adds the dialogs; tests call these directly).
// Each takes a consistent capture from the sim thread (frame + provenance + energy series of one instant),
// builds the bytes, and writes them with gran::writeFileAtomic: on failure the message names the file and
// the system's reason, and any existing file is untouched. Returns an empty string on success.
#pragma once

#include <QSize>
#include <QString>

#include "ui/sim_controller.hpp"

namespace ui {

class ViewportWidget;
class ChartsPanel;

class Exporter {
public:
  Exporter(SimController* c, ViewportWidget* v, ChartsPanel* charts) : m_c(c), m_view(v), m_charts(charts) {}

  QString snapshotPng(const QString& path, QSize size) const;
  QString snapshotSvg(const QString& path) const;
  QString profileCsv(const QString& path) const;
  QString energyCsv(const QString& path) const;
  /// index into ChartsPanel::plots(); svg: vector, else PNG at twice the on-screen size.
  QString chart(int index, const QString& path, bool svg) const;
  QString saveScenario(const QString& path) const;
  QString saveCheckpoint(const QString& path) const;
  /// Writes bytes atomically (used for the main-window screenshot too).
  static QString write(const QString& path, const QByteArray& bytes);

private:
  /// Waits for the sim thread's capture; error set if there is no simulation or it does not answer.
  bool capture(Capture& out, QString& error) const;

  SimController* m_c;
  ViewportWidget* m_view;
  ChartsPanel* m_charts;
};

}  // namespace ui
