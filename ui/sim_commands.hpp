// SPDX-License-Identifier: MIT
// Commands from the GUI to the simulation thread. They are queued under a mutex and applied between step
// batches only (Box2D's "locked world" rule), so the engine never sees a change in the middle of a step.
// Each command is one type with its own apply overload (sim_worker.cpp); SimController only queues them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "gran/core/params.hpp"
#include "gran/core/simulation.hpp"

namespace ui {

enum class SpeedMode {
  Fastest,  ///< step as fast as the machine allows
  RealTime  ///< simulated time advances `factor` times as fast as wall-clock time
};

namespace cmd {
struct SetAngle {
  double rad;
};
struct SetRoughness {
  double r;
};
struct Pause {};
struct Resume {};
struct StepN {
  std::int64_t n;
};  ///< run n more steps, then pause (works whether running or paused)
/// Build a new Simulation from params (on the sim thread). Empty name: rebuild the last applied scenario.
/// run: whether the new run starts running; nullopt keeps the current state (as it is when applied).
struct Reset {
  std::shared_ptr<const gran::SimParams> params;
  std::string name;
  std::optional<bool> run;
};
/// Continue from a simulation built elsewhere (a loaded checkpoint).
struct Replace {
  std::shared_ptr<gran::Simulation> sim;
  std::string name;
};
struct SetSpeed {
  SpeedMode mode;
  double factor;
};
struct SetDt {
  double dt;
  bool allowUnstable;
};
struct SetLive {
  gran::ContactParams contact;
  gran::ClusterParams cluster;
};
struct SetProfileWindow {
  double seconds;
};
/// The integrator, switched between steps (Simulation::setScheme).
struct SetScheme {
  gran::Scheme scheme;
};
/// Times the step's phases (Simulation::setStepProfiling) for View > Step profile; kept for new runs.
struct SetStepProfiling {
  bool on;
};
/// Runs arbitrary code on the sim thread between batches (exports, checkpoints).
struct Call {
  std::function<void(gran::Simulation*)> fn;
};
/// Installs (empty fn: removes) a step observer: fn(sim) runs on the sim thread when installed and then at
/// the steps it asks for: it returns how many steps may pass before it must run again (>= 1). It is one of
/// the worker's samplers in gran::stepObserved, so it sees exactly those steps (the Reproduce menu's
/// recorder). A new simulation removes it; an exception it throws removes it and is reported.
struct SetObserver {
  std::function<std::int64_t(const gran::Simulation&)> fn;
};
/// Timeline "continue from here": restore the newest kept full state at or before `step`, step forward to
/// `step` (deterministic: the same frame as recorded), drop the history after it, and run if `run`
/// (timeline.hpp).
struct Restore {
  std::int64_t step;
  bool run;
};
/// The mouse drag (the Box2D testbed's mouse joint, drag_spring.hpp): DragStart picks the mobile disk whose
/// body contains (x, z) [m] on the sim thread (by its stable id; none: nothing happens), DragMove moves the
/// pointer, DragEnd releases the disk. The spring acts while the run steps.
struct DragStart {
  double x, z;
};
struct DragMove {
  double x, z;
};
struct DragEnd {};
/// Shift+click: removes the obstacle (a fixed disk that is not the bed) containing (x, z), or else places
/// one of radius r [m] there (Simulation::addFixedDisk: mobile disks it overlaps are lifted clear).
struct ToggleObstacle {
  double x, z, r;
};
}  // namespace cmd

using Command = std::variant<cmd::SetAngle, cmd::SetRoughness, cmd::Pause, cmd::Resume, cmd::StepN, cmd::Reset,
                             cmd::Replace, cmd::SetSpeed, cmd::SetDt, cmd::SetLive, cmd::SetProfileWindow,
                             cmd::SetScheme, cmd::SetStepProfiling, cmd::Call, cmd::SetObserver, cmd::Restore,
                             cmd::DragStart, cmd::DragMove, cmd::DragEnd, cmd::ToggleObstacle>;

}  // namespace ui
