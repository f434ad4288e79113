// SPDX-License-Identifier: MIT
// When the simulation thread builds a frame for the display (pure, unit-tested). A frame at N = 100,000 is
// several MB of copies plus conversions, taken from the simulation's own time: it is built only when the
// display has taken the previous one (so never faster than the screen draws, at most ~60 per second), with
// a slow fallback so plots and the status bar keep moving while the view is hidden or minimised. The
// whole-state diagnostics (energies, stability estimate) are recomputed at most a few times a second (once a
// second from 200,000 disks).
#pragma once

#include <chrono>
#include <cstddef>

namespace ui {

struct FramePacing {
  using Duration = std::chrono::steady_clock::duration;
  Duration minPeriod = std::chrono::milliseconds(16);       ///< at most ~60 frames per second
  Duration largeMinPeriod = std::chrono::milliseconds(33);  ///< at most ~30 frames per second for large N
  std::size_t largeN = 20000;  ///< from this many disks a frame costs the simulation's core time: throttle
  Duration fallbackPeriod = std::chrono::milliseconds(250);     ///< publish even if nobody took the last one
  Duration diagnosticsPeriod = std::chrono::milliseconds(250);  ///< energies() + stability() refresh
  /// From hugeN disks the refresh is once a second: each of the two passes costs a third of a step, and at
  /// N = 1,000,000 a step is tens of milliseconds (at a few frames a second they were recomputed every frame).
  Duration hugeDiagnosticsPeriod = std::chrono::seconds(1);
  std::size_t hugeN = 200000;

  /// dirty: the state changed since the last frame; idle: paused (every change is shown at once);
  /// consumed: the display took the last frame; sinceLast: time since the last frame was due (nextDue).
  /// n: mobile disks. At large N the display is throttled to ~30 frames/s: on a 2-core machine every frame
  /// drawn is CPU taken from the simulation (docs/GUI.md, "Performance"), and 30 is plenty to follow a flow.
  bool shouldPublish(bool dirty, bool idle, bool consumed, Duration sinceLast, std::size_t n = 0) const {
    if (!dirty) return false;
    if (idle) return true;
    if (sinceLast < (n >= largeN ? largeMinPeriod : minPeriod)) return false;
    return consumed || sinceLast >= fallbackPeriod;
  }
  /// The frame clock: when the frame just published was due, given when the last one was due. Frames fall
  /// due every period, not a period after the last publish: the worker checks between batches of about 4 ms,
  /// and measuring from the publish added up to a batch to every period (53 frames/s at N = 400 with a
  /// 16 ms period, BENCHMARKS.md). After a gap (paused, a slow display, the first frame) the clock restarts
  /// from now, so it never bursts to catch up.
  template <class TimePoint>
  TimePoint nextDue(TimePoint lastDue, TimePoint now, std::size_t n = 0) const {
    const Duration period = n >= largeN ? largeMinPeriod : minPeriod;
    return now - lastDue < 2 * period ? lastDue + period : now;
  }
  /// Whether a frame may copy the diagnostics of the previous one (computed sinceDiagnostics ago) instead
  /// of recomputing them. Never while idle (a paused state is shown exactly) or after a command. n: mobile disks.
  bool reuseDiagnostics(bool idle, bool commandApplied, Duration sinceDiagnostics, std::size_t n = 0) const {
    return !idle && !commandApplied && sinceDiagnostics < (n >= hugeN ? hugeDiagnosticsPeriod : diagnosticsPeriod);
  }
};

}  // namespace ui
