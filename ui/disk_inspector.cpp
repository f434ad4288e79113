// SPDX-License-Identifier: MIT
#include "disk_inspector.hpp"

#include <QCheckBox>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim_controller.hpp"
#include "view_transform.hpp"
#include "viewport_widget.hpp"

namespace ui {
namespace {

constexpr std::size_t kMaxTrace = 4000;  // points kept (the oldest go first)

QString num(double v, int prec = 4) { return QString::number(v, 'g', prec); }

}  // namespace

DiskInspector::DiskInspector(SimController* c, ViewportWidget* view, QWidget* parent)
    : QWidget(parent), m_controller(c), m_view(view) {
  auto* v = new QVBoxLayout(this);
  m_follow = new QCheckBox("Follow: trace its path", this);
  m_follow->setChecked(true);
  m_follow->setToolTip("Draw the path of the selected disk in the view (unwrapped across the periodic seam)");
  m_text = new QLabel(this);
  m_text->setWordWrap(true);
  m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_text->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  m_text->setText("Click a disk in the view to inspect it.");
  v->addWidget(m_follow);
  v->addWidget(m_text, 1);
  connect(m_follow, &QCheckBox::toggled, this, [this](bool on) {
    if (!on) m_trace.clear();
    m_view->update();
  });
  connect(&m_timer, &QTimer::timeout, this, &DiskInspector::refresh);
  m_timer.start(250);
}

void DiskInspector::setFollow(bool on) { m_follow->setChecked(on); }
bool DiskInspector::following() const { return m_follow->isChecked(); }
QString DiskInspector::text() const { return m_text->text(); }

int DiskInspector::pick(const gran::Frame& f, QPointF w) {
  int best = -1;
  double bestD2 = INFINITY;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    double dx = w.x() - f.x[i];
    if (f.length > 0) dx -= f.length * std::round(dx / f.length);
    const double dz = w.y() - f.z[i], d2 = dx * dx + dz * dz, r = f.r[i];
    if (d2 <= r * r && d2 < bestD2) {
      best = int(i);
      bestD2 = d2;
    }
  }
  return best;
}

void DiskInspector::select(int index) {
  m_index = index;
  m_trace.clear();
  m_unwrap = 0;
  m_lastSerial = 0;
  m_lastStep = -1;
  m_contacts.clear();
  m_contactsStep = -1;
  m_pending.reset();
  refresh();
  m_view->update();
  emit selectionChanged(index);
}

void DiskInspector::onFrame(const gran::Frame& f) {
  if (m_index < 0 || std::size_t(m_index) >= f.x.size()) return;
  if (f.serial == m_lastSerial) return;
  m_lastSerial = f.serial;
  // A step back (the timeline, a rollback) starts the trace again: it would not be a path otherwise.
  if (f.step < m_lastStep) {
    m_trace.clear();
    m_unwrap = 0;
  }
  m_lastStep = f.step;
  if (!following()) return;
  const double L = f.length;
  double x = f.x[std::size_t(m_index)] + m_unwrap;
  if (!m_trace.empty() && L > 0) {
    // Crossing the seam: keep the path continuous.
    const double jump = x - m_trace.back().x();
    if (jump > 0.5 * L) {
      m_unwrap -= L;
      x -= L;
    } else if (jump < -0.5 * L) {
      m_unwrap += L;
      x += L;
    }
  }
  m_trace.push_back({x, f.z[std::size_t(m_index)]});
  if (m_trace.size() > kMaxTrace)
    m_trace.erase(m_trace.begin(), m_trace.begin() + std::ptrdiff_t(m_trace.size() - kMaxTrace));
}

void DiskInspector::refresh() {
  auto f = m_view->shownFrame();
  if (!f || m_index < 0) {
    if (m_index < 0) m_text->setText("Click a disk in the view to inspect it.");
    return;
  }
  if (std::size_t(m_index) >= f->x.size()) {
    m_text->setText("The selected disk is not in this run.");
    return;
  }
  onFrame(*f);
  const auto i = std::size_t(m_index);
  const double vx = f->vx[i], vz = f->vz[i];
  int clusterSize = 0;
  const int cl = i < f->clusterId.size() ? f->clusterId[i] : -1;
  if (cl >= 0)
    for (const int c : f->clusterId) clusterSize += c == cl;
  QString t = QString("<b>Disk %1</b> of %2 (radius %3 m)<br>").arg(m_index).arg(f->x.size()).arg(num(f->r[i]));
  t += QString("t = %1 s, step %2%3<br>")
           .arg(f->time, 0, 'f', 3)
           .arg(f->step)
           .arg(m_view->pinned() ? " (timeline)" : "");
  t += QString("x = %1 m, z = %2 m<br>").arg(num(f->x[i], 6), num(f->z[i], 6));
  t += QString("v = (%1, %2) m/s, |v| = %3 m/s<br>").arg(num(vx), num(vz), num(std::hypot(vx, vz)));
  t += QString("\xcf\x89 = %1 rad/s<br>").arg(num(f->omega[i]));
  t += cl >= 0 ? QString("In cluster %1 (%2 disks)<br>").arg(cl).arg(clusterSize) : QString("In no cluster<br>");

  // Contacts come from the engine's live state: not available for a timeline frame.
  if (m_pending && m_pending->wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    try {
      Answer a = m_pending->get();
      m_contacts = std::move(a.contacts);
      m_bedDisks = a.bedDisks;
    } catch (const std::exception&) {
      m_contacts.clear();
    }
    m_pending.reset();
  }
  if (m_view->pinned()) {
    t += "<br><i>Contacts and forces: only for the live state (press Live on the timeline).</i>";
  } else {
    if (!m_pending && m_contactsStep != f->step) {
      const int index = m_index;
      m_pending = m_controller->call<Answer>([index](gran::Simulation& s) {
        return Answer{gran::contactsOf(s, index), s.bedDiskCount()};
      });
      m_contactsStep = f->step;
    }
    t += QString("<br><b>%1 contact%2</b> (overlap \xce\xbe, normal force F_N, shear force F_t):")
             .arg(m_contacts.size())
             .arg(m_contacts.size() == 1 ? "" : "s");
    t += "<table cellspacing=2>";
    double fx = 0, fz = 0;
    for (const auto& c : m_contacts) {
      t += QString("<tr><td>%1</td><td>\xce\xbe = %2 m</td><td>F_N = %3 N</td><td>F_t = %4 N</td></tr>")
               .arg(partnerName(c, m_bedDisks, *f), num(c.overlap, 3), num(c.fn, 3), num(c.ft, 3));
      fx += c.fx;
      fz += c.fz;
    }
    t += "</table>";
    if (!m_contacts.empty()) t += QString("Sum of contact forces: (%1, %2) N").arg(num(fx, 3), num(fz, 3));
  }
  m_text->setText(t);
  m_view->update();
}

QString DiskInspector::partnerName(const gran::DiskContact& c, int bedDisks, const gran::Frame& f) {
  if (c.wall) {  // a wall contact is `fixed` too (gran/core/inspect.hpp): test it first
    const bool known = c.other >= 0 && std::size_t(c.other) < f.walls.size();
    const QString side = known ? (f.walls[std::size_t(c.other)].normal > 0 ? " (floor)" : " (lid)") : QString();
    return QString("wall %1%2").arg(c.other).arg(side);
  }
  if (!c.fixed) return QString("disk %1").arg(c.other);
  if (c.other < bedDisks) return QString("bed disk %1").arg(c.other);
  return QString("obstacle %1").arg(c.other - bedDisks);
}

void DiskInspector::paint(QPainter& p, const ViewTransform& t, QSizeF size, const gran::Frame& f) const {
  if (m_index < 0 || std::size_t(m_index) >= f.x.size()) return;
  const auto i = std::size_t(m_index);
  p.setRenderHint(QPainter::Antialiasing);
  if (following() && m_trace.size() > 1) {
    // Shift the unwrapped path so that its newest point lies on the disk as drawn.
    const double shift = f.x[i] - m_trace.back().x();
    const double L = f.length > 0 ? f.length : 1;
    const double k = std::round(shift / L) * L;
    QPainterPath path;
    path.moveTo(t.toScreen(m_trace.front().x() + k, m_trace.front().y(), size));
    for (std::size_t j = 1; j < m_trace.size(); ++j) path.lineTo(t.toScreen(m_trace[j].x() + k, m_trace[j].y(), size));
    p.setPen(QPen(QColor(213, 94, 0, 200), 2.0));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
  }
  const QPointF c = t.toScreen(f.x[i], f.z[i], size);
  const double r = f.r[i] * t.scale;
  p.setPen(QPen(QColor(213, 94, 0), 2.5));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, r + 3, r + 3);
}

}  // namespace ui
