// SPDX-License-Identifier: MIT
// End to end, in-process, with GL (needs a display: CI runs it under xvfb-run; it never skips). Launches the
// main window, runs steps, turns the angle and the roughness, exports PNG, SVG and CSV and checks the files.
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

#include <cmath>

#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "disk_inspector.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "step_profile_panel.hpp"
#include "viewport_widget.hpp"
#include "window_fixture.hpp"

using namespace ui;

namespace {

int dataRows(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  int rows = 0;
  bool header = false;
  for (const QByteArray& line : f.readAll().split('\n')) {
    if (line.isEmpty() || line.startsWith('#')) continue;
    if (!header)
      header = true;
    else
      ++rows;
  }
  return rows;
}

int countNonBackground(const QImage& img, QColor bg) {
  int n = 0;
  for (int y = 0; y < img.height(); y += 3)
    for (int x = 0; x < img.width(); x += 3)
      if (img.pixelColor(x, y).rgb() != bg.rgb()) ++n;
  return n;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("chute-tests");  // never touch the user's settings
    QCoreApplication::setApplicationName("main_window_test");
  }

  void endToEnd() {
    AppOptions o;
    o.preset = "smoke";
    MainWindow w(o);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SimController* c = w.controller();
    ViewportWidget* v = w.viewport();

    // Runs, and the view shows frames drawn by GL.
    QTRY_VERIFY_WITH_TIMEOUT(v->shownFrame() && v->shownFrame()->step > 500, 30000);
    QVERIFY2(v->glReady(), "the GL shaders did not build");
    const QImage fb = v->grabFramebuffer();
    QVERIFY(fb.width() > 100);
    QVERIFY2(countNonBackground(fb, v->sceneOptions().background) > 200, "the GL view drew nothing");
    QTRY_VERIFY_WITH_TIMEOUT(w.charts()->energyPoints() > 2, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(w.charts()->profilePoints() > 2, 20000);

    // Angle and roughness, live: gravity turns and the bed is rebuilt while the run continues.
    const std::int64_t bed0 = v->shownFrame()->bedVersion;
    const double r0 = c->side()->params.bed.roughness;
    w.controls()->setAngleDeg(27.5);
    w.controls()->setRoughness(r0 > 0.5 ? 0.0 : 1.0);
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(v->shownFrame()->angle - 27.5 * M_PI / 180) < 1e-9, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(v->shownFrame()->bedVersion > bed0, 20000);
    QVERIFY(c->isRunning());
    const std::int64_t s1 = v->shownFrame()->step;
    QTRY_VERIFY_WITH_TIMEOUT(v->shownFrame()->step > s1, 20000);

    // Tilted view and colour modes draw too.
    w.setColorMode(ColorMode::Speed);
    v->setTilted(true);
    QTest::qWait(200);
    QVERIFY(countNonBackground(v->grabFramebuffer(), v->sceneOptions().background) > 200);

    // Pause; exports of one instant.
    c->pause();
    QTRY_VERIFY(!c->isRunning());

    // Keyboard: Right on a focused slider moves the slider (not the "Step" shortcut).
    QSlider* angle = nullptr;
    for (QSlider* sl : w.findChildren<QSlider*>())
      if (sl->accessibleName() == "Chute angle") angle = sl;
    QVERIFY(angle);
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    angle->setFocus();
    QTRY_VERIFY(angle->hasFocus());
    const int a0 = angle->value();
    const std::int64_t st0 = c->latestFrame()->step;
    QTest::keyClick(angle, Qt::Key_Right);
    QCOMPARE(angle->value(), a0 + 1);
    QTest::qWait(200);
    QCOMPARE(c->latestFrame()->step, st0);
    // CHUTE_TEST_OUTPUT=<folder> keeps the exported files for a look (the folder must exist).
    QTemporaryDir tmp;
    struct Dir {
      QString base;
      QString filePath(const QString& f) const { return base + "/" + f; }
    } dir{qEnvironmentVariableIsSet("CHUTE_TEST_OUTPUT") ? qEnvironmentVariable("CHUTE_TEST_OUTPUT") : tmp.path()};
    const QString png = dir.filePath("snap.png"), svg = dir.filePath("snap.svg");
    const QString prof = dir.filePath("profile.csv"), en = dir.filePath("energy.csv");
    const QSize big(2600, 1500);  // beyond the window's size
    QCOMPARE(w.exporter().snapshotPng(png, big), QString());
    QCOMPARE(w.exporter().snapshotSvg(svg), QString());
    QCOMPARE(w.exporter().profileCsv(prof), QString());
    QCOMPARE(w.exporter().energyCsv(en), QString());
    QCOMPARE(w.exporter().chart(0, dir.filePath("energy_chart.svg"), true), QString());
    QCOMPARE(w.exporter().chart(2, dir.filePath("velocity_chart.png"), false), QString());

    QImage img(png);
    QCOMPARE(img.size(), big);
    QVERIFY(countNonBackground(img, v->sceneOptions().background) > 2000);
    QVERIFY(img.text("chute:program").startsWith("chute "));

    QFile s(svg);
    QVERIFY(s.open(QIODevice::ReadOnly));
    const QByteArray text = s.readAll();
    const auto frame = c->latestFrame();
    QCOMPARE(int(text.count("<circle class=\"disk")), int(frame->x.size()));
    QCOMPARE(int(frame->x.size()), c->side()->params.n);
    QVERIFY(text.contains("<metadata>"));

    QCOMPARE(dataRows(prof), int(frame->profile.h.size()));
    QVERIFY(dataRows(prof) > 3);
    QCOMPARE(dataRows(en), int(c->side()->energy.size()));
    QVERIFY(QImage(dir.filePath("velocity_chart.png")).width() > 100);
    QFile chartSvg(dir.filePath("energy_chart.svg"));
    QVERIFY(chartSvg.open(QIODevice::ReadOnly) && chartSvg.readAll().contains("<svg"));

    // An export that cannot be written reports why and leaves the old file alone.
    const QString err = w.exporter().snapshotSvg(dir.filePath("missing/dir/x.svg"));
    QVERIFY(!err.isEmpty());

    // Scenario round trip and checkpoint.
    const QString scen = dir.filePath("s.json"), chk = dir.filePath("c.chk");
    QCOMPARE(w.exporter().saveScenario(scen), QString());
    QCOMPARE(w.exporter().saveCheckpoint(chk), QString());
    const std::int64_t savedStep = c->latestFrame()->step;
    QCOMPARE(w.openCheckpoint(chk), QString());
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step == savedStep && !c->isRunning(), 20000);
    QCOMPARE(w.openScenario(scen), QString());
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step < savedStep, 20000);
    QVERIFY(!w.openScenario(dir.filePath("nope.json")).isEmpty());

    // A blow-up pauses the run and shows the engine's explanation in the banner.
    QTRY_VERIFY_WITH_TIMEOUT(c->latestFrame()->step > 300, 20000);
    c->setTimeStep(c->latestFrame()->dt * 40, true);
    c->resume();
    QTRY_VERIFY_WITH_TIMEOUT(w.bannerVisible(), 60000);
    QVERIFY2(w.bannerText().contains("blow-up", Qt::CaseInsensitive), qPrintable(w.bannerText()));
    QVERIFY(!c->isRunning());
  }

  // View > Step profile shows the engine's phase times live; hidden, the engine stops timing.
  void stepProfileIsShownLive() {
    AppOptions o;
    o.preset = "smoke";
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QAction* toggle = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text() == "Step p&rofile") toggle = a;
    QVERIFY(toggle);
    toggle->trigger();  // View > Step profile
    auto* panel = w.findChild<StepProfilePanel*>();
    QVERIFY(panel);
    QTRY_VERIFY(panel->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(panel->shownSteps() > 0, 30000);
    double sum = 0;
    for (int i = 0; i < 6; ++i) sum += panel->shownMicroseconds(i);
    const double total = panel->shownMicroseconds(6);
    QVERIFY(total > 0);
    QVERIFY(std::abs(sum - total) <= 1e-9 * total + 1e-12);
    QVERIFY(panel->shownMicroseconds(2) > 0);  // the pair loop runs every step
    toggle->trigger();                         // hidden: the engine stops timing its phases
    QTRY_VERIFY(!w.controller()->call<bool>([](gran::Simulation& s) { return s.stepProfiling(); }).get());
  }

  // QApplication gives a widget with Qt::WheelFocus the focus as the wheel passes over it, before any event
  // filter sees the wheel event; so no field of the window may keep that policy, whenever it was polished
  // (found under Xvfb: the wheel over the Controls panel changed N steps and the speed).
  void noFieldTakesFocusFromTheWheel() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    int fields = 0;
    for (QWidget* f : w.findChildren<QWidget*>()) {
      if (!qobject_cast<QAbstractSpinBox*>(f) && !qobject_cast<QComboBox*>(f) && !qobject_cast<QSlider*>(f)) continue;
      ++fields;
      QVERIFY2((f->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus,
               qPrintable(f->metaObject()->className() + QString(" ") + f->toolTip()));
    }
    QVERIFY(fields >= 5);
  }

  // Keyboard users open a menu with Alt+letter and pick an item by its underlined letter: within one menu (the
  // menu bar included) two items with the same letter only cycle the highlight and neither runs (found under
  // Xvfb: View had &Tilted, &Theme and &Timeline, so Alt+V, T never reached the theme).
  void everyMenuHasDistinctMnemonics() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    int menus = 0;
    QStringList clashes;
    const auto check = [&](const QList<QAction*>& items, const QString& where, const auto& self) -> void {
      ++menus;
      QMap<QChar, QString> seen;
      for (QAction* a : items) {
        if (a->isSeparator() || !a->isVisible()) continue;
        const QString t = a->text();
        const qsizetype amp = t.indexOf(QRegularExpression("&[^&]"));
        if (amp >= 0) {
          const QChar c = t.at(amp + 1).toLower();
          if (seen.contains(c)) clashes << where + ": '" + seen.value(c) + "' and '" + t + "' share &" + c;
          seen.insert(c, t);
        }
        if (QMenu* m = a->menu()) self(m->actions(), where + " > " + QString(t).remove('&'), self);
      }
    };
    check(w.menuBar()->actions(), "menu bar", check);
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join("\n")));
    QVERIFY(menus >= 8);
  }

  // The view uploads instances only when something changed, and the level of detail follows the zoom.
  void uploadsOnlyOnChangeAndLevelOfDetail() {
    AppOptions o = test::pausedPreset("smoke");
    MainWindow w(o);
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    SimController* c = w.controller();
    ViewportWidget* v = w.viewport();
    QTRY_VERIFY_WITH_TIMEOUT(v->shownFrame() && v->mobileUploads() > 0, 30000);
    QTest::qWait(300);  // let the first frames settle
    const int mobile0 = v->mobileUploads(), bed0 = v->bedUploads();
    for (int i = 0; i < 5; ++i) {  // repaints of an unchanged picture (paused, same view) upload nothing
      v->update();
      QTest::qWait(40);
    }
    QCOMPARE(v->mobileUploads(), mobile0);
    QCOMPARE(v->bedUploads(), bed0);
    // One step: the disks are uploaded again, the unchanged bed is not.
    const std::int64_t s0 = v->shownFrame()->step;
    c->stepN(1);
    QTRY_VERIFY_WITH_TIMEOUT(v->shownFrame()->step == s0 + 1, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(v->mobileUploads() > mobile0, 5000);
    QCOMPARE(v->bedUploads(), bed0);

    // 60 disks fill the view: full detail. Zoomed far out they become dots, unless full detail is chosen.
    v->fitToView();
    QTRY_COMPARE(v->lastDetail(), DiskDetail::Full);
    for (int i = 0; i < 30; ++i) v->zoomOut();  // 0.8^30: a disk of ~100 px becomes a tenth of a pixel
    QTRY_COMPARE(v->lastDetail(), DiskDetail::Dots);
    v->setDetailMode(DetailMode::Full);
    QTRY_COMPARE(v->lastDetail(), DiskDetail::Full);
    v->setDetailMode(DetailMode::Automatic);
    QTRY_COMPARE(v->lastDetail(), DiskDetail::Dots);

    // The mouse reaches the view through its GL window: a drag pans, the wheel zooms, a double-click fits.
    v->fitToView();
    QWindow* gl = v->surfaceWindow();
    QVERIFY(gl);
    const ViewTransform before = v->transform();
    // From a point with no disk under it (a drag that starts on a disk pulls the disk: mouse_test).
    QPoint a(gl->width() / 2, gl->height() / 2);
    for (int y = 8; y < gl->height() && a.y() == gl->height() / 2; y += 16)
      for (int x = 8; x < gl->width(); x += 16)
        if (DiskInspector::pick(*v->shownFrame(), v->transform().toWorld(QPointF(x, y), v->size())) < 0) {
          a = QPoint(x, y);
          break;
        }
    const QPoint b = a + QPoint(80, 0);
    QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, a);
    QTest::mouseMove(gl, b);
    QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, b);
    QTRY_VERIFY(std::abs(v->transform().cx - before.cx) > 1e-9);
    QTest::mouseDClick(gl, Qt::LeftButton, Qt::NoModifier, a);
    QTRY_VERIFY(std::abs(v->transform().cx - before.cx) < 1e-9 * std::max(1.0, std::abs(before.cx)));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
