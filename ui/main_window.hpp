// SPDX-License-Identifier: MIT
// The main window: builds the view, the docks, the banner and the status bar, builds the menus from action
// tables (main_window_menus.cpp, ActionTable), and wires the widgets to the controller. What it opens
// (presets, scenarios, checkpoints), the theme, the view style and presentation mode are its own; exports go
// through Exporter, the Reproduce menu through ReproduceController, the scripted screenshot mode through
// ScriptedScreenshot.
#pragma once

#include <QMainWindow>
#include <QTimer>

#include <memory>

#include "app_options.hpp"
#include "exporter.hpp"
#include "figure_view.hpp"
#include "frame_to_instances.hpp"
#include "theme.hpp"

class QDockWidget;

namespace ui {

class ActionTable;
class Banner;
class CaptionBar;
class DiskInspector;
class LessonsPanel;
class TimelineBar;
class VideoRecorder;
class ChartsPanel;
class ControlPanel;
class RecentFiles;
class RegimeMapPanel;
class ReproduceController;
class SimController;
class StatusReadout;
class ViewportWidget;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(const AppOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  SimController* controller() const { return m_controller.get(); }
  ViewportWidget* viewport() const { return m_viewport; }
  ChartsPanel* charts() const { return m_charts; }
  ControlPanel* controls() const { return m_controls; }
  ReproduceController* reproduce() const { return m_reproduce; }
  ActionTable* actionTable() const { return m_actions; }
  RegimeMapPanel* regimeMap() const { return m_regimeMap; }
  const Exporter& exporter() const { return *m_exporter; }
  // the classroom features (main_window_classroom.cpp)
  TimelineBar* timelineBar() const { return m_timelineBar; }
  CaptionBar* caption() const { return m_caption; }
  LessonsPanel* lessonsPanel() const { return m_lessonsPanel; }
  DiskInspector* inspector() const { return m_inspector; }
  VideoRecorder* recorder() const { return m_recorder; }
  /// Sets up lesson `index` of Help > Lessons; 0 is the first demo.
  void startLesson(int index);
  /// View > Scales: lock the colour and stick scales [m/s], [rad/s] (0: auto per frame).
  void setLockedScales(double speed, double spin);
  /// Loads a scenario file; returns an error message or empty.
  QString openScenario(const QString& path);
  QString openCheckpoint(const QString& path);
  /// Loads a complete scenario given as JSON text, paused (Explore > Regime map); returns an error or empty.
  QString openScenarioText(const QString& json, const QString& name);
  /// Shows Explore > Regime map on a sweep database (an error in a dialog; --regime-map checks it at start).
  void openRegimeMap(const QString& path);
  void loadPreset(const QString& name);
  void setColorMode(ColorMode m);
  void setTheme(Theme t);
  bool bannerVisible() const;
  QString bannerText() const;

protected:
  void closeEvent(QCloseEvent* e) override;

private:
  // main_window_menus.cpp: the action tables
  void buildFileMenu();
  void buildSimulationMenu();
  void buildViewMenu();
  void buildExportMenu();
  void buildHelpMenu();
  // main_window_explore.cpp: Explore > Regime map
  void buildExploreMenu();
  QString askSave(const QString& title, const QString& filter, const QString& suffix);
  /// An export's result: the error in a dialog (saying nothing was lost), or okMessage in the status bar.
  void report(const QString& title, const QString& error, const QString& okMessage);
  /// An open's result: the error in a dialog (saying the current run continues).
  void reportOpen(const QString& title, const QString& error);
  // main_window.cpp
  void buildDocks();
  void wireController();
  void applyOptions();
  void restoreSettings();
  void updateStatus();
  void showBanner(const QString& html);
  void togglePresentation(bool on);
  void applyViewStyle();
  /// Remembers the colour mode and map (QSettings) the user chose in View ▸ Colour: only the user's own choice,
  /// never a lesson's or a figure's, so a lesson does not change what the next launch shows.
  void rememberViewStyle();
  void applyFigureView(const FigureView& view);
  void setScenarioName(const QString& name);
  void startMeasure(double seconds);
  // main_window_classroom.cpp: the Inspector and Lessons docks, View > Scales, Help > Lessons, Export > Record video
  void buildClassroom();

  AppOptions m_options;
  std::unique_ptr<SimController> m_controller;  // outlives nothing that reads it: reset in the destructor first
  ViewportWidget* m_viewport = nullptr;
  ChartsPanel* m_charts = nullptr;
  ControlPanel* m_controls = nullptr;
  std::unique_ptr<Exporter> m_exporter;
  ActionTable* m_actions = nullptr;
  QDockWidget *m_controlDock = nullptr, *m_plotDock = nullptr, *m_profileDock = nullptr;
  ReproduceController* m_reproduce = nullptr;
  RegimeMapPanel* m_regimeMap = nullptr;
  QDockWidget* m_regimeDock = nullptr;
  RecentFiles* m_recent = nullptr;
  Banner* m_banner = nullptr;
  StatusReadout* m_readout = nullptr;
  TimelineBar* m_timelineBar = nullptr;  // the scrubber under the view
  CaptionBar* m_caption = nullptr;       // a lesson's caption above the view
  LessonsPanel* m_lessonsPanel = nullptr;
  QDockWidget* m_lessonsDock = nullptr;
  DiskInspector* m_inspector = nullptr;  // a click on a disk
  QDockWidget* m_inspectorDock = nullptr;
  VideoRecorder* m_recorder = nullptr;  // Export > Record video
  QString m_recordPath;
  double m_speedScale = 0, m_spinScale = 0;  // View > Scales: 0 = auto per frame
  QTimer m_statusTimer;
  Theme m_theme = Theme::Light;
  QString m_scenarioName = "demo";
  QByteArray m_stateBeforePresentation;
  double m_fontBeforePresentation = 0;
  bool m_scripted = false;
  bool m_startRunning = true;
  bool m_layoutRestored = false;  // a saved dock layout of this version was restored
};

}  // namespace ui
