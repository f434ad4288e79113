// SPDX-License-Identifier: MIT
#include "snapshot_export.hpp"

#include <QBuffer>
#include <QPainter>
#include <QSvgGenerator>
#include <QWidget>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ui {
namespace {

using gran::xmlEscape;

std::string hex(std::uint32_t c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", red(c), green(c), blue(c));
  return b;
}

std::string hex(const QColor& c) { return c.name().toStdString(); }

std::string f3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

std::string metadataText(const gran::Metadata& meta) {
  std::string s;
  for (const auto& [k, v] : meta) s += k + ": " + v + "\n";
  return s;
}

ViewTransform scaledView(const ViewTransform& screen, QSizeF screenSize, QSize outSize) {
  ViewTransform t = screen;
  const double k = std::min(outSize.width() / std::max(1.0, screenSize.width()),
                            outSize.height() / std::max(1.0, screenSize.height()));
  t.scale *= k;
  return t;
}

QImage renderSnapshot(const gran::Frame& f, const ViewStyle& style, const ViewTransform& view, QSize outSize,
                      const SceneOptions& options) {
  QImage img(outSize, QImage::Format_ARGB32_Premultiplied);
  QPainter p(&img);
  paintScene(p, QSizeF(outSize), view, frameToInstances(f, style), bedToInstances(f), f, options);
  p.end();
  return img;
}

QByteArray pngBytes(const QImage& image, const gran::Metadata& meta) {
  QImage copy = image;
  for (const auto& [k, v] : meta) copy.setText(QString::fromStdString("chute:" + k), QString::fromStdString(v));
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  if (!copy.save(&buf, "PNG")) return {};
  return bytes;
}

std::string snapshotSvg(const gran::Frame& f, const ViewStyle& style, const ViewTransform& t, QSize size,
                        const SceneOptions& o, const gran::Metadata& meta) {
  const Instances inst = frameToInstances(f, style);
  const auto bed = bedToInstances(f);
  const QSizeF sz(size);
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << size.width() << "\" height=\""
    << size.height() << "\" viewBox=\"0 0 " << size.width() << ' ' << size.height() << "\">\n"
    << "<title>chute snapshot: step " << f.step << ", t = " << f.time << " s</title>\n"
    << "<desc>" << xmlEscape(metadataText(meta)) << "</desc>\n"
    << "<metadata>\n<provenance xmlns=\"https://example.org/chute/provenance\">\n";
  for (const auto& [k, v] : meta) s << "  <entry key=\"" << xmlEscape(k) << "\">" << xmlEscape(v) << "</entry>\n";
  s << "</provenance>\n</metadata>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"" << hex(o.background) << "\"/>\n";
  auto circles = [&](const std::vector<DiskInstance>& disks, const char* cls, bool clusterClass) {
    for (const auto& d : disks) {
      const QPointF c = t.toScreen(d.x, d.z, sz);
      const double r = d.r * t.scale, w = std::max(0.5, d.outline * r);
      s << "<circle class=\"" << cls << (clusterClass && d.outline >= kBoldOutline ? " cluster" : "") << "\" cx=\""
        << f3(c.x()) << "\" cy=\"" << f3(c.y()) << "\" r=\"" << f3(r - w / 2) << "\" fill=\"" << hex(d.fill)
        << "\" stroke=\"" << hex(d.line) << "\" stroke-width=\"" << f3(w) << "\"/>\n";
    }
  };
  s << "<g id=\"bed\">\n";
  circles(bed, "bed", false);
  s << "</g>\n<g id=\"disks\">\n";
  circles(inst.disks, "disk", true);
  s << "</g>\n<g id=\"sticks\" stroke-linecap=\"round\">\n";
  for (const auto& d : inst.disks) {
    if (d.sx == 0.f && d.sz == 0.f) continue;
    const QPointF a = t.toScreen(d.x, d.z, sz);
    const QPointF b = t.toScreen(d.x + d.sx * d.r * (1 - d.outline), d.z + d.sz * d.r * (1 - d.outline), sz);
    s << "<line x1=\"" << f3(a.x()) << "\" y1=\"" << f3(a.y()) << "\" x2=\"" << f3(b.x()) << "\" y2=\"" << f3(b.y())
      << "\" stroke=\"" << hex(stickColor(d.fill)) << "\" stroke-width=\"" << f3(std::max(0.6, 0.14 * d.r * t.scale))
      << "\"/>\n";
  }
  s << "</g>\n";
  const auto walls = wallShapes(sz, t, f, o);
  if (!walls.empty()) {
    // As paintWalls draws them: a hatched band on the solid side and the surface line.
    s << "<defs><pattern id=\"wall-hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\">"
      << "<path d=\"M0,6 L6,0\" stroke=\"" << hex(kBedLine) << "\" stroke-width=\"1\"/></pattern></defs>\n"
      << "<g id=\"walls\">\n";
    for (const WallShape& w : walls) {
      std::string pts;
      for (const QPointF& q : w.band) pts += f3(q.x()) + "," + f3(q.y()) + " ";
      s << "<polygon class=\"wall\" points=\"" << pts << "\" fill=\"" << hex(kBedFill) << "\"/>\n"
        << "<polygon points=\"" << pts << "\" fill=\"url(#wall-hatch)\"/>\n"
        << "<line x1=\"" << f3(w.surface.x1()) << "\" y1=\"" << f3(w.surface.y1()) << "\" x2=\"" << f3(w.surface.x2())
        << "\" y2=\"" << f3(w.surface.y2()) << "\" stroke=\"" << hex(kBedLine) << "\" stroke-width=\""
        << f3(std::max(1.5, 2.0 * o.uiScale)) << "\"/>\n";
    }
    s << "</g>\n";
  }
  if (o.seams) {
    const QRectF b = sceneBounds(f);
    const double pad = 0.15 * b.height();
    s << "<g id=\"seams\" stroke=\"" << hex(o.foreground) << "\" stroke-opacity=\"0.45\" stroke-dasharray=\"6 4\">\n";
    for (double x : {0.0, f.length}) {
      const QPointF a = t.toScreen(x, b.top() - pad, sz), c = t.toScreen(x, b.bottom() + pad, sz);
      s << "<line x1=\"" << f3(a.x()) << "\" y1=\"" << f3(a.y()) << "\" x2=\"" << f3(c.x()) << "\" y2=\"" << f3(c.y())
        << "\"/>\n";
    }
    s << "</g>\n";
  }
  if (o.scaleBar && t.scale > 0) {
    const double target = 120.0 * o.uiScale / t.scale;
    const double e = std::pow(10.0, std::floor(std::log10(target)));
    double len = 10 * e;
    for (double m : {1.0, 2.0, 5.0})
      if (m * e >= target) {
        len = m * e;
        break;
      }
    const double y = size.height() - 12.0 * o.uiScale, x0 = 12.0 * o.uiScale;
    s << "<g id=\"scale-bar\" stroke=\"" << hex(o.foreground) << "\" fill=\"" << hex(o.foreground) << "\">\n"
      << "<line x1=\"" << f3(x0) << "\" y1=\"" << f3(y) << "\" x2=\"" << f3(x0 + len * t.scale) << "\" y2=\"" << f3(y)
      << "\" stroke-width=\"2.5\"/>\n<text x=\"" << f3(x0) << "\" y=\"" << f3(y - 8)
      << "\" stroke=\"none\" font-size=\"" << f3(12 * o.uiScale) << "\" font-family=\"sans-serif\">" << len << " m";
    if (f.radius > 0) s << " = " << len / f.radius << " R";
    s << "</text>\n</g>\n";
  }
  s << "<text x=\"" << f3(12 * o.uiScale) << "\" y=\"" << f3(24 * o.uiScale) << "\" font-size=\"" << f3(12 * o.uiScale)
    << "\" font-family=\"sans-serif\" fill=\"" << hex(o.foreground) << "\">t = " << f3(f.time) << " s, step " << f.step
    << ", L = " << f.length << " m (periodic), bold: in a cluster, flow toward -x</text>\n";
  s << "</svg>\n";
  return s.str();
}

QByteArray widgetSvg(QWidget* w, const QString& title, const gran::Metadata& meta) {
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  QSvgGenerator gen;
  gen.setOutputDevice(&buf);
  gen.setSize(w->size());
  gen.setViewBox(QRect(QPoint(0, 0), w->size()));
  gen.setTitle(title);
  gen.setDescription(QString::fromStdString(metadataText(meta)));
  QPainter p(&gen);
  w->render(&p);
  p.end();
  return bytes;
}

QByteArray widgetPng(QWidget* w, double scale, const gran::Metadata& meta) {
  QImage img((QSizeF(w->size()) * scale).toSize(), QImage::Format_ARGB32_Premultiplied);
  img.fill(w->palette().color(QPalette::Window));
  QPainter p(&img);
  p.scale(scale, scale);
  w->render(&p);
  p.end();
  return pngBytes(img, meta);
}

}  // namespace ui
