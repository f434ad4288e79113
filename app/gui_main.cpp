// SPDX-License-Identifier: MIT
// chute-gui: the desktop app. Everything lives in gran_ui; this only sets up the application.
#include <QApplication>

#include "ui/app_options.hpp"
#include "ui/main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("chute");
  QApplication::setApplicationName("chute");
  QApplication::setApplicationDisplayName("Chute");
  QApplication::setApplicationVersion(GRAN_VERSION);
  QApplication::setDesktopFileName("chute");
  int code = 0;
  const auto options = ui::parseAppOptions(QApplication::arguments(), &code);
  if (!options) return code;
  ui::MainWindow window(*options);
  window.show();
  return QApplication::exec();
}
