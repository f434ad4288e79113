// SPDX-License-Identifier: MIT
// The dock panels' controls. Live controls (angle, roughness, speed) go to the controller: sliders while they
// move, typed values on Enter or when the field loses focus. The parameter form builds a SimParams, validates
// it with SimParams::validate() (the engine's own message is shown), and applies it live (contact, cluster
// rule, dt, profile window; "Apply live" or Enter in one of those fields) or on "Apply & reset" (anything,
// through a new Simulation). The panel shows what the controller applied (showApplied, setFromParams), so the
// angle and the bed have one source: the running simulation's parameters.
#pragma once

#include <QWidget>

#include <optional>

#include "gran/core/frame.hpp"
#include "gran/core/params.hpp"

class QAction;
class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace ui {

class SimController;

struct RunActions {
  QAction* playPause;
  QAction* step;
  QAction* stepN;
  QAction* reset;
};

class ControlPanel : public QWidget {
  Q_OBJECT
public:
  ControlPanel(SimController* c, const RunActions& actions, QWidget* parent = nullptr);

  /// Shows a simulation's parameters in every field (after a preset, scenario, checkpoint or reset).
  void setFromParams(const gran::SimParams& p);
  /// The parameters of the preset, scenario, lesson or checkpoint just loaded (`name`): what "Revert to
  /// preset" puts back into the form. Apply & reset, Reset and live changes do not change it.
  void setLoaded(const gran::SimParams& p, const QString& name);
  /// "Revert to preset": the form's fields get the loaded parameters back (not applied: Apply live or Apply &
  /// reset then uses them). The live angle and bed are left as they are.
  void revertToLoaded();
  /// A live change the controller applied: the running parameters after it (SimController::liveApplied).
  void showApplied(const gran::SimParams& p, const QString& what);
  /// The engine's stability estimate of the frame shown: dt/dt_max for the running dt and, while the dt
  /// field holds another value, for the typed one.
  void showStability(const gran::Stability& s);
  /// The form's parameters on top of `base`; on failure returns nullopt and sets `error`.
  std::optional<gran::SimParams> editedParams(QString* error) const;
  std::int64_t stepsPerClick() const;

  // Programmatic live changes (menus, tests) that keep the widgets in sync.
  void setAngleDeg(double deg);
  /// The angle by deltaDeg from the one shown (Ctrl+Up/Down), rounded to whole degrees.
  void stepAngle(double deltaDeg);
  double angleDeg() const;
  void setRoughness(double r);
  /// +1: faster (double the real-time factor, past 1000x: as fast as possible); -1: slower (from "as fast as
  /// possible" to real time, then halve). Returns a status line.
  QString changeSpeed(int direction);
  /// Sets the speed control (lessons): a multiple of real time, or as fast as possible.
  void setSpeed(bool realTime, double factor);

  QWidget* runBox() const { return m_runBox; }
  QWidget* chuteBox() const { return m_chuteBox; }
  QWidget* paramBox() const { return m_paramBox; }

signals:
  /// Apply & reset pressed with valid parameters.
  void resetRequested(const gran::SimParams& p);
  void message(const QString& text);

private:
  void buildRun(const RunActions& a);
  void buildChute();
  void buildParams();
  void validateForm();
  void applyLive();
  void showAngleNote(double deg);
  void showDtRatio();
  void sendSpeed();
  /// The parameter form's fields (not the live angle and bed) from p.
  void fillForm(const gran::SimParams& p);
  /// live: Enter applies the form live (the field is one "Apply live" changes).
  /// key: the field's glossary entry (glossary.hpp), its tooltip; action: how a change is applied.
  QLineEdit* addField(QFormLayout* form, const QString& label, const QString& unit, const char* key,
                      const QString& action, bool live);

  SimController* m_controller;
  gran::SimParams m_base;  // parameters of the running simulation; fields the form does not show come from it
  QWidget *m_runBox, *m_chuteBox, *m_paramBox;
  // run
  QSpinBox* m_stepN;
  QComboBox* m_speedMode;
  QDoubleSpinBox* m_speedFactor;
  // chute
  QSlider* m_angleSlider;
  QDoubleSpinBox* m_angleSpin;
  QRadioButton *m_smooth, *m_rough, *m_custom;
  QSlider* m_roughSlider;
  QDoubleSpinBox* m_roughSpin;
  QTimer* m_roughDebounce;
  bool m_syncing = false;
  // parameters
  QSpinBox* m_n;
  QLineEdit *m_radius, *m_kN, *m_gammaN, *m_gammaS, *m_mu, *m_dt, *m_lambda, *m_persistence, *m_seed, *m_window;
  QLineEdit* m_restitution = nullptr;  ///< e at sqrt(g R), shown beside gamma_N and editable either way
  /// Keeps e and gamma_N consistent after one of them was edited (gran/core/restitution.hpp).
  void syncRestitution(bool fromGamma);
  QCheckBox* m_allowUnstable;
  QLabel* m_dtRatio;
  QLabel* m_angleNote;
  double m_dtMax = 0;  // engine's stability limit for the running contact law and scheme [s]
  double m_runningRatio = 0;
  QLabel* m_validation;
  QPushButton *m_applyLive, *m_applyReset, *m_revert;
  std::optional<gran::SimParams> m_loaded;  ///< the last loaded preset's or scenario's parameters
  QString m_loadedName;
};

}  // namespace ui
