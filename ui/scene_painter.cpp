// SPDX-License-Identifier: MIT
#include "scene_painter.hpp"

#include <QLinearGradient>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ui {

QColor toQColor(std::uint32_t c) { return QColor(int(red(c)), int(green(c)), int(blue(c)), int(alpha(c))); }

QRectF sceneBounds(const gran::Frame& f) {
  double z0 = 0, z1 = 0;
  bool any = false;
  auto take = [&](double lo, double hi) {
    z0 = any ? std::min(z0, lo) : lo;
    z1 = any ? std::max(z1, hi) : hi;
    any = true;
  };
  for (std::size_t i = 0; i < f.bedZ.size() && i < f.bedR.size(); ++i)
    take(f.bedZ[i] - f.bedR[i], f.bedZ[i] + f.bedR[i]);
  for (std::size_t i = 0; i < f.z.size() && i < f.r.size(); ++i) take(f.z[i] - f.r[i], f.z[i] + f.r[i]);
  // A wall and a little of its band (a lid far above the pile is part of the experiment: it is shown).
  for (const gran::WallParams& w : f.walls)
    take(std::min(w.z, w.z - w.normal * f.radius), std::max(w.z, w.z - w.normal * f.radius));
  const double L = f.length > 0 ? f.length : 1.0;
  if (!any) return {0, -0.5 * L, L, L};
  return QRectF(0, z0, L, std::max(z1 - z0, 1e-9));
}

void paintDisks(QPainter& p, QSizeF size, const ViewTransform& t, const std::vector<DiskInstance>& disks,
                double offsetX, double opacity) {
  p.save();
  p.setOpacity(opacity);
  const QRectF view(-size.width() * 0.05, -size.height() * 0.05, size.width() * 1.1, size.height() * 1.1);
  for (const auto& d : disks) {
    const QPointF c = t.toScreen(d.x + offsetX, d.z, size);
    const double r = d.r * t.scale;
    if (!view.intersects(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r))) continue;
    // Outline drawn as a ring inside the disk, as in the shader: the disk never grows past its radius.
    const double w = std::max(0.5, d.outline * r);
    p.setPen(QPen(toQColor(d.line), w));
    p.setBrush(toQColor(d.fill));
    p.drawEllipse(c, r - w / 2, r - w / 2);
    if (d.sx != 0.f || d.sz != 0.f) {
      const QPointF e =
          t.toScreen(d.x + offsetX + d.sx * d.r * (1.0 - d.outline), d.z + d.sz * d.r * (1.0 - d.outline), size);
      p.setPen(
          QPen(toQColor(stickColor(d.fill)), std::max(0.6, (0.14 + 0.2 * d.outline) * r), Qt::SolidLine, Qt::RoundCap));
      p.drawLine(c, e);
    }
  }
  p.restore();
}

std::vector<WallShape> wallShapes(QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o) {
  std::vector<WallShape> out;
  if (f.walls.empty() || !(t.scale > 0)) return out;
  // Far enough along x to cross the whole view at any tilt and pan: the view's diagonal, in metres.
  const double reach = (size.width() + size.height()) / t.scale;
  const QPointF mid = t.toWorld(QPointF(size.width() / 2, size.height() / 2), size);
  const double x0 = mid.x() - reach, x1 = mid.x() + reach;
  const double thick = std::max(0.5 * f.radius, 6.0 * o.uiScale / t.scale);  // [m]
  for (const gran::WallParams& w : f.walls) {
    const double solid = w.z - w.normal * thick;  // the band lies on the side the flow is not on
    WallShape s;
    s.surface = QLineF(t.toScreen(x0, w.z, size), t.toScreen(x1, w.z, size));
    s.band << t.toScreen(x0, w.z, size) << t.toScreen(x1, w.z, size) << t.toScreen(x1, solid, size)
           << t.toScreen(x0, solid, size);
    out.push_back(s);
  }
  return out;
}

void paintWalls(QPainter& p, QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o) {
  const auto shapes = wallShapes(size, t, f, o);
  if (shapes.empty()) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  for (const WallShape& s : shapes) {
    p.setPen(Qt::NoPen);
    p.setBrush(toQColor(kBedFill));
    p.drawPolygon(s.band);
    p.setBrush(QBrush(toQColor(kBedLine), Qt::BDiagPattern));  // the drawing convention for a fixed surface
    p.drawPolygon(s.band);
    p.setPen(QPen(toQColor(kBedLine), std::max(1.5, 2.0 * o.uiScale)));
    p.drawLine(s.surface);
  }
  p.restore();
}

void paintSeams(QPainter& p, QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o) {
  const QRectF b = sceneBounds(f);
  QColor c = o.foreground;
  c.setAlphaF(0.45f);
  QPen pen(c, 1.2 * o.uiScale, Qt::DashLine);
  p.save();
  p.setPen(pen);
  const double pad = 0.15 * b.height();
  for (double x : {0.0, f.length})
    p.drawLine(t.toScreen(x, b.top() - pad, size), t.toScreen(x, b.bottom() + pad, size));
  p.restore();
}

namespace {

double niceLength(double target) {
  const double e = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= target) return m * e;
  return 10 * e;
}

QString num(double v) { return QString::number(v, 'g', 3); }

void plate(QPainter& p, const QRectF& r, const SceneOptions& o) { paintPlate(p, r, o); }

}  // namespace

void paintPlate(QPainter& p, const QRectF& r, const SceneOptions& o) {
  // Nearly opaque, with a thin outline in the text colour: on the light theme a plate of the (near-white)
  // background colour alone could not be told from the background, and the disks showing through it at
  // 0.78 made the text busy (issue 13, presentation mode).
  QColor bg = o.background;
  bg.setAlphaF(0.9f);
  QColor edge = o.foreground;
  edge.setAlphaF(0.35f);
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(edge, std::max(1.0, 1.0 * o.uiScale)));
  p.setBrush(bg);
  const double pad = 4 * o.uiScale;
  p.drawRoundedRect(r.adjusted(-pad, -pad, pad, pad), 3 * o.uiScale, 3 * o.uiScale);
  p.restore();
}

QString lengthLabel(double metres) {
  // Whole numbers as written ("1000 m", never "1e+03 m"); fractions with three significant digits.
  if (metres >= 1 && metres < 1e7 && std::abs(metres - std::round(metres)) < 1e-9 * metres)
    return QString::number(std::llround(metres)) + " m";
  return QString::number(metres, 'g', 3) + " m";
}

QStringList legendItems(const gran::Frame& f, const SceneOptions& o) {
  QStringList items{QString("t = %1 s").arg(QString::number(f.time, 'f', 3)), QString("step %1").arg(f.step),
                    QString("L = %1 (periodic)").arg(lengthLabel(std::round(f.length)))};
  if (o.ghosts) items << "faded: neighbouring periods";
  items << "bold: in a cluster";
  return items;
}

void paintOverlays(QPainter& p, QSizeF size, const ViewTransform& t, const Instances& inst, const gran::Frame& f,
                   const SceneOptions& o) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setPointSizeF(font.pointSizeF() * o.uiScale);
  p.setFont(font);
  const QFontMetricsF fm(font);
  const double m = 12 * o.uiScale;
  p.setPen(o.foreground);
  // Flow direction (top right): down-slope is -x, drawn with the current tilt.
  const QString flow = "flow (down-slope, \xe2\x88\x92x)";
  const double flowWidth = fm.horizontalAdvance(flow);
  {
    const QRectF label(size.width() - m - flowWidth, m, flowWidth, fm.height());
    const QPointF mid(size.width() - m - 30 * o.uiScale, m + fm.height() + 30 * o.uiScale);
    plate(p, label.united(QRectF(mid - QPointF(28, 28) * o.uiScale, mid + QPointF(28, 28) * o.uiScale)), o);
    p.drawText(QPointF(label.left(), m + fm.ascent()), flow);
    const QPointF c0 = t.toScreen(0, 0, size), c1 = t.toScreen(-1, 0, size);
    QPointF d = c1 - c0;
    const double n = std::hypot(d.x(), d.y());
    if (n > 0) {
      d /= n;
      const double len = 40 * o.uiScale;
      const QPointF start = mid - d * len / 2, end = mid + d * len / 2;  // centred, whatever the direction
      p.setPen(QPen(o.foreground, 2 * o.uiScale));
      p.drawLine(start, end);
      const QPointF nrm(-d.y(), d.x());
      QPolygonF head;
      head << end << end - d * 9 * o.uiScale + nrm * 5 * o.uiScale << end - d * 9 * o.uiScale - nrm * 5 * o.uiScale;
      p.setBrush(o.foreground);
      p.drawPolygon(head);
      p.setBrush(Qt::NoBrush);
    }
  }
  // Legend (top left): what bold and faded mean, so the picture explains itself. Its items wrap into lines
  // that end before the flow label.
  {
    const double room = std::max(120.0 * o.uiScale, size.width() - 3 * m - flowWidth);
    QStringList lines{QString()};
    for (const QString& item : legendItems(f, o)) {
      const QString joined = lines.back().isEmpty() ? item : lines.back() + "   " + item;
      if (lines.back().isEmpty() || fm.horizontalAdvance(joined) <= room)
        lines.back() = joined;
      else
        lines << item;
    }
    double w = 0;
    for (const auto& l : lines) w = std::max(w, fm.horizontalAdvance(l));
    plate(p, QRectF(m, m, w, fm.height() * double(lines.size())), o);
    p.setPen(o.foreground);
    for (int i = 0; i < int(lines.size()); ++i) p.drawText(QPointF(m, m + fm.ascent() + i * fm.height()), lines[i]);
  }
  // Scale bar (bottom left): a round length near 120 px, also given in particle radii.
  if (o.scaleBar && t.scale > 0) {
    const double len = niceLength(120.0 * o.uiScale / t.scale);
    const double px = len * t.scale;
    const QPointF a(m, size.height() - m), b(m + px, size.height() - m);
    QString label = lengthLabel(len);
    if (f.radius > 0) label += QString(" = %1 R").arg(num(len / f.radius));
    const QPointF at(m, size.height() - m - 9 * o.uiScale);
    plate(p,
          QRectF(m, at.y() - fm.ascent(), std::max(px, fm.horizontalAdvance(label)),
                 size.height() - m - at.y() + fm.ascent()),
          o);
    p.setPen(QPen(o.foreground, 2.5 * o.uiScale, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
    p.drawLine(a, a - QPointF(0, 6 * o.uiScale));
    p.drawLine(b, b - QPointF(0, 6 * o.uiScale));
    p.drawText(at, label);
  }
  // Colour bar (bottom right); its texts are right-aligned with it, so they never leave the view.
  if (o.colorBar && !inst.bar.label.empty()) {
    const double w = 180 * o.uiScale, h = 12 * o.uiScale;
    const QRectF r(size.width() - m - w, size.height() - m - h - fm.height(), w, h);
    const QString label = QString::fromStdString(inst.bar.label);
    const QString below = inst.bar.categorical ? QString("colours repeat every 7 clusters") : QString();
    const double textW = std::max({w, fm.horizontalAdvance(label), fm.horizontalAdvance(below)});
    plate(p,
          QRectF(r.right() - textW, r.top() - fm.height() - 4 * o.uiScale, textW, h + 2 * fm.height() + 6 * o.uiScale),
          o);
    if (inst.bar.categorical) {
      const int k = 7;
      for (int i = 0; i < k; ++i)
        p.fillRect(QRectF(r.left() + i * w / k, r.top(), w / k, h), toQColor(categoryColor(i)));
    } else {
      QLinearGradient g(r.topLeft(), r.topRight());
      for (int i = 0; i <= 10; ++i) g.setColorAt(i / 10.0, toQColor(mapColor(inst.bar.map, i / 10.0)));
      p.fillRect(r, g);
    }
    p.setPen(QPen(o.foreground, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    p.drawText(QPointF(r.right() - fm.horizontalAdvance(label), r.top() - 4 * o.uiScale), label);
    if (!inst.bar.categorical) {
      p.drawText(QPointF(r.left(), r.bottom() + fm.ascent() + 2), num(inst.bar.lo));
      const QString hi = num(inst.bar.hi);
      p.drawText(QPointF(r.right() - fm.horizontalAdvance(hi), r.bottom() + fm.ascent() + 2), hi);
    } else {
      p.drawText(QPointF(r.right() - fm.horizontalAdvance(below), r.bottom() + fm.ascent() + 2), below);
    }
  }
  p.restore();
}

void paintScene(QPainter& p, QSizeF size, const ViewTransform& t, const Instances& inst,
                const std::vector<DiskInstance>& bed, const gran::Frame& f, const SceneOptions& o) {
  p.fillRect(QRectF(QPointF(0, 0), size), o.background);
  p.setRenderHint(QPainter::Antialiasing);
  if (o.ghosts && f.length > 0) {
    for (double off : {-f.length, f.length}) {
      paintDisks(p, size, t, bed, off, kGhostAlpha);
      paintDisks(p, size, t, inst.disks, off, kGhostAlpha);
    }
  }
  paintDisks(p, size, t, bed, 0, 1.0);
  paintDisks(p, size, t, inst.disks, 0, 1.0);
  paintWalls(p, size, t, f, o);
  if (o.seams) paintSeams(p, size, t, f, o);
  paintOverlays(p, size, t, inst, f, o);
}

}  // namespace ui
