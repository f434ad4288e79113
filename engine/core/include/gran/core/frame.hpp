// SPDX-License-Identifier: MIT
// An immutable picture of the simulation for a renderer, and the latest-wins mailbox that carries it
// from the simulation thread to the GUI thread (docs/ARCHITECTURE.md, "Threads and data flow").
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gran/core/profiles.hpp"
#include "gran/core/simulation.hpp"

namespace gran {

/// Filled on the simulation thread by fillFrame(); never modified after publication.
struct Frame {
  std::uint64_t serial = 0;  ///< increases with every published frame
  std::int64_t step = 0;
  double time = 0;                                 ///< [s]
  double length = 0;                               ///< chute length L [m]
  double radius = 0;                               ///< nominal R [m]
  double angle = 0;                                ///< chute angle [rad]
  double dt = 0;                                   ///< [s]
  std::vector<float> x, z, vx, vz, omega, phi, r;  ///< mobile disks [m], [m/s], [rad/s], [rad], [m]
  std::vector<std::int32_t> clusterId;             ///< -1 = not in a cluster
  std::vector<float> bedX, bedZ, bedR;             ///< fixed disks [m]
  std::int64_t bedVersion = 0;
  std::vector<WallParams> walls;  ///< flat walls (scenario version 2): z [m] and which side the flow is on
  Energies energies;
  Stability stability;
  int clusterCount = 0, largestCluster = 0;
  double clusterFraction = 0;
  double maxOverlapRatio = 0;  ///< largest xi / R_S [-]
  HeightProfile profile;       ///< the averaged profile over the current window (may be empty)
  double stepsPerSecond = 0;   ///< measured by the publisher
  std::string status;          ///< e.g. the blow-up message; empty when all is well
};

/// Fills a frame from a simulation (the caller sets serial, profile, stepsPerSecond, status).
/// With `reuse` (an earlier frame of the same simulation), the whole-state diagnostics (energies(),
/// stability(): each a pass over every contact, about as costly as a third of a step) are copied from it
/// instead of recomputed, and so is the bed when its bedVersion is unchanged. The live view publishes
/// tens of frames a second; the status bar reads the diagnostics four times a second.
void fillFrame(const Simulation& sim, Frame& f, const Frame* reuse = nullptr);

/// Single-slot, latest-wins exchange. publish() from the producer, latest() from any thread.
/// The lock is held only to swap a shared_ptr: never while stepping or drawing.
/// The display reads latest() and calls markShown() once the frame is on screen, so the producer can wait for
/// that before it spends time on the next one (consumed()) instead of building frames nobody draws. Marked when
/// the view looked (before its GL update request was served), a frame published before the draw replaced the
/// one waiting to be drawn (6% of the frames at N = 400 under Xvfb, BENCHMARKS.md).
class FrameMailbox {
public:
  void publish(std::shared_ptr<const Frame> f) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_frame = std::move(f);
    m_shown = false;
  }
  std::shared_ptr<const Frame> latest() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_frame;
  }
  /// The display has drawn the frame with this serial; a frame published since then is still waiting.
  void markShown(std::uint64_t serial) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_frame && m_frame->serial == serial) m_shown = true;
  }
  /// True once the display has shown the newest frame (or when there is none yet).
  bool consumed() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_shown || !m_frame;
  }

private:
  mutable std::mutex m_mutex;
  std::shared_ptr<const Frame> m_frame;
  bool m_shown = false;
};

}  // namespace gran
