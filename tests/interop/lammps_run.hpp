// SPDX-License-Identifier: MIT
// Running an exported deck in LAMMPS for the cross-checks: one force evaluation (`run 0`), or a run with the
// final state written at full precision.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gran/core/simulation.hpp"
#include "gran/io/lammps.hpp"
#include "interop_util.hpp"

namespace interop {

struct Dumped {
  double fx, fy, tq;
};

/// Skips `in` past the "ITEM: ATOMS" line of a dump.
inline void skipToAtoms(std::istringstream& in) {
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
}

/// Runs `run 0` in LAMMPS on the state of `sim` and returns per-atom forces and torques by LAMMPS id.
inline std::map<long long, Dumped> lammpsForces(const gran::Simulation& sim, const std::string& name) {
  const std::string dir = tempDir(name);
  gran::LammpsOptions opt;
  opt.steps = 0;
  opt.profiles = false;
  const auto deck = gran::lammpsDeck(sim, opt);
  spit(dir + "/chute.data", deck.data);
  std::string input = deck.input;
  input.replace(input.rfind("run 0"), 5,
                "dump f all custom 1 forces.dump id fx fy tqz\ndump_modify f format float %.17g\nrun 0");
  spit(dir + "/in.chute", input);
  EXPECT_EQ(runLammps(dir), 0) << slurp(dir + "/lmp.out");
  std::istringstream in(slurp(dir + "/forces.dump"));
  skipToAtoms(in);
  std::map<long long, Dumped> out;
  long long id;
  Dumped d;
  while (in >> id >> d.fx >> d.fy >> d.tq) out[id] = d;
  return out;
}

/// x y vx vy omega_z of one atom at the end of a run.
using Final = std::array<double, 5>;

/// Runs LAMMPS on the deck of `sim` for `steps` (thermo every 0.05 s, with the flow's centre of mass height as
/// a fifth column), then writes every atom's x y vx vy wz; returns them by id. `log` gets LAMMPS's screen
/// output, `dirOut` the folder (final.data is there).
inline std::map<long long, Final> lammpsRun(const gran::Simulation& sim, std::int64_t steps, const std::string& name,
                                            std::string* log = nullptr, std::string* dirOut = nullptr) {
  const std::string dir = tempDir(name);
  gran::LammpsOptions opt;
  opt.steps = steps;
  opt.profiles = false;
  opt.thermoInterval = 0.05;
  const auto deck = gran::lammpsDeck(sim, opt);
  spit(dir + "/chute.data", deck.data);
  std::string input = deck.input;
  const std::string thermo = "thermo_style custom step time c_etr v_erot";
  const auto at = input.find(thermo);
  EXPECT_NE(at, std::string::npos) << input;
  input.replace(at, thermo.size(), "compute com flow com\n" + thermo + " c_com[2]\nthermo_modify format float %.17g");
  input += "write_dump all custom final.dump id x y vx vy omegaz modify format float %.17g\n";
  spit(dir + "/in.chute", input);
  EXPECT_EQ(runLammps(dir), 0) << slurp(dir + "/lmp.out");
  if (log) *log = slurp(dir + "/lmp.out");
  if (dirOut) *dirOut = dir;
  std::istringstream in(slurp(dir + "/final.dump"));
  skipToAtoms(in);
  std::map<long long, Final> out;
  long long id;
  Final v;
  while (in >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4]) out[id] = v;
  return out;
}

/// The thermo rows of a LAMMPS screen log (step time E_tr E_rot com_y), in order.
inline std::vector<std::array<double, 5>> thermoRows(const std::string& log) {
  std::vector<std::array<double, 5>> rows;
  std::istringstream in(log);
  std::string line;
  bool table = false;
  while (std::getline(in, line)) {
    if (line.rfind("   Step", 0) == 0 || line.rfind("Step", 0) == 0) {
      table = true;
      continue;
    }
    if (!table) continue;
    std::istringstream ls(line);
    std::array<double, 5> r;
    if (!(ls >> r[0] >> r[1] >> r[2] >> r[3] >> r[4])) {
      table = false;
      continue;
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace interop
