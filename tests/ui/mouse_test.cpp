// SPDX-License-Identifier: MIT
// The mouse on the chute view, as a person uses it (issue 13, "Click a disk"; needs a display: the GL view):
// dragging a disk pulls it on a spring to the pointer and releasing lets it fall; a drag from empty space still
// pans; a click still selects; Shift+click places an obstacle and Shift+click on it removes it; the pillars
// lesson places its pillars and they hold the flow back; a placed obstacle is part of the scenario (Reset, Apply &
// reset, Save scenario and opening the file keep it).
#include <QDockWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

#include <cmath>

#include "control_panel.hpp"
#include "disk_inspector.hpp"
#include "exporter.hpp"
#include "gran/core/scenario.hpp"
#include "lessons.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "viewport_widget.hpp"
#include "window_fixture.hpp"

using namespace ui;

using test::button;

namespace {

/// A point of the view (GL window pixels) with no mobile disk under it.
QPoint emptyPoint(ViewportWidget* v) {
  const auto f = v->shownFrame();
  for (int y = 8; y < v->height(); y += 16)
    for (int x = 8; x < v->width(); x += 16)
      if (f && DiskInspector::pick(*f, v->transform().toWorld(QPointF(x, y), v->size())) < 0) return {x, y};
  return {-1, -1};
}

void runSteps(SimController* c, std::int64_t n) {
  const std::int64_t target = c->latestFrame()->step + n;
  c->stepN(n);
  QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == target && !c->isRunning(), 300000);
}

gran::DiskState diskState(SimController* c, std::int64_t id) {
  return c->call<gran::DiskState>([id](gran::Simulation& s) { return s.disk(id); }).get();
}

int fixedCount(SimController* c) {
  return c->call<int>([](gran::Simulation& s) { return int(s.fixedDisks().size()); }).get();
}

gran::FixedDisk lastFixed(SimController* c) {
  return c->call<gran::FixedDisk>([](gran::Simulation& s) { return s.fixedDisks().back(); }).get();
}

bool sameDisk(const gran::FixedDisk& a, const gran::FixedDisk& b) {
  return a.x == b.x && a.z == b.z && a.radius == b.radius;
}

}  // namespace

class MouseTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w;

  void open(const QString& preset) { test::openWindow(w, test::pausedPreset(preset), QSize(1280, 720)); }
  /// The smoke preset (60 disks of R = 20 m in a lattice above the bed, about to fall), the view fitted and then
  /// zoomed in and out: a zoom ends the view's following of the pile, so world points stay where they are on
  /// screen.
  ViewportWidget* openStillView() {
    open("smoke");
    if (QTest::currentTestFailed()) return nullptr;
    ViewportWidget* v = w->viewport();
    v->fitToView();
    v->zoomIn();
    v->zoomOut();
    QTest::qWait(200);
    return v;
  }

private slots:
  void initTestCase() { test::isolateSettings("mouse_test"); }
  void cleanup() { w.reset(); }

  void draggingADiskPullsItToThePointer() {
    ViewportWidget* v = openStillView();
    QVERIFY(v);
    const auto f = v->shownFrame();
    // The top disk of the lattice, and a point 30 px above it on screen (about 5 R).
    std::size_t top = 0;
    for (std::size_t i = 0; i < f->z.size(); ++i)
      if (f->z[i] > f->z[top]) top = i;
    const QPoint a = v->transform().toScreen(f->x[top], f->z[top], v->size()).toPoint(), b = a - QPoint(0, 30);
    const QPointF target = v->transform().toWorld(QPointF(b), v->size());
    QVERIFY(target.y() > f->z[top] + 0.5 * f->r[top]);
    QWindow* gl = v->surfaceWindow();
    QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, a);
    QTest::mouseMove(gl, a - QPoint(0, 10));
    QTest::mouseMove(gl, b);
    QTRY_VERIFY(w->controller()->dragLine().active);
    const std::int64_t id = w->controller()->dragLine().id;
    QVERIFY(id >= 0);
    // 3 s of simulated time with the button held: the others fall, the dragged disk hangs at the pointer.
    runSteps(w->controller(), std::llround(3.0 / w->controller()->side()->params.dt));
    gran::DiskState d = diskState(w->controller(), id);
    const double R = w->controller()->side()->params.radius;
    QVERIFY2(
        std::abs(d.z - target.y()) < 0.5 * R && std::abs(d.x - target.x()) < 0.5 * R,
        qPrintable(QString("disk at (%1, %2), pointer at (%3, %4)").arg(d.x).arg(d.z).arg(target.x()).arg(target.y())));
    // Released, it falls freely (1/2 g t^2 = 4.9 m in 1 s; the spring would hold it within 0.2 m).
    QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, b);
    QTRY_VERIFY(!w->controller()->dragLine().active);
    const double z0 = diskState(w->controller(), id).z;
    runSteps(w->controller(), std::llround(1.0 / w->controller()->side()->params.dt));
    d = diskState(w->controller(), id);
    QVERIFY2(d.z < z0 - 3.0, qPrintable(QString("z %1 -> %2").arg(z0).arg(d.z)));
  }

  void aDragFromEmptySpacePansAndAClickSelects() {
    ViewportWidget* v = openStillView();
    QVERIFY(v);
    QWindow* gl = v->surfaceWindow();
    const QPoint e = emptyPoint(v);
    QVERIFY(e.x() >= 0);
    const double cx = v->transform().cx;
    QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, e);
    QTest::mouseMove(gl, e + QPoint(40, 0));
    QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, e + QPoint(40, 0));
    QTRY_VERIFY(std::abs(v->transform().cx - cx) > 1e-9);
    QVERIFY(!w->controller()->dragLine().active);
    // A click (no movement) on a disk selects it in the Inspector.
    const auto f = v->shownFrame();
    const QPoint p = v->transform().toScreen(f->x[0], f->z[0], v->size()).toPoint();
    QTest::mouseClick(gl, Qt::LeftButton, Qt::NoModifier, p);
    QTRY_COMPARE(w->inspector()->selected(), 0);
    QVERIFY(!w->controller()->dragLine().active);
  }

  void shiftClickPlacesAndRemovesAnObstacle() {
    ViewportWidget* v = openStillView();
    QVERIFY(v);
    QWindow* gl = v->surfaceWindow();
    const int bed = fixedCount(w->controller());
    const QPoint e = emptyPoint(v);
    QVERIFY(e.x() >= 0);
    const QPointF at = v->transform().toWorld(QPointF(e), v->size());
    QSignalSpy applied(w->controller(), &SimController::liveApplied);
    QTest::mouseClick(gl, Qt::LeftButton, Qt::ShiftModifier, e);
    QTRY_COMPARE(fixedCount(w->controller()), bed + 1);
    QTRY_VERIFY(!applied.isEmpty());
    QCOMPARE(applied.last().at(1).toString(), QString("obstacle placed"));
    // It is drawn with the fixed disks (the frame's bed arrays), at the pointer, radius R.
    QTRY_VERIFY(v->shownFrame()->bedX.size() == std::size_t(bed + 1));
    const auto f = v->shownFrame();
    double dx = f->bedX.back() - at.x();
    dx -= f->length * std::round(dx / f->length);  // the point may lie in a neighbouring period: x is wrapped
    QVERIFY2(std::abs(dx) < 1e-2 && std::abs(f->bedZ.back() - at.y()) < 1e-2,
             qPrintable(QString("obstacle at (%1, %2), click at (%3, %4)")
                            .arg(f->bedX.back())
                            .arg(f->bedZ.back())
                            .arg(at.x())
                            .arg(at.y())));
    QCOMPARE(double(f->bedR.back()), f->radius);
    QVERIFY(w->inspector()->selected() < 0);  // a Shift+click is not a selection
    // Shift+click on it again removes it.
    QTest::mouseClick(gl, Qt::LeftButton, Qt::ShiftModifier, e);
    QTRY_COMPARE(fixedCount(w->controller()), bed);
    QTRY_COMPARE(applied.last().at(1).toString(), QString("obstacle removed"));
  }

  void aPlacedObstacleIsPartOfTheScenario() {
    // Issue 13: obstacles were state only, so Reset dropped them and Save scenario lost them.
    ViewportWidget* v = openStillView();
    QVERIFY(v);
    SimController* c = w->controller();
    const int bed = fixedCount(c);
    const QPoint e = emptyPoint(v);
    QVERIFY(e.x() >= 0);
    QTest::mouseClick(v->surfaceWindow(), Qt::LeftButton, Qt::ShiftModifier, e);
    QTRY_COMPARE(fixedCount(c), bed + 1);
    const gran::FixedDisk placed = lastFixed(c);
    runSteps(c, 400);
    QSignalSpy replaced(c, &SimController::simulationReplaced);
    // Reset (Ctrl+R, as a person restarts): the new run has it, at the same place.
    QTest::keyClick(w.get(), Qt::Key_R, Qt::ControlModifier);
    QTRY_COMPARE(replaced.count(), 1);
    QTRY_COMPARE(c->latestFrame()->step, std::int64_t(0));
    QCOMPARE(fixedCount(c), bed + 1);
    QVERIFY(sameDisk(lastFixed(c), placed));
    // Apply & reset (the form's new run) keeps it too.
    QPushButton* applyReset = button(*w->controls(), "Apply & reset");
    QVERIFY(applyReset);
    applyReset->click();
    QTRY_COMPARE(replaced.count(), 2);
    QCOMPARE(fixedCount(c), bed + 1);
    // File > Save scenario writes it (scenario version 2, "obstacles"); opening the file builds it again.
    QTemporaryDir dir;
    const QString path = dir.filePath("with-obstacle.json");
    QCOMPARE(w->exporter().saveScenario(path), QString());
    const gran::SimParams saved = gran::loadScenario(path.toStdString());
    QCOMPARE(saved.obstacles.size(), std::size_t(1));
    QCOMPARE(saved.obstacles[0].x, placed.x);
    QCOMPARE(saved.obstacles[0].z, placed.z);
    QCOMPARE(w->openScenario(path), QString());
    QTRY_COMPARE(replaced.count(), 3);
    QCOMPARE(fixedCount(c), bed + 1);
    QVERIFY(sameDisk(lastFixed(c), placed));
    QTRY_VERIFY(v->shownFrame()->bedX.size() == std::size_t(bed + 1));  // and drawn
    // Removed again (Shift+click on it), Reset starts without it.
    QTest::mouseClick(v->surfaceWindow(), Qt::LeftButton, Qt::ShiftModifier,
                      v->transform().toScreen(placed.x, placed.z, v->size()).toPoint());
    QTRY_COMPARE(fixedCount(c), bed);
    QTest::keyClick(w.get(), Qt::Key_R, Qt::ControlModifier);
    QTRY_COMPARE(replaced.count(), 4);
    QCOMPARE(fixedCount(c), bed);
  }

  void thePillarsLessonHoldsTheFlowBack() {
    open("smoke");
    int lesson = -1;
    for (std::size_t i = 0; i < lessons().size(); ++i)
      if (lessons()[i].title.startsWith("Pillars")) lesson = int(i);
    QVERIFY(lesson >= 0);
    w->startLesson(lesson);
    QTRY_VERIFY_WITH_TIMEOUT(w->controller()->side()->scenarioName == "steady-rough", 20000);
    const int bed = w->controller()->call<int>([](gran::Simulation& s) { return s.bedDiskCount(); }).get();
    QTRY_COMPARE(fixedCount(w->controller()), bed + 3);
    QVERIFY(w->caption()->text().contains("Shift+click"));
    // The lesson's claim (lessons.cpp): the pillars hold the steady flow back, E_tr 8-19 J from 15 s on; without
    // them this pile keeps E_tr near 120 J (docs/REGIMES.md, steady-rough).
    runSteps(w->controller(), std::llround(30.0 / w->controller()->side()->params.dt));
    const double etr =
        w->controller()->call<double>([](gran::Simulation& s) { return s.energies().translational; }).get();
    QVERIFY2(etr < 40.0, qPrintable(QString("E_tr at 30 s = %1 J").arg(etr)));
  }
};

QTEST_MAIN(MouseTest)
#include "mouse_test.moc"
