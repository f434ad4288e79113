// SPDX-License-Identifier: MIT
// World [m] <-> screen [logical px] mapping shared by the GL viewport and the offscreen exporters, so a
// PNG/SVG shows exactly what the screen shows. screen = centre + S * Rot(tilt) * (p - c), y flipped.
// tilt = the chute angle when the view is "tilted" (gravity points straight down on screen, the flow runs
// down to the left as in the paper's set-up figure), 0 when aligned with the bed.
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QRectF>
#include <QSizeF>

namespace ui {

struct ViewTransform {
  double cx = 0, cz = 0;  ///< world point at the screen centre [m]
  double scale = 1;       ///< logical pixels per metre
  double tilt = 0;        ///< rotation of the world on screen [rad], counter-clockwise

  QPointF toScreen(double x, double z, QSizeF size) const;
  QPointF toWorld(QPointF screen, QSizeF size) const;
  /// Column-major clip-space matrix for GL (z ignored).
  QMatrix4x4 clipMatrix(QSizeF size) const;
  /// Zooms by `factor` keeping the world point under `screen` fixed.
  void zoomAt(QPointF screen, QSizeF size, double factor);
  void panBy(QPointF screenDelta);
  /// Fits the world rectangle (x0..x1, z0..z1) into `size` with a margin fraction, at the current tilt.
  static ViewTransform fit(const QRectF& world, QSizeF size, double tilt, double margin = 0.06);
};

}  // namespace ui
