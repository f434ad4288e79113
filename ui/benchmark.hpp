// SPDX-License-Identifier: MIT
// chute-gui --measure SECONDS: the repeatable "GUI at scale" measurement (docs/GUI.md, BENCHMARKS.md).
// 1. Copies the running state (on the sim thread, paused) and steps the copy headless on the GUI thread for
//    SECONDS with the same thread count: the headless reference, with nothing else running.
// 2. Resumes the displayed run; after 2 s of warm-up counts, over SECONDS, the steps the sim thread did,
//    the frames it built and the frames the view painted, and the GUI thread's time per painted frame
//    (instance build, upload, draw, overlays, charts).
// 3. Prints one key=value line per group on stdout and exits the application.
#pragma once

#include <QElapsedTimer>
#include <QObject>

namespace ui {

class SimController;
class ViewportWidget;
class ChartsPanel;

class Benchmark : public QObject {
  Q_OBJECT
public:
  Benchmark(SimController* c, ViewportWidget* v, ChartsPanel* charts, double seconds, QObject* parent);
  /// Starts the measurement (the event loop must run).
  void start();

private:
  void headless();
  void displayed();

  SimController* m_controller;
  ViewportWidget* m_viewport;
  ChartsPanel* m_charts;
  double m_seconds;
  double m_headlessStepsPerSecond = 0, m_headlessStepsPerCpuSecond = 0;
  std::int64_t m_n = 0;
};

}  // namespace ui
