// SPDX-License-Identifier: MIT
// MainWindow's classroom parts, in their own file so that main_window.cpp only calls buildClassroom(): the
// Inspector dock (disk_inspector.hpp: a click on a disk), Help ▸ Lessons with its dock and the caption above
// the view (lessons.hpp), View ▸ Scales (locked colour and stick scales, the log energy axis) and Export ▸
// Record video (video_recorder.hpp). The timeline bar is part of the central widget (main_window.cpp).
#include <QAction>
#include <QDockWidget>
#include <QInputDialog>
#include <QMenu>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

#include "action_table.hpp"
#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "disk_inspector.hpp"
#include "gran/io/presets.hpp"
#include "lessons.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "timeline_spill.hpp"
#include "video_recorder.hpp"
#include "viewport_widget.hpp"

namespace ui {
namespace {
// View > Timeline's disk budget [MB]: the default, and the range the dialog allows.
constexpr int kDefaultSpillMB = 2048, kMinSpillMB = 64, kMaxSpillMB = 1 << 20;
}  // namespace

void MainWindow::buildClassroom() {
  // --- Inspector: a click on a disk ---
  m_inspector = new DiskInspector(m_controller.get(), m_viewport, this);
  m_inspectorDock = new QDockWidget("Inspector", this);
  m_inspectorDock->setObjectName("InspectorDock");
  m_inspectorDock->setWidget(m_inspector);
  // A tab beside the Controls: a third column would squeeze the view at 1280x720 (issue 13).
  addDockWidget(Qt::LeftDockWidgetArea, m_inspectorDock);
  tabifyDockWidget(m_controlDock, m_inspectorDock);
  m_inspectorDock->hide();
  m_viewport->setAnnotation([this](QPainter& p, const ViewTransform& t, QSizeF size, const gran::Frame& f) {
    if (m_inspectorDock->isVisible()) m_inspector->paint(p, t, size, f);
    // The mouse drag's spring: a line from the dragged disk to the pointer (the Box2D testbed's mouse joint).
    const DragLine d = m_controller->dragLine();
    if (!d.active) return;
    const QPointF a = t.toScreen(d.diskX, d.diskZ, size), b = t.toScreen(d.targetX, d.targetZ, size);
    p.setRenderHint(QPainter::Antialiasing);
    const QColor c = m_viewport->viewStyle().dark ? QColor(255, 160, 80) : QColor(213, 94, 0);
    p.setPen(QPen(c, 2.0));
    p.drawLine(a, b);
    p.setBrush(c);
    p.drawEllipse(b, 3.5, 3.5);
  });

  // --- Mouse: drag a disk on a spring; Shift+click places or removes an obstacle (a fixed disk of radius R) ---
  connect(m_viewport, &ViewportWidget::diskDragStarted, this, [this](QPointF w) {
    m_controller->dragStart(w.x(), w.y());
    statusBar()->showMessage(m_controller->isRunning()
                                 ? "Pulling the disk on a spring: release the button to let it go"
                                 : "Pulling the disk on a spring: it moves once the run plays (Space)",
                             4000);
  });
  connect(m_viewport, &ViewportWidget::diskDragMoved, this,
          [this](QPointF w) { m_controller->dragMove(w.x(), w.y()); });
  connect(m_viewport, &ViewportWidget::diskDragEnded, this, [this] { m_controller->dragEnd(); });
  connect(m_viewport, &ViewportWidget::obstacleClicked, this, [this](QPointF w) {
    const auto side = m_controller->side();
    if (!side) return;
    m_controller->toggleObstacle(w.x(), w.y(), side->params.radius);
  });
  connect(m_viewport, &ViewportWidget::worldClicked, this, [this](QPointF w) {
    auto f = m_viewport->shownFrame();
    if (!f) return;
    const int i = DiskInspector::pick(*f, w);
    if (i < 0 && m_inspector->selected() < 0) return;  // empty space, nothing selected: nothing to do
    m_inspector->select(i);
    if (i >= 0) {
      m_inspectorDock->show();
      m_inspectorDock->raise();
      statusBar()->showMessage(QString("Disk %1 selected: see the Inspector; click empty space to deselect").arg(i),
                               4000);
    }
  });
  // A new run: the selected index may not exist, or be another disk.
  connect(m_controller.get(), &SimController::simulationReplaced, m_inspector, [this] { m_inspector->select(-1); });

  // --- Help > Lessons ---
  m_lessonsPanel = new LessonsPanel(this);
  m_lessonsDock = new QDockWidget("Lessons", this);
  m_lessonsDock->setObjectName("LessonsDock");
  m_lessonsDock->setWidget(m_lessonsPanel);
  // A tab beside the Controls, as the Inspector: in the right column it narrowed the view at 1280x720.
  addDockWidget(Qt::LeftDockWidgetArea, m_lessonsDock);
  tabifyDockWidget(m_controlDock, m_lessonsDock);
  m_lessonsDock->hide();
  connect(m_lessonsPanel, &LessonsPanel::setUpRequested, this, &MainWindow::startLesson);
  QAction* lessons = m_actions->add({"&Help", "&Lessons", QKeySequence(Qt::CTRL | Qt::Key_L),
                                     [this] {
                                       m_lessonsDock->show();
                                       m_lessonsDock->raise();
                                     },
                                     "Guided steps on the presets: what to watch, what to try"});
  if (QMenu* help = m_actions->menu("&Help"); help->actions().size() > 2) {  // right after the user guide
    help->removeAction(lessons);
    help->insertAction(help->actions().at(1), lessons);
  }

  // --- View > Scales ---
  // Auto per frame makes a calm pile look as colourful as a fast one; a locked scale lets colours be compared
  // over time (and between runs).
  // Action tables, one action per line (as in main_window_menus.cpp).
  // clang-format off
  const QString scales = "&View/Sc&ales";
  m_actions->menu(scales)->setToolTipsVisible(true);
  m_actions->add({
      {scales, "&Auto per frame", {}, [this] { setLockedScales(0, 0); },
       "Colour bar and sticks scaled to the fastest (spinning) disk of each frame", "scales", true, true},
      {scales, "&Lock at the current values", {}, [this] {
         auto f = m_viewport->shownFrame();
         if (!f) return;
         double v2 = 0, w = 0;
         for (std::size_t i = 0; i < f->vx.size(); ++i) {
           v2 = std::max(v2, double(f->vx[i]) * f->vx[i] + double(f->vz[i]) * f->vz[i]);
           w = std::max(w, std::abs(double(f->omega[i])));
         }
         setLockedScales(v2 > 0 ? std::sqrt(v2) : 1.0, w > 0 ? w : 1.0);
         statusBar()->showMessage(QString("Scales locked: |v| up to %1 m/s, |\xcf\x89| up to %2 rad/s")
                                      .arg(m_speedScale, 0, 'g', 3)
                                      .arg(m_spinScale, 0, 'g', 3),
                                  5000);
       }, "Keep the current frame's speed and spin scales for every frame from now on", "scales"},
      {scales, "&Fixed speed scale\xe2\x80\xa6", {}, [this] {
         bool ok = false;
         const double v = QInputDialog::getDouble(this, "Fixed speed scale", "Top of the speed colour bar |v| [m/s]:",
                                                  m_speedScale > 0 ? m_speedScale : 5.0, 1e-6, 1e6, 3, &ok);
         if (ok) setLockedScales(v, m_spinScale);
       }, "Type the speed at the top of the colour bar (faster disks get the top colour)", "scales"},
      {scales, "-"},
  });
  // clang-format on
  QAction* log = m_actions->add({scales,
                                 "&Energy chart: logarithmic",
                                 {},
                                 {},
                                 "A log scale for the energy chart: E_rot is often orders of magnitude below E_tr",
                                 {},
                                 true,
                                 false,
                                 {},
                                 "energyLog"});
  connect(log, &QAction::toggled, m_charts, &ChartsPanel::setEnergyLog);

  // --- View > Timeline: the frames beyond the memory budget go to disk instead of being dropped (off by
  // default; timeline_spill.hpp), up to a budget in MB; both remembered ---
  FrameSpill::removeStale();  // the folders of an app that ended without removing its own (a crash)
  const QString tl = "&View/Tim&eline";
  m_actions->menu(tl)->setToolTipsVisible(true);
  QAction* spill = m_actions->add(
      {tl,
       "Keep older frames on &disk",
       {},
       {},
       "Frames beyond the timeline's memory budget go to a temp folder instead of being dropped, so the scrubber "
       "reaches them (the folder is removed when the app closes)",
       {},
       true,
       false,
       {},
       "timelineSpill"});
  const QSettings st;
  spill->setData(std::clamp(m_scripted ? kDefaultSpillMB : st.value("timeline/spillMB", kDefaultSpillMB).toInt(),
                            kMinSpillMB, kMaxSpillMB));
  auto applySpill = [this, spill] {
    const std::size_t mb = std::size_t(spill->data().toInt());
    m_controller->setTimelineSpill(spill->isChecked() ? mb << 20 : 0);
    if (const QString e = QString::fromStdString(m_controller->timeline().spillError()); !e.isEmpty())
      statusBar()->showMessage("Timeline: " + e, 8000);
    if (m_scripted) return;
    QSettings s;
    s.setValue("timeline/spill", spill->isChecked());
    s.setValue("timeline/spillMB", spill->data().toInt());
  };
  connect(spill, &QAction::toggled, this, applySpill);
  m_actions->add({tl,
                  "Disk &budget for older frames\xe2\x80\xa6",
                  {},
                  [this, spill, applySpill] {
                    bool ok = false;
                    const int mb = QInputDialog::getInt(this, "Timeline: disk budget",
                                                        "Older frames on disk, at most [MB] (the oldest go first):",
                                                        spill->data().toInt(), kMinSpillMB, kMaxSpillMB, 256, &ok);
                    if (!ok) return;
                    spill->setData(mb);
                    applySpill();
                  },
                  "How much disk the timeline's older frames may take",
                  {},
                  false,
                  false,
                  {},
                  "timelineSpillBudget"});
  spill->setChecked(!m_scripted && st.value("timeline/spill", false).toBool());  // toggled applies it

  // --- Export > Record video: start asks for the file, the frame rate and the size; a second trigger stops ---
  m_recorder = new VideoRecorder(m_controller.get(), m_viewport, this);
  m_actions->add({"&Export", "-"});
  QAction* rec = m_actions->add(
      {"&Export",
       "&Record video\xe2\x80\xa6",
       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V),
       {},
       "Record the view with its overlays to MP4 (" + VideoEncoder::mp4Codec() + ") or GIF; again to stop",
       {},
       true,
       false,
       {},
       "recordVideo"});
  connect(rec, &QAction::triggered, this, [this, rec](bool on) {
    if (!on) {
      const std::int64_t n = m_recorder->framesWritten(), dropped = m_recorder->framesDropped();
      report("Record video", m_recorder->stop(),
             QString("Video saved to %1 (%2 frames%3)")
                 .arg(m_recordPath)
                 .arg(n)
                 .arg(dropped ? QString(", %1 dropped: the encoder was behind").arg(dropped) : QString()));
      return;
    }
    rec->setChecked(false);  // until it really starts
    const QString f = askSave("Record video", "MP4 video (*.mp4);;GIF animation (*.gif)", "mp4");
    if (f.isEmpty()) return;
    VideoSettings vs;
    vs.path = f;
    if (!VideoRecorder::askSettings(this, vs, m_viewport->size() * m_viewport->devicePixelRatioF())) return;
    const QString e = m_recorder->start(vs);
    report("Record video", e, "Recording to " + f + " \xe2\x80\x94 Export \xe2\x96\xb8 Record video again to stop");
    if (e.isEmpty()) {
      m_recordPath = f;
      rec->setChecked(true);
    }
  });
  connect(m_recorder, &VideoRecorder::recordingChanged, rec, &QAction::setChecked);
}

void MainWindow::setLockedScales(double speed, double spin) {
  m_speedScale = std::max(0.0, speed);
  m_spinScale = std::max(0.0, spin);
  applyViewStyle();
}

void MainWindow::startLesson(int index) {
  if (index < 0 || index >= int(lessons().size())) return;
  const Lesson& l = lessons()[std::size_t(index)];
  try {
    const gran::SimParams p = lessonParams(l);
    setScenarioName(l.preset);
    m_controller->start(p, l.preset.toStdString(), !l.paused);
    m_controls->setLoaded(p, "the lesson's preset " + l.preset);
  } catch (const std::exception& e) {
    reportOpen("Lesson", QString::fromStdString(e.what()));
    return;
  }
  m_lessonsPanel->select(index);
  setColorMode(l.color);
  m_controls->setSpeed(l.realTime > 0, l.realTime > 0 ? l.realTime : 1.0);
  m_caption->showCaption(l.title, l.caption);
  statusBar()->showMessage("Lesson: " + l.title + (l.paused ? " \xe2\x80\x94 press Space to start" : ""), 6000);
}

}  // namespace ui
