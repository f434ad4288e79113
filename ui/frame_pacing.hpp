// SPDX-License-Identifier: MIT
// When the simulation thread builds a frame for the display (pure, unit-tested). A frame at N = 100,000 is
// several MB of copies plus conversions, taken from the simulation's own time: it is built only when the
// display has taken the previous one (so never faster than the screen draws, at most ~60 per second), with
// a slow fallback so plots and the status bar keep moving while the view is hidden or minimised. The
// whole-state diagnostics (energies, stability estimate) are recomputed at most a few times a second.
#pragma once

#include <chrono>

namespace ui {

struct FramePacing {
  using Duration = std::chrono::steady_clock::duration;
  Duration minPeriod = std::chrono::milliseconds(16);         ///< at most ~60 frames per second
  Duration fallbackPeriod = std::chrono::milliseconds(250);   ///< publish even if nobody took the last one
  Duration diagnosticsPeriod = std::chrono::milliseconds(250); ///< energies() + stability() refresh

  /// dirty: the state changed since the last frame; idle: paused (every change is shown at once);
  /// consumed: the display took the last frame; sinceLast: time since the last frame was published.
  bool shouldPublish(bool dirty, bool idle, bool consumed, Duration sinceLast) const {
    if (!dirty) return false;
    if (idle) return true;
    if (sinceLast < minPeriod) return false;
    return consumed || sinceLast >= fallbackPeriod;
  }
  /// Whether a frame may copy the diagnostics of the previous one (computed sinceDiagnostics ago) instead
  /// of recomputing them. Never while idle (a paused state is shown exactly) or after a command.
  bool reuseDiagnostics(bool idle, bool commandApplied, Duration sinceDiagnostics) const {
    return !idle && !commandApplied && sinceDiagnostics < diagnosticsPeriod;
  }
};

}  // namespace ui
