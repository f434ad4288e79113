// SPDX-License-Identifier: MIT
// MainWindow's Explore menu: the regime map of a sweep database (RegimeMapPanel) in a dock; a run clicked on
// the map is loaded into the main view, paused, ready to play.
#include <QDockWidget>
#include <QFileDialog>
#include <QStatusBar>

#include "action_table.hpp"
#include "control_panel.hpp"
#include "gran/core/scenario.hpp"
#include "lessons.hpp"
#include "main_window.hpp"
#include "regime_map_panel.hpp"
#include "sim_controller.hpp"

namespace ui {

void MainWindow::buildExploreMenu() {
  m_regimeMap = new RegimeMapPanel(this);
  m_regimeDock = new QDockWidget("Regime map", this);
  m_regimeDock->setObjectName("RegimeMapDock");
  m_regimeDock->setWidget(m_regimeMap);
  // A tab beside the Plots: the full width of the window for the map, and the view keeps its width (a third
  // column does not fit at 1280x720).
  addDockWidget(Qt::BottomDockWidgetArea, m_regimeDock);
  if (m_plotDock) tabifyDockWidget(m_plotDock, m_regimeDock);
  m_regimeDock->hide();  // until asked for (restoreState may show it again)
  m_actions->add({"E&xplore",
                  QString("&Regime map") + "\xe2\x80\xa6",
                  {},
                  [this] {
                    m_regimeDock->show();
                    m_regimeDock->raise();
                    if (!m_regimeMap->databasePath().isEmpty()) return;
                    const QString f = QFileDialog::getOpenFileName(this, "Open sweep database", QString(),
                                                                   "Sweep databases (*.sqlite *.db);;All files (*)");
                    if (!f.isEmpty()) openRegimeMap(f);
                  },
                  "The phase diagram of a sweep database (chute-cli sweep, docs/SWEEPS.md): hover a point for the "
                  "run's metrics, click it to load that run paused",
                  {},
                  false,
                  false,
                  {},
                  "regimeMap"});
  connect(m_regimeMap, &RegimeMapPanel::scenarioChosen, this, [this](const QString& json, const QString& label) {
    const QString e = openScenarioText(json, label);
    if (!e.isEmpty())
      reportOpen("Regime map", e);
    else
      statusBar()->showMessage(label + " loaded, paused: press Space to play", 8000);
  });
}

void MainWindow::openRegimeMap(const QString& path) {
  m_regimeDock->show();
  m_regimeDock->raise();
  if (const QString e = m_regimeMap->openDatabase(path); !e.isEmpty()) reportOpen("Regime map", e);
}

QString MainWindow::openScenarioText(const QString& json, const QString& name) {
  try {
    const gran::SimParams p = gran::parseScenario(json.toStdString());
    setScenarioName(name);
    m_caption->hide();  // a preset's or lesson's caption belongs to that run
    m_controller->start(p, name.toStdString(), false);
    m_controls->setLoaded(p, name);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace ui
