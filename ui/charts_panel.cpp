// SPDX-License-Identifier: MIT
#include "charts_panel.hpp"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QElapsedTimer>
#include <QGridLayout>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QToolTip>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "chart_ticks.hpp"
#include "glossary.hpp"
#include "sim_controller.hpp"

namespace ui {

ChartsPanel::ChartsPanel(SimController* c, QWidget* parent) : QWidget(parent), m_controller(c) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(2, 2, 2, 2);
  grid->setSpacing(2);
  // Each quantity keeps its colour in both themes (a chart theme would assign its own palette's colours, and
  // the light and dark palettes differ): Okabe-Ito blue and vermilion, readable on white and on dark grey.
  const QColor blue(0, 114, 178), vermilion(213, 94, 0), green(0, 158, 115), purple(204, 121, 167);
  m_energy = makeChart("Kinetic energy (paper Figs. 3, 12, 17)", "t [s]", "E [J]",
                       {"E_tr (translational)", "E_rot (rotational)"}, {blue, vermilion});
  m_density = makeChart("Density (Figs. 5, 9, 14)", "h [m] (from the bed-centre line)", "area fraction [-]",
                        {"density"}, {blue});
  // The paper's sign convention: the flow goes toward -x, so down-slope velocities are negative.
  // (Axis titles are rich text: "<" must be escaped.)
  m_velocity =
      makeChart("Mean horizontal velocity (Figs. 6, 10, 15)", "h [m]      (v_x &lt; 0: down-slope, as in the paper)",
                "\xe2\x9f\xa8v_x\xe2\x9f\xa9 [m/s]", {"mean v_x"}, {green});
  m_cluster = makeChart("Cluster density: in clusters / all (Figs. 7, 11, 16)", "h [m]", "c(h) [-]",
                        {"cluster density"}, {purple});
  m_plots = {{"energy", nullptr}, {"density", nullptr}, {"velocity", nullptr}, {"clusters", nullptr}};
  Chart* charts[] = {&m_energy, &m_density, &m_velocity, &m_cluster};
  for (int i = 0; i < 4; ++i) {
    auto* v = new QChartView(charts[i]->chart, this);
    v->setRenderHint(QPainter::Antialiasing);
    v->setMinimumSize(220, 140);  // four of them still leave the view and the timeline room at 1280x720
    v->setAccessibleName(charts[i]->chart->title());
    v->setToolTip(i == 0   ? glossaryTip({"E_tr", "E_rot", "t"},
                                         "Export \xe2\x96\xb8 Chart for PNG/SVG; View \xe2\x96\xb8 "
                                           "Scales \xe2\x96\xb8 Energy chart: logarithmic")
                  : i == 1 ? glossaryTip({"rho", "h", "window"})
                  : i == 2 ? glossaryTip({"v_x", "h", "window"})
                           : glossaryTip({"c", "h", "window"}));
    m_plots[i].view = v;
    grid->addWidget(v, i / 2, i % 2);
  }
  m_cursor = new QLineSeries;
  m_cursor->setName("shown moment");
  m_energy.chart->addSeries(m_cursor);
  m_cursor->attachAxis(m_energy.x);
  m_cursor->attachAxis(m_energy.y);
  for (auto* mk : m_energy.chart->legend()->markers(m_cursor)) mk->setVisible(false);
  m_cursor->setPen(QPen(QColor(200, 60, 0), 1.5, Qt::DashLine));
  connect(&m_timer, &QTimer::timeout, this, &ChartsPanel::refresh);
  m_timer.start(100);  // ~10 Hz: charts never need more, and the sim thread is not involved
}

ChartsPanel::Chart ChartsPanel::makeChart(const QString& title, const QString& xTitle, const QString& yTitle,
                                          const QStringList& names, const std::vector<QColor>& colors) {
  Chart c;
  c.chart = new QChart;
  c.chart->setTitle(title);
  c.chart->setMargins(QMargins(4, 4, 4, 4));
  c.chart->setAnimationOptions(QChart::NoAnimation);
  c.x = new QValueAxis;
  c.y = new QValueAxis;
  c.x->setTitleText(xTitle);
  c.y->setTitleText(yTitle);

  c.chart->addAxis(c.x, Qt::AlignBottom);
  c.chart->addAxis(c.y, Qt::AlignLeft);
  for (const auto& n : names) {
    auto* s = new QLineSeries;
    s->setName(n);
    c.chart->addSeries(s);
    s->attachAxis(c.x);
    s->attachAxis(c.y);
    c.series.push_back(s);
  }
  c.colors = colors;
  c.chart->legend()->setVisible(names.size() > 1);
  c.chart->legend()->setAlignment(Qt::AlignRight);
  styleChart(c);
  return c;
}

void ChartsPanel::styleChart(Chart& c) {
  // Small axis fonts: four charts share a dock, and Qt Charts elides labels that do not fit.
  QFont f = QApplication::font();
  f.setPointSizeF(std::max(7.0, f.pointSizeF() * 0.8));
  for (QValueAxis* a : {c.x, c.y}) {
    a->setTitleFont(f);
    a->setLabelsFont(f);
    a->setTickType(QValueAxis::TicksDynamic);  // at multiples of a round step (fitAxes)
  }
  QFont tf = c.chart->titleFont();
  tf.setPointSizeF(std::max(7.5, f.pointSizeF() * 1.05));
  c.chart->setTitleFont(tf);
  c.chart->legend()->setFont(f);
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    QPen pen = c.series[i]->pen();
    pen.setWidthF(2.0);
    if (i < c.colors.size()) pen.setColor(c.colors[i]);
    c.series[i]->setPen(pen);
  }
}

void ChartsPanel::setDark(bool dark) {
  for (Chart* c : {&m_energy, &m_density, &m_velocity, &m_cluster}) {
    c->chart->setTheme(dark ? QChart::ChartThemeDark : QChart::ChartThemeLight);
    styleChart(*c);  // a theme resets fonts and pens
  }
  m_cursor->setPen(QPen(dark ? QColor(255, 140, 60) : QColor(200, 60, 0), 1.5, Qt::DashLine));
  for (auto* s : m_markers) s->setPen(QPen(dark ? QColor(170, 170, 170) : QColor(120, 120, 120), 1.0, Qt::DotLine));
}

namespace {

/// The bounding box of every point of the series (with y = 0 inside it if includeZeroY); false when there
/// are no points. A single x gets a unit range, so the axis has a span.
bool dataExtent(const std::vector<QLineSeries*>& series, bool includeZeroY, double& x0, double& x1, double& y0,
                double& y1) {
  x0 = INFINITY, x1 = -INFINITY, y0 = includeZeroY ? 0 : INFINITY, y1 = includeZeroY ? 0 : -INFINITY;
  for (auto* s : series)
    for (const QPointF& p : s->points()) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  if (!(x1 >= x0) || !(y1 >= y0) || !std::isfinite(x1 - x0) || !std::isfinite(y1 - y0)) return false;
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  return true;
}

}  // namespace

void ChartsPanel::fitAxes(Chart& c, bool includeZeroY) {
  double x0, x1, y0, y1;
  if (!dataExtent(c.series, includeZeroY, x0, x1, y0, y1)) return;
  // A flat series (e.g. no clusters yet: c(h) = 0) gets a unit range: round ticks need a span.
  if (y1 - y0 < 1e-9 * std::max(1.0, std::abs(y0))) y1 = y0 + 1;
  const double pad = (y1 - y0) * 0.05 + 1e-12;
  y0 -= y0 < 0 ? pad : 0;
  y1 += y1 > 0 ? pad : 0;
  // Round ticks (chart_ticks.hpp): x keeps its data range, ticks at multiples of a round step; y is widened
  // to whole steps.
  const double sx = niceTickStep(x1 - x0), sy = niceTickStep(y1 - y0);
  setTicks(c.x, x0, x1, sx);
  setTicks(c.y, std::floor(y0 / sy + 1e-9) * sy, std::ceil(y1 / sy - 1e-9) * sy, sy);
}

void ChartsPanel::setTicks(QValueAxis* a, double lo, double hi, double step) {
  // Qt Charts lays the ticks out as soon as the range or the interval changes: a new range with the old
  // interval (or the reverse) can ask for millions of ticks. So: an interval as wide as both ranges first,
  // then the range, then the interval.
  a->setTickInterval(std::max({hi - lo, a->max() - a->min(), step}));
  a->setRange(lo, hi);
  a->setTickAnchor(0);
  a->setTickInterval(step);
  a->setLabelFormat(tickFormat(step));
}

void ChartsPanel::refresh() {
  if (!isVisible() && m_lastSide > 0) return;  // hidden: nothing to draw
  QElapsedTimer clock;
  clock.start();
  ++m_refreshes;
  struct Account {
    QElapsedTimer& c;
    double& sum;
    ~Account() { sum += double(c.nsecsElapsed()) * 1e-9; }
  } account{clock, m_refreshSeconds};
  if (auto side = m_controller->side(); side && side->version != m_lastSide) {
    m_lastSide = side->version;
    // At most ~1000 points per line: more than the chart has pixels, and line series cost per point.
    const std::size_t n = side->energy.size(), stride = std::max<std::size_t>(1, (n + 999) / 1000);
    QList<QPointF> tr, rot;
    tr.reserve(qsizetype(n / stride + 2));
    rot.reserve(qsizetype(n / stride + 2));
    // On a log axis a sample <= 0 (E_rot at rest) cannot be drawn: it is left out.
    auto put = [this](QList<QPointF>& l, double t, double e) {
      if (!m_log || e > 0) l.append({t, e});
    };
    for (std::size_t i = 0; i < n; i += stride) {
      const auto& e = side->energy[i];
      put(tr, e.time, e.translational);
      put(rot, e.time, e.rotational);
    }
    if (n > 0 && (n - 1) % stride != 0) {  // always end at the latest sample
      put(tr, side->energy.back().time, side->energy.back().translational);
      put(rot, side->energy.back().time, side->energy.back().rotational);
    }
    m_energy.series[0]->replace(tr);
    m_energy.series[1]->replace(rot);
    if (m_log)
      fitEnergyLog();
    else
      fitAxes(m_energy, true);
    m_markerVersion = 0;  // the axes moved: re-place the vertical lines
  }
  updateMarkers();
  auto f = m_controller->latestFrame();
  if (!f || f->serial == m_lastProfileSerial) return;
  m_lastProfileSerial = f->serial;
  const auto& p = f->profile;
  // Frames arrive much more often than the windowed profile changes: re-plot only a new profile.
  const std::array<double, 5> key{p.tStart, p.tEnd, double(p.samples), double(f->x.size()), f->length};
  if (key == m_lastProfile) return;
  m_lastProfile = key;
  auto fill = [&](Chart& c, const std::vector<double>& v, bool zero) {
    QList<QPointF> pts;
    for (std::size_t i = 0; i < p.h.size() && i < v.size(); ++i)
      if (std::isfinite(v[i])) pts.append({p.h[i], v[i]});  // empty bins (NaN) are left out
    c.series[0]->replace(pts);
    fitAxes(c, zero);
  };
  fill(m_density, p.density, true);
  fill(m_velocity, p.vx, true);
  fill(m_cluster, p.cluster, true);
  m_density.chart->setTitle(QString("Density, %1 snapshots over t = %2\xe2\x80\x93%3 s")
                                .arg(p.samples)
                                .arg(p.tStart, 0, 'f', 2)
                                .arg(p.tEnd, 0, 'f', 2));
}

void ChartsPanel::placeVertical(QLineSeries* s, double t) const {
  const double lo = m_log ? m_energyLogY->min() : m_energy.y->min(),
               hi = m_log ? m_energyLogY->max() : m_energy.y->max();
  s->replace(QList<QPointF>{{t, lo}, {t, hi}});
}

void ChartsPanel::fitEnergyLog() {
  double x0, x1, y0, y1;
  if (!dataExtent(m_energy.series, false, x0, x1, y0, y1)) return;
  m_energy.x->setRange(x0, x1);
  // Whole decades: the ticks are then round powers of ten.
  m_energyLogY->setRange(std::pow(10.0, std::floor(std::log10(y0))), std::pow(10.0, std::ceil(std::log10(y1) + 1e-9)));
}

void ChartsPanel::setEnergyLog(bool on) {
  if (on == m_log) return;
  if (!m_energyLogY) {
    m_energyLogY = new QLogValueAxis;
    m_energyLogY->setBase(10);
    m_energyLogY->setLabelFormat("%g");
    m_energyLogY->setTitleText(m_energy.y->titleText() + " (log)");
    m_energyLogY->setTitleFont(m_energy.y->titleFont());
    m_energyLogY->setLabelsFont(m_energy.y->labelsFont());
  }
  QAbstractAxis* from = on ? static_cast<QAbstractAxis*>(m_energy.y) : m_energyLogY;
  QAbstractAxis* to = on ? static_cast<QAbstractAxis*>(m_energyLogY) : m_energy.y;
  m_energy.chart->addAxis(to, Qt::AlignLeft);
  std::vector<QLineSeries*> all = m_energy.series;
  all.insert(all.end(), m_markers.begin(), m_markers.end());
  all.push_back(m_cursor);
  for (QLineSeries* s : all) {
    s->detachAxis(from);
    s->attachAxis(to);
  }
  m_energy.chart->removeAxis(from);  // the chart keeps ownership of neither: both stay alive
  from->setParent(this);
  m_log = on;
  m_lastSide = 0;  // re-plot with or without the samples <= 0
  m_markerVersion = 0;
  refresh();
}

void ChartsPanel::updateMarkers() {
  // Live changes of the angle, the bed or a parameter (ui/timeline.hpp), as thin vertical lines; the label is
  // the line's tooltip. Only the newest kMax are drawn: a chart has no room for more.
  constexpr std::size_t kMax = 40;
  const Timeline& tl = m_controller->timeline();
  const std::uint64_t v = tl.version();
  if (v == m_markerVersion) return;
  m_markerVersion = v;
  std::vector<TimelineEvent> ev = tl.events();
  if (ev.size() > kMax) ev.erase(ev.begin(), ev.end() - std::ptrdiff_t(kMax));
  while (m_markers.size() > ev.size()) {
    m_energy.chart->removeSeries(m_markers.back());
    delete m_markers.back();
    m_markers.pop_back();
  }
  while (m_markers.size() < ev.size()) {
    auto* s = new QLineSeries;
    m_energy.chart->addSeries(s);
    s->attachAxis(m_energy.x);
    s->attachAxis(m_energy.y);
    for (auto* mk : m_energy.chart->legend()->markers(s)) mk->setVisible(false);
    s->setPen(QPen(QColor(120, 120, 120), 1.0, Qt::DotLine));
    connect(s, &QLineSeries::hovered, this, [this, s](const QPointF&, bool on) {
      if (on) QToolTip::showText(QCursor::pos(), s->name(), this);
    });
    m_markers.push_back(s);
  }
  for (std::size_t i = 0; i < ev.size(); ++i) {
    m_markers[i]->setName(QString("t = %1 s: %2").arg(ev[i].time, 0, 'f', 2).arg(QString::fromStdString(ev[i].label)));
    placeVertical(m_markers[i], ev[i].time);
  }
  if (m_cursorTime) placeVertical(m_cursor, *m_cursorTime);
}

void ChartsPanel::setCursor(std::optional<double> time) {
  m_cursorTime = time;
  if (time)
    placeVertical(m_cursor, *time);
  else
    m_cursor->clear();
}

QColor ChartsPanel::energyColor(int series) const { return m_energy.series.at(std::size_t(series))->pen().color(); }

int ChartsPanel::energyPoints() const { return int(m_energy.series[0]->count()); }
int ChartsPanel::profilePoints() const { return int(m_density.series[0]->count()); }

}  // namespace ui
