// SPDX-License-Identifier: MIT
// Live plots (Qt Charts): E_tr and E_rot against time (the paper's energy figures) and the height profiles
// against h: density, mean v_x, cluster density (the paper's profile figures). Sampled from the controller
// at ~10 Hz with QXYSeries::replace() (one bulk update per series, never append per point).
#pragma once

#include <QColor>
#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QLogValueAxis;
class QValueAxis;

namespace ui {

class SimController;

class ChartsPanel : public QWidget {
  Q_OBJECT
public:
  explicit ChartsPanel(SimController* c, QWidget* parent = nullptr);

  struct Plot {
    QString name;  ///< file-name friendly: energy, density, velocity, clusters
    QChartView* view;
  };
  const std::vector<Plot>& plots() const { return m_plots; }
  void setDark(bool dark);
  /// Refreshes now (also done by the 10 Hz timer); public for tests and exports.
  void refresh();
  /// Points currently in the series (for tests).
  int energyPoints() const;
  int profilePoints() const;
  /// Vertical lines on the energy chart where a live change happened (from the controller's timeline).
  int markerCount() const { return int(m_markers.size()); }
  /// The pen colour of the energy chart's series (0: E_tr, 1: E_rot): the same in both themes (tests).
  QColor energyColor(int series) const;
  /// A vertical cursor on the energy chart at this time [s] (the timeline's shown moment); nullopt: none.
  void setCursor(std::optional<double> time);
  /// A logarithmic energy axis (E_rot is orders of magnitude below E_tr); samples <= 0 are left out then.
  void setEnergyLog(bool on);
  bool energyLog() const { return m_log; }
  /// Time spent in refresh() so far [s] and its calls (benchmarks; --measure).
  double refreshSeconds() const { return m_refreshSeconds; }
  int refreshes() const { return m_refreshes; }

private:
  struct Chart {
    QChart* chart = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
    std::vector<QLineSeries*> series;
    std::vector<QColor> colors;  ///< per series, the same in every theme
  };
  Chart makeChart(const QString& title, const QString& xTitle, const QString& yTitle, const QStringList& names,
                  const std::vector<QColor>& colors);
  static void fitAxes(Chart& c, bool includeZeroY);
  static void setTicks(QValueAxis* a, double lo, double hi, double step);
  static void styleChart(Chart& c);
  void updateMarkers();
  void placeVertical(QLineSeries* s, double t) const;
  void fitEnergyLog();

  SimController* m_controller;
  QTimer m_timer;
  Chart m_energy, m_density, m_velocity, m_cluster;
  std::vector<Plot> m_plots;
  std::uint64_t m_lastSide = 0, m_lastProfileSerial = 0;  // SideData::version and Frame::serial shown
  // The profile shown: window, snapshots, N and L (it changes every half window, not every frame).
  std::array<double, 5> m_lastProfile{-1, -1, -1, -1, -1};
  std::vector<QLineSeries*> m_markers;  // one per timeline event, on the energy chart
  QLineSeries* m_cursor = nullptr;
  QLogValueAxis* m_energyLogY = nullptr;  // replaces m_energy.y while m_log
  bool m_log = false;
  std::optional<double> m_cursorTime;
  std::uint64_t m_markerVersion = 0;
  double m_refreshSeconds = 0;
  int m_refreshes = 0;
};

}  // namespace ui
