// SPDX-License-Identifier: MIT
// physics.md §4 case 17: is a steady chute flow's velocity profile Bagnold's, v_x(h) ∝ H^1.5 - (H - h)^1.5
// [S01], with a flat bulk density? A pure function of an averaged height profile.
#pragma once

#include <string>

#include "gran/core/profiles.hpp"

namespace gran::repro {

struct BagnoldFit {
  double bulkDensity = 0;    ///< median area fraction of the bins above 2 R that hold disks [-]
  double surface = 0;        ///< H: top of the highest bin whose density is at least half the bulk's [m]
  double amplitude = 0;      ///< A of the least-squares fit |v_x| = A (H^1.5 - (H - h)^1.5) [m^-0.5 s^-1]
  double r2 = 0;             ///< coefficient of determination of that fit over the bulk bins [-]
  double densitySpread = 0;  ///< max |density / mean - 1| over the bulk bins [-]
  int bins = 0;              ///< bulk bins used: h in [2 R, H - 2 R], disks present
  bool bagnold = false;      ///< r2 >= minR2
  bool flat = false;         ///< densitySpread <= maxSpread
  std::string reason;        ///< why a fit was not possible ("" when it was)
};

/// The case's test on `p` (h from the bed-centre line, physics.md §1.7), excluding 2 R at the base and at the
/// surface: R^2 >= minR2 and the bulk density within +-maxSpread of its mean.
BagnoldFit bagnoldFit(const HeightProfile& p, double radius, double minR2 = 0.95, double maxSpread = 0.05);

}  // namespace gran::repro
