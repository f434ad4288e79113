// SPDX-License-Identifier: MIT
// Owns the simulation thread. GUI -> sim: a mutex-protected command queue drained between step batches.
// Sim -> GUI: immutable frames through gran::FrameMailbox (latest wins, built only when the display took the
// previous one, at most ~60 per second; frame_pacing.hpp) and a small
// SideData record (energy series, provenance) at ~10 Hz. The GUI pulls both on its own timers; the only
// signals are rare state changes. No lock is held while stepping or drawing.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <condition_variable>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gran/core/frame.hpp"
#include "gran/io/io.hpp"
#include "sim_commands.hpp"
#include "timeline.hpp"

namespace ui {

/// Published by the sim thread together with frames, at a lower rate. Immutable once published.
struct SideData {
  std::uint64_t version = 0;  ///< increases with every publication (compare this, not pointers)
  std::uint64_t frameSerial = 0;
  std::vector<gran::EnergySample> energy;  ///< whole run, evenly decimated for the chart (EnergySeries::chart)
  gran::Metadata provenance;               ///< gran::provenance() of the current state
  gran::SimParams params;                  ///< the running simulation's parameters (with live changes)
  std::string scenarioName;
  std::vector<std::string> warnings;  ///< Simulation::warnings()
  gran::StepProfile stepProfile;      ///< sums since profiling began for this run (zero while off)
  bool running = false;
};

/// CPU time of the calling thread [ns] (benchmarks: separates scheduling from the cost of the work).
std::int64_t threadCpuNanoseconds();

/// Counters of the simulation thread since it started (benchmarks: --measure).
struct SimStats {
  std::int64_t steps = 0;            ///< steps done
  double stepSeconds = 0;            ///< wall time inside Simulation::step()
  double stepCpuSeconds = 0;         ///< the sim thread's CPU time inside Simulation::step()
  std::int64_t framesPublished = 0;  ///< frames built for the display
  double frameSeconds = 0;           ///< wall time building them (fillFrame and the profile copy)
};

/// A consistent picture of one instant, taken on the sim thread (for exports).
struct Capture {
  std::shared_ptr<const gran::Frame> frame;
  std::shared_ptr<const SideData> side;
  std::vector<gran::EnergySample> energy;  ///< every sample kept (EnergySeries::full), for the CSV
  std::int64_t energyThinning = 1;         ///< EnergySeries::thinning(): 1 = every sample taken
  double energyInterval = 0;               ///< sampling interval [s] before any thinning
};

/// The mouse drag as the sim thread last saw it: the spring from the dragged disk to the pointer [m].
struct DragLine {
  bool active = false;
  double diskX = 0, diskZ = 0, targetX = 0, targetZ = 0;
  std::int64_t id = -1;  ///< the dragged disk's stable id
};

class SimController : public QObject {
  Q_OBJECT
public:
  explicit SimController(QObject* parent = nullptr);
  /// Requests stop and joins the worker (safe while it is running).
  ~SimController() override;

  // --- commands (GUI thread; any thread is safe) ---
  void start(const gran::SimParams& p, const std::string& name, bool run = true);
  void setAngle(double rad) { post(cmd::SetAngle{rad}); }
  void setRoughness(double r) { post(cmd::SetRoughness{r}); }
  void pause() { post(cmd::Pause{}); }
  void resume() { post(cmd::Resume{}); }
  void togglePause() { isRunning() ? pause() : resume(); }
  void stepN(std::int64_t n) { post(cmd::StepN{n}); }
  void reset() { post(cmd::Reset{nullptr, {}, std::nullopt}); }
  void setSpeed(SpeedMode mode, double factor) { post(cmd::SetSpeed{mode, factor}); }
  void setTimeStep(double dt, bool allowUnstable) { post(cmd::SetDt{dt, allowUnstable}); }
  void setLiveParams(const gran::ContactParams& c, const gran::ClusterParams& cl) { post(cmd::SetLive{c, cl}); }
  void setProfileWindow(double seconds) { post(cmd::SetProfileWindow{seconds}); }
  void setScheme(gran::Scheme s) { post(cmd::SetScheme{s}); }
  void setStepProfiling(bool on) { post(cmd::SetStepProfiling{on}); }
  /// See cmd::SetObserver.
  void setObserver(std::function<std::int64_t(const gran::Simulation&)> fn) { post(cmd::SetObserver{std::move(fn)}); }
  void replaceSimulation(gran::Simulation sim, const std::string& name);
  /// See cmd::Restore (failure: commandFailed, nothing changed).
  void continueFrom(std::int64_t step, bool run = true) { post(cmd::Restore{step, run}); }
  /// The mouse drag (cmd::DragStart ...) and Shift+click obstacles (cmd::ToggleObstacle), world coordinates [m].
  void dragStart(double x, double z) { post(cmd::DragStart{x, z}); }
  void dragMove(double x, double z) { post(cmd::DragMove{x, z}); }
  void dragEnd() { post(cmd::DragEnd{}); }
  void toggleObstacle(double x, double z, double r) { post(cmd::ToggleObstacle{x, z, r}); }
  /// The drag's spring as last applied on the sim thread (for drawing it).
  DragLine dragLine() const {
    std::lock_guard lock(m_dragMutex);
    return m_dragLine;
  }
  /// Runs fn(sim) on the sim thread between batches. The future is broken if there is no simulation.
  template <class R>
  std::future<R> call(std::function<R(gran::Simulation&)> fn) {
    auto task = std::make_shared<std::packaged_task<R(gran::Simulation&)>>(std::move(fn));
    auto fut = task->get_future();
    post(cmd::Call{[task](gran::Simulation* s) {
      if (s) (*task)(*s);
    }});
    return fut;
  }
  /// A consistent frame + provenance + energy series of one instant (waits for the current batch).
  std::future<Capture> capture();

  // --- state (any thread) ---
  std::shared_ptr<const gran::Frame> latestFrame() const { return m_mailbox.latest(); }
  /// The display has drawn the frame with this serial: the sim thread may build the next one (frames are built
  /// only as fast as they are shown; frame_pacing.hpp).
  void frameShown(std::uint64_t serial) { m_mailbox.markShown(serial); }
  SimStats stats() const {
    return {m_stepsDone.load(), 1e-9 * double(m_stepNs.load()), 1e-9 * double(m_stepCpuNs.load()),
            m_framesPublished.load(), 1e-9 * double(m_frameBuildNs.load())};
  }
  std::shared_ptr<const SideData> side() const;
  bool isRunning() const { return m_running.load(); }
  /// The run's history (recorded on the sim thread; readable from any thread).
  const Timeline& timeline() const { return *m_timeline; }
  /// View > Timeline: the frames beyond the memory budget go to disk, up to capBytes (0: dropped). Any thread.
  void setTimelineSpill(std::size_t capBytes) { m_timeline->setSpill(capBytes); }

signals:
  void runningChanged(bool running);
  /// The engine detected a blow-up; the run is paused and the state is the last good one.
  void blowUp(const QString& message);
  /// A command could not be applied (e.g. an unstable dt, bad parameters); nothing changed.
  void commandFailed(const QString& message);
  /// A live change was applied: `params` are the running simulation's parameters after it (the engine may
  /// have clamped a value), `what` names the change ("angle", "dt", ...).
  void liveApplied(const gran::SimParams& params, const QString& what);
  /// A new simulation was built or loaded: its parameters and its set-up warnings (Simulation::warnings()).
  void simulationReplaced(const gran::SimParams& params, const QStringList& warnings);
  /// The run went back to a kept moment of its timeline (continueFrom): `params` are that moment's.
  void restored(const gran::SimParams& params, qint64 step);

private:
  struct Worker;  // the sim thread's state and the commands' effects: sim_worker.hpp
  void post(Command c);
  void run(std::stop_token st);

  gran::FrameMailbox m_mailbox;
  mutable std::mutex m_sideMutex;
  std::shared_ptr<const SideData> m_side;

  std::mutex m_queueMutex;
  std::condition_variable m_wake;
  std::vector<Command> m_queue;
  bool m_stop = false;
  std::atomic<bool> m_running{false};
  std::atomic<std::int64_t> m_stepsDone{0}, m_stepNs{0}, m_stepCpuNs{0}, m_framesPublished{0}, m_frameBuildNs{0};

  mutable std::mutex m_dragMutex;
  DragLine m_dragLine;  // written by the sim thread (DragSampler), read by the view

  std::shared_ptr<Timeline> m_timeline = std::make_shared<Timeline>();  // written by the sim thread only
  std::unique_ptr<Worker> m_worker;                                     // state touched only by the sim thread
  std::jthread m_thread;  // last member: started after, joined before everything above
};

}  // namespace ui
