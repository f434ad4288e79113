// SPDX-License-Identifier: MIT
#include "status_readout.hpp"

#include <QLabel>
#include <QStatusBar>

#include <cmath>

#include "glossary.hpp"
#include "gran/core/frame.hpp"

namespace ui {

StatusReadout::StatusReadout(QStatusBar* bar) : QObject(bar) {
  auto mk = [bar](const QString& tip) {
    auto* l = new QLabel(bar);
    l->setToolTip(tip);
    bar->addPermanentWidget(l);
    return l;
  };
  m_time = mk(glossaryTip("t"));
  m_step = mk("Step count");
  m_rate = mk("Steps per second (simulation thread)");
  m_fps = mk("Frames per second drawn");
  m_n = mk(glossaryTip("N"));
  m_energy = mk(glossaryTip({"E_tr", "E_rot"}));
  m_dt = mk(glossaryTip({"dt", "dt_max"}, "Marked \xe2\x9a\xa0 and orange above 1: expect a blow-up"));
  // Presentation mode's large text: a status message and all the read-outs do not fit at 1280 px (the message
  // was cut into the time); while a message is shown, the step and the energies make room for it.
  connect(bar, &QStatusBar::messageChanged, this, [this](const QString& m) {
    for (QLabel* l : {m_step, m_energy}) l->setVisible(!m_compact || m.isEmpty());
  });
}

void StatusReadout::show(const gran::Frame& f, double framesPerSecond) {
  auto g = [](double v) { return QString::number(v, 'g', 4); };
  m_time->setText(QString("t = %1 s").arg(f.time, 0, 'f', 3));
  m_step->setText(QString("step %1").arg(f.step));
  m_rate->setText(QString("%1 steps/s").arg(std::llround(f.stepsPerSecond)));
  m_fps->setText(QString("%1 frames/s").arg(framesPerSecond, 0, 'f', 0));
  m_n->setText(QString("N = %1").arg(f.x.size()));
  m_energy->setText(QString("E_tr = %1 J, E_rot = %2 J").arg(g(f.energies.translational), g(f.energies.rotational)));
  const double r = f.stability.ratio;
  m_dt->setText(QString("dt/dt_max = %1%2").arg(r, 0, 'f', 3).arg(r > 1 ? " \xe2\x9a\xa0" : ""));
  m_dt->setStyleSheet(r > 1 ? "color: #d55e00; font-weight: bold;" : "");
}

QString StatusReadout::dtText() const { return m_dt->text(); }

void StatusReadout::setCompact(bool on) {
  m_compact = on;
  for (QLabel* l : {m_rate, m_fps, m_n}) l->setVisible(!on);
  const bool message = !static_cast<QStatusBar*>(parent())->currentMessage().isEmpty();  // shown already
  for (QLabel* l : {m_step, m_energy}) l->setVisible(!on || !message);
}

}  // namespace ui
