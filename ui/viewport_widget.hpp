// SPDX-License-Identifier: MIT
// The live view: pulls the latest frame from the controller on its own 60 Hz timer (never pushed by the
// sim thread), re-uploads disks only when the frame serial changed and the bed only when bedVersion
// changed, draws with DiskRenderer and paints the overlays with QPainter. Pan (drag), zoom (wheel, +/-),
// fit (double-click, F). All sizes honour devicePixelRatio.
#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QOpenGLWidget>
#include <QTimer>

#include <memory>

#include "ui/disk_renderer.hpp"
#include "ui/frame_to_instances.hpp"
#include "ui/scene_painter.hpp"
#include "ui/view_transform.hpp"

namespace ui {

class SimController;

class ViewportWidget : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit ViewportWidget(SimController* controller, QWidget* parent = nullptr);
  ~ViewportWidget() override;

  const ViewStyle& viewStyle() const { return m_style; }
  void setViewStyle(const ViewStyle& s);
  bool tilted() const { return m_tilted; }
  void setTilted(bool on);
  const SceneOptions& sceneOptions() const { return m_options; }
  void setSceneOptions(const SceneOptions& o);
  /// The transform the screen currently uses (tilt follows the frame's angle when tilted).
  ViewTransform transform() const;
  double framesPerSecond() const { return m_fps; }
  /// Frames with new content painted since start (benchmarks).
  int framesPainted() const { return m_framesPainted; }
  std::shared_ptr<const gran::Frame> shownFrame() const { return m_frame; }
  /// False if the GL shaders could not be built (the view then falls back to QPainter).
  bool glReady() const { return m_renderer.isInitialized(); }

public slots:
  void fitToView();
  void zoomIn() { zoomBy(1.25); }
  void zoomOut() { zoomBy(0.8); }

signals:
  void frameShown();

protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

private:
  void poll();
  void cleanup();
  void zoomBy(double f);
  double currentTilt() const;

  SimController* m_controller;
  QTimer m_timer;
  DiskRenderer m_renderer;
  std::shared_ptr<const gran::Frame> m_frame;
  Instances m_instances;
  std::vector<DiskInstance> m_bed;
  std::uint64_t m_uploadedSerial = 0;
  std::int64_t m_uploadedBed = -1;
  bool m_styleDirty = true;
  bool m_glFailed = false;
  ViewStyle m_style;
  SceneOptions m_options;
  bool m_tilted = false;
  ViewTransform m_view;   // tilt is filled in at paint time
  bool m_autoFit = true;  // until the user pans or zooms, follow the pile
  QPoint m_lastMouse;
  bool m_dragging = false;
  QImage m_overlay;  // scale bar, colour bar, legend (raster-painted, see paintGL)
  ViewTransform m_overlayView;
  std::uint64_t m_overlaySerial = 0;
  bool m_overlayDirty = true;
  QElapsedTimer m_overlayClock;
  QElapsedTimer m_fpsClock;
  int m_fpsCount = 0;
  int m_framesPainted = 0;
  double m_fps = 0;
};

}  // namespace ui
