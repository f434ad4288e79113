// SPDX-License-Identifier: MIT
// The mouse on the chute view, as a person uses it (issue 13, "Click a disk"; needs a display: the GL view):
// dragging a disk pulls it on a spring to the pointer and releasing lets it fall; a drag from empty space still
// pans; a click still selects; Shift+click places an obstacle and Shift+click on it removes it; the pillars
// lesson places its pillars and they hold the flow back.
#include <QDockWidget>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include <cmath>

#include "disk_inspector.hpp"
#include "lessons.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "viewport_widget.hpp"

using namespace ui;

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

}  // namespace

class MouseTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w;

  void open(const QString& preset) {
    AppOptions o;
    o.preset = preset;
    o.paused = true;
    w = std::make_unique<MainWindow>(o);
    w->resize(1280, 720);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QTRY_VERIFY_WITH_TIMEOUT(w->viewport()->shownFrame() && w->controller()->side(), 20000);
  }

private slots:
  void cleanup() { w.reset(); }

  void draggingADiskPullsItToThePointer() {
    open("smoke");  // 60 disks of R = 20 m in a lattice above the bed, about to fall
    ViewportWidget* v = w->viewport();
    v->fitToView();
    v->zoomIn();  // a zoom ends the view's following of the pile: world points stay where they are on screen
    v->zoomOut();
    QTest::qWait(200);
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
    open("smoke");
    ViewportWidget* v = w->viewport();
    v->fitToView();
    v->zoomIn();  // a zoom ends the view's following of the pile: world points stay where they are on screen
    v->zoomOut();
    QTest::qWait(200);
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
    open("smoke");
    ViewportWidget* v = w->viewport();
    v->fitToView();
    v->zoomIn();  // a zoom ends the view's following of the pile: world points stay where they are on screen
    v->zoomOut();
    QTest::qWait(200);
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
