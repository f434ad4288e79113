// SPDX-License-Identifier: MIT
// Offscreen exports without GL: PNG at a resolution beyond the screen, SVG with one circle per mobile disk,
// CSVs identical to the engine's writers, provenance in every file, and atomic failure handling.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>

#include "gran/io/io.hpp"
#include "gran/io/presets.hpp"
#include "exporter.hpp"
#include "snapshot_export.hpp"

using namespace ui;
using namespace std::chrono_literals;

namespace {

Capture runAndCapture(SimController& c, std::int64_t steps) {
  c.start(gran::preset("smoke"), "smoke", false);
  c.stepN(steps);
  for (int i = 0; i < 2000; ++i) {
    QTest::qWait(10);
    auto f = c.latestFrame();
    if (f && f->step >= steps && !c.isRunning()) break;
  }
  auto fut = c.capture();
  if (fut.wait_for(20s) != std::future_status::ready) return {};
  return fut.get();
}

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

class SnapshotExportTest : public QObject {
  Q_OBJECT
private slots:
  void pngBeyondScreenSizeWithProvenance() {
    SimController c;
    const Capture cap = runAndCapture(c, 400);
    QVERIFY(cap.frame);
    const QSize out(3000, 1800);
    const auto view = ViewTransform::fit(sceneBounds(*cap.frame), QSizeF(out), 0.0);
    SceneOptions o;
    const QImage img = renderSnapshot(*cap.frame, ViewStyle{}, view, out, o);
    QCOMPARE(img.size(), out);
    int notBackground = 0;
    for (int y = 0; y < img.height(); y += 7)
      for (int x = 0; x < img.width(); x += 7)
        if (img.pixelColor(x, y).rgb() != o.background.rgb()) ++notBackground;
    QVERIFY2(notBackground > 1000, qPrintable(QString::number(notBackground)));
    const QByteArray png = pngBytes(img, cap.side->provenance);
    QImage back;
    QVERIFY(back.loadFromData(png, "PNG"));
    QCOMPARE(back.size(), out);
    QCOMPARE(back.text("chute:scenario"), QString("smoke"));
    QCOMPARE(back.text("chute:step"), QString::number(cap.frame->step));
  }

  void svgHasOneCirclePerMobileDisk() {
    SimController c;
    const Capture cap = runAndCapture(c, 300);
    QVERIFY(cap.frame);
    const QSize size(1200, 700);
    const auto view = ViewTransform::fit(sceneBounds(*cap.frame), QSizeF(size), 0.3);
    const std::string svg = snapshotSvg(*cap.frame, ViewStyle{}, view, size, SceneOptions{}, cap.side->provenance);
    QCOMPARE(countOf(svg, "<circle class=\"disk"), int(cap.frame->x.size()));
    QCOMPARE(countOf(svg, "<circle class=\"bed\""), int(cap.frame->bedX.size()));
    QVERIFY(countOf(svg, "<line ") > 0);
    QVERIFY(svg.find("<metadata>") != std::string::npos);
    QVERIFY(svg.find("key=\"seed\"") != std::string::npos);
    QVERIFY(svg.find("<desc>program: chute") != std::string::npos);
  }

  void wallsAreDrawnInPngAndSvg() {
    // A box of two flat walls (scenario version 2) and one disk resting on the floor, no bed: the floor's band
    // lies below z = 0, the lid's above z = 200 m, both in the bed's colour (hatched), across the whole width.
    gran::Frame f;
    f.length = 400;
    f.radius = 20;
    f.x = {200};
    f.z = {20};
    f.vx = f.vz = f.omega = f.phi = {0};
    f.r = {20};
    f.clusterId = {-1};
    f.walls = {{0, 1}, {200, -1}};
    const QSize out(800, 500);
    const auto view = ViewTransform::fit(sceneBounds(f), QSizeF(out), 0.0);
    QVERIFY(sceneBounds(f).top() <= -20 && sceneBounds(f).bottom() >= 220);  // both bands are in the picture
    SceneOptions o;
    o.scaleBar = o.colorBar = false;
    const QImage img = renderSnapshot(f, ViewStyle{}, view, out, o);
    auto brownish = [&](double x, double z) {
      const QPointF p = view.toScreen(x, z, QSizeF(out));
      const QColor c = img.pixelColor(p.toPoint());
      const QColor fill = toQColor(kBedFill), line = toQColor(kBedLine);
      auto near = [&](const QColor& a) {
        return std::abs(c.red() - a.red()) + std::abs(c.green() - a.green()) + std::abs(c.blue() - a.blue()) < 60;
      };
      return near(fill) || near(line);
    };
    int floor = 0, lid = 0, open = 0;
    for (int k = 0; k < 40; ++k) {
      const double x = 10.0 + k * 9.5;  // along the whole period, under and beside the disk
      floor += brownish(x, -5);
      lid += brownish(x, 205);
      open += brownish(x, 100);
    }
    QVERIFY2(floor >= 36 && lid >= 36, qPrintable(QString("floor %1, lid %2 of 40").arg(floor).arg(lid)));
    QCOMPARE(open, 0);  // between the walls: the background
    const std::string svg = snapshotSvg(f, ViewStyle{}, view, out, o, {});
    QCOMPARE(countOf(svg, "<polygon class=\"wall\""), 2);
    QVERIFY(svg.find("<g id=\"walls\">") != std::string::npos);
  }

  void csvIsTheEnginesFormat() {
    SimController c;
    const Capture cap = runAndCapture(c, 2000);
    QVERIFY(cap.frame);
    QVERIFY(!cap.frame->profile.h.empty());
    const std::string csv = gran::profileCsv(cap.frame->profile, cap.side->provenance, cap.frame->radius);
    int data = 0, header = 0;
    std::size_t start = 0;
    while (start < csv.size()) {
      const auto end = csv.find('\n', start);
      const std::string line = csv.substr(start, end - start);
      if (!line.empty() && line[0] != '#') ++(header == 0 ? header : data);
      start = end == std::string::npos ? csv.size() : end + 1;
    }
    QCOMPARE(header, 1);
    QCOMPARE(data, int(cap.frame->profile.h.size()));
    QVERIFY(cap.side->energy.size() >= 2);
  }

  void failedWriteLosesNothing() {
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.txt");
    QVERIFY(Exporter::write(path, "original").isEmpty());
    const QString err = Exporter::write(dir.filePath("no/such/folder/x.png"), "new");
    QVERIFY(!err.isEmpty());
    QVERIFY2(err.contains("no/such/folder"), qPrintable(err));  // the message names the file
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("original"));
  }
};

QTEST_MAIN(SnapshotExportTest)
#include "snapshot_export_test.moc"
