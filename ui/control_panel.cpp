// SPDX-License-Identifier: MIT
#include "control_panel.hpp"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

#include "glossary.hpp"
#include "gran/core/restitution.hpp"
#include "input_policy.hpp"
#include "sim_controller.hpp"

namespace ui {
namespace {

constexpr double kDeg = M_PI / 180.0;

QString g(double v) { return QLocale::c().toString(v, 'g', 10); }

// Numbers are read in the C locale whatever the desktop's: "0.5" must mean the same everywhere.
bool readDouble(const QLineEdit* e, double& out) {
  bool ok = false;
  out = QLocale::c().toDouble(e->text().trimmed(), &ok);
  return ok;
}

}  // namespace

namespace {

// The window's arrow-key shortcuts (Step = Right, N steps = Shift+Right) must not steal the keys from a
// focused slider: accepting ShortcutOverride hands the key to the slider, so sliders stay keyboard-operable.
class SliderKeys : public QObject {
public:
  using QObject::QObject;
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::ShortcutOverride) {
      switch (static_cast<QKeyEvent*>(e)->key()) {
        case Qt::Key_Left:
        case Qt::Key_Right:
        case Qt::Key_Up:
        case Qt::Key_Down:
        case Qt::Key_PageUp:
        case Qt::Key_PageDown:
        case Qt::Key_Home:
        case Qt::Key_End: e->accept(); return true;
        default: break;
      }
    }
    return QObject::eventFilter(o, e);
  }
};

}  // namespace

ControlPanel::ControlPanel(SimController* c, const RunActions& actions, QWidget* parent)
    : QWidget(parent), m_controller(c) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  buildRun(actions);
  buildChute();
  buildParams();
  v->addWidget(m_runBox);
  v->addWidget(m_chuteBox);
  v->addWidget(m_paramBox);
  v->addStretch(1);
  auto* keys = new SliderKeys(this);
  m_angleSlider->installEventFilter(keys);
  m_roughSlider->installEventFilter(keys);
}

void ControlPanel::buildRun(const RunActions& a) {
  auto* box = new QGroupBox("Run", this);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  for (QAction* act : {a.playPause, a.step, a.stepN, a.reset}) {
    auto* b = new QToolButton(box);
    b->setDefaultAction(act);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setAccessibleName(act->text().remove('&'));
    row->addWidget(b);
  }
  v->addLayout(row);
  auto* form = new QFormLayout;
  m_stepN = new QSpinBox(box);
  m_stepN->setRange(1, 100000000);
  m_stepN->setValue(1000);
  m_stepN->setToolTip(glossaryTip("steps"));
  form->addRow("N steps:", m_stepN);
  m_speedMode = new QComboBox(box);
  m_speedMode->addItem("As fast as possible");
  m_speedMode->addItem("Multiple of real time");
  m_speedFactor = new QDoubleSpinBox(box);
  m_speedFactor->setRange(0.01, 10000);
  m_speedFactor->setDecimals(2);
  m_speedFactor->setValue(1.0);
  m_speedFactor->setSuffix(" \xc3\x97 real time");
  m_speedFactor->setEnabled(false);
  m_speedFactor->setToolTip(glossaryTip("speed", "+ / \xe2\x88\x92 change it; a typed value applies on Enter"));
  m_speedMode->setToolTip(glossaryTip("speed", "+ / \xe2\x88\x92 change it"));
  m_speedFactor->setKeyboardTracking(false);  // a typed value applies on Enter or focus-out, not per key
  form->addRow("Speed:", m_speedMode);
  form->addRow("", m_speedFactor);
  v->addLayout(form);
  connect(m_speedMode, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_speedFactor->setEnabled(i == 1);
    sendSpeed();
  });
  connect(m_speedFactor, &QDoubleSpinBox::valueChanged, this, [this] { sendSpeed(); });
  m_runBox = box;
}

void ControlPanel::sendSpeed() {
  m_controller->setSpeed(m_speedMode->currentIndex() == 1 ? SpeedMode::RealTime : SpeedMode::Fastest,
                         m_speedFactor->value());
}

void ControlPanel::setSpeed(bool realTime, double factor) {
  m_speedFactor->setValue(factor);
  m_speedMode->setCurrentIndex(realTime ? 1 : 0);
  sendSpeed();
}

QString ControlPanel::changeSpeed(int direction) {
  const bool fastest = m_speedMode->currentIndex() == 0;
  double f = m_speedFactor->value();
  if (direction > 0) {
    if (!fastest) {
      if (f * 2 > 1000)
        m_speedMode->setCurrentIndex(0);
      else
        m_speedFactor->setValue(f * 2);
    }
  } else {
    if (fastest) {
      m_speedFactor->setValue(1.0);
      m_speedMode->setCurrentIndex(1);
    } else {
      m_speedFactor->setValue(std::max(0.01, f / 2));
    }
  }
  return m_speedMode->currentIndex() == 0 ? QString("Speed: as fast as possible")
                                          : QString("Speed: %1 \xc3\x97 real time").arg(m_speedFactor->value());
}

std::int64_t ControlPanel::stepsPerClick() const { return m_stepN->value(); }

void ControlPanel::buildChute() {
  auto* box = new QGroupBox("Chute (live)", this);
  auto* form = new QFormLayout(box);
  m_angleSlider = new QSlider(Qt::Horizontal, box);
  // The whole range the engine accepts (SimParams::validate, angle_deg in [-90, 90]); the note below says
  // when an angle is outside the paper's 0-45 degrees.
  m_angleSlider->setRange(-900, 900);
  m_angleSlider->setPageStep(10);
  m_angleSlider->setAccessibleName("Chute angle");
  m_angleSpin = new QDoubleSpinBox(box);
  m_angleSpin->setRange(-90, 90);
  m_angleSpin->setDecimals(1);
  m_angleSpin->setSingleStep(0.5);
  m_angleSpin->setSuffix(" \xc2\xb0");
  m_angleSpin->setKeyboardTracking(false);  // "20" applies 20, never 2 on the way
  m_angleSpin->setAccessibleName("Chute angle value");
  m_angleSpin->setToolTip(
      glossaryTip("angle", "-90 to 90\xc2\xb0, live: gravity turns, the run continues (Enter applies)"));
  m_angleSlider->setToolTip(glossaryTip("angle", "Live while it moves; Ctrl+Up / Ctrl+Down: 1\xc2\xb0"));
  auto* angleRow = new QHBoxLayout;
  angleRow->addWidget(m_angleSlider, 1);
  angleRow->addWidget(m_angleSpin);
  form->addRow("Angle:", angleRow);
  m_angleNote = new QLabel(box);
  m_angleNote->setWordWrap(true);
  m_angleNote->setStyleSheet("color: #d55e00;");
  m_angleNote->hide();
  form->addRow("", m_angleNote);
  connect(m_angleSlider, &QSlider::valueChanged, this, [this](int t) {
    if (m_syncing) return;
    setAngleDeg(t / 10.0);
  });
  connect(m_angleSpin, &QDoubleSpinBox::valueChanged, this, [this](double d) {
    if (m_syncing) return;
    setAngleDeg(d);
  });

  m_smooth = new QRadioButton("Smooth", box);
  m_rough = new QRadioButton("Rough", box);
  m_custom = new QRadioButton("Between", box);
  m_smooth->setToolTip(glossaryTip("roughness", "Smooth: touching bed disks, r = 0 (paper Fig. 2 left)"));
  m_rough->setToolTip(glossaryTip("roughness", "Rough: the paper's random rough bed, r = 1 (Fig. 2 right)"));
  m_custom->setToolTip(glossaryTip("roughness", "Any roughness in between (slider)"));
  auto* radios = new QHBoxLayout;
  radios->addWidget(m_smooth);
  radios->addWidget(m_rough);
  radios->addWidget(m_custom);
  form->addRow("Bed:", radios);
  m_roughSlider = new QSlider(Qt::Horizontal, box);
  m_roughSlider->setRange(0, 100);
  m_roughSlider->setAccessibleName("Bed roughness");
  m_roughSpin = new QDoubleSpinBox(box);
  m_roughSpin->setRange(0, 1);
  m_roughSpin->setDecimals(2);
  m_roughSpin->setSingleStep(0.05);
  m_roughSpin->setToolTip(
      glossaryTip("roughness", "Live: a change rebuilds the bed, overlapping grains are lifted (Enter applies)"));
  m_roughSlider->setToolTip(glossaryTip("roughness", "Live: the bed is rebuilt once the slider rests"));
  m_roughSpin->setKeyboardTracking(false);  // "0.3" applies 0.3, never 0 on the way
  m_roughSpin->setAccessibleName("Bed roughness value");
  auto* roughRow = new QHBoxLayout;
  roughRow->addWidget(m_roughSlider, 1);
  roughRow->addWidget(m_roughSpin);
  form->addRow("Roughness:", roughRow);
  // Rebuilding the bed is not free: wait until the slider rests for a moment.
  m_roughDebounce = new QTimer(this);
  m_roughDebounce->setSingleShot(true);
  m_roughDebounce->setInterval(150);
  connect(m_roughDebounce, &QTimer::timeout, this, [this] { m_controller->setRoughness(m_roughSpin->value()); });
  connect(m_roughSlider, &QSlider::valueChanged, this, [this](int t) {
    if (!m_syncing) setRoughness(t / 100.0);
  });
  connect(m_roughSpin, &QDoubleSpinBox::valueChanged, this, [this](double r) {
    if (!m_syncing) setRoughness(r);
  });
  connect(m_smooth, &QRadioButton::clicked, this, [this] { setRoughness(0.0); });
  connect(m_rough, &QRadioButton::clicked, this, [this] { setRoughness(1.0); });
  connect(m_custom, &QRadioButton::clicked, this, [this] {
    if (m_roughSpin->value() == 0.0 || m_roughSpin->value() == 1.0) setRoughness(0.5);
  });
  m_chuteBox = box;
}

void ControlPanel::setAngleDeg(double deg) {
  deg = std::clamp(deg, -90.0, 90.0);
  m_syncing = true;
  m_angleSlider->setValue(int(std::lround(deg * 10)));
  m_angleSpin->setValue(deg);
  m_syncing = false;
  showAngleNote(deg);
  m_controller->setAngle(deg * kDeg);
}

double ControlPanel::angleDeg() const { return m_angleSpin->value(); }

void ControlPanel::stepAngle(double deltaDeg) { setAngleDeg(std::round(angleDeg()) + deltaDeg); }

void ControlPanel::showAngleNote(double deg) {
  m_angleNote->setVisible(deg < 0 || deg > 45);
  m_angleNote->setText(
      deg < 0 ? "\xe2\x9a\xa0 Below 0\xc2\xb0: gravity pulls the grains up the chute (the paper: 0\xe2\x80\x93"
                "45\xc2\xb0)."
              : "\xe2\x9a\xa0 Steeper than the paper's range (0\xe2\x80\x93"
                "45\xc2\xb0).");
}

void ControlPanel::setRoughness(double r) {
  r = std::clamp(r, 0.0, 1.0);
  m_syncing = true;
  m_roughSlider->setValue(int(std::lround(r * 100)));
  m_roughSpin->setValue(r);
  (r == 0.0 ? m_smooth : r == 1.0 ? m_rough : m_custom)->setChecked(true);
  m_syncing = false;
  m_roughDebounce->start();
}

QLineEdit* ControlPanel::addField(QFormLayout* form, const QString& label, const QString& unit, const char* key,
                                  const QString& action, bool live) {
  auto* e = new QLineEdit(m_paramBox);
  e->setToolTip(glossaryTip(key, action + (live ? "; Enter applies the form live" : "")));
  e->setAccessibleName(label);
  InputPolicy::markNumeric(e);
  if (live)
    connect(e, &QLineEdit::returnPressed, this, [this] {
      if (m_applyLive->isEnabled()) applyLive();
    });
  auto* row = new QHBoxLayout;
  row->addWidget(e, 1);
  if (!unit.isEmpty()) row->addWidget(new QLabel(unit, m_paramBox));
  form->addRow(label + ":", row);
  connect(e, &QLineEdit::textEdited, this, &ControlPanel::validateForm);
  return e;
}

void ControlPanel::buildParams() {
  m_paramBox = new QGroupBox("Parameters", this);
  auto* v = new QVBoxLayout(m_paramBox);
  auto* form = new QFormLayout;
  m_n = new QSpinBox(m_paramBox);
  m_n->setRange(0, 5000000);  // the engine's range is [1, 5,000,000]: 0 is shown as an error, not replaced
  m_n->setToolTip(glossaryTip("N", "Needs Apply & reset"));
  m_n->setAccessibleName("N");
  form->addRow("N:", m_n);
  connect(m_n, &QSpinBox::valueChanged, this, &ControlPanel::validateForm);
  m_radius = addField(form, "R", "m", "R", "Needs Apply & reset", false);
  m_kN = addField(form, "k_N", "N/m^1.5", "k_N", "Live (Apply live) or Apply & reset", true);
  m_gammaN = addField(form, "gamma_N", "1/s", "gamma_N", "Live (Apply live) or Apply & reset; e follows", true);
  m_restitution =
      addField(form, "e", "at sqrt(gR)", "e", "Editing it sets gamma_N; live (Apply live) or Apply & reset", true);
  connect(m_gammaN, &QLineEdit::textEdited, this, [this] { syncRestitution(true); });
  connect(m_kN, &QLineEdit::textEdited, this, [this] { syncRestitution(true); });
  connect(m_radius, &QLineEdit::textEdited, this, [this] { syncRestitution(true); });
  connect(m_restitution, &QLineEdit::textEdited, this, [this] { syncRestitution(false); });
  m_gammaS = addField(form, "gamma_S", "1/s", "gamma_S", "Live (Apply live) or Apply & reset", true);
  m_mu = addField(form, "mu", "", "mu", "Live (Apply live) or Apply & reset", true);
  m_dt = addField(form, "dt", "s", "dt", "Live (Apply live) or Apply & reset; dt/dt_max is shown below", true);
  m_dtRatio = new QLabel(m_paramBox);
  m_dtRatio->setToolTip(glossaryTip("dt_max"));
  form->addRow("dt/dt_max:", m_dtRatio);
  connect(m_dt, &QLineEdit::textEdited, this, &ControlPanel::showDtRatio);
  m_allowUnstable = new QCheckBox("Allow dt above the stability estimate", m_paramBox);
  m_allowUnstable->setToolTip(
      glossaryTip("dt_max", "Checked: a dt above dt_max is accepted (expect a blow-up: the guard rolls back)"));
  form->addRow("", m_allowUnstable);
  connect(m_allowUnstable, &QCheckBox::toggled, this, &ControlPanel::validateForm);
  m_lambda = addField(form, "Cluster \xce\xbb", "R", "lambda", "Live (Apply live) or Apply & reset", true);
  m_persistence = addField(form, "Persistence", "s", "persistence", "Live (Apply live) or Apply & reset", true);
  m_window = addField(form, "Profile window", "s", "window", "Live (Apply live) or Apply & reset", true);
  m_seed = addField(form, "Seed", "", "seed", "Needs Apply & reset", false);
  v->addLayout(form);
  m_validation = new QLabel(m_paramBox);
  m_validation->setWordWrap(true);
  m_validation->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(m_validation);
  auto* row = new QHBoxLayout;
  m_applyLive = new QPushButton("Apply live", m_paramBox);
  m_applyLive->setToolTip("Apply k_N, gamma, mu, dt, cluster rule and profile window without restarting");
  m_applyReset = new QPushButton("Apply && reset", m_paramBox);
  m_applyReset->setToolTip("Start a new run with every parameter of the form");
  row->addWidget(m_applyLive);
  row->addWidget(m_applyReset);
  v->addLayout(row);
  m_revert = new QPushButton("Revert to preset", m_paramBox);
  m_revert->setEnabled(false);
  m_revert->setToolTip("Put the values of the last loaded preset or scenario back into the form");
  v->addWidget(m_revert);
  connect(m_revert, &QPushButton::clicked, this, &ControlPanel::revertToLoaded);
  connect(m_applyLive, &QPushButton::clicked, this, &ControlPanel::applyLive);
  connect(m_applyReset, &QPushButton::clicked, this, [this] {
    QString err;
    if (auto p = editedParams(&err))
      emit resetRequested(*p);
    else
      emit message(err);
  });
}

void ControlPanel::setFromParams(const gran::SimParams& p) {
  m_base = p;
  m_syncing = true;
  const double deg = p.angle / kDeg;
  m_angleSlider->setValue(int(std::lround(deg * 10)));
  m_angleSpin->setValue(deg);
  const double r = p.bed.roughness;
  m_roughSlider->setValue(int(std::lround(r * 100)));
  m_roughSpin->setValue(r);
  (r == 0.0 ? m_smooth : r == 1.0 ? m_rough : m_custom)->setChecked(true);
  fillForm(p);
  m_syncing = false;
  showAngleNote(deg);
  validateForm();
  showDtRatio();
}

void ControlPanel::fillForm(const gran::SimParams& p) {
  m_n->setValue(p.particles.empty() ? p.n : int(p.particles.size()));
  m_radius->setText(g(p.radius));
  m_kN->setText(g(p.contact.kN));
  m_gammaN->setText(g(p.contact.gammaN));
  m_restitution->setText(g(gran::restitutionOf(p)));
  m_gammaS->setText(g(p.contact.gammaS));
  m_mu->setText(g(p.contact.mu));
  m_dt->setText(g(p.dt));
  m_allowUnstable->setChecked(p.allowUnstableDt);
  m_lambda->setText(g(p.cluster.lambda));
  m_persistence->setText(g(p.cluster.persistence));
  m_window->setText(g(p.profile.window));
  m_seed->setText(QString::number(p.seed));
}

void ControlPanel::setLoaded(const gran::SimParams& p, const QString& name) {
  m_loaded = p;
  m_loadedName = name;
  m_revert->setEnabled(true);
  m_revert->setToolTip("Put the values of " + name +
                       " back into the form (N, R, contact law, dt, cluster rule, profile window, seed); Apply live "
                       "or Apply & reset then uses them. The angle and the bed stay as they are.");
}

void ControlPanel::revertToLoaded() {
  if (!m_loaded) return;
  m_syncing = true;
  fillForm(*m_loaded);
  m_syncing = false;
  validateForm();
  showDtRatio();
  emit message("Form reverted to the values of " + m_loadedName + ": Apply live or Apply & reset uses them");
}

void ControlPanel::showApplied(const gran::SimParams& p, const QString& what) {
  // Only what the change touched: the form may hold edits the user has not applied yet.
  m_syncing = true;
  if (what == "angle") {
    const double deg = p.angle / kDeg;
    if (!m_angleSpin->hasFocus()) m_angleSpin->setValue(deg);
    if (!m_angleSlider->isSliderDown()) m_angleSlider->setValue(int(std::lround(deg * 10)));
    showAngleNote(deg);
  } else if (what == "bed roughness") {
    const double r = p.bed.roughness;
    if (!m_roughSpin->hasFocus()) m_roughSpin->setValue(r);
    if (!m_roughSlider->isSliderDown()) m_roughSlider->setValue(int(std::lround(r * 100)));
    (r == 0.0 ? m_smooth : r == 1.0 ? m_rough : m_custom)->setChecked(true);
  }
  m_syncing = false;
  m_base.angle = p.angle;
  m_base.bed = p.bed;
  m_base.contact = p.contact;
  m_base.cluster = p.cluster;
  m_base.dt = p.dt;
  m_base.allowUnstableDt = p.allowUnstableDt;
  m_base.profile = p.profile;
  m_base.scheme = p.scheme;
  m_base.obstacles = p.obstacles;  // Shift+click: Apply & reset keeps the obstacles (they are scenario)
  showDtRatio();
}

void ControlPanel::showStability(const gran::Stability& s) {
  m_dtMax = s.dtMax;
  m_runningRatio = s.ratio;
  showDtRatio();
}

void ControlPanel::showDtRatio() {
  double typed = 0;
  const bool other = readDouble(m_dt, typed) && typed > 0 && std::abs(typed - m_base.dt) > 1e-15 * m_base.dt;
  const double ratio = other && m_dtMax > 0 ? typed / m_dtMax : m_runningRatio;
  const bool bad = ratio > 1.0;
  // Warning colour plus a symbol and text: never colour alone.
  m_dtRatio->setText(
      QString("%1 (dt_max = %2 s)%3%4")
          .arg(ratio, 0, 'f', 3)
          .arg(m_dtMax, 0, 'g', 3)
          .arg(other ? QString(" for the typed dt; running: %1").arg(m_runningRatio, 0, 'f', 3) : QString())
          .arg(bad ? "  \xe2\x9a\xa0 above the stability limit" : ""));
  m_dtRatio->setStyleSheet(bad ? "color: #d55e00; font-weight: bold;" : "");
}

std::optional<gran::SimParams> ControlPanel::editedParams(QString* error) const {
  gran::SimParams p = m_base;
  struct F {
    const QLineEdit* e;
    double* target;
    const char* name;
  } fields[] = {{m_radius, &p.radius, "R"},
                {m_kN, &p.contact.kN, "k_N"},
                {m_gammaN, &p.contact.gammaN, "gamma_N"},
                {m_gammaS, &p.contact.gammaS, "gamma_S"},
                {m_mu, &p.contact.mu, "mu"},
                {m_dt, &p.dt, "dt"},
                {m_lambda, &p.cluster.lambda, "cluster lambda"},
                {m_persistence, &p.cluster.persistence, "persistence"},
                {m_window, &p.profile.window, "profile window"}};
  double restitution = 0;
  if (m_restitution && (!readDouble(m_restitution, restitution) || !(restitution >= 0 && restitution < 1))) {
    if (error)
      *error = QString("e: '%1' is out of range: allowed 0 <= e < 1 (it sets gamma_N)").arg(m_restitution->text());
    return std::nullopt;
  }
  for (const auto& f : fields) {
    if (!readDouble(f.e, *f.target)) {
      if (error) *error = QString("%1: '%2' is not a number (use a '.' decimal point)").arg(f.name, f.e->text());
      return std::nullopt;
    }
  }
  // The form's gamma_N is the input (e only sets it): a scenario's contact.restitution must not override it
  // when the run is rebuilt or saved (gran::applyRestitution).
  p.contact.restitution = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;
  const qulonglong seed = m_seed->text().trimmed().toULongLong(&ok);
  if (!ok) {
    if (error) *error = QString("seed: '%1' is not a non-negative integer").arg(m_seed->text());
    return std::nullopt;
  }
  p.seed = seed;
  if (p.particles.empty()) p.n = m_n->value();
  p.allowUnstableDt = m_allowUnstable->isChecked();
  p.angle = m_angleSpin->value() * kDeg;
  p.bed.roughness = m_roughSpin->value();
  try {
    p.validate();  // the engine's own message names the field and the allowed range
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
  return p;
}

void ControlPanel::syncRestitution(bool fromGamma) {
  gran::SimParams p = m_base;
  double kN = 0, R = 0, gammaN = 0, e = 0;
  if (!readDouble(m_kN, kN) || !readDouble(m_radius, R) || !(kN > 0) || !(R > 0)) return;  // validateForm says why
  p.contact.kN = kN;
  p.radius = R;
  if (fromGamma) {
    if (!readDouble(m_gammaN, gammaN) || gammaN < 0) return;
    p.contact.gammaN = gammaN;
    m_restitution->setText(g(gran::restitutionOf(p)));
  } else {
    if (!readDouble(m_restitution, e) || !(e > 0 && e < 1) || !(gran::restitutionSpeed(p) > 0)) {
      validateForm();
      return;
    }
    m_gammaN->setText(
        g(gran::gammaNForRestitution(e, kN, 0.5 * p.mass, gran::restitutionSpeed(p), p.contact.clampNormal)));
  }
  validateForm();
}

void ControlPanel::validateForm() {
  if (m_syncing) return;
  QString err;
  const bool ok = editedParams(&err).has_value();
  m_validation->setText(ok ? QString() : "\xe2\x9a\xa0 " + err);
  m_validation->setStyleSheet(ok ? "" : "color: #d55e00;");
  m_applyLive->setEnabled(ok);
  m_applyReset->setEnabled(ok);
}

void ControlPanel::applyLive() {
  QString err;
  const auto p = editedParams(&err);
  if (!p) {
    emit message(err);
    return;
  }
  // The controller reports each change it applied (liveApplied) or refused (commandFailed): the panel's
  // base follows what was applied, never what was asked.
  m_controller->setLiveParams(p->contact, p->cluster);
  if (p->dt != m_base.dt || p->allowUnstableDt != m_base.allowUnstableDt)
    m_controller->setTimeStep(p->dt, p->allowUnstableDt);
  if (p->profile.window != m_base.profile.window) m_controller->setProfileWindow(p->profile.window);
}

}  // namespace ui
