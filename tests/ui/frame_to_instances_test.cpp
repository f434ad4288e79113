// SPDX-License-Identifier: MIT
// The pure mapping layer, without GL: frame -> instances, colour maps, view transform, and the sim-thread
// helpers (energy decimation, profile window).
#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>

#include "gran/io/presets.hpp"
#include "gran/core/simulation.hpp"
#include "chart_ticks.hpp"
#include "colormap.hpp"
#include "energy_series.hpp"
#include "frame_to_instances.hpp"
#include "profile_window.hpp"
#include "scene_painter.hpp"
#include "view_transform.hpp"

using namespace ui;

namespace {

gran::Frame threeDisks() {
  gran::Frame f;
  f.serial = 7;
  f.length = 100;
  f.radius = 1;
  f.x = {10, 20, 30};
  f.z = {5, 5, 7};
  f.r = {1, 1, 1.5f};
  f.vx = {-4, -2, 0};  // fastest is disk 0: |v| = 5
  f.vz = {3, 0, 0};
  f.omega = {1, -2, 0};
  f.clusterId = {-1, 0, 0};
  f.bedX = {0, 2, 4, 6};
  f.bedZ = {0, 0, 0, 0};
  f.bedR = {0.66f, 0.66f, 0.66f, 0.66f};
  return f;
}

}  // namespace

class FrameToInstancesTest : public QObject {
  Q_OBJECT
private slots:
  void mapsEveryDiskWithStickScaledToFastest() {
    const auto in = frameToInstances(threeDisks(), ViewStyle{});
    QCOMPARE(in.serial, std::uint64_t(7));
    QCOMPARE(in.disks.size(), std::size_t(3));
    QCOMPARE(in.maxSpeed, 5.0);
    // Fastest particle: stick spans the radius, pointing along v.
    QCOMPARE(in.disks[0].sx, -0.8f);
    QCOMPARE(in.disks[0].sz, 0.6f);
    QCOMPARE(in.disks[1].sx, -0.4f);  // half as fast: half as long
    QCOMPARE(in.disks[2].sx, 0.f);    // at rest: no stick
    QCOMPARE(in.disks[2].r, 1.5f);
    QCOMPARE(in.disks[2].z, 7.f);
  }
  // The dots level reads only the scales its colours need (no pass over the velocities in the plain and
  // cluster modes): the colour bar and the colours are frameToInstances' in every mode.
  void leanScalesGiveTheSameBarAndColours() {
    const gran::Frame f = threeDisks();
    for (const ColorMode mode : {ColorMode::Plain, ColorMode::Speed, ColorMode::Spin, ColorMode::Cluster})
      for (const double locked : {0.0, 2.0}) {
        ViewStyle s;
        s.mode = mode;
        s.speedScale = locked;
        s.spinScale = locked;
        const Instances in = frameToInstances(f, s);
        const ColourScales lean = colourScales(f, s, false);
        const ColorBar bar = colourBar(s, lean);
        QCOMPARE(bar.label, in.bar.label);
        QCOMPARE(bar.lo, in.bar.lo);
        QCOMPARE(bar.hi, in.bar.hi);
        const DiskColours c(f, s, lean);
        for (std::size_t i = 0; i < in.disks.size(); ++i) {
          QCOMPARE(c.fill(i), in.disks[i].fill);
          QCOMPARE(c.line(i), in.disks[i].line);
        }
      }
    ViewStyle plain;
    QCOMPARE(colourScales(f, plain, false).maxSpeed, 0.0);  // not needed, not computed
    QCOMPARE(colourScales(f, plain, true).maxSpeed, 5.0);
    ViewStyle spin;
    spin.mode = ColorMode::Spin;
    QCOMPARE(colourScales(f, spin, false).maxSpin, 2.0);
  }
  void clusterMembersAreBold() {
    const auto in = frameToInstances(threeDisks(), ViewStyle{});
    QCOMPARE(in.disks[0].outline, kThinOutline);
    QCOMPARE(in.disks[1].outline, kBoldOutline);
    QCOMPARE(in.disks[0].fill, kPlainFill);
    QCOMPARE(in.disks[1].fill, kClusterFill);  // plain mode: the paper's filled dark members
    QVERIFY(stickColor(in.disks[1].fill) != stickColor(in.disks[0].fill));  // stick visible on both
    ViewStyle s;
    s.boldClusters = false;
    const auto flat = frameToInstances(threeDisks(), s);
    QCOMPARE(flat.disks[1].outline, kThinOutline);
    QCOMPARE(flat.disks[1].fill, kPlainFill);
  }
  void darkThemeKeepsClustersAndPlainDisksVisible() {
    // Issue 13: dark rings on the dark ground hid the clusters; plain disks were muddy.
    const double ground = luminance(rgba(0x1b, 0x1c, 0x1f));  // themeSceneColors(Theme::Dark)
    ViewStyle s;
    s.dark = true;
    for (ColorMode m : {ColorMode::Plain, ColorMode::Speed, ColorMode::Cluster, ColorMode::Spin}) {
      s.mode = m;
      const auto in = frameToInstances(threeDisks(), s);
      QCOMPARE(in.disks[1].outline, kBoldOutline);
      QVERIFY2(luminance(in.disks[1].line) - ground > 0.6, "a cluster member's ring is lost on the dark ground");
    }
    s.mode = ColorMode::Plain;
    const auto plain = frameToInstances(threeDisks(), s);
    QVERIFY(luminance(plain.disks[0].fill) - ground > 0.05);                         // free disks stand out ...
    QVERIFY(luminance(plain.disks[1].fill) - luminance(plain.disks[0].fill) > 0.5);  // ... members more
    QVERIFY(stickColor(plain.disks[1].fill) != stickColor(plain.disks[0].fill));
  }
  void sticksCanBeHidden() {
    ViewStyle s;
    s.sticks = false;
    const auto in = frameToInstances(threeDisks(), s);
    for (const auto& d : in.disks) QVERIFY(d.sx == 0.f && d.sz == 0.f);
  }
  void colourModes() {
    ViewStyle s;
    s.mode = ColorMode::Speed;
    auto in = frameToInstances(threeDisks(), s);
    QCOMPARE(in.disks[0].fill, mapColor(ColorMap::Viridis, 1.0));
    QCOMPARE(in.disks[1].fill, mapColor(ColorMap::Viridis, 0.4));
    QCOMPARE(in.disks[2].fill, mapColor(ColorMap::Viridis, 0.0));
    QCOMPARE(in.bar.hi, 5.0);
    QVERIFY(!in.bar.label.empty());
    QCOMPARE(in.disks[1].outline, kBoldOutline);  // boldness kept in colour modes: never colour alone
    s.mode = ColorMode::Spin;
    s.map = ColorMap::Cividis;
    in = frameToInstances(threeDisks(), s);
    QCOMPARE(in.bar.lo, -2.0);
    QCOMPARE(in.bar.hi, 2.0);
    QCOMPARE(in.disks[1].fill, mapColor(ColorMap::Cividis, 0.0));  // omega = -2 = -max
    QCOMPARE(in.disks[2].fill, mapColor(ColorMap::Cividis, 0.5));
    s.mode = ColorMode::Cluster;
    in = frameToInstances(threeDisks(), s);
    QCOMPARE(in.disks[1].fill, categoryColor(0));
    QCOMPARE(in.disks[2].fill, categoryColor(0));
    QVERIFY(in.disks[0].fill != categoryColor(0));
    QVERIFY(in.bar.categorical);
    s.mode = ColorMode::Plain;
    QVERIFY(frameToInstances(threeDisks(), s).bar.label.empty());
  }
  void bedIsDistinct() {
    const auto bed = bedToInstances(threeDisks());
    QCOMPARE(bed.size(), std::size_t(4));
    for (const auto& d : bed) {
      QCOMPARE(d.fill, kBedFill);
      QVERIFY(d.sx == 0.f && d.sz == 0.f);
    }
    QVERIFY(kBedFill != kPlainFill && kBedFill != kClusterFill);
  }
  void emptyFrame() {
    gran::Frame f;
    const auto in = frameToInstances(f, ViewStyle{});
    QVERIFY(in.disks.empty());
    QCOMPARE(in.maxSpeed, 0.0);
  }
  void realFrameFromEngine() {
    gran::Simulation sim(gran::preset("smoke"));
    sim.step(50);
    gran::Frame f;
    gran::fillFrame(sim, f);
    const auto in = frameToInstances(f, ViewStyle{});
    QCOMPARE(int(in.disks.size()), sim.mobileCount());
    QCOMPARE(bedToInstances(f).size(), sim.fixedDisks().size());
    float longest = 0;
    for (const auto& d : in.disks) longest = std::max(longest, std::hypot(d.sx, d.sz));
    QVERIFY(std::abs(longest - 1.f) < 1e-5f);
  }
  void colourMapsAreOrderedAndSafe() {
    QCOMPARE(mapColor(ColorMap::Viridis, 0), rgba(0x44, 0x01, 0x54));
    QCOMPARE(mapColor(ColorMap::Viridis, 1), rgba(0xfd, 0xe7, 0x25));
    QCOMPARE(mapColor(ColorMap::Viridis, std::nan("")), mapColor(ColorMap::Viridis, 0));
    double last = -1;  // perceptually ordered: luminance rises monotonically
    for (int i = 0; i <= 20; ++i) {
      const double l = luminance(mapColor(ColorMap::Cividis, i / 20.0));
      QVERIFY(l > last);
      last = l;
    }
  }
  void viewTransformRoundTrip() {
    const QSizeF size(800, 600);
    ViewTransform t;
    t.cx = 50;
    t.cz = 10;
    t.scale = 4;
    t.tilt = 0.35;
    const QPointF p = t.toScreen(60, 20, size);
    const QPointF w = t.toWorld(p, size);
    QVERIFY(std::abs(w.x() - 60) < 1e-9 && std::abs(w.y() - 20) < 1e-9);
    QCOMPARE(t.toScreen(50, 10, size), QPointF(400, 300));
    // The GL matrix agrees with toScreen.
    const QVector4D c = t.clipMatrix(size) * QVector4D(60, 20, 0, 1);
    QVERIFY(std::abs((c.x() + 1) / 2 * 800 - p.x()) < 1e-3);
    QVERIFY(std::abs((1 - c.y()) / 2 * 600 - p.y()) < 1e-3);
    // Tilted: down-slope (-x) points down on screen, so gravity points straight down.
    const double g[2] = {-std::sin(0.35), -std::cos(0.35)};
    const QPointF d = t.toScreen(50 + g[0], 10 + g[1], size) - QPointF(400, 300);
    QVERIFY(std::abs(d.x()) < 1e-9 && d.y() > 0);
    // Fit keeps the whole rectangle inside.
    const auto f = ViewTransform::fit(QRectF(0, 0, 1000, 300), size, 0.35);
    for (QPointF q : {QPointF(0, 0), QPointF(1000, 0), QPointF(0, 300), QPointF(1000, 300)}) {
      const QPointF s = f.toScreen(q.x(), q.y(), size);
      QVERIFY(s.x() >= 0 && s.x() <= 800 && s.y() >= 0 && s.y() <= 600);
    }
  }
  void chartTicksAreRound() {
    // Issue 13: ticks at 5/158/310 or labelled "1.57e+03".
    QCOMPARE(niceTickStep(310 - 5), 100.0);
    QCOMPARE(niceTickStep(0.15), 0.05);
    QCOMPARE(niceTickStep(1570), 500.0);
    QCOMPARE(niceTickStep(8), 2.0);
    QCOMPARE(tickFormat(500), QString("%.0f"));
    QCOMPARE(tickFormat(0.05), QString("%.2f"));
    QCOMPARE(tickFormat(0.2), QString("%.1f"));
    QCOMPARE(QString::asprintf(qPrintable(tickFormat(niceTickStep(1570))), 1500.0), QString("1500"));
  }
  void overlayTexts() {
    QCOMPARE(lengthLabel(1000), QString("1000 m"));  // was "1e+03 m"
    QCOMPARE(lengthLabel(0.05), QString("0.05 m"));
    QCOMPARE(lengthLabel(20), QString("20 m"));
    SceneOptions o;
    QVERIFY(legendItems(threeDisks(), o).join(" ").contains("faded: neighbouring periods"));
    o.ghosts = false;  // no ghosts drawn: the legend does not explain them
    QVERIFY(!legendItems(threeDisks(), o).join(" ").contains("faded"));
  }
  void energySeriesChartDecimatesEvenly() {
    EnergySeries e(16, 100000);
    e.reset(10);
    for (std::int64_t s = 0; s <= 1000; ++s)
      if (s == 0 || e.dueAt(s)) e.add({s, s * 1e-3, 1, 0, 0, 0, 0, 0, 0, 0});  // the start, then the grid
    QCOMPARE(int(e.full().size()), 101);                                       // every sample, 10 steps apart
    QCOMPARE(e.thinning(), std::int64_t(1));
    const auto& c = e.chart();
    QVERIFY(c.size() < 16);
    QCOMPARE(c.front().step, std::int64_t(0));
    const std::int64_t gap = c[1].step - c[0].step;
    QVERIFY(gap > 10);
    for (std::size_t i = 1; i < c.size(); ++i) QCOMPARE(c[i].step - c[i - 1].step, gap);
  }
  void energySeriesKeepsItsHistoryThroughDtChangesAndRollbacks() {
    EnergySeries e;
    e.reset(10);
    for (std::int64_t s = 0; s <= 500; ++s)
      if (s == 0 || e.dueAt(s)) e.add({s, s * 1e-3, 1, 0, 0, 0, 0, 0, 0, 0});
    QCOMPARE(int(e.full().size()), 51);
    e.setInterval(20);  // dt halved: the same 0.01 s is twice the steps; the history stays
    QCOMPARE(int(e.full().size()), 51);
    QCOMPARE(e.nextStep(500), std::int64_t(520));
    e.rollBackTo(305);  // a blow-up rolled the state back to step 305: later samples are undone
    QCOMPARE(e.full().back().step, std::int64_t(300));
    QCOMPARE(int(e.full().size()), 31);
    QCOMPARE(e.chart().back().step, std::int64_t(300));
  }
  void energySeriesSaysHowItWasThinned() {
    EnergySeries e(16, 40);
    e.reset(1);
    for (std::int64_t s = 0; s < 100; ++s)
      if (e.dueAt(s)) e.add({s, s * 1e-3, 1, 0, 0, 0, 0, 0, 0, 0});
    QVERIFY(e.full().size() < 40);
    QCOMPARE(e.thinning(), std::int64_t(4));  // 40 samples at step 39: halved; 40 again at step 78: halved again
    for (std::size_t i = 1; i < e.full().size(); ++i) QVERIFY(e.full()[i].step - e.full()[i - 1].step <= 4);
  }
  void profileWindowAveragesTheLastWindow() {
    gran::Simulation sim(gran::preset("smoke"));
    ProfileWindow w;
    w.configure(200, 20, sim.params().radius);
    QVERIFY(w.sample(sim));
    QCOMPARE(w.current().samples, 1);
    for (int k = 0; k < 30; ++k) {
      sim.step(20);
      w.sample(sim);
    }
    const auto p = w.current();  // a complete window: 200 steps / 20 per sample
    QCOMPARE(p.samples, 10);
    QVERIFY(!p.h.empty());
    QVERIFY(p.tEnd - p.tStart > 0);
    QVERIFY(p.tEnd <= sim.time() + 1e-12);
  }

  /// Issue 13, presentation mode on the light theme: the plate behind an overlay text must be visible against
  /// the light background (an outline) and hide the disks under it (nearly opaque). Before: the background
  /// colour at 0.78 and no outline, so a plate on the background was invisible and disks showed through.
  void overlayPlatesAreVisibleOnTheLightTheme() {
    SceneOptions o;  // the light theme's colours
    QImage img(200, 100, QImage::Format_ARGB32);
    img.fill(o.background);
    QImage disks(200, 100, QImage::Format_ARGB32);
    disks.fill(QColor(0xfd, 0xe7, 0x25));  // viridis yellow, the fastest disks
    {
      QPainter p(&img);
      paintPlate(p, QRectF(20, 20, 60, 40), o);  // on the background
      QPainter q(&disks);
      paintPlate(q, QRectF(120, 20, 60, 40), o);  // on disks
    }
    auto dist = [](QColor a, QColor b) {
      return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
    };
    // The outline (the plate is 4 px larger than the text's rectangle) stands out from the background.
    int edge = 0;
    for (int y = 10; y < 30; ++y) edge = std::max(edge, dist(img.pixelColor(16, y), o.background));
    QVERIFY2(edge > 60, qPrintable(QString("outline contrast %1").arg(edge)));
    // Inside, the plate is the background colour with at most 12% of the disk colour showing through.
    const QColor inside = disks.pixelColor(150, 40);
    QVERIFY2(dist(inside, o.background) < 0.12 * dist(QColor(0xfd, 0xe7, 0x25), o.background),
             qPrintable(inside.name()));
  }
};

QTEST_APPLESS_MAIN(FrameToInstancesTest)
#include "frame_to_instances_test.moc"
