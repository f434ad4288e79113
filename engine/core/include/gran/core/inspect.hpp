// SPDX-License-Identifier: MIT
// Queries about one disk for inspectors (the GUI's disk inspector): its contacts, each with the overlap and the
// force of the contact law (physics.md §1.3) evaluated at the current positions and velocities. Brute force over
// all disks (O(N)): meant for one disk at a time, a few times a second, never inside the step.
#pragma once

#include <vector>

#include "gran/core/simulation.hpp"

namespace gran {

struct DiskContact {
  bool fixed = false;     ///< the partner is a fixed disk (bed or obstacle)
  int other = -1;         ///< index of the partner (mobile: ParticleData order; fixed: fixedDisks() order)
  double overlap = 0;     ///< xi = r_i + r_j - d [m], > 0
  double fn = 0;          ///< normal force on the disk [N] (> 0 pushes it away from the partner)
  double ft = 0;          ///< tangential (shear) force [N], capped at mu |F_N|
  double fx = 0, fz = 0;  ///< total contact force on the disk [N]
  bool wall = false;      ///< the partner is a flat wall (`other` indexes params().walls; `fixed` is true too)
};

/// Contacts of mobile disk `index` (0 <= index < mobileCount(); else empty). The forces use the same law and
/// effective masses as the step (M_eff: reduced mass for mobile pairs, the bed rule for fixed partners); they
/// are those of the current state, which differ from the step's last evaluation (at the predicted state) by
/// O(dt).
std::vector<DiskContact> contactsOf(const Simulation& sim, int index);

}  // namespace gran
