// SPDX-License-Identifier: MIT
// Export of a scenario or a running state as a LAMMPS deck (issue 6): a data file (atom_style sphere), an
// input script expressing our model as closely as LAMMPS can, and run.sh for 1..P MPI ranks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gran/core/simulation.hpp"

namespace gran {

struct LammpsOptions {
  std::int64_t steps = 1000;     ///< `run` length [steps]
  double thermoInterval = 0.01;  ///< thermo output every ... [s]
  bool profiles = true;          ///< fix ave/chunk height profiles in our bins
  std::string dataName = "chute.data";
};

struct LammpsDeck {
  std::string data;                ///< the data file
  std::string input;               ///< in.chute
  std::string runSh;               ///< run.sh
  std::vector<std::string> notes;  ///< where LAMMPS cannot express our model exactly
};

/// Builds the deck from the current state (positions, velocities, spins; the bed as frozen type-2 disks; walls
/// as fix wall/gran; each disk's own mass as its density, its spin by the integrator of its group).
/// Throws ValidationError for what LAMMPS cannot express here: mobile disks of different radii (per-type
/// coefficients assume one mobile radius), a disk's moment of inertia other than m r^2/2, 2/5 m r^2 or
/// fixed_rotation (atom_style sphere derives I from mass and radius).
LammpsDeck lammpsDeck(const Simulation& sim, const LammpsOptions& opt);
/// Writes in.chute, chute.data, run.sh (executable) and NOTES.txt into `dir` (created), atomically.
void writeLammpsDeck(const Simulation& sim, const LammpsOptions& opt, const std::string& dir);

}  // namespace gran
