// SPDX-License-Identifier: MIT
// The run's history for the timeline scrubber (docs/GUI.md, "Timeline"): frames at a fixed interval of
// simulated time, full engine states (Simulation::serialize) at a coarser interval and at every live change,
// and the live changes themselves as events (chart markers). Memory-bounded: when either budget is exceeded
// the oldest frames and states go first (a ring). Written by the simulation thread only (observe()), read by
// the GUI thread under a short lock; frames are immutable and shared, so readers never copy disk data.
//
// Optionally (setSpill, View ▸ Timeline in the app) the frames the memory budget would drop go to disk instead
// (timeline_spill.hpp), up to a size cap, and the scrubber still reaches them: frame(i) reads such a frame back.
// Full states are never spilled (a moment older than the oldest kept state can be watched, not continued from).
//
// Why states at every change: "continue from here" restores the newest state at or before the chosen frame
// and steps forward to it. The engine is deterministic (bit-identical for every thread count), so this
// reproduces the frame exactly, provided no live change happened in between; a state recorded at the very
// step a change took effect guarantees that.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gran/core/frame.hpp"
#include "gran/core/simulation.hpp"
#include "timeline_spill.hpp"

namespace ui {

/// A live change seen by the timeline: the chute angle, the bed, dt, the scheme or a contact parameter.
struct TimelineEvent {
  std::int64_t step = 0;
  double time = 0;    ///< [s]
  std::string label;  ///< e.g. "angle 20 -> 25 deg"
};

/// A full engine state kept for "continue from here".
struct TimelineState {
  std::int64_t step = 0;
  double time = 0;                                          ///< [s]
  std::shared_ptr<const std::vector<unsigned char>> bytes;  ///< Simulation::serialize()
};

class Timeline {
public:
  struct Limits {
    std::size_t frameBytes = std::size_t(256) << 20;  ///< budget for the kept frames [bytes]
    std::size_t stateBytes = std::size_t(64) << 20;   ///< budget for the kept full states [bytes]
    double frameInterval = 0.02;  ///< simulated time between kept frames [s] (50 per simulated second)
    double stateInterval = 0.5;   ///< simulated time between periodic full states [s]
  };
  explicit Timeline(Limits limits);
  Timeline() : Timeline(Limits{}) {}

  // --- any thread ---
  /// Frames beyond the memory budget go to disk, up to `capBytes` there (the oldest on disk go first); 0: off
  /// (they are dropped, and those on disk are deleted). The folder is made under `root` on first use.
  void setSpill(std::size_t capBytes, const QString& root = QDir::tempPath());
  std::size_t spillCap() const;
  /// Frames on disk, their bytes, and the folder ("" before the first spill).
  std::size_t spilledCount() const;
  std::size_t spilledBytes() const;
  QString spillPath() const;
  /// Why frames could not be kept on disk (a full disk, no temp folder); empty when all went well. After such
  /// a failure the timeline drops frames again until setSpill is called anew.
  std::string spillError() const;

  // --- simulation thread ---
  /// A new run (preset, scenario, checkpoint): forget everything and record its first frame and state.
  void reset(const gran::Simulation& sim);
  /// Call after commands were applied and after every batch of steps. Records a frame (and a state) when due,
  /// records an event and a state when a parameter changed, and drops what lies after the current step when
  /// the run went back (a blow-up rollback, or "continue from here": the history then branches).
  void observe(const gran::Simulation& sim);
  /// The run was set back to an earlier kept moment ("continue from here"): drop what lies after it, without
  /// taking the parameter difference to the dropped future for a live change.
  void rewound(const gran::Simulation& sim);
  /// Steps until the next frame is due (>= 1): the controller cuts its batches there.
  std::int64_t stepsToNext(const gran::Simulation& sim) const;

  // --- any thread ---
  std::size_t frameCount() const;
  /// Frame i, oldest first, those on disk included (read back from disk); nullptr if out of range or unreadable.
  std::shared_ptr<const gran::Frame> frame(std::size_t i) const;
  /// Index of the newest kept frame at or before `time` [s] (0 if all are later); nullopt if empty.
  std::optional<std::size_t> indexAtTime(double time) const;
  /// Times of the kept frames [s], oldest first.
  std::vector<double> frameTimes() const;
  /// The newest kept state at or before `step`.
  std::optional<TimelineState> stateAtOrBefore(std::int64_t step) const;
  std::size_t stateCount() const;
  std::vector<TimelineEvent> events() const;
  /// Bytes held by frames and by states (estimates of the heap used).
  std::size_t frameBytes() const;
  std::size_t stateBytes() const;
  /// Frames dropped to stay within the budgets (memory, and the disk's when spilling) since the run started.
  std::int64_t framesEvicted() const;
  /// Increases whenever anything changed (readers compare it to skip work).
  std::uint64_t version() const;
  const Limits& limits() const { return m_limits; }

  /// Approximate heap size of a frame [bytes].
  static std::size_t bytesOf(const gran::Frame& f);

private:
  /// The parameters a user can change live (a copy of SimParams would copy its explicit particle list).
  struct Knobs {
    double angle = 0, roughness = 0, dt = 0, kN = 0, gammaN = 0, gammaS = 0, mu = 0, lambda = 0, persistence = 0;
    gran::Scheme scheme = gran::Scheme::Gear6;
    std::int64_t bedVersion = 0;
  };
  static Knobs knobsOf(const gran::Simulation& sim);
  /// What a live change looks like; empty if nothing differs.
  static std::string describeChange(const Knobs& before, const Knobs& after);
  void recordFrame(const gran::Simulation& sim);
  void recordState(const gran::Simulation& sim);
  void truncateAfter(std::int64_t step);
  void dropKeptAt(std::int64_t step);
  void enforceBudget();
  /// Writes the frames enforceBudget moved to m_spilling (outside the lock), then keeps the disk within its cap.
  void flushSpill();
  void clearSpilledLocked();
  std::int64_t frameEvery(const gran::Simulation& sim) const;
  std::int64_t stateEvery(const gran::Simulation& sim) const;

  Limits m_limits;
  mutable std::mutex m_mutex;
  /// A frame on disk: what the index needs without reading it.
  struct Spilled {
    std::int64_t step = 0;
    double time = 0;
    std::uint64_t key = 0;
    std::size_t bytes = 0;
  };
  // The index runs over m_spilled (oldest), then m_spilling (being written), then m_frames (in memory).
  std::deque<Spilled> m_spilled;
  std::deque<std::shared_ptr<const gran::Frame>> m_spilling;
  std::shared_ptr<FrameSpill> m_spill;
  std::size_t m_spillCap = 0, m_spillBytes = 0;
  std::uint64_t m_spillKey = 0;
  std::string m_spillError;
  mutable std::pair<std::uint64_t, std::shared_ptr<const gran::Frame>> m_lastRead;  // scrubbing re-reads one
  std::deque<std::shared_ptr<const gran::Frame>> m_frames;
  std::deque<TimelineState> m_states;
  std::vector<TimelineEvent> m_events;
  std::size_t m_frameBytes = 0, m_stateBytes = 0;
  std::int64_t m_evicted = 0;
  std::uint64_t m_version = 0;
  // simulation thread only
  std::optional<Knobs> m_lastKnobs;
  std::int64_t m_lastFrameStep = -1, m_lastStateStep = -1;
  std::uint64_t m_serial = 0;
};

}  // namespace ui
