// SPDX-License-Identifier: MIT
#include "timeline_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionSlider>

#include <algorithm>

#include "sim_controller.hpp"
#include "viewport_widget.hpp"

namespace ui {

TimelineSlider::TimelineSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

void TimelineSlider::paintEvent(QPaintEvent* e) {
  QSlider::paintEvent(e);
  if (m_marks.empty() || maximum() <= minimum()) return;
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle = style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  const int span = groove.width() - handle.width();
  QPainter p(this);
  p.setPen(QPen(QColor(213, 94, 0), 2));
  for (int m : m_marks) {
    const int x =
        groove.x() + handle.width() / 2 + QStyle::sliderPositionFromValue(minimum(), maximum(), m, std::max(1, span));
    p.drawLine(x, rect().top() + 1, x, rect().top() + 5);
    p.drawLine(x, rect().bottom() - 5, x, rect().bottom() - 1);
  }
}

TimelineBar::TimelineBar(SimController* c, ViewportWidget* view, QWidget* parent)
    : QWidget(parent), m_controller(c), m_view(view) {
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(6, 2, 6, 2);
  m_live = new QPushButton("Live", this);
  m_live->setToolTip("Back to the running simulation (the view follows the newest state again)");
  m_replayButton = new QPushButton("Replay", this);
  m_replayButton->setCheckable(true);
  m_replayButton->setToolTip("Play the kept history forward from the moment shown, at 1x simulated time");
  m_slider = new TimelineSlider(this);
  m_slider->setAccessibleName("Timeline");
  m_slider->setToolTip(
      "The run's history: drag to go back to any kept moment (the run pauses). Orange ticks: "
      "live changes of the angle, the bed or a parameter.");
  m_slider->setFocusPolicy(Qt::NoFocus);  // arrow keys stay the Step shortcuts
  m_slider->setMinimumWidth(160);         // beside docks on a 1280-pixel screen it must stay usable
  m_continue = new QPushButton("Continue from here", this);
  m_continue->setToolTip("Restart the simulation from the moment shown; the history after it is dropped");
  m_label = new QLabel(this);
  m_label->setMinimumWidth(120);
  for (QPushButton* b : {m_live, m_replayButton, m_continue}) b->setFocusPolicy(Qt::NoFocus);
  h->addWidget(m_live);
  h->addWidget(m_replayButton);
  h->addWidget(m_slider, 1);
  h->addWidget(m_label);
  h->addWidget(m_continue);

  connect(m_live, &QPushButton::clicked, this, &TimelineBar::goLive);
  connect(m_replayButton, &QPushButton::toggled, this, &TimelineBar::setReplaying);
  connect(m_continue, &QPushButton::clicked, this, &TimelineBar::continueFromShown);
  // Only the user's own moves scrub (setValue from refresh() does not emit sliderMoved / actionTriggered).
  connect(m_slider, &QSlider::sliderMoved, this, [this](int v) { showIndex(v); });
  connect(m_slider, &QSlider::actionTriggered, this, [this](int) {
    if (!m_slider->isSliderDown()) showIndex(m_slider->sliderPosition());
  });
  // Play (Space) or a new run returns to live.
  connect(m_controller, &SimController::runningChanged, this, [this](bool r) {
    if (r && m_shown) goLive();
  });
  connect(m_controller, &SimController::simulationReplaced, this, [this] {
    if (m_shown) goLive();
  });
  connect(&m_poll, &QTimer::timeout, this, &TimelineBar::refresh);
  m_poll.start(250);
  connect(&m_replay, &QTimer::timeout, this, &TimelineBar::replayTick);
  refresh();
}

void TimelineBar::refresh() {
  const Timeline& tl = m_controller->timeline();
  const std::size_t n = tl.frameCount();
  m_slider->setEnabled(n > 0);
  m_slider->setRange(0, std::max<int>(0, int(n) - 1));
  if (!m_shown && !m_slider->isSliderDown()) m_slider->setValue(m_slider->maximum());
  if (const std::uint64_t v = tl.version(); v != m_version) {
    m_version = v;
    std::vector<int> marks;
    for (const auto& e : tl.events())
      if (auto i = tl.indexAtTime(e.time)) marks.push_back(int(*i));
    m_slider->setMarks(std::move(marks));
  }
  m_continue->setEnabled(bool(m_shown));
  m_live->setEnabled(bool(m_shown));
  const auto first = tl.frame(0), last = n ? tl.frame(n - 1) : nullptr;
  const double mb = double(tl.frameBytes() + tl.stateBytes()) / double(1 << 20);
  if (!first) {
    m_label->setText("no history yet");
  } else {
    const QString range = QString("%1\xe2\x80\x93%2 s").arg(first->time, 0, 'f', 2).arg(last->time, 0, 'f', 2);
    m_label->setText(m_shown ? QString("t = %1 s of %2").arg(m_shown->time, 0, 'f', 2).arg(range)
                             : QString("live; kept %1").arg(range));
  }
  QString tip = QString("%1 frames and %2 full states kept (%3 MB of %4 MB in memory); %5 older frames dropped")
                    .arg(n)
                    .arg(tl.stateCount())
                    .arg(mb, 0, 'f', 1)
                    .arg(double(tl.limits().frameBytes + tl.limits().stateBytes) / double(1 << 20), 0, 'f', 0)
                    .arg(tl.framesEvicted());
  // View > Timeline > Keep older frames on disk.
  if (tl.spillCap() > 0 || tl.spilledCount() > 0)
    tip += QString("\n%1 of the frames on disk (%2 MB of %3 MB, in %4)")
               .arg(tl.spilledCount())
               .arg(double(tl.spilledBytes()) / double(1 << 20), 0, 'f', 1)
               .arg(double(tl.spillCap()) / double(1 << 20), 0, 'f', 0)
               .arg(tl.spillPath());
  if (const std::string e = tl.spillError(); !e.empty()) tip += "\nNot kept on disk: " + QString::fromStdString(e);
  m_label->setToolTip(tip);
}

bool TimelineBar::showIndex(int i) {
  auto f = m_controller->timeline().frame(std::size_t(std::max(0, i)));
  if (!f) return false;
  if (m_controller->isRunning()) m_controller->pause();
  m_shown = f;
  m_view->pinFrame(f);
  if (m_slider->value() != i) m_slider->setValue(i);
  emit shownTimeChanged(f->time);
  refresh();
  return true;
}

void TimelineBar::goLive() {
  setReplaying(false);
  m_shown.reset();
  m_view->pinFrame(nullptr);
  emit shownTimeChanged(std::nullopt);
  refresh();
}

void TimelineBar::setReplaying(bool on) {
  if (m_replayButton->isChecked() != on) m_replayButton->setChecked(on);  // re-enters once via toggled
  if (on == m_replay.isActive()) return;
  if (!on) {
    m_replay.stop();
    return;
  }
  const Timeline& tl = m_controller->timeline();
  if (tl.frameCount() == 0) return setReplaying(false);
  // From the moment shown; when live or at the end, from the oldest kept frame.
  if (!m_shown || m_slider->value() >= m_slider->maximum()) showIndex(0);
  m_replayStart = m_shown->time;
  m_replayClock.start();
  m_replay.start(16);
}

void TimelineBar::replayTick() {
  const Timeline& tl = m_controller->timeline();
  const double t = m_replayStart + 1e-3 * double(m_replayClock.elapsed());
  const auto i = tl.indexAtTime(t);
  if (!i) return setReplaying(false);
  if (int(*i) != m_slider->value() || !m_shown) showIndex(int(*i));
  if (*i + 1 >= tl.frameCount()) setReplaying(false);  // the end of the history: stay on its last frame
}

void TimelineBar::continueFromShown() {
  if (!m_shown) return;
  const std::int64_t step = m_shown->step;
  setReplaying(false);
  m_controller->continueFrom(step, true);
  // The view goes live once the controller reports running (runningChanged).
}

}  // namespace ui
