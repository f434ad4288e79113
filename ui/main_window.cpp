// SPDX-License-Identifier: MIT
#include "main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cstdio>

#include "action_table.hpp"
#include "banner.hpp"
#include "benchmark.hpp"
#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "figure_runner.hpp"
#include "gran/core/scenario.hpp"
#include "gran/io/io.hpp"
#include "gran/io/presets.hpp"
#include "input_policy.hpp"
#include "lessons.hpp"
#include "recent_files.hpp"
#include "regime_map_panel.hpp"
#include "reproduce_controller.hpp"
#include "reproduce_menu.hpp"
#include "scripted_screenshot.hpp"
#include "sim_controller.hpp"
#include "status_readout.hpp"
#include "step_profile_panel.hpp"
#include "timeline_bar.hpp"
#include "video_recorder.hpp"
#include "viewport_widget.hpp"

// Resources live in a static library: their registration must be pulled in explicitly.
static void initChuteResources() { Q_INIT_RESOURCE(chute); }

namespace ui {
namespace {
constexpr double kPresentationScale = 1.6;
}  // namespace

MainWindow::MainWindow(const AppOptions& options, QWidget* parent)
    : QMainWindow(parent), m_options(options), m_controller(std::make_unique<SimController>()) {
  initChuteResources();
  // Scripted runs start paused (the script steps exactly N) and never overwrite the user's settings.
  m_scripted = !options.screenshot.isEmpty() || !options.record.isEmpty();
  m_startRunning = !m_scripted && !options.paused;
  setScenarioName(m_scenarioName);
  setWindowIcon(QIcon(":/chute/chute.svg"));
  setObjectName("MainWindow");

  m_viewport = new ViewportWidget(m_controller.get(), this);
  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(0);
  m_banner = new Banner(central);
  v->addWidget(m_banner);
  m_caption = new CaptionBar(central);
  v->addWidget(m_caption);
  v->addWidget(m_viewport, 1);
  m_timelineBar = new TimelineBar(m_controller.get(), m_viewport, central);
  v->addWidget(m_timelineBar);
  setCentralWidget(central);

  m_charts = new ChartsPanel(m_controller.get(), this);
  connect(m_timelineBar, &TimelineBar::shownTimeChanged, m_charts, &ChartsPanel::setCursor);
  m_exporter = std::make_unique<Exporter>(m_controller.get(), m_viewport, m_charts);
  m_actions = new ActionTable(this);
  buildFileMenu();
  buildSimulationMenu();  // the Run actions the Controls panel shows as buttons
  m_controls = new ControlPanel(
      m_controller.get(),
      {m_actions->action("play"), m_actions->action("step"), m_actions->action("stepN"), m_actions->action("reset")},
      this);
  buildDocks();
  buildViewMenu();
  buildExportMenu();
  m_reproduce = new ReproduceController({this, m_controller.get(), m_charts, m_controlDock, m_plotDock});
  m_actions->adopt(m_reproduce->menu());
  buildExploreMenu();  // Explore > Regime map (main_window_explore.cpp)
  buildHelpMenu();
  buildClassroom();  // main_window_classroom.cpp
  m_readout = new StatusReadout(statusBar());
  new InputPolicy(this, m_viewport);
  restoreSettings();
  wireController();
  m_statusTimer.setInterval(250);
  connect(&m_statusTimer, &QTimer::timeout, this, &MainWindow::updateStatus);
  m_statusTimer.start();
  applyOptions();
}

MainWindow::~MainWindow() {
  m_statusTimer.stop();
  // Join the sim thread before any widget that polls it goes away.
  m_controller.reset();
}

void MainWindow::buildDocks() {
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(m_controls);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(m_controls->sizeHint().width() + 24);
  m_controlDock = new QDockWidget("Controls", this);
  m_controlDock->setObjectName("ControlsDock");
  m_controlDock->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, m_controlDock);
  m_plotDock = new QDockWidget("Plots", this);
  m_plotDock->setObjectName("PlotsDock");
  m_plotDock->setWidget(m_charts);
  addDockWidget(Qt::BottomDockWidgetArea, m_plotDock);
  // View > Step profile: the engine times its phases only while this dock is shown (StepProfilePanel).
  m_profileDock = new QDockWidget("Step profile", this);
  m_profileDock->setObjectName("StepProfileDock");
  m_profileDock->setWidget(new StepProfilePanel(m_controller.get(), m_profileDock));
  addDockWidget(Qt::RightDockWidgetArea, m_profileDock);
  m_profileDock->hide();
}

void MainWindow::wireController() {
  SimController* c = m_controller.get();
  connect(m_controls, &ControlPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(m_controls, &ControlPanel::resetRequested, this, [this](const gran::SimParams& p) {
    m_controller->start(p, m_scenarioName.toStdString(), m_controller->isRunning());
    statusBar()->showMessage("New run with the edited parameters", 4000);
  });
  connect(c, &SimController::runningChanged, this, [this](bool r) {
    m_actions->action("play")->setText(r ? "&Pause" : "&Play");
    if (r) m_banner->hide();
  });
  connect(c, &SimController::blowUp, this, [this](const QString& m) {
    showBanner(
        "<b>The run was paused: the engine detected a blow-up.</b> The state shown is the last good one "
        "(rolled back). " +
        m.toHtmlEscaped());
  });
  connect(c, &SimController::commandFailed, this, [this](const QString& m) {
    showBanner("<b>Not applied:</b> " + m.toHtmlEscaped());
    statusBar()->clearMessage();
  });
  // What the controller applied is what the panel shows: no read-back of the running state.
  connect(c, &SimController::liveApplied, this, [this](const gran::SimParams& p, const QString& what) {
    m_controls->showApplied(p, what);
    statusBar()->showMessage("Applied live: " + what, 4000);
  });
  connect(c, &SimController::simulationReplaced, this, [this](const gran::SimParams& p, const QStringList& warnings) {
    m_controls->setFromParams(p);
    if (!warnings.isEmpty()) {
      QString w;
      for (const auto& x : warnings) w += x.toHtmlEscaped() + "<br>";
      showBanner("<b>Warnings about this run:</b><br>" + w);
    }
    m_viewport->fitToView();
  });
  // Timeline "continue from here": the moment's parameters (angle, bed, dt may differ from the newest).
  connect(c, &SimController::restored, this, [this](const gran::SimParams& p, qint64) {
    m_controls->setFromParams(p);
    statusBar()->showMessage("Continuing from the moment chosen on the timeline", 4000);
  });
  connect(m_reproduce, &ReproduceController::status, this,
          [this](const QString& t, int ms) { statusBar()->showMessage(t, ms); });
  connect(m_reproduce, &ReproduceController::failed, this,
          [this](const QString& title, const QString& e) { reportOpen(title, e); });
  connect(m_reproduce, &ReproduceController::scenarioNamed, this, &MainWindow::setScenarioName);
  connect(m_reproduce, &ReproduceController::styleRequested, this, &MainWindow::applyFigureView);
}

void MainWindow::applyOptions() {
  const AppOptions& o = m_options;
  // What to run first: checkpoint > scenario > preset (default "demo", running).
  QString err;
  if (!o.checkpoint.isEmpty())
    err = openCheckpoint(o.checkpoint);
  else if (!o.scenario.isEmpty())
    err = openScenario(o.scenario);
  else if (o.firstDemo)
    startLesson(0);  // a plain launch: the first demo, paused at 1x real time, with a caption
  else
    loadPreset(o.preset);
  if (!err.isEmpty()) {
    std::fprintf(stderr, "chute-gui: %s\n", qPrintable(err));
    loadPreset("demo");
  }
  if (!o.color.isEmpty()) setColorMode(ColorMode(QStringList{"plain", "speed", "cluster", "spin"}.indexOf(o.color)));
  if (o.tilted) {
    m_actions->action("tilted")->setChecked(true);
    m_viewport->setTilted(true);
  }
  if (!o.theme.isEmpty()) setTheme(themeFromString(o.theme));
  if (!o.detail.isEmpty()) {
    const int d = o.detail == "full" ? 1 : 0;
    m_actions->group("detail")->actions().at(d)->setChecked(true);
    m_viewport->setDetailMode(DetailMode(d));
  }
  if (o.size.isValid()) resize(o.size);
  // No saved layout: the Plots get about 40% of the height (their own size hint takes more than half of a
  // 720 px window and leaves the view a strip).
  if (!m_layoutRestored)
    resizeDocks({m_plotDock}, {std::max(m_plotDock->minimumSizeHint().height(), height() * 2 / 5)}, Qt::Vertical);
  if (!o.regimeMap.isEmpty()) openRegimeMap(o.regimeMap);  // main_window_explore.cpp
  if (o.reproduce > 0) {
    m_reproduce->menu()->quickAction()->setChecked(o.quick);
    if (const QString e = m_reproduce->start(o.reproduce); !e.isEmpty())
      std::fprintf(stderr, "chute-gui: %s\n", qPrintable(e));
  }
  if (!o.record.isEmpty()) {
    VideoSettings vs;
    vs.path = o.record;
    vs.fps = o.recordFps;
    vs.size = o.recordSize;
    (new ScriptedRecording(m_controller.get(), m_viewport, vs, std::max<std::int64_t>(0, o.steps), o.recordSpeed, this))
        ->start();
  } else if (!o.screenshot.isEmpty()) {
    new ScriptedScreenshot({this, m_controller.get(), m_viewport, m_charts, m_exporter.get(),
                            [this] { return m_reproduce->runner()->busy(); }, [this] { return bannerText(); }},
                           std::max<std::int64_t>(0, o.steps), o.screenshot);
  } else if (o.measure > 0) {
    startMeasure(o.measure);
  }
}

void MainWindow::setScenarioName(const QString& name) {
  m_scenarioName = name;
  // The application display name ("Chute") is appended by Qt on most platforms: the title names only the run.
  setWindowTitle(name + " \xe2\x80\x94 granular flow down an inclined chute");
}

void MainWindow::updateStatus() {
  auto f = m_viewport->shownFrame();
  if (!f) return;
  m_readout->show(*f, m_viewport->framesPerSecond());
  m_controls->showStability(f->stability);
  if (!f->status.empty() && !m_banner->isVisible() && !m_controller->isRunning() && m_banner->text().isEmpty())
    showBanner(QString::fromStdString(f->status).toHtmlEscaped());
}

void MainWindow::showBanner(const QString& html) { m_banner->showMessage(html); }
bool MainWindow::bannerVisible() const { return m_banner->isVisible(); }
QString MainWindow::bannerText() const { return m_banner->text(); }

void MainWindow::loadPreset(const QString& name) {
  try {
    gran::SimParams p = gran::preset(name.toStdString());
    if (m_options.seed) p.seed = *m_options.seed;
    if (m_options.n) {
      p.n = *m_options.n;
      p.length = 0;  // default rule: L = 50 R N / 400, the paper's depth
    }
    setScenarioName(name);
    m_caption->hide();  // a lesson's caption belongs to the lesson's run
    // The regime presets (docs/REGIMES.md) carry a paragraph for a teacher: shown above the view.
    for (const gran::PresetInfo& info : gran::presets())
      if (info.name == name.toStdString() && info.description.rfind("What to show a class:", 0) == 0)
        m_caption->showCaption(QString::fromStdString(info.title), QString::fromStdString(info.description));
    m_controller->start(p, name.toStdString(), m_startRunning);
    m_controls->setLoaded(p, "the preset " + name);
    m_startRunning = true;  // only the first run honours --paused / scripted mode
    if (!m_scripted) QSettings().setValue("lastScenario", "preset:" + name);
    statusBar()->showMessage("Preset: " + name, 4000);
  } catch (const std::exception& e) {
    reportOpen("Preset", QString::fromStdString(e.what()));
  }
}

QString MainWindow::openScenario(const QString& path) {
  try {
    gran::SimParams p = gran::loadScenario(path.toStdString());
    if (m_options.seed) p.seed = *m_options.seed;
    if (m_options.n && p.particles.empty()) p.n = *m_options.n;
    p.validate();
    setScenarioName(QFileInfo(path).fileName());
    m_caption->hide();
    m_controller->start(p, path.toStdString(), m_startRunning);
    m_controls->setLoaded(p, QFileInfo(path).fileName());
    m_startRunning = true;
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  if (!m_scripted) {
    m_recent->add(path);
    QSettings().setValue("lastScenario", path);
  }
  return {};
}

QString MainWindow::openCheckpoint(const QString& path) {
  try {
    gran::Simulation sim = gran::loadCheckpoint(path.toStdString());
    setScenarioName(QFileInfo(path).fileName());
    m_caption->hide();
    m_controls->setLoaded(sim.params(), QFileInfo(path).fileName());
    m_controller->replaceSimulation(std::move(sim), path.toStdString());
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  if (!m_scripted) m_recent->add(path);
  statusBar()->showMessage("Checkpoint loaded (paused): press Space to continue", 6000);
  return {};
}

void MainWindow::applyViewStyle() {
  ViewStyle s;
  QAction* colour = m_actions->group("colour")->checkedAction();
  QAction* map = m_actions->group("colourmap")->checkedAction();
  s.mode = ColorMode(colour ? colour->data().toInt() : 0);
  s.map = map && map->data().toInt() == 1 ? ColorMap::Cividis : ColorMap::Viridis;
  s.sticks = m_actions->action("sticks")->isChecked();
  s.boldClusters = m_actions->action("bold")->isChecked();
  s.dark = m_theme == Theme::Dark;
  s.speedScale = m_speedScale;  // View > Scales (main_window_classroom.cpp)
  s.spinScale = m_spinScale;
  m_viewport->setViewStyle(s);
}

void MainWindow::rememberViewStyle() {
  if (m_scripted) return;
  const ViewStyle& s = m_viewport->viewStyle();
  QSettings st;
  st.setValue("view/color", int(s.mode));
  st.setValue("view/map", int(s.map));
}

void MainWindow::applyFigureView(const FigureView& view) {
  m_actions->action("sticks")->setChecked(view.sticks);
  m_actions->action("bold")->setChecked(view.boldClusters);
  if (view.color)
    setColorMode(*view.color);
  else
    applyViewStyle();
}

void MainWindow::setColorMode(ColorMode m) {
  m_actions->group("colour")->actions().at(int(m))->setChecked(true);
  applyViewStyle();
}

void MainWindow::setTheme(Theme t) {
  m_theme = t;
  applyTheme(t);
  m_actions->group("theme")->actions().at(t == Theme::Dark ? 1 : 0)->setChecked(true);
  SceneOptions o = m_viewport->sceneOptions();
  themeSceneColors(t, o);
  m_viewport->setSceneOptions(o);
  m_charts->setDark(t == Theme::Dark);
  m_banner->setDark(t == Theme::Dark);
  m_caption->setDark(t == Theme::Dark);
  if (m_regimeMap) m_regimeMap->setDark(t == Theme::Dark);
  applyViewStyle();  // the disks' plain colours and rings follow the theme
  if (!m_scripted) QSettings().setValue("theme", toString(t));
}

void MainWindow::togglePresentation(bool on) {
  SceneOptions o = m_viewport->sceneOptions();
  QFont font = QApplication::font();
  if (on) {
    m_stateBeforePresentation = saveState();
    m_fontBeforePresentation = font.pointSizeF();
    m_controlDock->hide();
    m_plotDock->hide();
    font.setPointSizeF(m_fontBeforePresentation * kPresentationScale);
    o.uiScale = kPresentationScale;
    m_readout->setCompact(true);
    showFullScreen();
  } else {
    if (m_fontBeforePresentation > 0) font.setPointSizeF(m_fontBeforePresentation);
    o.uiScale = 1.0;
    m_readout->setCompact(false);
    showNormal();
    if (!m_stateBeforePresentation.isEmpty()) restoreState(m_stateBeforePresentation);
  }
  QApplication::setFont(font);
  m_viewport->setSceneOptions(o);
}

namespace {
// The dock layout's version: a layout saved by an older version (the Lessons dock in the right column) is
// not restored, so its docks take their new places (QMainWindow::restoreState refuses another version).
constexpr int kLayoutVersion = 1;
}  // namespace

void MainWindow::restoreSettings() {
  // Scripted runs (tests, docs screenshots) are reproducible: they ignore the remembered look.
  QSettings s;
  if (m_scripted || !restoreGeometry(s.value("geometry").toByteArray())) {
    const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1400, 900);
    resize(std::min(1400, avail.width() - 40), std::min(900, avail.height() - 40));
  }
  m_layoutRestored = !m_scripted && restoreState(s.value("windowState").toByteArray(), kLayoutVersion);
  const int c = m_scripted ? 0 : s.value("view/color", 0).toInt(), m = m_scripted ? 0 : s.value("view/map", 0).toInt();
  if (c >= 0 && c < 4) m_actions->group("colour")->actions().at(c)->setChecked(true);
  if (m >= 0 && m < 2) m_actions->group("colourmap")->actions().at(m)->setChecked(true);
  setTheme(m_scripted ? Theme::Light : themeFromString(s.value("theme", "light").toString()));  // applies the style
  const int d = m_scripted ? 0 : s.value("view/detail", 0).toInt();
  if (d >= 0 && d < 2) m_actions->group("detail")->actions().at(d)->setChecked(true);
  m_viewport->setDetailMode(DetailMode(std::clamp(d, 0, 1)));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (m_recorder && m_recorder->recording()) m_recorder->stop();  // a recording in progress is kept, not lost
  if (m_actions->action("presentation")->isChecked()) togglePresentation(false);
  if (!m_scripted) {
    QSettings s;
    s.setValue("geometry", saveGeometry());
    s.setValue("windowState", saveState(kLayoutVersion));
  }
  QMainWindow::closeEvent(e);
}

void MainWindow::startMeasure(double seconds) {
  // Benchmark mode (ui/benchmark.hpp): headless reference, then the displayed run; prints and exits.
  m_scripted = true;
  m_viewport->setFinishEachFrame(m_options.measureGlFinish);
  (new Benchmark(m_controller.get(), m_viewport, m_charts, seconds, this))->start();
}

}  // namespace ui
