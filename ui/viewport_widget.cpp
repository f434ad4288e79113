// SPDX-License-Identifier: MIT
#include "viewport_widget.hpp"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QVBoxLayout>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <array>
#include <chrono>
#include <cmath>

#include "disk_inspector.hpp"
#include "sim_controller.hpp"

namespace ui {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

class ViewportWidget::Surface : public QOpenGLWindow {
public:
  explicit Surface(ViewportWidget* v) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), m_v(v) {
    // Keyboard focus stays with the widgets, so the main window's shortcuts keep working over the view.
    setFlag(Qt::WindowDoesNotAcceptFocus);
  }

protected:
  void initializeGL() override { m_v->initializeGL(); }
  void resizeGL(int w, int h) override { m_v->resizeGL(w, h); }
  void paintGL() override { m_v->paintGL(); }
  void mousePressEvent(QMouseEvent* e) override { m_v->mousePressEvent(e); }
  void mouseMoveEvent(QMouseEvent* e) override { m_v->mouseMoveEvent(e); }
  void mouseReleaseEvent(QMouseEvent* e) override { m_v->mouseReleaseEvent(e); }
  void mouseDoubleClickEvent(QMouseEvent* e) override { m_v->mouseDoubleClickEvent(e); }
  void wheelEvent(QWheelEvent* e) override { m_v->wheelEvent(e); }

private:
  ViewportWidget* m_v;
};

ViewportWidget::ViewportWidget(SimController* controller, QWidget* parent) : QWidget(parent), m_controller(controller) {
  m_surface = new Surface(this);
  QSurfaceFormat fmt = m_surface->format();
  fmt.setVersion(3, 3);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSamples(0);  // edges are antialiased in the fragment shader
  m_surface->setFormat(fmt);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  QWidget* container = QWidget::createWindowContainer(m_surface, this);
  container->setFocusPolicy(Qt::NoFocus);
  container->setToolTip(
      "Drag a disk to pull it on a spring; drag empty space to pan; wheel to zoom; double-click to fit; click a disk "
      "to "
      "inspect it; Shift+click to place an obstacle (on an obstacle: remove it)");
  layout->addWidget(container);
  setMinimumSize(320, 200);
  setFocusPolicy(Qt::StrongFocus);
  setAccessibleName("Chute view");
  setToolTip(
      "Drag a disk to pull it on a spring; drag empty space to pan; wheel to zoom; double-click to fit; click a disk "
      "to "
      "inspect it; Shift+click to place an obstacle (on an obstacle: remove it)");
  connect(&m_timer, &QTimer::timeout, this, &ViewportWidget::poll);
  // Poll well above the display rate: the simulation thread publishes the next frame only once this one is
  // taken (frame_pacing.hpp), so a 16 ms coarse poll beside its 16 ms frame clock left up to a period
  // between publish and take, and gave 52-55 frames/s at N = 400. A poll is a mutex and a compare.
  m_timer.setTimerType(Qt::PreciseTimer);
  m_timer.start(4);
  m_fpsClock.start();
  m_overlayClock.start();
}

ViewportWidget::~ViewportWidget() {
  cleanup();
  // The GL window and its context are children of the window container, which ~QWidget deletes after this
  // destructor: the context's aboutToBeDestroyed must not call cleanup() on the half-destroyed object.
  if (QOpenGLContext* c = m_surface->context()) disconnect(c, nullptr, this, nullptr);
}

void ViewportWidget::cleanup() {
  if (!m_renderer.isInitialized() || !m_surface->context()) return;
  m_surface->makeCurrent();
  m_renderer.release();
  m_surface->doneCurrent();
}

void ViewportWidget::update() {
  m_surface->update();
  QWidget::update();
}

QWindow* ViewportWidget::surfaceWindow() const { return m_surface; }

QImage ViewportWidget::grabFramebuffer() {
  if (!m_surface->isValid()) return {};
  // After a swap the back buffer's contents are undefined: draw the current picture once more, read it.
  m_surface->makeCurrent();
  paintGL();
  QImage img = m_surface->grabFramebuffer();
  m_surface->doneCurrent();
  return img;
}

void ViewportWidget::pinFrame(std::shared_ptr<const gran::Frame> f) {
  m_pinned = bool(f);
  if (f) {
    m_frame = std::move(f);
    m_uploadedBed = -1;  // frames of another branch of the run may share a bedVersion with a different bed
    m_overlayDirty = true;
    update();
  } else {
    poll();
  }
}

void ViewportWidget::setViewStyle(const ViewStyle& s) {
  m_style = s;
  m_overlayDirty = true;
  m_styleDirty = true;
  update();
}

void ViewportWidget::setDetailMode(DetailMode m) {
  m_detailMode = m;
  update();
}

void ViewportWidget::setTilted(bool on) {
  m_tilted = on;
  fitToView();
}

void ViewportWidget::setSceneOptions(const SceneOptions& o) {
  m_options = o;
  m_overlayDirty = true;
  m_cullDirty = true;  // ghosts and the background are part of the culled lists and of the dots image
  update();
}

double ViewportWidget::currentTilt() const { return (m_tilted && m_frame) ? m_frame->angle : 0.0; }

ViewTransform ViewportWidget::transform() const {
  ViewTransform t = m_view;
  t.tilt = currentTilt();
  return t;
}

QRectF ViewportWidget::frameBounds() {
  // Once per frame: at N = 1,000,000 a pass over the disks, wanted by the fit (every new frame while the view
  // follows the pile) and by the seams (every paint).
  if (m_frame.get() != m_boundsFrame || m_frame->serial != m_boundsSerial) {
    m_bounds = sceneBounds(*m_frame);
    m_boundsFrame = m_frame.get();
    m_boundsSerial = m_frame->serial;
  }
  return m_bounds;
}

void ViewportWidget::fitToView() {
  m_autoFit = true;
  if (m_frame) m_view = ViewTransform::fit(frameBounds(), size(), currentTilt());
  update();
}

void ViewportWidget::zoomBy(double f) {
  m_autoFit = false;
  m_view.tilt = currentTilt();
  m_view.zoomAt(QPointF(width() / 2.0, height() / 2.0), size(), f);
  update();
}

void ViewportWidget::poll() {
  // Frames per second shown = frames actually painted with new content, over the last second.
  if (m_fpsClock.elapsed() >= 1000) {
    m_fps = m_fpsCount * 1000.0 / double(m_fpsClock.restart());
    m_fpsCount = 0;
  }
  if (m_pinned) return;
  // Looked at, not taken: the sim thread builds the next frame once this one is drawn (paintGL), so no
  // frame is replaced while its update request waits (frame_pacing.hpp, FrameMailbox::markShown).
  auto f = m_controller->latestFrame();
  if (!f || (m_frame && f->serial == m_frame->serial)) return;
  const bool first = !m_frame || f->length != m_frame->length || f->step < m_frame->step;
  // Going back in time (a new run, a timeline frame before): its bed may differ under the same bedVersion.
  if (first || f->step < m_frame->step) m_uploadedBed = -1;
  m_frame = std::move(f);
  if (first || m_autoFit) {
    // Follow the pile while the user has not taken over; grow-only, so a bouncing grain doesn't jitter it.
    const ViewTransform fit = ViewTransform::fit(frameBounds(), size(), currentTilt());
    if (first || fit.scale < m_view.scale * 0.999 || std::abs(fit.tilt - m_view.tilt) > 1e-9) m_view = fit;
  }
  update();
}

void ViewportWidget::initializeGL() {
  connect(m_surface->context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::cleanup,
          Qt::UniqueConnection);
  m_glFailed = !m_renderer.initialize();
  if (m_glFailed) qWarning("chute: GL shaders failed, drawing with QPainter: %s", qPrintable(m_renderer.log()));
  m_uploadedSerial = 0;
  m_uploadedBed = -1;
  m_styleDirty = true;
  m_cullDirty = true;
}

void ViewportWidget::resizeGL(int, int) {
  if (m_autoFit && m_frame) m_view = ViewTransform::fit(frameBounds(), size(), currentTilt());
}

void ViewportWidget::paintGL() {
  using Clock = std::chrono::steady_clock;
  const auto paintStart = Clock::now();
  ++m_timings.paints;
  const QSizeF sz = size();
  const ViewTransform t = transform();
  const float mpp = float(1.0 / (t.scale * devicePixelRatioF()));
  // Level of detail from the nominal radius on screen; the user's stick setting is already in the instances.
  const DiskDetail detail = m_frame ? diskDetail(m_detailMode, m_frame->radius / double(mpp)) : DiskDetail::Full;
  // The dots are drawn from the frame's arrays (drawFrameDots): their instances are built only if something
  // else draws them (the GL disks when zoomed in, the QPainter fallback).
  const bool dots = detail == DiskDetail::Dots && !m_glFailed;
  if (m_frame && (m_frame->serial != m_uploadedSerial || m_styleDirty)) {
    const auto t0 = Clock::now();
    if (dots) {
      const ColourScales c = colourScales(*m_frame, m_style, false);  // what the colours and the bar need
      m_instances.serial = m_frame->serial;
      m_instances.maxSpeed = c.maxSpeed;
      m_instances.maxSpin = c.maxSpin;
      m_instances.bar = colourBar(m_style, c);
      m_instancesBuilt = false;
    } else {
      frameToInstances(*m_frame, m_style, m_instances);
      m_instancesBuilt = true;
    }
    m_timings.instances += secondsSince(t0);
    m_cullDirty = true;
    ++m_timings.newFrames;
    m_uploadedSerial = m_frame->serial;
    m_styleDirty = false;
    ++m_fpsCount;
    ++m_framesPainted;
    if (!m_pinned) m_controller->frameShown(m_frame->serial);
    emit frameShown();
  }
  if (m_frame && !dots && !m_instancesBuilt) {  // zoomed in on a frame drawn as dots so far
    const auto t0 = Clock::now();
    frameToInstances(*m_frame, m_style, m_instances);
    m_instancesBuilt = true;
    m_cullDirty = true;
    m_timings.instances += secondsSince(t0);
  }
  if (m_frame && m_frame->bedVersion != m_uploadedBed) {
    m_bed = bedToInstances(*m_frame);
    if (!m_glFailed) m_renderer.upload(DiskRenderer::Bed, m_bed);
    m_uploadedBed = m_frame->bedVersion;
    m_cullDirty = true;
  }

  if (m_glFailed || !m_frame) {
    // Same raster detour as the overlays (see below).
    QImage img((sz * devicePixelRatioF()).toSize(), QImage::Format_ARGB32_Premultiplied);
    img.setDevicePixelRatio(devicePixelRatioF());
    {
      QPainter ip(&img);
      if (m_frame) {
        paintScene(ip, sz, t, m_instances, m_bed, *m_frame, m_options);
      } else {
        ip.fillRect(QRectF(QPointF(0, 0), sz), m_options.background);
        ip.setPen(m_options.foreground);
        ip.drawText(QRectF(QPointF(0, 0), sz), Qt::AlignCenter, "Building the simulation\xe2\x80\xa6");
      }
    }
    QPainter p(m_surface);
    p.drawImage(QPointF(0, 0), img);
    m_timings.paint += secondsSince(paintStart);
    return;
  }

  const auto drawStart = Clock::now();
  const QColor bg = m_options.background;
  QOpenGLFunctions* gl = m_surface->context()->functions();
  gl->glClearColor(bg.redF(), bg.greenF(), bg.blueF(), 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glEnable(GL_BLEND);
  // Colour blends normally; destination alpha stays 1 so the composited widget is opaque (faint ghosts
  // would otherwise punch translucent holes that the compositor shows as dark).
  gl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const QMatrix4x4 clip = t.clipMatrix(sz);
  const float L = float(m_frame->length);
  m_lastDetail = detail;
  // The world rectangle in view (axis-aligned around the possibly tilted screen).
  double v0 = 0, v1 = 0, w0 = 0, w1 = 0;
  {
    const QPointF c[4] = {t.toWorld({0, 0}, sz), t.toWorld({sz.width(), 0}, sz), t.toWorld({0, sz.height()}, sz),
                          t.toWorld({sz.width(), sz.height()}, sz)};
    v0 = v1 = c[0].x();
    w0 = w1 = c[0].y();
    for (const QPointF& q : c) {
      v0 = std::min(v0, q.x());
      v1 = std::max(v1, q.x());
      w0 = std::min(w0, q.y());
      w1 = std::max(w1, q.y());
    }
  }
  const double margin = 2.0 * m_frame->radius;
  const std::vector<float> bedOffsets = visiblePeriodOffsets(v0, v1, -margin, L + margin, L, m_options.ghosts);
  // Only the disks in view (and the ghosts' seam strips) are drawn, culled again when the frame or the view
  // changes; an unchanged picture uploads nothing. Dots are drawn on the CPU into an image instead.
  const qreal dprDraw = devicePixelRatioF();
  const QSize pxDraw = (sz * dprDraw).toSize();
  const std::array<double, 8> cullKey{
      t.cx, t.cz, t.scale, t.tilt, sz.width(), sz.height(), m_options.ghosts ? 1.0 : 0.0, dots ? 1.0 : 0.0};
  if (m_cullDirty || cullKey != m_cullKey) {
    auto t0 = Clock::now();
    if (dots) {
      // One pass from the frame's arrays to the image (the ghosts of the seam strips first, then the bed, then
      // the disks; off-image disks skipped): no instances, no copy of the disks in view.
      if (m_dots.size() != pxDraw) m_dots = QImage(pxDraw, QImage::Format_RGBA8888_Premultiplied);
      DotsScene scene;
      scene.v0x = v0;
      scene.v1x = v1;
      scene.v0z = w0;
      scene.v1z = w1;
      scene.ghosts = m_options.ghosts;
      scene.bedOffsets = bedOffsets;
      scene.ghostAlpha = float(kGhostAlpha);
      scene.background = bg;
      drawFrameDots(m_dots, *m_frame, m_bed, m_style, {m_instances.maxSpeed, m_instances.maxSpin}, t, dprDraw, scene,
                    m_dotsScratch);
    } else {
      cullToView(m_instances.disks, v0, v1, w0, w1, L, m_options.ghosts, m_visible, m_ghostVisible);
    }
    m_timings.instances += secondsSince(t0);
    if (!dots) {
      t0 = Clock::now();
      m_renderer.upload(DiskRenderer::Mobile, m_visible);
      m_renderer.upload(DiskRenderer::Ghost, m_ghostVisible);
      m_timings.upload += secondsSince(t0);
    }
    m_cullKey = cullKey;
    m_cullDirty = false;
  }
  if (dots) {
    // One opaque image for the whole view (the picture is a few pixels per disk; see rasterizeDots).
    const auto t0 = Clock::now();
    QPainter dp(m_surface);
    dp.drawImage(QRectF(QPointF(0, 0), sz), m_dots);
    dp.end();
    m_timings.upload += secondsSince(t0);
  } else {
    const DiskDetail bedDetail = DiskDetail::NoSticks;
    for (const float off : bedOffsets)
      if (off != 0.f) m_renderer.draw(DiskRenderer::Bed, clip, mpp, off, float(kGhostAlpha), bedDetail);
    m_renderer.draw(DiskRenderer::Ghost, clip, mpp, 0.f, float(kGhostAlpha), detail);
    m_renderer.draw(DiskRenderer::Bed, clip, mpp, 0.f, 1.f, bedDetail);
    m_renderer.draw(DiskRenderer::Mobile, clip, mpp, 0.f, 1.f, detail);
  }
  gl->glDisable(GL_BLEND);

  // Seams in GL, exact for every frame.
  if (m_options.seams && L > 0) {
    const QRectF b = frameBounds();
    const double pad = 0.15 * b.height();
    const float z0 = float(b.top() - pad), z1 = float(b.bottom() + pad);
    QColor c = m_options.foreground;
    c.setAlphaF(0.45f);
    gl->glEnable(GL_BLEND);
    gl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    m_renderer.drawLines({0.f, z0, 0.f, z1, L, z0, L, z1}, clip, c);
    gl->glDisable(GL_BLEND);
  }

  // Overlays are painted with the raster engine into an image, then drawn as one texture. Text drawn
  // straight onto the GL surface would put GL glyph caches into font engines shared with Qt Charts, which
  // Qt 6.4 destroys after the GL context at exit (crash in QOpenGLTextureGlyphCache). The image is redrawn
  // at most ~10 times a second (or when the view changes): an unchanged QImage keeps its cached texture,
  // so most frames upload nothing.
  if (m_finishEachFrame) gl->glFinish();
  m_timings.draw += secondsSince(drawStart);
  const auto overlayStart = Clock::now();
  const qreal dpr = devicePixelRatioF();
  const QSize px = (sz * dpr).toSize();
  const bool viewChanged = t.cx != m_overlayView.cx || t.cz != m_overlayView.cz || t.scale != m_overlayView.scale ||
                           t.tilt != m_overlayView.tilt;
  if (m_overlay.size() != px || viewChanged || m_overlayDirty ||
      (m_frame->serial != m_overlaySerial && m_overlayClock.elapsed() >= 100)) {
    if (m_overlay.size() != px) m_overlay = QImage(px, QImage::Format_RGBA8888_Premultiplied);
    m_overlay.setDevicePixelRatio(dpr);
    m_overlay.fill(Qt::transparent);
    {
      QPainter op(&m_overlay);
      op.setRenderHint(QPainter::Antialiasing);
      // Flat walls (scenario version 2) are drawn here, with the same code as the exports (paintScene): they
      // change only with the view, and a wall's band lies where no disk is.
      paintWalls(op, sz, t, *m_frame, m_options);
      paintOverlays(op, sz, t, m_instances, *m_frame, m_options);
    }
    m_overlayBands = opaqueRowBands(m_overlay);
    m_overlayView = t;
    m_overlaySerial = m_frame->serial;
    m_overlayDirty = false;
    m_overlayClock.restart();
  }
  QPainter p(m_surface);
  // Only the strips with something on them: the rest of the image is transparent.
  for (const auto& [y0, y1] : m_overlayBands) {
    const QRect src(0, y0, m_overlay.width(), y1 - y0);
    p.drawImage(QRectF(0, y0 / dpr, m_overlay.width() / dpr, (y1 - y0) / dpr), m_overlay, src);
  }
  if (m_annotation) m_annotation(p, t, sz, *m_frame);
  p.end();
  if (m_finishEachFrame) gl->glFinish();
  m_timings.overlay += secondsSince(overlayStart);
  m_timings.paint += secondsSince(paintStart);
}

void ViewportWidget::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);  // a click on the view takes the keyboard back from a field
  if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
    m_dragging = true;
    m_lastMouse = e->position().toPoint();
    m_pressOnDisk = false;
    if (e->button() == Qt::LeftButton) {
      m_pressAt = m_lastMouse;
      const auto f = shownFrame();
      m_pressOnDisk = !(e->modifiers() & Qt::ShiftModifier) && f &&
                      DiskInspector::pick(*f, transform().toWorld(e->position(), size())) >= 0;
    }
    m_surface->setCursor(m_pressOnDisk ? Qt::PointingHandCursor : Qt::ClosedHandCursor);
  }
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* e) {
  if (!m_dragging) return;
  const QPoint p = e->position().toPoint();
  if (m_pressOnDisk) {
    if (!m_diskDragging && (p - m_pressAt).manhattanLength() >= 4) {
      m_diskDragging = true;
      emit diskDragStarted(transform().toWorld(QPointF(m_pressAt), size()));
    }
    if (m_diskDragging) emit diskDragMoved(transform().toWorld(e->position(), size()));
    update();  // the spring's line follows the pointer, also while paused
    return;
  }
  m_autoFit = false;
  m_view.tilt = currentTilt();
  m_view.panBy(QPointF(p - m_lastMouse));
  m_lastMouse = p;
  update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (m_diskDragging) {
    m_diskDragging = false;
    emit diskDragEnded();
  } else if (e->button() == Qt::LeftButton && m_dragging &&
             (e->position().toPoint() - m_pressAt).manhattanLength() < 4) {
    const QPointF w = transform().toWorld(e->position(), size());
    if (e->modifiers() & Qt::ShiftModifier)
      emit obstacleClicked(w);
    else
      emit worldClicked(w);
  }
  m_pressOnDisk = false;
  m_dragging = false;
  m_surface->unsetCursor();
}

void ViewportWidget::mouseDoubleClickEvent(QMouseEvent*) { fitToView(); }

void ViewportWidget::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps == 0) return;
  m_autoFit = false;
  m_view.tilt = currentTilt();
  m_view.zoomAt(e->position(), size(), std::pow(1.15, steps));
  update();
}

}  // namespace ui
