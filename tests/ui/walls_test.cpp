// SPDX-License-Identifier: MIT
// Flat walls (scenario version 2, issue 12) in the real window (needs a display: the GL view): a floor and a lid
// are drawn as hatched bands on their solid sides, and the Inspector names a disk's partners as a person reads
// them ("wall 0 (floor)", "wall 1 (lid)", "obstacle 0"), never "fixed" for a wall.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "disk_inspector.hpp"
#include "main_window.hpp"
#include "scene_painter.hpp"
#include "sim_controller.hpp"
#include "viewport_widget.hpp"
#include "window_fixture.hpp"

using namespace ui;

namespace {

// A box of R = 20 m disks, no bed: a floor at z = 0, a lid at z = 300 m, one obstacle. Disks 0 and 1 rest on the
// floor 0.5 m deep, disk 1 also touches the obstacle (0.3 m: less than the deepest contact, so it is not lifted
// when the obstacle is placed), disk 2 touches the lid.
constexpr char kBox[] = R"({
  "format": "chute-scenario", "version": 2, "radius": 20, "length": 400, "bed": {"enabled": false},
  "walls": [{"z": 0, "normal": 1}, {"z": 300, "normal": -1}],
  "obstacles": [{"x": 239.7, "z": 19.5}],
  "particles": [{"x": 100, "z": 19.5}, {"x": 200, "z": 19.5}, {"x": 320, "z": 280.5}]
})";

bool nearColour(const QColor& c, std::uint32_t want) {
  const QColor a = toQColor(want);
  return std::abs(c.red() - a.red()) + std::abs(c.green() - a.green()) + std::abs(c.blue() - a.blue()) < 60;
}

}  // namespace

class WallsTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w;

private slots:
  void initTestCase() { test::isolateSettings("walls_test"); }
  void cleanup() { w.reset(); }

  void wallsAreDrawnAndTheInspectorNamesThem() {
    QTemporaryDir dir;
    const QString path = dir.filePath("box.json");
    {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(kBox);
    }
    AppOptions o;
    o.scenario = path;
    o.paused = true;
    test::openWindow(w, o, QSize(1280, 720));
    if (QTest::currentTestFailed()) return;
    ViewportWidget* v = w->viewport();
    const auto f = v->shownFrame();
    QCOMPARE(f->walls.size(), std::size_t(2));
    // Zoomed out, so the walls lie clear of the overlay plates along the view's top and bottom edges.
    v->zoomOut();
    v->zoomOut();
    QTest::qWait(300);  // the overlay image (where the walls are painted) is redrawn at most every 100 ms

    // The view: 0.3 R into each wall's band, along the middle of the view, the bed's colours; half-way between the walls, where no disk is, none of them.
    const QImage img = v->grabFramebuffer();
    const double dpr = double(img.width()) / v->width();
    auto count = [&](double z) {
      int hits = 0, n = 0;
      for (double sx = 0.35 * v->width(); sx < 0.65 * v->width(); sx += 5, ++n) {
        const QPointF world = v->transform().toWorld(QPointF(sx, 0), v->size());
        const QPointF s = v->transform().toScreen(world.x(), z, v->size()) * dpr;
        const QColor c = img.pixelColor(s.toPoint());
        hits += nearColour(c, kBedFill) || nearColour(c, kBedLine);
      }
      return std::pair(hits, n);
    };
    const auto [floorHits, n] = count(-0.3 * f->radius);
    const auto [lidHits, n2] = count(300 + 0.3 * f->radius);
    const auto [openHits, n3] = count(200);
    QVERIFY2(
        floorHits >= 0.8 * n && lidHits >= 0.8 * n2,
        qPrintable(QString("wall colours: floor %1 of %2, lid %3 of %4").arg(floorHits).arg(n).arg(lidHits).arg(n2)));
    QCOMPARE(openHits, 0);
    Q_UNUSED(n3);

    // The Inspector: disk 1's partners are the floor and the obstacle; disk 2's is the lid.
    w->inspector()->select(1);
    QTRY_VERIFY_WITH_TIMEOUT(w->inspector()->contacts().size() == 2 && w->inspector()->text().contains("2 contacts"),
                             10000);
    QString t = w->inspector()->text();
    QVERIFY2(t.contains("wall 0 (floor)") && t.contains("obstacle 0") && !t.contains("fixed"), qPrintable(t));
    w->inspector()->select(2);
    QTRY_VERIFY_WITH_TIMEOUT(w->inspector()->text().contains("1 contact"), 10000);
    t = w->inspector()->text();
    QVERIFY2(t.contains("wall 1 (lid)") && !t.contains("fixed"), qPrintable(t));
  }
};

QTEST_MAIN(WallsTest)
#include "walls_test.moc"
