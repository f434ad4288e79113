// SPDX-License-Identifier: MIT
// The live view: takes the latest frame from the controller on its own 60 Hz timer (never pushed by the
// sim thread), culls the disks to the view and uploads them only when the frame or the view changed (the
// bed only when bedVersion changed), draws with DiskRenderer (or, for sub-pixel disks, as CPU dots) and
// paints the overlays with QPainter. Pan (drag), zoom (wheel, +/-),
// fit (double-click, F). All sizes honour devicePixelRatio.
#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>
#include <QTimer>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "disk_renderer.hpp"
#include "frame_to_instances.hpp"
#include "level_of_detail.hpp"
#include "scene_painter.hpp"
#include "view_transform.hpp"

namespace ui {

class SimController;

/// A QWidget holding the GL view as a QOpenGLWindow in a window container: only the view is presented on
/// each frame. (A QOpenGLWidget makes Qt compose the whole main window through GL on every frame: 30 ms of
/// CPU per frame at 1600x1000 in llvmpipe with nothing drawn, tests/bench/gl_composition_probe.)
class ViewportWidget : public QWidget {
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
  /// Shows this frame (one of the timeline's) instead of the live ones; nullptr: live again.
  void pinFrame(std::shared_ptr<const gran::Frame> f);
  bool pinned() const { return m_pinned; }
  /// Extra drawing on top of the view every frame (the inspector's ring and trace). Shapes only: no text
  /// (see the overlay comment in paintGL).
  using Annotation = std::function<void(QPainter&, const ViewTransform&, QSizeF, const gran::Frame&)>;
  void setAnnotation(Annotation fn) {
    m_annotation = std::move(fn);
    update();
  }
  /// Schedules a repaint of the GL view (hides QWidget::update()).
  void update();
  /// The view as drawn now (paints it once into the back buffer and reads it back).
  QImage grabFramebuffer();
  /// The GL window that receives the mouse (tests drive it with QTest).
  QWindow* surfaceWindow() const;
  /// False if the GL shaders could not be built (the view then falls back to QPainter).
  bool glReady() const { return m_renderer.isInitialized(); }
  DetailMode detailMode() const { return m_detailMode; }
  void setDetailMode(DetailMode m);
  /// What the last painted frame drew for the mobile disks (automatic level of detail).
  DiskDetail lastDetail() const { return m_lastDetail; }
  /// Instance uploads of the mobile disks and of the bed so far (tests).
  int mobileUploads() const { return m_renderer.uploads(DiskRenderer::Mobile); }
  int bedUploads() const { return m_renderer.uploads(DiskRenderer::Bed); }

  /// GUI-thread time per painted frame, summed (benchmarks; --measure).
  struct Timings {
    int paints = 0;        ///< paintGL calls
    int newFrames = 0;     ///< ... with a new frame
    double instances = 0;  ///< frameToInstances and the culling to the view (cullToView), or the dots [s]
    double upload = 0;     ///< instance uploads [s]
    double draw = 0;       ///< GL draw calls (with glFinish when finishEachFrame: the rasterisation too) [s]
    double overlay = 0;    ///< overlay image and its draw [s]
    double paint = 0;      ///< whole paintGL [s]
  };
  const Timings& timings() const { return m_timings; }
  /// Benchmarks: glFinish() after the draw calls, so Timings::draw includes the software rasteriser's work.
  void setFinishEachFrame(bool on) { m_finishEachFrame = on; }

public slots:
  void fitToView();
  void zoomIn() { zoomBy(1.25); }
  void zoomOut() { zoomBy(0.8); }

signals:
  void frameShown();
  /// A left click without a drag, at this world point [m] (the inspector picks the disk there).
  void worldClicked(QPointF world);
  /// Shift + left click at this world point [m]: place or remove an obstacle there.
  void obstacleClicked(QPointF world);
  /// A left drag that began on a mobile disk of the shown frame: the spring drag (drag_spring.hpp). Started
  /// once the pointer has moved a few pixels (a click stays a click), at the press point; then each move; then
  /// the release. A drag from empty space pans the view instead.
  void diskDragStarted(QPointF world);
  void diskDragMoved(QPointF world);
  void diskDragEnded();

protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

private:
  class Surface;  // the QOpenGLWindow: forwards GL callbacks and mouse events here
  void initializeGL();
  void paintGL();
  void resizeGL(int w, int h);
  void poll();
  void cleanup();
  void zoomBy(double f);
  double currentTilt() const;
  /// sceneBounds() of the shown frame, worked out once per frame.
  QRectF frameBounds();

  SimController* m_controller;
  Surface* m_surface = nullptr;  // owned by its window container (a child widget)
  QTimer m_timer;
  DiskRenderer m_renderer;
  std::shared_ptr<const gran::Frame> m_frame;
  Instances m_instances;  // serial, scales and colour bar of the shown frame; its disks only if m_instancesBuilt
  bool m_instancesBuilt = false;  // m_instances.disks holds the shown frame's disks (the dots level skips them)
  QRectF m_bounds;                // frameBounds() of ...
  const gran::Frame* m_boundsFrame = nullptr;
  std::uint64_t m_boundsSerial = 0;  // ... this frame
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
  bool m_pressOnDisk = false;   // the left press hit a mobile disk: a drag pulls it instead of panning
  bool m_diskDragging = false;  // diskDragStarted was emitted
  QImage m_overlay;             // scale bar, colour bar, legend (raster-painted, see paintGL)
  std::vector<std::pair<int, int>> m_overlayBands;  // its rows with something drawn [device px]
  ViewTransform m_overlayView;
  std::uint64_t m_overlaySerial = 0;
  bool m_overlayDirty = true;
  QElapsedTimer m_overlayClock;
  QElapsedTimer m_fpsClock;
  int m_fpsCount = 0;
  int m_framesPainted = 0;
  double m_fps = 0;
  DetailMode m_detailMode = DetailMode::Automatic;
  DiskDetail m_lastDetail = DiskDetail::Full;
  Timings m_timings;
  std::vector<DiskInstance> m_visible, m_ghostVisible;  // what was uploaded: the disks in view (cullToView)
  std::array<double, 8> m_cullKey{};                    // the view they were culled for
  QImage m_dots;                                        // the "dots" level of detail, drawn on the CPU
  FrameDotsScratch m_dotsScratch;                       // drawFrameDots' lists, kept between frames
  bool m_cullDirty = true;
  bool m_finishEachFrame = false;
  bool m_pinned = false;  // showing a timeline frame (pinFrame)
  Annotation m_annotation;
  QPoint m_pressAt;  // where the left button went down (a click, not a drag, if released close by)
};

}  // namespace ui
