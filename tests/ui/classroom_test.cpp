// SPDX-License-Identifier: MIT
// The classroom features in the real window (needs a display: the GL view): scrubbing the timeline shows a kept
// frame and pauses, the energy chart gets a marker for a live change, "continue from here" goes live from that
// moment, lessons set up their runs (the first demo starts paused at 1x real time with a caption; the paper's
// time step blows up and the history before it is kept), and a live recording writes a video.
#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QInputDialog>
#include <QToolButton>
#include <QMenu>
#include <QPainter>
#include <QProcess>
#include <QRadioButton>
#include <QStatusBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>

#include "action_table.hpp"
#include "app_options.hpp"
#include "gran/io/presets.hpp"
#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "disk_inspector.hpp"
#include "lessons.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "timeline_bar.hpp"
#include "video_recorder.hpp"
#include "viewport_widget.hpp"
#include "window_fixture.hpp"

using namespace ui;

namespace {

/// With CHUTE_SCREENSHOT_DIR set, saves the window as the user sees it (the GL view composited in, as the
/// scripted --screenshot mode does) for docs/gui-screenshots. Not a check.
void saveShot(MainWindow& w, const QString& name) {
  const QString dir = qEnvironmentVariable("CHUTE_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QTest::qWait(400);  // a few frames and a chart refresh
  w.charts()->refresh();
  QImage img = w.grab().toImage();
  {
    QPainter p(&img);
    ViewportWidget* v = w.viewport();
    p.drawImage(QRect(v->mapTo(&w, QPoint(0, 0)), v->size()), v->grabFramebuffer());
  }
  QVERIFY(img.save(dir + "/" + name));
}

void runSteps(SimController* c, std::int64_t n) {
  const std::int64_t target = c->latestFrame()->step + n;
  c->stepN(n);
  QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == target && !c->isRunning(), 300000);
}

}  // namespace

class ClassroomTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("chute-tests");
    QCoreApplication::setApplicationName("classroom_test");
  }

  void scrubMarkAndContinue() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SimController* c = w.controller();
    TimelineBar* bar = w.timelineBar();
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame() && c->latestFrame()->step == 0, 20000);
    c->stepN(2000);
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == 2000 && !c->isRunning(), 60000);
    w.controls()->setAngleDeg(25);
    c->stepN(2000);
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == 4000 && !c->isRunning(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(w.charts()->markerCount() == 1, 5000);  // the angle change on the energy chart
    bar->refresh();
    QVERIFY(bar->slider()->maximum() >= 9);
    QVERIFY(bar->isLive());

    // Scrub back: the view shows the kept frame, the run is paused.
    QVERIFY(bar->showIndex(3));
    const auto kept = c->timeline().frame(3);
    QVERIFY(w.viewport()->pinned());
    QCOMPARE(w.viewport()->shownFrame()->step, kept->step);
    QCOMPARE(w.viewport()->shownFrame()->x, kept->x);
    QVERIFY(!c->isRunning());
    QTest::qWait(200);  // the live frames keep coming from the controller, but the view stays on the kept one
    QCOMPARE(w.viewport()->shownFrame()->step, kept->step);

    // Continue from here: live again, from that moment, with its parameters (before the angle change).
    QSignalSpy restored(c, &SimController::restored);
    bar->continueFromShown();
    QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 1, 20000);
    // The restored moment is the kept frame's step (the signal carries it); the run then goes on, so any
    // later frame may already lie past the old end at 4000 on a fast engine.
    QCOMPARE(restored.at(0).at(1).value<qint64>(), static_cast<qint64>(kept->step));
    QTRY_VERIFY_WITH_TIMEOUT(bar->isLive() && !w.viewport()->pinned(), 10000);
    // A frame of the new branch: the old branch's last frames (25 deg, steps up to 4000) also lie past the kept
    // step and may still be on screen for a moment, so the step alone does not tell them apart.
    QTRY_VERIFY_WITH_TIMEOUT(w.viewport()->shownFrame()->step >= kept->step &&
                                 w.viewport()->shownFrame()->angle == gran::preset("smoke").angle,
                             20000);
    QTRY_VERIFY_WITH_TIMEOUT(w.charts()->markerCount() == 0, 5000);  // the change lay in the dropped future
    c->pause();
  }

  void replayPlaysTheHistory() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SimController* c = w.controller();
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame() && c->latestFrame()->step == 0, 20000);
    c->stepN(4000);  // 0.2 s: 11 kept frames
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == 4000 && !c->isRunning(), 60000);
    TimelineBar* bar = w.timelineBar();
    bar->refresh();
    bar->setReplaying(true);
    QVERIFY(bar->replaying());
    QCOMPARE(bar->slider()->value(), 0);
    // 0.2 s of history at 1x: over in about 0.2 s of wall time, ending on the newest frame.
    QTRY_VERIFY_WITH_TIMEOUT(!bar->replaying(), 10000);
    QCOMPARE(bar->slider()->value(), bar->slider()->maximum());
    QCOMPARE(w.viewport()->shownFrame()->step, std::int64_t(4000));
  }

  /// Issue 16: "if a block with free particles exists anywhere, it becomes the demo a teacher sees first" (study
  /// (b) found it: the block-free-particles preset). A plain launch (no arguments) starts it paused at 1x real
  /// time, coloured by cluster, with the first lesson's caption.
  void theFirstDemoIsTheBlockWithFreeParticlesPausedAtRealTime() {
    int code = -1;
    const std::optional<AppOptions> parsed = parseAppOptions({"chute-gui"}, &code);
    QVERIFY(parsed);
    QVERIFY(parsed->firstDemo);
    MainWindow w(*parsed);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->latestFrame() && w.controller()->side(), 20000);
    QTest::qWait(300);
    QVERIFY(!w.controller()->isRunning());
    QCOMPARE(w.controller()->latestFrame()->step, std::int64_t(0));
    // The preset's parameters are the ones running (N, angle, the bouncy contact law's gamma_N).
    const gran::SimParams want = gran::preset("block-free-particles");
    const auto side = w.controller()->side();
    QCOMPARE(int(w.controller()->latestFrame()->x.size()), want.n);
    QCOMPARE(side->params.angle, want.angle);
    QCOMPARE(side->params.contact.gammaN, want.contact.gammaN);
    QCOMPARE(side->params.n, want.n);
    QVERIFY(w.windowTitle().startsWith("block-free-particles"));
    QCOMPARE(lessons().front().preset, QString("block-free-particles"));
    QVERIFY(w.caption()->isVisible());
    QVERIFY(w.caption()->text().contains("Press Space"));
    QVERIFY(w.caption()->text().contains("block"));
    QVERIFY(w.caption()->text().contains("free grains"));
    // The Play/Pause button says what Space will do: the run is paused, so "Play".
    QToolButton* play = nullptr;
    for (auto* b : w.controls()->findChildren<QToolButton*>())
      if (b->text().remove('&') == "Play" || b->text().remove('&') == "Pause") play = b;
    QVERIFY(play);
    QCOMPARE(play->text().remove('&'), QString("Play"));
    QCOMPARE(w.viewport()->viewStyle().mode, ColorMode::Cluster);
    // Speed: 1x real time (one simulated second per second of wall time).
    const auto spins = w.controls()->findChildren<QDoubleSpinBox*>();
    bool oneX = false;
    for (auto* s : spins)
      if (s->suffix().contains("real time")) oneX = s->value() == 1.0 && s->isEnabled();
    QVERIFY2(oneX, "the speed is not 1x real time");
    // Loading another preset hides the caption.
    w.loadPreset("smoke");
    QVERIFY(!w.caption()->isVisible());
  }

  /// Session 5's last check saw the first demo coloured by speed on a machine whose settings remembered the
  /// dark theme. The lesson's colour mode wins over a remembered one, at a plain launch and when the lesson is
  /// set up from the panel; the remembered theme stays, and so does the remembered colour mode (a lesson's
  /// choice is not the user's: it used to overwrite it). What changed the colours then was a typed "2" with the
  /// focus on a form control: keys 1-4 are the colour shortcuts wherever the focus is; the status bar says so.
  void theFirstDemoIsColouredByClusterWhateverWasRemembered() {
    {
      QSettings s;
      s.setValue("view/color", int(ColorMode::Speed));
      s.setValue("theme", "dark");
    }
    int code = -1;
    const std::optional<AppOptions> parsed = parseAppOptions({"chute-gui"}, &code);
    QVERIFY(parsed && parsed->firstDemo);
    {
      MainWindow w(*parsed);
      w.resize(1280, 720);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.activateWindow();
      QVERIFY(QTest::qWaitForWindowActive(&w));  // window shortcuts need the active window
      QTRY_VERIFY_WITH_TIMEOUT(w.viewport()->shownFrame(), 20000);
      QCOMPARE(w.viewport()->viewStyle().mode, ColorMode::Cluster);
      QCOMPARE(w.actionTable()->group("colour")->checkedAction()->data().toInt(), int(ColorMode::Cluster));
      QVERIFY(w.viewport()->viewStyle().dark);
      QCOMPARE(QSettings().value("view/color").toInt(), int(ColorMode::Speed));  // the user's choice stays
      // A "2" typed with the focus on a radio button of the form (Tab, then a number): By speed, and said.
      QRadioButton* rough = nullptr;
      for (QRadioButton* r : w.controls()->findChildren<QRadioButton*>())
        if (r->text().remove('&') == "Rough") rough = r;
      QVERIFY(rough);
      rough->setFocus(Qt::TabFocusReason);
      QTest::keyClick(rough, Qt::Key_2);
      QTRY_COMPARE(w.viewport()->viewStyle().mode, ColorMode::Speed);
      QVERIFY2(w.statusBar()->currentMessage().contains("Colour: by speed (View"),
               qPrintable(w.statusBar()->currentMessage()));
      QVERIFY(rough->isChecked());  // the bed did not change
      // Another colour chosen, then the lesson set up again from the panel: its colour again.
      w.actionTable()->group("colour")->actions().at(int(ColorMode::Spin))->trigger();
      QCOMPARE(w.viewport()->viewStyle().mode, ColorMode::Spin);
      QCOMPARE(QSettings().value("view/color").toInt(), int(ColorMode::Spin));  // chosen in View > Colour
      w.startLesson(0);
      QCOMPARE(w.viewport()->viewStyle().mode, ColorMode::Cluster);
      QCOMPARE(QSettings().value("view/color").toInt(), int(ColorMode::Spin));
    }
    QSettings s;
    s.remove("view/color");
    s.remove("theme");
  }

  /// Issue 13 at 1280x720: the Lessons dock used to open as a third column on the right and narrowed the view;
  /// it is a tab beside the Controls now, so the view keeps its width.
  void theLessonsDockDoesNotNarrowTheView() {
    AppOptions o = test::pausedPreset("smoke");
    o.size = QSize(1280, 720);
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->latestFrame(), 20000);
    QTest::qWait(200);
    const int width = w.viewport()->width();
    QAction* lessonsAction = nullptr;
    for (QAction* a : w.actionTable()->menu("&Help")->actions())
      if (a->text().remove('&') == "Lessons") lessonsAction = a;
    QVERIFY(lessonsAction);
    lessonsAction->trigger();
    auto* dock = w.findChild<QDockWidget*>("LessonsDock");
    QTRY_VERIFY(dock->isVisible());
    QTest::qWait(200);
    QCOMPARE(w.viewport()->width(), width);
    QVERIFY(w.tabifiedDockWidgets(w.findChild<QDockWidget*>("ControlsDock")).contains(dock));
  }

  void thePapersTimeStepBlowsUpAndTheHistoryStays() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    int lesson = -1;
    for (std::size_t i = 0; i < lessons().size(); ++i)
      if (lessons()[i].title.contains("time step")) lesson = int(i);
    QVERIFY(lesson >= 0);
    QSignalSpy blown(w.controller(), &SimController::blowUp);
    w.startLesson(lesson);
    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->latestFrame() && w.controller()->latestFrame()->dt == 1e-3, 20000);
    QVERIFY(w.controller()->latestFrame()->stability.ratio > 1);  // as the caption says
    w.controller()->resume();
    QTRY_VERIFY_WITH_TIMEOUT(blown.count() == 1, 120000);
    QTRY_VERIFY(!w.controller()->isRunning());
    QVERIFY(w.controller()->timeline().frameCount() > 1);
    QCOMPARE(w.controller()->timeline().frame(0)->step, std::int64_t(0));
  }

  void everyLessonBuildsValidParameters() {
    for (const Lesson& l : lessons()) {
      const gran::SimParams p = lessonParams(l);
      if (!p.allowUnstableDt) p.validate();  // throws with the field named
      QVERIFY(!l.caption.isEmpty() && !l.details.isEmpty());
    }
    QVERIFY(lessons().size() >= 4);
  }

  void aLiveRecordingWritesAVideo() {
    AppOptions o;
    o.preset = "smoke";
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->latestFrame() && w.controller()->latestFrame()->step > 0, 20000);
    QTemporaryDir dir;
    VideoRecorder rec(w.controller(), w.viewport());
    VideoSettings s;
    s.path = dir.filePath("live.mp4");
    s.fps = 20;
    s.size = QSize(320, 200);
    QCOMPARE(rec.start(s), QString());
    QTest::qWait(1500);
    QCOMPARE(rec.stop(), QString());
    QVERIFY(rec.framesWritten() >= 10);
    QProcess p;
    p.start(QStandardPaths::findExecutable("ffprobe"),
            {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries", "stream=nb_read_frames", "-of",
             "csv=p=0", s.path});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(QString::fromUtf8(p.readAllStandardOutput()).trimmed().toLongLong(), rec.framesWritten());
  }

  /// View > Timeline as a user drives it: "Keep older frames on disk" turns the spill on with the default budget,
  /// "Disk budget..." asks for it in a dialog typed into key by key (a value below the range is refused, the last
  /// one kept), unchecking turns it off, and the next window starts with what was chosen.
  void theTimelineMenuSetsTheSpillAndRemembersIt() {
    constexpr std::size_t MB = std::size_t(1) << 20;
    QSettings().remove("timeline");
    // Types into the dialog the next trigger opens and presses Return: `afterReturn` is what the box shows then
    // ("" once the dialog closed). A dialog still open then gets a second Return (the value the box corrected
    // to); one open after that is closed and fails the test, so that a wrong step never leaves it waiting.
    QString afterReturn;
    bool dialogClosed = false;
    const auto typeIntoBudgetDialog = [&](const QString& keys) {
      dialogClosed = false;
      afterReturn = "(no dialog)";
      QTimer::singleShot(0, [keys, &dialogClosed, &afterReturn] {
        QInputDialog* d = nullptr;
        for (int i = 0; i < 100 && !d; ++i, QTest::qWait(50))
          d = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
        if (!d) return;
        auto* box = d->findChild<QSpinBox*>();
        if (box && d->intMinimum() == 64) {  // MB: the range the dialog allows
          box->setFocus();
          box->selectAll();
          QTest::keyClick(box, Qt::Key_Backspace);
          QTest::keyClicks(box, keys);
          QTest::keyClick(box, Qt::Key_Return);
          QTest::qWait(50);
          afterReturn = d->isVisible() ? box->text() : QString();
          if (d->isVisible()) QTest::keyClick(box, Qt::Key_Return);
          QTest::qWait(50);
        }
        dialogClosed = !d->isVisible();
        if (!dialogClosed) d->reject();
      });
    };
    {
      AppOptions o = test::pausedPreset("smoke");
      MainWindow w(o);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      SimController* c = w.controller();
      QAction* spill = w.actionTable()->action("timelineSpill");
      QAction* budget = w.actionTable()->action("timelineSpillBudget");
      QVERIFY(spill && budget);
      QVERIFY(w.actionTable()->menu("&View/Tim&eline")->actions().contains(spill));
      QVERIFY(!spill->isChecked());
      QCOMPARE(c->timeline().spillCap(), std::size_t(0));

      spill->trigger();
      QVERIFY(spill->isChecked());
      QCOMPARE(c->timeline().spillCap(), 2048 * MB);
      QCOMPARE(QSettings().value("timeline/spill").toBool(), true);

      typeIntoBudgetDialog("512");
      budget->trigger();
      QVERIFY2(dialogClosed, "Return did not close the budget dialog");
      QCOMPARE(afterReturn, QString());  // a valid value: one Return closes it
      QCOMPARE(c->timeline().spillCap(), 512 * MB);
      QCOMPARE(QSettings().value("timeline/spillMB").toInt(), 512);

      typeIntoBudgetDialog("10");  // below 64 MB: Return puts the last value back, the dialog stays open
      budget->trigger();
      QCOMPARE(afterReturn, QString("512"));
      QVERIFY2(dialogClosed, "a second Return did not close the budget dialog");
      QCOMPARE(c->timeline().spillCap(), 512 * MB);
      QCOMPARE(QSettings().value("timeline/spillMB").toInt(), 512);

      spill->trigger();
      QVERIFY(!spill->isChecked());
      QCOMPARE(c->timeline().spillCap(), std::size_t(0));
      QCOMPARE(QSettings().value("timeline/spill").toBool(), false);
      spill->trigger();  // on again: the next window starts with it
    }
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    QVERIFY(w.actionTable()->action("timelineSpill")->isChecked());
    QCOMPARE(w.controller()->timeline().spillCap(), 512 * MB);
    QSettings().remove("timeline");
  }

  /// docs/gui-screenshots: timeline, inspector, lessons, presentation mode (run under a 1280x720 screen).
  void screenshots() {
    if (qEnvironmentVariable("CHUTE_SCREENSHOT_DIR").isEmpty()) QSKIP("CHUTE_SCREENSHOT_DIR not set");
    AppOptions o = test::pausedPreset("demo");
    MainWindow w(o);
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SimController* c = w.controller();
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame() && c->latestFrame()->step == 0, 20000);
    w.setColorMode(ColorMode::Speed);
    runSteps(c, 40000);
    w.controls()->setAngleDeg(26);
    runSteps(c, 30000);
    w.controls()->setRoughness(0);
    runSteps(c, 30000);
    TimelineBar* bar = w.timelineBar();
    bar->refresh();
    QVERIFY(bar->showIndex(bar->slider()->maximum() * 45 / 100));
    saveShot(w, "timeline.png");
    bar->goLive();

    // Inspector: a disk in the middle of the pile, followed for a while.
    auto f = c->latestFrame();
    std::size_t pickI = 0;
    double best = 1e300;
    const double zMid =
        0.5 * (*std::min_element(f->z.begin(), f->z.end()) + *std::max_element(f->z.begin(), f->z.end()));
    for (std::size_t i = 0; i < f->x.size(); ++i) {
      const double d = std::abs(f->z[i] - zMid) + std::abs(f->x[i] - 0.5 * f->length);
      if (d < best) best = d, pickI = i;
    }
    w.inspector()->select(int(pickI));
    w.findChild<QDockWidget*>("InspectorDock")->show();
    w.findChild<QDockWidget*>("InspectorDock")->raise();  // a tab beside the Controls, as a click raises it
    for (int k = 0; k < 25; ++k) {
      runSteps(c, 800);
      QTest::qWait(30);
      w.inspector()->refresh();
    }
    QTRY_VERIFY_WITH_TIMEOUT(!w.inspector()->contacts().empty() || w.inspector()->text().contains("0 contacts"), 10000);
    saveShot(w, "inspector.png");
    w.findChild<QDockWidget*>("InspectorDock")->hide();

    // Lessons: the first demo (the block with free grains, 20 s in: the block has formed) and the panel.
    w.startLesson(0);
    w.findChild<QDockWidget*>("LessonsDock")->show();
    w.findChild<QDockWidget*>("LessonsDock")->raise();
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == 0, 20000);
    runSteps(c, std::llround(20.0 / c->side()->params.dt));
    saveShot(w, "lessons.png");
    w.findChild<QDockWidget*>("LessonsDock")->hide();

    // Presentation mode (F11) on a 1280x720 screen.
    QAction* presentation = w.actionTable()->action("presentation");
    QVERIFY(presentation);
    presentation->trigger();
    QTest::qWait(1200);
    saveShot(w, "presentation-1280x720.png");
    presentation->trigger();
    QTest::qWait(600);

    // Pillars: the lesson 15 s in, a disk pulled on the spring (the orange line), in the dark theme.
    int pillars = -1;
    for (std::size_t i = 0; i < lessons().size(); ++i)
      if (lessons()[i].title.startsWith("Pillars")) pillars = int(i);
    QVERIFY(pillars >= 0);
    w.setTheme(Theme::Dark);
    w.startLesson(pillars);
    QTRY_VERIFY_WITH_TIMEOUT(c->side() && c->side()->scenarioName == "steady-rough" && c->latestFrame()->step == 0,
                             20000);
    runSteps(c, std::llround(15.0 / c->side()->params.dt));
    QTest::qWait(300);
    ViewportWidget* v = w.viewport();
    auto pf = v->shownFrame();
    std::size_t top = 0;
    for (std::size_t i = 0; i < pf->z.size(); ++i)
      if (pf->z[i] > pf->z[top]) top = i;
    const QPoint from = v->transform().toScreen(pf->x[top], pf->z[top], v->size()).toPoint();
    QTest::mousePress(v->surfaceWindow(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(v->surfaceWindow(), from + QPoint(-10, -10));
    QTest::mouseMove(v->surfaceWindow(), from + QPoint(-90, -60));
    runSteps(c, std::llround(0.3 / c->side()->params.dt));
    saveShot(w, "pillars-dark-1280x720.png");
    QTest::mouseRelease(v->surfaceWindow(), Qt::LeftButton, Qt::NoModifier, from + QPoint(-90, -60));
    w.setTheme(Theme::Light);
  }
};

QTEST_MAIN(ClassroomTest)
#include "classroom_test.moc"
