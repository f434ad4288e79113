// SPDX-License-Identifier: MIT
// MainWindow's part of the Reproduce menu, in its own file so that main_window.cpp only calls it: the menu,
// the Figure dock, and what the window shows for a figure (view style, charts, docks).
#include <QAction>
#include <QChartView>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>

#include <cmath>

#include "ui/charts_panel.hpp"
#include "ui/figure_panel.hpp"
#include "ui/figure_runner.hpp"
#include "ui/figure_view.hpp"
#include "ui/main_window.hpp"
#include "ui/reproduce_menu.hpp"
#include "ui/sim_controller.hpp"

namespace ui {

void MainWindow::buildReproduce() {
  m_figureRunner = new FigureRunner(m_controller.get(), this);
  m_figurePanel = new FigurePanel(this);
  m_figureDock = new QDockWidget("Figure", this);
  m_figureDock->setObjectName("FigureDock");
  m_figureDock->setWidget(m_figurePanel);
  // A tab beside the Controls: the view keeps its width, and the controls matter little during a figure run.
  addDockWidget(Qt::LeftDockWidgetArea, m_figureDock);
  tabifyDockWidget(m_controlDock, m_figureDock);
  m_figureDock->hide();  // until a figure is picked (restoreState may show it again)
  m_reproduceMenu = new ReproduceMenu(m_figureRunner, this);
  menuBar()->addMenu(m_reproduceMenu);
  QAction* panel = m_figureDock->toggleViewAction();
  panel->setText("Show the &Figure panel");
  m_reproduceMenu->insertAction(m_reproduceMenu->aboutAction(), panel);

  connect(m_reproduceMenu, &ReproduceMenu::figureRequested, this, &MainWindow::startFigure);
  connect(m_figurePanel, &FigurePanel::cancelRequested, m_figureRunner, [this] { m_figureRunner->cancel(); });
  connect(m_figureRunner, &FigureRunner::progressChanged, this, [this] {
    const FigureRunner::Progress p = m_figureRunner->progress();
    m_figurePanel->showProgress(p);
    statusBar()->showMessage(QString("Fig. %1: %2%, %3").arg(m_figureRunner->figure()).arg(std::lround(100 * p.fraction)).arg(p.text), 2000);
  });
  connect(m_figureRunner, &FigureRunner::finished, this, &MainWindow::figureFinished);
  connect(m_controller.get(), &SimController::simulationReplaced, this, [this] {
    if (m_figureRunner->busy()) return;  // the figure run's own scenario
    for (const auto& p : m_charts->plots()) p.view->setStyleSheet("");  // another run: no figure's chart now
  });
}

void MainWindow::startFigure(int number) {
  const gran::repro::Options opt = m_reproduceMenu->options();
  const QString error = m_figureRunner->start(number, opt);
  if (!error.isEmpty()) {
    report("Reproduce", error, {});
    return;
  }
  const gran::repro::FigureInfo& fig = gran::repro::figure(number);
  m_scenarioName = QString("Fig. %1 (%2)").arg(number).arg(QString::fromStdString(gran::repro::scenario(fig.scenario).preset));
  // Styled from the start, so the live run already looks like the figure.
  const FigureView view = figureView(fig.kind);
  m_sticks->setChecked(view.sticks);
  m_bold->setChecked(view.boldClusters);
  if (view.color) setColorMode(*view.color);
  else applyViewStyle();
  const auto& plots = m_charts->plots();
  for (int i = 0; i < int(plots.size()); ++i)
    plots[std::size_t(i)].view->setStyleSheet(i == view.chart ? "border: 3px solid #e69f00;" : "");
  if (view.chart >= 0) {
    m_plotDock->show();
    m_plotDock->raise();
  }
  m_figurePanel->showStarted(number, opt, view.hint);
  const bool wasHidden = m_figureDock->isHidden();
  m_figureDock->show();
  m_figureDock->raise();
  if (wasHidden) resizeDocks({m_figureDock}, {440}, Qt::Horizontal);  // room for the criteria table
  statusBar()->showMessage(QString("Fig. %1: loading its scenario and running to the figure's step").arg(number), 4000);
}

void MainWindow::figureFinished(const FigureOutcome& o) {
  m_figurePanel->showOutcome(o);
  m_charts->refresh();
  using S = FigureOutcome::Status;
  const QString what = o.status == S::Done ? "done" : o.status == S::Cancelled ? "cancelled" : "failed";
  statusBar()->showMessage(QString("Fig. %1 %2 at t = %3 s").arg(o.figure).arg(what).arg(o.viewTime, 0, 'g', 6), 8000);
}

}  // namespace ui
