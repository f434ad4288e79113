// SPDX-License-Identifier: MIT
// Trajectory and snapshot exports readable by the tools users already have (issue 6): extended XYZ (OVITO),
// LAMMPS dump custom, VTK PolyData (.vtp) with a .pvd time series (ParaView). Mobile disks are type 1 /
// species "F", fixed disks type 2 / species "B". 2D positions (x, z) are written as (x, y, 0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"

namespace gran {

enum class TrajectoryFormat { Xyz, LammpsDump, Vtp };

/// Parses "xyz", "lammps" (or "dump"), "vtp" (or "vtk"). Throws ValidationError naming the allowed values.
TrajectoryFormat parseTrajectoryFormat(const std::string& name);

/// One frame in each format, as text.
std::string xyzFrame(const Simulation& sim);
std::string lammpsDumpFrame(const Simulation& sim);
std::string vtpFrame(const Simulation& sim);

/// Writes frames of a run into a folder. Multi-frame files (traj.xyz, traj.dump) grow in a ".partial" file
/// that is renamed when close() is called, so a reader never sees a half-written trajectory under the final
/// name; each .vtp frame is written atomically and traj.pvd is rewritten atomically after every frame.
/// Every write, flush and close is checked (std::runtime_error naming the file); a writer destroyed without a
/// successful close() removes its ".partial" files (an incomplete trajectory never gets the final name).
class TrajectoryWriter {
public:
  TrajectoryWriter(std::string dir, std::vector<TrajectoryFormat> formats);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;
  void write(const Simulation& sim);
  /// Finishes the multi-frame files; returns the paths written.
  std::vector<std::string> close();

private:
  std::string m_dir;
  std::vector<TrajectoryFormat> m_formats;
  std::vector<std::pair<double, std::string>> m_vtpFrames;  // (time, file name)
  std::vector<AppendFile> m_partials;
  bool m_closed = false;
  int m_frames = 0;
};

/// What a LAMMPS data file gave.
struct LammpsImport {
  SimParams params;                   ///< base params with explicit particles, length and radius/mass set
  std::vector<std::string> notes;     ///< what was assumed
  std::vector<std::string> warnings;  ///< what may be wrong (the file's masses differ from the ones used, ...)
};

/// Where the mobile disks' mass comes from on import (atom_style sphere files carry a density, which LAMMPS
/// turns into a mass with the sphere volume; a run that set masses with `set type 1 mass` has a meaningless one).
struct LammpsMass {
  enum class Rule {
    Scenario,  ///< the scenario's "mass" (default)
    File,      ///< density x 4/3 pi r^3, as LAMMPS read_data does (per disk when the densities differ)
    Value      ///< `value` [kg]
  } rule = Rule::Scenario;
  double value = 0;
};

/// Reads a 2D LAMMPS data file with atom_style sphere (our exported one, or a user's): atoms of `mobileType`
/// become mobile disks, all other types fixed. Positions (x, y) become (x, z); x is shifted so xlo = 0 and
/// the box's x extent is the chute length. Physics parameters come from `base`, the mass from `mass`. Parsing is
/// strict: ValidationError with file:line for a malformed number, a non-integer id or type, an unknown line,
/// xhi <= xlo, out-of-plane velocities or spins, another atom style, mixed mobile radii.
LammpsImport importLammpsData(const std::string& path, const SimParams& base, int mobileType = 1, LammpsMass mass = {});

}  // namespace gran
