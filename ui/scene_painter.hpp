// SPDX-License-Identifier: MIT
// QPainter renderer of the same instance data the GL viewport draws: used for PNG snapshots at any
// resolution (beyond screen size) and for the overlays (scale bar, colour bar, flow arrow, seam labels)
// that the viewport paints on top of its GL scene.
#pragma once

#include <QColor>
#include <QLineF>
#include <QPainter>
#include <QPolygonF>
#include <QRectF>
#include <QSizeF>
#include <QStringList>

#include <vector>

#include "frame_to_instances.hpp"
#include "view_transform.hpp"

namespace ui {

struct SceneOptions {
  bool ghosts = true;  ///< faded copies of the neighbouring periods (wrap-around is visible)
  bool seams = true;   ///< dashed lines at x = 0 and x = L, the periodic seams
  bool scaleBar = true;
  bool colorBar = true;
  QColor background = QColor(0xfb, 0xfb, 0xf8);
  QColor foreground = QColor(0x20, 0x20, 0x20);  ///< text, seams, scale bar
  double uiScale = 1.0;                          ///< text and line size factor (presentation mode, large exports)
};

/// The plate behind an overlay text (r: the text's rectangle; the plate is a little larger): the background
/// colour at 0.9 opacity with a thin outline, readable over disks in either theme.
void paintPlate(QPainter& p, const QRectF& r, const SceneOptions& o);

/// Opacity of the ghost copies of the neighbouring periods.
constexpr double kGhostAlpha = 0.28;

/// World rectangle to fit: one period [0, L] in x, bed bottom to the highest disk in z [m], walls included.
QRectF sceneBounds(const gran::Frame& f);

/// Disks shifted by offsetX [m] (ghost periods), with an opacity.
void paintDisks(QPainter& p, QSizeF size, const ViewTransform& t, const std::vector<DiskInstance>& disks,
                double offsetX, double opacity);
/// A flat wall (scenario version 2) on screen: its surface line across the whole view and a band on its solid
/// side (below a floor, above a lid), 0.5 R thick but at least 6 px, so a wall reads as solid ground as the bed
/// does. Walls are infinite lines: they run through the ghost periods too.
struct WallShape {
  QLineF surface;  ///< screen [px]
  QPolygonF band;  ///< screen [px]
};
std::vector<WallShape> wallShapes(QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o);
/// Draws the walls: the band in the bed's colour, hatched, and the surface line in the bed's outline colour.
void paintWalls(QPainter& p, QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o);
/// Seam lines at x = 0 and x = L.
void paintSeams(QPainter& p, QSizeF size, const ViewTransform& t, const gran::Frame& f, const SceneOptions& o);
/// "1000 m", "0.05 m": the scale bar's and the legend's lengths.
QString lengthLabel(double metres);
/// The legend's items: time, step, L, and what faded (only with ghosts on) and bold mean.
QStringList legendItems(const gran::Frame& f, const SceneOptions& o);
/// Scale bar, colour bar, flow-direction arrow and the legend (wrapped to end before the flow label), each
/// on a translucent plate of the background colour.
void paintOverlays(QPainter& p, QSizeF size, const ViewTransform& t, const Instances& inst, const gran::Frame& f,
                   const SceneOptions& o);
/// Everything: background, ghosts, bed, disks, walls, seams, overlays.
void paintScene(QPainter& p, QSizeF size, const ViewTransform& t, const Instances& inst,
                const std::vector<DiskInstance>& bed, const gran::Frame& f, const SceneOptions& o);

QColor toQColor(std::uint32_t rgba8);

}  // namespace ui
