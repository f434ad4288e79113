// SPDX-License-Identifier: MIT
// The pure parts of drawing at scale (no GL): level-of-detail thresholds, the period copies in view, culling
// to the view with ghost strips, the overlay's painted strips, and the frame pacing of the sim thread.
#include <QImage>
#include <QPainter>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <random>

#include "frame_pacing.hpp"
#include "level_of_detail.hpp"

using namespace ui;
using namespace std::chrono_literals;

namespace {

DiskInstance disk(float x, float z, float r = 1.f) {
  DiskInstance d{};
  d.x = x;
  d.z = z;
  d.r = r;
  return d;
}

bool hasX(const std::vector<DiskInstance>& v, float x) {
  return std::any_of(v.begin(), v.end(), [x](const DiskInstance& d) { return d.x == x; });
}

/// A small flowing pile for the dots: n polydisperse disks over the period [0, L) = [0, 10) m (some of them
/// within a radius of the seams, where the ghosts are), speeds, spins and clusters all different, and a bed row.
gran::Frame pileFrame(int n, float rMin, float rMax, unsigned seed) {
  std::mt19937 rng(seed);
  auto u = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  gran::Frame f;
  f.serial = 3;
  f.length = 10;
  f.radius = 0.5 * (rMin + rMax);
  for (int i = 0; i < n; ++i) {
    const float x = i % 7 == 0 ? (i % 2 ? u(0.f, 0.4f) : u(9.6f, 10.f)) : u(0.f, 10.f);  // 1 in 7 at a seam
    f.x.push_back(x);
    f.z.push_back(u(0.f, 2.f));
    f.r.push_back(u(rMin, rMax));
    f.vx.push_back(u(-3.f, 1.f));
    f.vz.push_back(u(-1.f, 1.f));
    f.omega.push_back(u(-20.f, 20.f));
    f.clusterId.push_back(i % 5 == 0 ? int(rng() % 9) : -1);
  }
  for (int i = 0; i < 40; ++i) {
    f.bedX.push_back(0.25f * float(i));
    f.bedZ.push_back(-0.15f);
    f.bedR.push_back(0.12f);
  }
  return f;
}

struct DotsCase {
  ViewTransform t;
  QSize px;
  double dpr = 1;
  bool ghosts = true;
};

/// The world rectangle in view and the bed's period copies, as the live view works them out.
DotsScene sceneFor(const gran::Frame& f, const DotsCase& c) {
  const QSizeF sz = QSizeF(c.px) / c.dpr;
  const QPointF q[4] = {c.t.toWorld({0, 0}, sz), c.t.toWorld({sz.width(), 0}, sz), c.t.toWorld({0, sz.height()}, sz),
                        c.t.toWorld({sz.width(), sz.height()}, sz)};
  DotsScene s;
  s.v0x = s.v1x = q[0].x();
  s.v0z = s.v1z = q[0].y();
  for (const QPointF& p : q) {
    s.v0x = std::min(s.v0x, p.x());
    s.v1x = std::max(s.v1x, p.x());
    s.v0z = std::min(s.v0z, p.y());
    s.v1z = std::max(s.v1z, p.y());
  }
  s.ghosts = c.ghosts;
  const double margin = 2.0 * f.radius;
  s.bedOffsets = visiblePeriodOffsets(s.v0x, s.v1x, -margin, f.length + margin, f.length, c.ghosts);
  s.ghostAlpha = 0.28f;
  s.background = QColor(250, 248, 240);
  return s;
}

enum class Order { Right, GhostsOnTop };
/// The dots drawn layer by layer from the instances (the live view before the fused pass): frameToInstances,
/// cullGhostsToView, then rasterizeDots per layer. GhostsOnTop: a wrong order, to show the frames below can
/// tell the difference.
QImage multiPass(const gran::Frame& f, const ViewStyle& st, const DotsCase& c, std::size_t* drawn,
                 Order order = Order::Right) {
  const DotsScene s = sceneFor(f, c);
  QImage img(c.px, QImage::Format_RGBA8888_Premultiplied);
  img.fill(s.background);
  const Instances in = frameToInstances(f, st);
  const std::vector<DiskInstance> bed = bedToInstances(f);
  std::vector<DiskInstance> ghosts;
  cullGhostsToView(in.disks, s.v0x, s.v1x, s.v0z, s.v1z, f.length, s.ghosts, ghosts);
  const DotColour dc = st.mode == ColorMode::Plain ? DotColour::Line : DotColour::Fill;
  std::size_t n = 0;
  for (const float off : s.bedOffsets)
    if (off != 0.f) n += rasterizeDots(img, bed, c.t, c.dpr, s.ghostAlpha, off, dc);
  if (order == Order::Right) n += rasterizeDots(img, ghosts, c.t, c.dpr, s.ghostAlpha, 0.f, dc);
  n += rasterizeDots(img, bed, c.t, c.dpr, 1.f, 0.f, dc);
  n += rasterizeDots(img, in.disks, c.t, c.dpr, 1.f, 0.f, dc);
  if (order == Order::GhostsOnTop) n += rasterizeDots(img, ghosts, c.t, c.dpr, s.ghostAlpha, 0.f, dc);
  if (drawn) *drawn = n;
  return img;
}

QImage fused(const gran::Frame& f, const ViewStyle& st, const DotsCase& c, std::size_t* drawn) {
  QImage img(c.px, QImage::Format_RGBA8888_Premultiplied);
  FrameDotsScratch scratch;
  const std::size_t n =
      drawFrameDots(img, f, bedToInstances(f), st, colourScales(f, st, false), c.t, c.dpr, sceneFor(f, c), scratch);
  if (drawn) *drawn = n;
  return img;
}

/// Pixels that differ (exact comparison of the premultiplied bytes), and where the first one is.
int differingPixels(const QImage& a, const QImage& b, QString* first = nullptr) {
  if (a.size() != b.size()) return -1;
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const uchar* p = a.constScanLine(y) + 4 * x;
      const uchar* q = b.constScanLine(y) + 4 * x;
      if (std::equal(p, p + 4, q)) continue;
      if (n++ == 0 && first)
        *first = QString("(%1, %2): %3 %4 %5 %6 vs %7 %8 %9 %10")
                     .arg(x)
                     .arg(y)
                     .arg(p[0])
                     .arg(p[1])
                     .arg(p[2])
                     .arg(p[3])
                     .arg(q[0])
                     .arg(q[1])
                     .arg(q[2])
                     .arg(q[3]);
    }
  return n;
}

int pixelsOtherThan(const QImage& img, QColor c) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += img.pixelColor(x, y) != c;
  return n;
}

}  // namespace

class LevelOfDetailTest : public QObject {
  Q_OBJECT
private slots:
  void detailFollowsTheRadiusOnScreen() {
    QCOMPARE(diskDetail(DetailMode::Automatic, 20.0), DiskDetail::Full);
    QCOMPARE(diskDetail(DetailMode::Automatic, kSticksFromPixels), DiskDetail::Full);
    QCOMPARE(diskDetail(DetailMode::Automatic, 0.99 * kSticksFromPixels), DiskDetail::NoSticks);
    QCOMPARE(diskDetail(DetailMode::Automatic, kDiskFromPixels), DiskDetail::NoSticks);
    QCOMPARE(diskDetail(DetailMode::Automatic, 0.99 * kDiskFromPixels), DiskDetail::Dots);
    QCOMPARE(diskDetail(DetailMode::Automatic, 0.1), DiskDetail::Dots);
    // Full detail never drops anything, however small the disks.
    QCOMPARE(diskDetail(DetailMode::Full, 0.1), DiskDetail::Full);
    QCOMPARE(diskDetail(DetailMode::Full, 2.0), DiskDetail::Full);
  }

  void periodCopiesInView() {
    // Scene x range [0, 10], period 10.
    auto offs = visiblePeriodOffsets(-1, 11, 0, 10, 10, true);  // whole period plus margins: both ghosts
    QCOMPARE(int(offs.size()), 3);
    QCOMPARE(offs.back(), 0.f);                          // the period itself last (drawn on top)
    offs = visiblePeriodOffsets(2, 8, 0, 10, 10, true);  // zoomed in: no ghost reaches into the view
    QCOMPARE(int(offs.size()), 1);
    offs = visiblePeriodOffsets(8, 12, 0, 10, 10, true);  // at the right seam: only the +L copy
    QCOMPARE(int(offs.size()), 2);
    QCOMPARE(offs.front(), 10.f);
    offs = visiblePeriodOffsets(-1, 11, 0, 10, 10, false);  // ghosts off
    QCOMPARE(int(offs.size()), 1);
  }

  void cullingKeepsWhatCanBeSeen() {
    const float L = 100;
    // In view: x in [40, 60] (plus radius), z in [0, 10].
    const std::vector<DiskInstance> all = {disk(50, 5), disk(10, 5),  disk(61, 5),
                                           disk(62, 5), disk(50, 20), disk(50, 11)};
    std::vector<DiskInstance> main, ghost;
    const std::size_t kept = cullToView(all, 40, 60, 0, 10, L, true, main, ghost);
    QCOMPARE(int(main.size()), 3);
    QVERIFY(hasX(main, 50));   // centre in view
    QVERIFY(hasX(main, 61));   // centre outside, but its circle reaches in
    QVERIFY(!hasX(main, 62));  // entirely outside
    QVERIFY(!hasX(main, 10));
    QCOMPARE(int(ghost.size()), 0);  // zoomed in, far from the seams
    QCOMPARE(kept, main.size());

    // Whole period plus a margin: every disk once, and only the seam strips as ghosts (shifted by +-L).
    const std::vector<DiskInstance> row = {disk(0.5f, 0), disk(50, 0), disk(99.5f, 0)};
    cullToView(row, -5, 105, -10, 10, L, true, main, ghost);
    QCOMPARE(int(main.size()), 3);
    QCOMPARE(int(ghost.size()), 2);
    QVERIFY(hasX(ghost, 100.5f));  // the disk at 0.5 seen again right of the seam at L
    QVERIFY(hasX(ghost, -0.5f));   // the disk at 99.5 seen again left of the seam at 0
    QVERIFY(!hasX(ghost, 150.f) && !hasX(ghost, -50.f));
    // The dots level culls the ghosts only: the same ghost list.
    std::vector<DiskInstance> ghostOnly{disk(7, 7)};
    QCOMPARE(int(cullGhostsToView(row, -5, 105, -10, 10, L, true, ghostOnly)), 2);
    QVERIFY(hasX(ghostOnly, 100.5f) && hasX(ghostOnly, -0.5f) && !hasX(ghostOnly, 7));
    cullToView(row, -5, 105, -10, 10, L, false, main, ghost);  // ghosts off
    QCOMPARE(int(ghost.size()), 0);
    QCOMPARE(int(cullGhostsToView(row, -5, 105, -10, 10, L, false, ghostOnly)), 0);
  }

  void dotsLandWhereTheDisksAre() {
    QImage img(100, 60, QImage::Format_RGBA8888_Premultiplied);
    img.fill(Qt::white);
    ViewTransform t;
    t.cx = 0;
    t.cz = 0;
    t.scale = 10;  // 10 px per metre: a disk of radius 0.1 m is 1 px in radius (2x2 square, cover pi/4)
    DiskInstance d = disk(0, 0, 0.04f);  // radius 0.4 px: one pixel, coverage 0.5
    d.fill = rgba(0, 0, 0);
    d.line = rgba(255, 0, 0);
    DiskInstance far = disk(100, 0, 0.04f);  // off the image
    far.fill = rgba(0, 0, 0);
    QCOMPARE(int(rasterizeDots(img, {d, far}, t, 1.0, 1.f)), 1);
    const QColor c = img.pixelColor(50, 30);
    QVERIFY2(std::abs(c.red() - 128) <= 3, qPrintable(QString::number(c.red())));  // half covered: mid grey
    QCOMPARE(img.pixelColor(52, 30), QColor(Qt::white));                           // neighbours untouched
    QCOMPARE(img.pixelColor(50, 32), QColor(Qt::white));
    // z up on screen: a disk at z = +1 m lands 10 px above the centre; offsetX shifts by periods.
    QImage img2(100, 60, QImage::Format_RGBA8888_Premultiplied);
    img2.fill(Qt::white);
    DiskInstance up = disk(-2, 1, 0.2f);  // radius 2 px: a 4x4 square, covered pi/4 (the disk's share of it)
    up.fill = rgba(0, 0, 0);
    up.line = rgba(255, 0, 0);
    rasterizeDots(img2, {up}, t, 1.0, 1.f, 2.f, DotColour::Line);  // -2 m + 2 m -> the centre column
    const QColor r = img2.pixelColor(50, 20);                      // the outline colour at coverage pi/4 over white
    QCOMPARE(r.red(), 255);
    QVERIFY2(std::abs(r.green() - int(255 * (1 - M_PI / 4))) <= 3, qPrintable(QString::number(r.green())));
    QCOMPARE(img2.pixelColor(50, 30), QColor(Qt::white));
    // Opacity blends: a faded ghost is lighter.
    QImage img3(100, 60, QImage::Format_RGBA8888_Premultiplied);
    img3.fill(Qt::white);
    rasterizeDots(img3, {up}, t, 1.0, 0.25f, 2.f, DotColour::Fill);
    const QColor g = img3.pixelColor(50, 20);
    QVERIFY2(std::abs(g.red() - int(255 * (1 - 0.25 * M_PI / 4))) <= 3, qPrintable(QString::number(g.red())));
    // Wrong image format: nothing drawn (never writes through a mismatched layout).
    QImage argb(10, 10, QImage::Format_ARGB32);
    QCOMPARE(int(rasterizeDots(argb, {d}, t, 1.0, 1.f)), 0);
  }

  void subPixelDotsAddUp() {
    // The whole chute in view at N = 1,000,000: hundreds of disks share a pixel, each covering 1/4,000 of it.
    // Their areas add up (packed disks do not overlap); one 8-bit blend per disk would leave the pixel white.
    ViewTransform t;
    t.cx = 0;
    t.cz = 0;
    t.scale = 10;                                            // 10 px per metre
    const float r = float(std::sqrt(2.5e-4 / M_PI) / 10.0);  // pi r_px^2 = 2.5e-4 px^2
    auto pile = [&](int count, std::uint32_t fill) {
      std::vector<DiskInstance> v(std::size_t(count), disk(0.01f, 0.01f, r));  // all inside pixel (50, 29)
      for (auto& d : v) d.fill = fill;
      return v;
    };
    QImage img(100, 60, QImage::Format_RGBA8888_Premultiplied);
    img.fill(Qt::white);
    QCOMPARE(int(rasterizeDots(img, pile(2000, rgba(0, 0, 0)), t, 1.0, 1.f)), 2000);  // covered 0.5 in all
    QVERIFY2(std::abs(img.pixelColor(50, 29).red() - 128) <= 2,
             qPrintable(QString::number(img.pixelColor(50, 29).red())));
    QCOMPARE(img.pixelColor(51, 29), QColor(Qt::white));
    QCOMPARE(img.pixelColor(50, 30), QColor(Qt::white));
    // Opacity scales the coverage; more disks than the pixel holds saturate at the disks' colour.
    img.fill(Qt::white);
    rasterizeDots(img, pile(2000, rgba(0, 0, 0)), t, 1.0, 0.5f);
    QVERIFY2(std::abs(img.pixelColor(50, 29).red() - 191) <= 2,
             qPrintable(QString::number(img.pixelColor(50, 29).red())));
    img.fill(Qt::white);
    rasterizeDots(img, pile(8000, rgba(0, 0, 0)), t, 1.0, 1.f);
    QCOMPARE(img.pixelColor(50, 29), QColor(Qt::black));
    // Colours mix by coverage: a quarter red and a quarter blue over white.
    img.fill(Qt::white);
    std::vector<DiskInstance> mixed = pile(1000, rgba(255, 0, 0));
    const std::vector<DiskInstance> blue = pile(1000, rgba(0, 0, 255));
    mixed.insert(mixed.end(), blue.begin(), blue.end());
    rasterizeDots(img, mixed, t, 1.0, 1.f);
    const QColor m = img.pixelColor(50, 29);
    QVERIFY2(std::abs(m.red() - 191) <= 2 && std::abs(m.green() - 128) <= 2 && std::abs(m.blue() - 191) <= 2,
             qPrintable(m.name()));
    // Disks that alternate between two pixels add up on each as if they came in a row (the sums are kept per
    // pixel, not per run of neighbours).
    img.fill(Qt::white);
    std::vector<DiskInstance> alternating = pile(4000, rgba(0, 0, 0));
    for (std::size_t i = 1; i < alternating.size(); i += 2) alternating[i].x = 0.11f;  // pixel (51, 29)
    rasterizeDots(img, alternating, t, 1.0, 1.f);
    for (const int x : {50, 51})
      QVERIFY2(std::abs(img.pixelColor(x, 29).red() - 128) <= 2,
               qPrintable(QString::number(img.pixelColor(x, 29).red())));
    // The sums are cleared after each call: a second call on a fresh image starts from nothing.
    img.fill(Qt::white);
    rasterizeDots(img, {}, t, 1.0, 1.f);
    QCOMPARE(img.pixelColor(50, 29), QColor(Qt::white));
  }

  // The live view draws the dots in one pass from the frame's arrays (drawFrameDots): the same bytes as the
  // layers drawn one by one from the instances, for every colour mode, sub-pixel disks and squares, a tilted
  // view, a view partly off the pile, device pixel ratio 2, ghosts on and off.
  void fusedDotsAreTheLayeredDots() {
    const gran::Frame f = pileFrame(700, 0.03f, 0.09f, 11);
    std::vector<DotsCase> cases;
    auto view = [](double cx, double cz, double scale, double tilt, QSize px, double dpr = 1, bool ghosts = true) {
      DotsCase c;
      c.t.cx = cx;
      c.t.cz = cz;
      c.t.scale = scale;
      c.t.tilt = tilt;
      c.px = px;
      c.dpr = dpr;
      c.ghosts = ghosts;
      return c;
    };
    cases.push_back(view(5, 1, 9, 0, {110, 40}));            // whole period and both seam strips: r 0.3-0.8 px
    cases.push_back(view(5, 1, 9, 0, {110, 40}, 1, false));  // ghosts off
    cases.push_back(view(5, 1, 5, 0.35, {90, 50}));          // tilted, all sub-pixel
    cases.push_back(view(0.5, 1, 14, 0, {60, 40}));          // the left seam, most of the pile off the image
    cases.push_back(view(9.8, 1.2, 7, -0.2, {60, 40}, 2));   // the right seam at dpr 2: squares of 1-2 px
    int compared = 0;
    for (const ColorMode mode : {ColorMode::Plain, ColorMode::Speed, ColorMode::Spin, ColorMode::Cluster})
      for (const bool dark : {false, true})
        for (std::size_t k = 0; k < cases.size(); ++k) {
          ViewStyle st;
          st.mode = mode;
          st.dark = dark;
          st.boldClusters = !dark || mode != ColorMode::Plain;
          if (dark) st.speedScale = 1.5;  // locked scales: the faster disks saturate
          if (dark) st.spinScale = 8;
          std::size_t nRef = 0, nFused = 0;
          const QImage ref = multiPass(f, st, cases[k], &nRef), got = fused(f, st, cases[k], &nFused);
          QString where;
          const int bad = differingPixels(ref, got, &where);
          QVERIFY2(bad == 0, qPrintable(QString("mode %1 dark %2 case %3: %4 pixels differ, first %5")
                                            .arg(int(mode))
                                            .arg(dark)
                                            .arg(k)
                                            .arg(bad)
                                            .arg(where)));
          QCOMPARE(nFused, nRef);
          QVERIFY(nRef > 50);  // a picture, not an empty view
          ++compared;
        }
    QCOMPARE(compared, 40);

    // The frames above can tell a wrong picture: the ghosts drawn over the disks instead of under them, a
    // wrong colour, the ghosts left out. (So the exact comparison is a check, not a formality.)
    ViewStyle st;
    const QImage right = multiPass(f, st, cases[0], nullptr);
    QVERIFY(differingPixels(right, multiPass(f, st, cases[0], nullptr, Order::GhostsOnTop)) > 0);
    ViewStyle speed;
    speed.mode = ColorMode::Speed;
    QVERIFY(differingPixels(right, fused(f, speed, cases[0], nullptr)) > 20);
    QVERIFY(differingPixels(right, fused(f, st, cases[1], nullptr)) > 0);
    QVERIFY(pixelsOtherThan(right, sceneFor(f, cases[0]).background) > 400);
  }

  // At N = 1,000,000 with the chute in view hundreds of disks share a pixel: the sums of the fused pass (run
  // by run in registers) are the layered ones to the bit.
  void fusedDotsSumPackedPiles() {
    gran::Frame f = pileFrame(30000, 0.002f, 0.004f, 5);
    DotsCase c;
    c.t.cx = 5;
    c.t.cz = 1;
    c.t.scale = 6;  // 66 x 13 px for 30,000 disks: ~35 a pixel, radius ~0.02 px
    c.px = QSize(70, 24);
    // In the frame's order neighbours share pixels (a packed pile), as in a real frame: sorted along x.
    std::vector<std::size_t> order(f.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f.x[a] < f.x[b]; });
    gran::Frame g = f;
    for (std::size_t i = 0; i < order.size(); ++i) {
      g.x[i] = f.x[order[i]];
      g.z[i] = f.z[order[i]];
    }
    for (const ColorMode mode : {ColorMode::Plain, ColorMode::Speed}) {
      ViewStyle st;
      st.mode = mode;
      for (const gran::Frame* fr : {&f, &g}) {
        std::size_t nRef = 0, nFused = 0;
        const QImage ref = multiPass(*fr, st, c, &nRef), got = fused(*fr, st, c, &nFused);
        QString where;
        QVERIFY2(differingPixels(ref, got, &where) == 0, qPrintable(where));
        QCOMPARE(nFused, nRef);
        QVERIFY(nRef >= 30000);
      }
    }
  }

  void overlayStrips() {
    QImage img(200, 100, QImage::Format_RGBA8888_Premultiplied);
    img.fill(Qt::transparent);
    QVERIFY(opaqueRowBands(img).empty());
    {
      QPainter p(&img);
      p.fillRect(QRect(10, 5, 20, 10), Qt::black);  // rows 5..14
      p.fillRect(QRect(150, 18, 5, 2), Qt::black);  // rows 18..19: closer than the gap, merged
      p.fillRect(QRect(0, 90, 200, 3), Qt::black);  // rows 90..92
    }
    const auto bands = opaqueRowBands(img, 8);
    QCOMPARE(int(bands.size()), 2);
    QCOMPARE(bands[0].first, 5);
    QCOMPARE(bands[0].second, 20);
    QCOMPARE(bands[1].first, 90);
    QCOMPARE(bands[1].second, 93);
    QCOMPARE(int(opaqueRowBands(img, 1).size()), 3);  // no merging
  }

  void framePacing() {
    const FramePacing p;
    // Nothing new: never.
    QVERIFY(!p.shouldPublish(false, false, true, 1s));
    QVERIFY(!p.shouldPublish(false, true, true, 1s));
    // Paused: every change at once.
    QVERIFY(p.shouldPublish(true, true, false, 0ms));
    // Running: not faster than ~60/s, and only once the display took the last frame ...
    QVERIFY(!p.shouldPublish(true, false, true, 5ms));
    QVERIFY(p.shouldPublish(true, false, true, 20ms));
    QVERIFY(!p.shouldPublish(true, false, false, 20ms));
    QVERIFY(!p.shouldPublish(true, false, false, 200ms));
    // Large N: at most ~30 a second (the display's CPU is taken from the simulation on small machines).
    QVERIFY(p.shouldPublish(true, false, true, 20ms, p.largeN - 1));
    QVERIFY(!p.shouldPublish(true, false, true, 20ms, p.largeN));
    QVERIFY(p.shouldPublish(true, false, true, 35ms, p.largeN));
    QVERIFY(p.shouldPublish(true, true, false, 0ms, p.largeN));  // paused: still at once
    // ... unless nobody has taken one for a while (hidden view): plots and status keep moving.
    QVERIFY(p.shouldPublish(true, false, false, 300ms));
    // Diagnostics are reused only while running, without a command, and while fresh.
    QVERIFY(p.reuseDiagnostics(false, false, 100ms));
    QVERIFY(!p.reuseDiagnostics(false, false, 300ms));
    QVERIFY(!p.reuseDiagnostics(true, false, 100ms));
    QVERIFY(!p.reuseDiagnostics(false, true, 100ms));
    // A huge run refreshes them once a second.
    QVERIFY(p.reuseDiagnostics(false, false, 900ms, p.hugeN));
    QVERIFY(!p.reuseDiagnostics(false, false, 1100ms, p.hugeN));
    QVERIFY(!p.reuseDiagnostics(false, false, 300ms, p.hugeN - 1));
    QVERIFY(!p.reuseDiagnostics(true, false, 100ms, p.hugeN));
  }

  void framePacingKeepsTheRateWhenChecksAreCoarse() {
    // The worker checks between batches (about 4 ms; here a coarser 5 ms). Publishing when the time since
    // the last frame's due time reaches the period, and advancing the due time by the period, keeps the
    // full rate: a clock restarted at each publish would give one frame per 20 ms (50 frames/s) here.
    const FramePacing p;
    using C = std::chrono::steady_clock;
    C::time_point due{}, t = C::time_point{} + 1h;
    int frames = 0;
    for (int i = 0; i < 400; ++i, t += 5ms)  // 2 s
      if (p.shouldPublish(true, false, true, t - due)) {
        due = p.nextDue(due, t);
        ++frames;
      }
    QVERIFY2(frames >= 2 * 60, qPrintable(QString::number(frames)));
    QVERIFY2(frames <= 2 * 63, qPrintable(QString::number(frames)));  // still at most ~60 a second
    // After a pause the clock restarts from now instead of bursting to catch up.
    const C::time_point late = due + 10s;
    QCOMPARE(p.nextDue(due, late), late);
    QCOMPARE(p.nextDue(due, due + 20ms), due + p.minPeriod);
    QCOMPARE(p.nextDue(due, due + 40ms, p.largeN), due + p.largeMinPeriod);
  }
};

QTEST_GUILESS_MAIN(LevelOfDetailTest)
#include "level_of_detail_test.moc"
