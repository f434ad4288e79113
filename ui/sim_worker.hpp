// SPDX-License-Identifier: MIT
// SimController's simulation-thread half: the state only the sim thread touches, one apply() overload per
// command (sim_commands.hpp), the step batch and the publication of frames and SideData. Private to
// sim_controller.cpp and sim_worker.cpp.
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "drag_spring.hpp"
#include "energy_series.hpp"
#include "profile_window.hpp"
#include "sim_controller.hpp"

namespace ui {

struct SimController::Worker {
  using Clock = std::chrono::steady_clock;
  explicit Worker(SimController& controller) : owner(controller) {
    timeline.timeline = owner.m_timeline.get();
    timeline.sim = &sim;
    drag.owner = &owner;
    drag.sim = &sim;
  }

  SimController& owner;
  std::optional<gran::Simulation> sim;
  gran::SimParams baseParams;  // last applied scenario, for Reset
  std::string name;
  bool running = false;
  bool stepProfiling = false;     // cmd::SetStepProfiling, applied to every new run too
  std::int64_t pendingSteps = 0;  // StepN budget; when it runs out, pause
  SpeedMode mode = SpeedMode::Fastest;
  double factor = 1.0;
  Clock::time_point wallAnchor;
  double simAnchor = 0;
  double secondsPerStep = 1e-5;  // measured, steers the batch size
  EnergySeries energy;
  ProfileWindow profile;
  std::string status;  // blow-up message shown until the run continues
  std::uint64_t serial = 0, sideVersion = 0;
  Clock::time_point lastFrame, lastSide;
  Clock::time_point frameDue;  // the frame clock (FramePacing::nextDue): when the last frame was due
  std::int64_t stepsAtLastFrame = 0;
  double stepsPerSecond = 0;
  bool dirty = true;              // something changed since the last frame
  bool sideDirty = true;          // ... since the last SideData
  bool commandSinceFrame = true;  // a command was applied since the last frame: recompute its diagnostics
  std::shared_ptr<const gran::Frame> lastPublished;  // diagnostics and bed are reused from it (same run only)
  /// Frames built before, refilled once nobody else holds them (makeFrame): at N = 1,000,000 a frame is 32 MB,
  /// and fresh memory costs the simulation thread its page faults every frame.
  std::array<std::shared_ptr<gran::Frame>, 4> spareFrames;
  Clock::time_point lastDiagnostics;
  /// cmd::SetObserver's function as a sampler: it runs at the steps it asks for; an exception it throws
  /// stops it (reported as a failed command), never the run.
  struct ObserverSampler : gran::Sampler {
    std::function<std::int64_t(const gran::Simulation&)> fn;
    std::int64_t due = kNever;
    std::string error;
    std::int64_t nextStep(std::int64_t step) const override { return fn ? std::max(due, step + 1) : kNever; }
    void observe(const gran::Simulation& sim) override;
  } observer;
  /// The timeline's frame recorder (timeline.hpp) as a sampler: it looks at every step a kept frame is due.
  struct TimelineSampler : gran::Sampler {
    Timeline* timeline = nullptr;
    const std::optional<gran::Simulation>* sim = nullptr;
    std::int64_t nextStep(std::int64_t step) const override;
    void observe(const gran::Simulation& s) override { timeline->observe(s); }
  } timeline;
  /// The mouse drag's spring (drag_spring.hpp) as a sampler: while a disk is dragged it renews the external
  /// force on it every spring.every steps, from the disk's state at that step.
  struct DragSampler : gran::Sampler {
    SimController* owner = nullptr;
    std::optional<gran::Simulation>* sim = nullptr;
    std::int64_t id = -1;  // the dragged disk's stable id; -1: no drag
    double targetX = 0, targetZ = 0;
    DragSpring spring;
    std::int64_t nextStep(std::int64_t step) const override {
      return id >= 0 ? (step / spring.every + 1) * spring.every : kNever;
    }
    void observe(const gran::Simulation&) override { update(); }
    /// Sets the spring force from the disk's current state and publishes the drag line.
    void update();
    /// Ends the drag: the force is removed.
    void release();
  } drag;

  /// Applies one command; a failure is reported (commandFailed) and changes nothing.
  void apply(Command& c);
  void apply(cmd::SetAngle& c);
  void apply(cmd::SetRoughness& c);
  void apply(cmd::Pause& c);
  void apply(cmd::Resume& c);
  void apply(cmd::StepN& c);
  void apply(cmd::Reset& c);
  void apply(cmd::Replace& c);
  void apply(cmd::SetSpeed& c);
  void apply(cmd::SetDt& c);
  void apply(cmd::SetLive& c);
  void apply(cmd::SetProfileWindow& c);
  void apply(cmd::SetScheme& c);
  void apply(cmd::SetStepProfiling& c);
  void apply(cmd::Call& c);
  void apply(cmd::SetObserver& c);
  void apply(cmd::Restore& c);
  void apply(cmd::DragStart& c);
  void apply(cmd::DragMove& c);
  void apply(cmd::DragEnd& c);
  void apply(cmd::ToggleObstacle& c);

  bool active() const { return sim && (running || pendingSteps > 0); }
  /// Steps one batch (a few ms of work, cut at the samplers' and the observer's due steps).
  void stepBatch();
  /// Publishes a frame and SideData when due (frame_pacing.hpp).
  void publish();
  std::shared_ptr<gran::Frame> makeFrame(bool reuseDiagnostics = false);
  std::shared_ptr<SideData> makeSide();
  Capture capture();

private:
  void setRunning(bool r);
  void replaced();
  void liveChanged(const char* what);
  void fail(const std::string& message);
  void anchor();
  void configureSampling();
  void configureProfile();
  std::int64_t batchSize(Clock::time_point now) const;
};

}  // namespace ui
