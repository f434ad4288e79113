// SPDX-License-Identifier: MIT
// Verlet neighbour rows with a skin, built from the cell grid and rebuilt only when some particle has moved
// more than half the skin since the last build (docs/ARCHITECTURE.md, "Neighbour search").
#include <algorithm>
#include <cmath>

#include "state.hpp"

namespace gran {

using detail::minImage;

bool Simulation::Impl::needsRebuild() const {
  if (!listValid) return true;
  const double half = 0.5 * p.skin * p.radius;
  const double lim2 = half * half;
  const double L = s.length, hL = 0.5 * L;
  const double* x = s.X[0].data();
  const double* z = s.Z[0].data();
  const double* rx = s.refX.data();
  const double* rz = s.refZ.data();
  for (int i = 0; i < s.n; ++i) {
    const double dx = minImage(x[i] - rx[i], L, hL), dz = z[i] - rz[i];
    if (dx * dx + dz * dz > lim2 || !std::isfinite(dz)) return true;
  }
  return false;
}

void Simulation::Impl::rebuildNeighbours(bool fromReference) {
  const int n = s.n;
  if (!fromReference) {
    s.refX = s.X[0];
    s.refZ = s.Z[0];
  }
  const double skinAbs = p.skin * p.radius;
  // Small fixed disks join the grid; very large ones (obstacles, a "flat wall") are checked against all.
  bigFixed.clear();
  allX.assign(s.refX.begin(), s.refX.end());
  allZ.assign(s.refZ.begin(), s.refZ.end());
  std::vector<std::uint32_t> gridFixed;
  double rMaxAll = c.rMax;
  for (std::size_t k = 0; k < s.fixR.size(); ++k) {
    if (s.fixR[k] > 2.0 * c.rMax) {
      bigFixed.push_back(static_cast<std::uint32_t>(k));
    } else {
      gridFixed.push_back(static_cast<std::uint32_t>(k));
      allX.push_back(s.fixX[k]);
      allZ.push_back(s.fixZ[k]);
      rMaxAll = std::max(rMaxAll, s.fixR[k]);
    }
  }
  const double cell = 2.0 * rMaxAll + skinAbs;
  const double L = s.length, hL = 0.5 * L;
  grid.build(allX.data(), allZ.data(), allX.size(), L, cell);

  pairScratch.clear();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fixedPairs;
  const auto un = static_cast<std::uint32_t>(n);
  grid.forEachCandidate([&](std::uint32_t a, std::uint32_t b) {
    if (a >= un && b >= un) return;  // bed-bed pairs never interact
    if (a > b) std::swap(a, b);      // a is mobile
    const double ra = c.radius[a];
    const double rb = b < un ? c.radius[b] : s.fixR[gridFixed[b - un]];
    const double dx = minImage(allX[a] - allX[b], L, hL), dz = allZ[a] - allZ[b];
    const double cut = ra + rb + skinAbs;
    if (dx * dx + dz * dz >= cut * cut) return;
    if (b < un)
      pairScratch.emplace_back(a, b);
    else
      fixedPairs.emplace_back(a, gridFixed[b - un]);
  });
  nbMobile.assign(static_cast<std::size_t>(n), pairScratch);
  nbFixed.assign(static_cast<std::size_t>(n), fixedPairs);
  listValid = true;
}

}  // namespace gran
