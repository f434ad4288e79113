// SPDX-License-Identifier: MIT
#include "lessons.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <cmath>

#include "gran/io/presets.hpp"

namespace ui {

const std::vector<Lesson>& lessons() {
  static const std::vector<Lesson> list = {
      {"First look: a block with free grains above it",
       "400 bouncy disks (restitution e \xe2\x89\x88 0.9) on a rough bed tilted by 20\xc2\xb0. Press Space (1\xc3\x97 "
       "real time): they land, and within about 15 s almost all of them lock into one block (one colour, drawn "
       "bold) that slides down at one speed, while about 25 free grains (grey) hop on top of it, faster. Watch "
       "the velocity chart: one value through the block, a jump at its top.",
       "<p>This is the picture of Pöschel's paper at low energy (its Figs. 4-7): a <i>block</i>, a large group of "
       "disks that move together as one solid, sliding over the rough bed, with a few <i>free particles</i> above "
       "it that move faster. With the paper's printed constants this program never shows it (docs/REGIMES.md); "
       "with contacts that bounce it does: study (b) of docs/REGIMES.md found it for 400 disks, 16 rows deep, at "
       "20\xc2\xb0 (reduced units: R = M = g = 1).</p>"
       "<p><b>Point at:</b> the colours (one colour = one cluster; grey = in no cluster; a cluster needs its disks "
       "to stay together for the persistence time, 7.1 s here, so the first ones appear after about 8 s), the velocity "
       "sticks (longer on the free grains), the <i>Cluster density</i> chart (1 through the block, 0 above it) and "
       "the <i>Mean horizontal velocity</i> chart: \xe2\x9f\xa8v_x\xe2\x9f\xa9 is the same at every height of the "
       "block and about 1.4 times larger among the free grains (in this program's run, seed 1: -3.55 and -4.7 to "
       "-5.1 m/s at t = 55 s).</p><p><b>Try:</b> click a free grain and a block disk (the Inspector shows their "
       "speeds and contacts); drag the timeline back to watch the block form; File \xe2\x96\xb8 New from preset "
       "\xe2\x96\xb8 block-break-up: the same pile at 24\xc2\xb0, whose block breaks up at about 68 s.</p>",
       "block-free-particles", nullptr, ColorMode::Cluster, 1.0, true},
      {"The paper's chute: a gentle slope and a steep one",
       "The pile at 8\xc2\xb0. Press Space and watch the energy chart after the landing: it keeps falling, the "
       "pile slows down. Then try the same at 25\xc2\xb0 (Angle slider, or Ctrl+\xe2\x86\x91).",
       "<p>This is Pöschel's own set-up (1993) with his printed constants: 400 equal disks of radius R = 20 m in "
       "a chute that repeats to the left and right (periodic), above a bed of fixed disks, in SI units.</p>"
       "<p><b>Point at:</b> the energy chart (View \xe2\x96\xb8 Scales \xe2\x96\xb8 Energy chart: logarithmic "
       "shows both curves). On the rough bed the landing's energy is lost in contacts at every angle; what "
       "differs is how fast. In this program's runs of this set-up (seed 1), E_tr at t = 12 s was about "
       "3,300 J at 8\xc2\xb0, 12,000 J at 14\xc2\xb0 and 44,000 J at 25\xc2\xb0: the steeper the chute, the "
       "more of gravity's pull along it (g sin \xce\xb1) keeps the disks moving.</p>"
       "<p><b>Note:</b> this model's shear force is viscous (it grows with the sliding speed, up to \xce\xbc F_N, "
       "and is zero when nothing slides), so nothing like a real sand pile's sharp angle of repose is built "
       "in.</p>",
       "demo", [](gran::SimParams& p) { p.angle = 8 * M_PI / 180; }, ColorMode::Speed, 2.0, true},
      {"Smooth bed versus rough bed",
       "The smooth bed: fixed disks touching each other. Watch the mean-velocity chart (lower left of the plots): "
       "is the bottom layer as fast as the top? Then Simulation \xe2\x96\xb8 Rough bed and watch it again.",
       "<p>The bed is a row of fixed disks. <b>Smooth</b> (roughness 0): they touch, so the floor is nearly flat. "
       "<b>Rough</b> (roughness 1): they are spaced at random, up to the paper's interval, so mobile disks sink "
       "into the gaps.</p><p><b>Point at:</b> the <i>Mean horizontal velocity</i> chart: \xe2\x9f\xa8v_x\xe2\x9f\xa9 "
       "against the height h above the bed (negative = down the slope). Compare the value nearest h = 0 with the "
       "top one, on each bed. The change of bed is marked on the energy chart.</p>",
       "paper-smooth-20", nullptr, ColorMode::Speed, 2.0, true},
      {"What a cluster (block) is",
       "Colour = cluster. Two disks are bonded when they stay within \xce\xbb R = 2.2 R of each other for T_c = "
       "5 s; a cluster is a connected group of bonded disks. None can exist before t = 5 s.",
       "<p>Pöschel's \"blocks\" are groups of disks that move together. The rule (physics.md §1.8): a pair is "
       "<i>bonded</i> once its centres have stayed within \xce\xbb R (\xce\xbb = 2.2) of each other for the "
       "persistence time T_c = 5 s; a <i>cluster</i> is a connected set of at least 2 bonded disks. "
       "Each cluster gets its own colour; disks in none are grey.</p><p><b>Point at:</b> the first clusters after "
       "5 s of simulated time, and the <i>Cluster density</i> chart: the fraction of disks in clusters at each "
       "height. <b>Try:</b> change \xce\xbb or T_c in the Parameters panel (Apply live).</p>",
       "demo", nullptr, ColorMode::Cluster, 2.0, true},
      {"Why the paper's time step blows up",
       "This run uses the paper's dt = 1 ms. The status bar shows dt/dt_max far above 1. Press Space: as soon as "
       "the disks land, the engine detects a blow-up, pauses and rolls back to the last good state.",
       "<p>The contacts' damping \xce\xb3_N = 1000 1/s is the stiffest rate of the model. The Gear 6 scheme the "
       "paper used is stable only for \xce\xbb\xc2\xb7"
       "dt \xe2\x89\xa4 0.163, and a dense pile has rates up to "
       "\xe2\x89\x88 3000 1/s, so dt must be below \xe2\x89\x88 5.4\xc2\xb7"
       "10\xe2\x81\xbb\xe2\x81\xb5 s "
       "(physics.md §2.4). In free fall there are no contacts, so the run is fine until the landing.</p>"
       "<p><b>Point at:</b> dt/dt_max in the status bar, the banner that explains the blow-up, and the timeline: "
       "the history before the blow-up is kept. <b>Try:</b> set dt = 5e-5 in the Parameters panel and Apply & "
       "reset, or choose Simulation \xe2\x96\xb8 Integrator \xe2\x96\xb8 two corrector passes.</p>",
       "demo",
       [](gran::SimParams& p) {
         p.dt = 1e-3;
         p.allowUnstableDt = true;
       },
       ColorMode::Speed, 1.0, true},
      {"What restitution changes",
       "Elastic contacts (restitution e \xe2\x89\x88 0.9): disks bounce off each other and off the bed. Compare "
       "with the tilt lesson (the paper's constants), where a disk that lands stays.",
       "<p>The restitution e is the ratio of the speeds after and before a collision. Here (reduced units, "
       "\xce\xb3_N = 10, physics.md §2.5) e \xe2\x89\x88 0.9. With the paper's numbers (\xce\xb3_N = 1000 1/s) "
       "every contact is overdamped about 30 times: e < 2\xc2\xb7"
       "10\xe2\x81\xbb\xe2\x81\xb5, no bounce at all "
       "(physics.md §2.2), which may be why blocks form so readily.</p><p><b>Point at:</b> the rebounds, the "
       "dilute, fast layer above the pile, and the energy chart (much more kinetic energy stays in the "
       "flow).</p>",
       "bouncy", nullptr, ColorMode::Speed, 1.0, true},
      {"Pillars: obstacles in a flow",
       "Three fixed pillars (brown, radius R) stand in a steady flow of 200 bouncy disks at 12\xc2\xb0. Press "
       "Space: the grains pile up behind the pillars and the flow slows to a crawl (watch the energy chart). "
       "Try: Shift+click a pillar to remove it, Shift+click elsewhere to place one, drag a disk with the mouse.",
       "<p>The <i>steady-rough</i> preset (docs/REGIMES.md) flows steadily at about 1 m/s: without obstacles its "
       "E_tr levels off near 120 J. Here three fixed disks of the grains' size stand in it, 5 R above the bed "
       "line and a third of the chute apart (the grains they overlapped at the start were lifted over them). In "
       "this program's run of this lesson (seed 1): E_tr about 26 J at 10 s and between 8 and 19 J from 15 s to "
       "60 s, against 116-121 J without the pillars: they hold the pile back, and it creeps past them in "
       "bursts.</p>"
       "<p><b>Point at:</b> the grains that lean on a pillar (short velocity sticks), the cluster colours "
       "(large clusters jammed behind the pillars), and the energy chart.</p>"
       "<p><b>Try:</b> Shift+click on a pillar removes it (the timeline marks every change); Shift+click in "
       "empty space places a new one; drag a disk with the mouse: a spring pulls it to the pointer. Compare "
       "with File \xe2\x96\xb8 New from preset \xe2\x96\xb8 steady-rough, the same flow without pillars.</p>",
       "steady-rough",
       nullptr,
       ColorMode::Cluster,
       2.0,
       true,
       {{12.5, 5.0, 1.0}, {25.0, 5.0, 1.0}, {37.5, 5.0, 1.0}}},
  };
  return list;
}

gran::SimParams lessonParams(const Lesson& l) {
  gran::SimParams p = gran::preset(l.preset.toStdString());
  if (l.adjust) l.adjust(p);
  // Obstacles are scenario (params.obstacles): the run is built with them, and Reset keeps them.
  for (const Obstacle& o : l.obstacles) p.obstacles.push_back({o.x * p.radius, o.z * p.radius, o.r * p.radius});
  return p;
}

CaptionBar::CaptionBar(QWidget* parent) : QWidget(parent) {
  setAutoFillBackground(true);
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(8, 4, 8, 4);
  m_text = new QLabel(this);
  m_text->setWordWrap(true);
  m_text->setTextFormat(Qt::RichText);
  m_text->setAccessibleName("Lesson caption");
  auto* close = new QPushButton("Hide", this);
  close->setFocusPolicy(Qt::NoFocus);
  close->setToolTip("Hide the caption (setting the lesson or preset up again shows it)");
  h->addWidget(m_text, 1);
  h->addWidget(close);
  connect(close, &QPushButton::clicked, this, &QWidget::hide);
  setDark(false);
  hide();
}

void CaptionBar::showCaption(const QString& title, const QString& text) {
  m_text->setText("<b>" + title.toHtmlEscaped() + ".</b> " + text.toHtmlEscaped());
  show();
}

QString CaptionBar::text() const { return m_text->text(); }

void CaptionBar::setDark(bool dark) {
  setStyleSheet(dark ? "background: #16324a; color: #e4f0fa;" : "background: #e4f0fa; color: #0b2a40;");
}

LessonsPanel::LessonsPanel(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  m_list = new QListWidget(this);
  for (const Lesson& l : lessons()) m_list->addItem(l.title);
  m_list->setMaximumHeight(m_list->sizeHintForRow(0) * int(lessons().size()) + 8);
  m_text = new QTextBrowser(this);
  m_text->setOpenExternalLinks(false);
  m_setUp = new QPushButton("Set up this lesson", this);
  m_setUp->setToolTip("Starts the lesson's run (the current run is replaced; it starts paused)");
  v->addWidget(m_list);
  v->addWidget(m_text, 1);
  v->addWidget(m_setUp);
  connect(m_list, &QListWidget::currentRowChanged, this, [this](int i) {
    if (i < 0 || i >= int(lessons().size())) return;
    const Lesson& l = lessons()[std::size_t(i)];
    m_text->setHtml("<h3>" + l.title.toHtmlEscaped() + "</h3>" + l.details);
  });
  connect(m_list, &QListWidget::itemActivated, this, [this] { emit setUpRequested(current()); });
  connect(m_setUp, &QPushButton::clicked, this, [this] { emit setUpRequested(current()); });
  select(0);
}

int LessonsPanel::current() const { return m_list->currentRow(); }

void LessonsPanel::select(int index) { m_list->setCurrentRow(index); }

}  // namespace ui
