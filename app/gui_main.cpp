// SPDX-License-Identifier: MIT
// chute-gui: the desktop app. Everything lives in gran_ui; this only sets up the application.
#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>

#include <cstdio>

#include <optional>

#include "app_options.hpp"
#include "main_window.hpp"

static void setNames() {
  QCoreApplication::setOrganizationName("chute");
  QCoreApplication::setApplicationName("chute");
  QCoreApplication::setApplicationVersion(GRAN_VERSION);
}

int main(int argc, char** argv) {
  int code = 0;
  std::optional<ui::AppOptions> options;
  {
    // Options are parsed before any display is needed, so --help, --version and errors work on a server.
    QCoreApplication pre(argc, argv);
    setNames();
    options = ui::parseAppOptions(QCoreApplication::arguments(), &code);
  }
  if (!options) return code;
  // A window's update request is delivered after an idle time of 5 ms where the platform has no vsync signal
  // (X11, Xvfb): the live view asks for a paint each time a frame arrives, so the wait is latency on every
  // frame, and it held N = 400 at 58 frames/s with frames built 62.5 a second (BENCHMARKS.md, "The GUI at
  // N = 400"). Updates are requested only when there is something new to draw, so the event loop does not
  // need that idle time. A value set by the user is kept.
  if (!qEnvironmentVariableIsSet("QT_QPA_UPDATE_IDLE_TIME")) qputenv("QT_QPA_UPDATE_IDLE_TIME", "0");
  QApplication app(argc, argv);
  setNames();
  QApplication::setApplicationDisplayName("Chute");
  QApplication::setDesktopFileName("chute");
  // A bad start-up file is said, not hidden behind the demo (issue 11, class 8): scripted runs exit 2 (a
  // screenshot of the demo would pass for the file's), interactive ones show a dialog and open the preset.
  const QString startupError = ui::checkStartupFiles(*options);
  if (!startupError.isEmpty()) {
    std::fprintf(stderr, "chute-gui: %s\n", qPrintable(startupError));
    if (ui::isScripted(*options)) return 2;
    const QString file = !options->checkpoint.isEmpty() ? options->checkpoint : options->scenario;
    QMessageBox::critical(nullptr, "Chute: cannot open " + QFileInfo(file).fileName(),
                          startupError + "\n\nThe preset '" + options->preset + "' is opened instead.");
    options->checkpoint.clear();
    options->scenario.clear();
  }
  ui::MainWindow window(*options);
  window.show();
  return QApplication::exec();
}
