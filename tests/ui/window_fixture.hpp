// SPDX-License-Identifier: MIT
// The main window as the GL tests open it: a paused run (a preset or a scenario file) at a given size, shown,
// exposed and active, with its first frame drawn and the controller's first side data published. Settings are
// the test's own, never the user's (a remembered colour mode or theme would change what a test sees).
#pragma once

#include <QCoreApplication>
#include <QPushButton>
#include <QSize>
#include <QTest>

#include <memory>

#include "main_window.hpp"
#include "sim_controller.hpp"
#include "viewport_widget.hpp"

namespace ui::test {

/// The options of a paused run of `preset`.
inline AppOptions pausedPreset(const QString& preset) {
  AppOptions o;
  o.preset = preset;
  o.paused = true;
  return o;
}

/// QSettings of this test program only (organisation "chute-tests"): call in initTestCase().
inline void isolateSettings(const QString& testName) {
  QCoreApplication::setOrganizationName("chute-tests");
  QCoreApplication::setApplicationName(testName);
}

/// Opens `w` with `o` at `size` and waits for its first frame. A failed QVERIFY returns from here only: the
/// test then fails, and the pointers the caller uses next may be null, so callers that go on check
/// QTest::currentTestFailed().
inline void openWindow(std::unique_ptr<MainWindow>& w, const AppOptions& o, QSize size) {
  w = std::make_unique<MainWindow>(o);
  w->resize(size);
  w->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.get()));
  w->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(w.get()));  // window shortcuts (Ctrl+R, Space) need the active window
  QTRY_VERIFY_WITH_TIMEOUT(w->viewport()->shownFrame() && w->controller()->side(), 20000);
}

/// The push button under `root` whose text, without its mnemonic mark, is `text` ("&&" is a literal "&", a single
/// "&" marks the mnemonic).
inline QPushButton* button(QWidget& root, const QString& text) {
  for (QPushButton* b : root.findChildren<QPushButton*>()) {
    QString t = b->text();
    t.replace("&&", QChar(1)).remove('&').replace(QChar(1), "&");
    if (t == text) return b;
  }
  return nullptr;
}

}  // namespace ui::test
