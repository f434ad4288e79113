// SPDX-License-Identifier: MIT
// An immutable picture of the simulation for a renderer, and the latest-wins mailbox that carries it
// from the simulation thread to the GUI thread (docs/ARCHITECTURE.md, "Threads and data flow").
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gran/profiles.hpp"
#include "gran/simulation.hpp"

namespace gran {

/// Built on the simulation thread by makeFrame(); never modified after publication.
struct Frame {
  std::uint64_t serial = 0;      ///< increases with every published frame
  std::int64_t step = 0;
  double time = 0;               ///< [s]
  double length = 0;             ///< chute length L [m]
  double radius = 0;             ///< nominal R [m]
  double angle = 0;              ///< chute angle [rad]
  double dt = 0;                 ///< [s]
  std::vector<float> x, z, vx, vz, omega, phi, r;  ///< mobile disks [m], [m/s], [rad/s], [rad], [m]
  std::vector<std::int32_t> clusterId;  ///< -1 = not in a cluster
  std::vector<float> bedX, bedZ, bedR;  ///< fixed disks [m]
  std::int64_t bedVersion = 0;
  Energies energies;
  Stability stability;
  int clusterCount = 0, largestCluster = 0;
  double clusterFraction = 0;
  double maxOverlapRatio = 0;    ///< largest xi / R_S [-]
  HeightProfile profile;         ///< the averaged profile over the current window (may be empty)
  double stepsPerSecond = 0;     ///< measured by the publisher
  std::string status;            ///< e.g. the blow-up message; empty when all is well
};

/// Fills a frame from a simulation (the caller sets serial, profile, stepsPerSecond, status).
void fillFrame(const Simulation& sim, Frame& f);

/// Single-slot, latest-wins exchange. publish() from the producer, latest() from any thread.
/// The lock is held only to swap a shared_ptr: never while stepping or drawing.
class FrameMailbox {
public:
  void publish(std::shared_ptr<const Frame> f) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_frame = std::move(f);
  }
  std::shared_ptr<const Frame> latest() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_frame;
  }

private:
  mutable std::mutex m_mutex;
  std::shared_ptr<const Frame> m_frame;
};

}  // namespace gran
