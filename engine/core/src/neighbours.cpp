// SPDX-License-Identifier: MIT
// Verlet neighbour rows with a skin, built from the cell grid and rebuilt only when some particle has moved
// more than half the skin since the last build (docs/ARCHITECTURE.md, "Neighbour search").
#include <algorithm>
#include <cmath>

#include "isa.hpp"
#include "state.hpp"

namespace gran {

using detail::minImage;

namespace {

// Number of particles that moved more than sqrt(lim2) since the build; branch-free so it vectorises.
// A moved distance is the minimum image, valid while no particle moves L/2 between builds.
[[gnu::always_inline]] inline std::size_t movedCountBody(const double* __restrict x, const double* __restrict z,
                                                         const double* __restrict rx, const double* __restrict rz,
                                                         std::size_t n, double L, double lim2) {
  const double hL = 0.5 * L;
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double dx = x[i] - rx[i];
    dx -= dx > hL ? L : 0.0;
    dx += dx < -hL ? L : 0.0;
    const double dz = z[i] - rz[i];
    // !(d2 <= lim2) also counts NaN as moved.
    moved += !(dx * dx + dz * dz <= lim2) ? 1u : 0u;
  }
  return moved;
}

GRAN_ISA_KERNEL(std::size_t, movedCount,
                (const double* __restrict x, const double* __restrict z, const double* __restrict rx,
                 const double* __restrict rz, std::size_t n, double L, double lim2),
                (x, z, rx, rz, n, L, lim2))

}  // namespace

bool Simulation::Impl::needsRebuild() const {
  if (!listValid) return true;
  return movedIn(0, static_cast<std::size_t>(s.n)) > 0;
}

std::size_t Simulation::Impl::movedIn(std::size_t b, std::size_t e) const {
  const double half = 0.5 * p.skin * p.radius;
  return movedCount(s.X[0].data() + b, s.Z[0].data() + b, s.refX.data() + b, s.refZ.data() + b, e - b, s.length,
                    half * half);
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
  const double clusterReach = p.cluster.enabled ? 0.5 * p.cluster.lambda : 0.0;
  const double cell = std::max(2.0 * rMaxAll, 2.0 * clusterReach * c.rMax) + skinAbs;
  const double L = s.length, hL = 0.5 * L;
  grid.build(allX.data(), allZ.data(), allX.size(), L, cell);

  pairScratch.clear();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fixedPairs, clusterPairs;
  const auto un = static_cast<std::uint32_t>(n);
  grid.forEachCandidate([&](std::uint32_t a, std::uint32_t b) {
    if (a >= un && b >= un) return;  // bed-bed pairs never interact
    if (a > b) std::swap(a, b);      // a is mobile
    const double ra = c.radius[a];
    const double rb = b < un ? c.radius[b] : s.fixR[gridFixed[b - un]];
    const double dx = minImage(allX[a] - allX[b], L, hL), dz = allZ[a] - allZ[b];
    // Pairs that can touch before the next rebuild go to the force rows; mobile pairs beyond that but within
    // the cluster distance go to the cluster rows only (the force pass would evaluate them for nothing).
    const double d2 = dx * dx + dz * dz;
    const double contactCut = ra + rb + skinAbs;
    if (d2 < contactCut * contactCut) {
      if (b < un)
        pairScratch.emplace_back(a, b);
      else
        fixedPairs.emplace_back(a, gridFixed[b - un]);
      return;
    }
    const double clusterCut = clusterReach * (ra + rb) + skinAbs;
    if (b < un && d2 < clusterCut * clusterCut) clusterPairs.emplace_back(a, b);
  });
  nbMobile.assign(static_cast<std::size_t>(n), pairScratch);
  // Partners in ascending order: deterministic, cache-friendlier, and the cluster keys come out sorted.
  for (int i = 0; i < n; ++i)
    std::sort(nbMobile.items.begin() + nbMobile.start[i], nbMobile.items.begin() + nbMobile.start[i + 1]);
  nbFixed.assign(static_cast<std::size_t>(n), fixedPairs);
  nbCluster.assign(static_cast<std::size_t>(n), clusterPairs);
  for (int i = 0; i < n; ++i)
    std::sort(nbCluster.items.begin() + nbCluster.start[i], nbCluster.items.begin() + nbCluster.start[i + 1]);
  // Owners per slot, for the force pass's loop over slots.
  auto owners = [n](const detail::PairRows& rows, std::vector<std::uint32_t>& out) {
    out.resize(rows.items.size());
    for (int i = 0; i < n; ++i)
      for (std::uint32_t k = rows.start[i]; k < rows.start[i + 1]; ++k) out[k] = static_cast<std::uint32_t>(i);
  };
  owners(nbMobile, mobileOwner);
  owners(nbFixed, fixedOwner);
  // Incoming slots: for each partner j, the slots k of pairs (i, j) in ascending i (rows are visited in order).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> incoming;
  incoming.reserve(nbMobile.items.size());
  for (int i = 0; i < n; ++i)
    for (std::uint32_t k = nbMobile.start[i]; k < nbMobile.start[i + 1]; ++k)
      incoming.emplace_back(nbMobile.items[k], k);
  nbIncoming.assign(static_cast<std::size_t>(n), incoming);
  owners(nbIncoming, incomingRow);
  // Per chunk of the force pass, the last chunk that holds a partner of one of its disks (rows are sorted, so
  // a row's last item is its largest partner): the threaded force pass evaluates chunks reaching into the
  // next thread's block first (forces.cpp).
  const int chunks = (n + kForceChunk - 1) / kForceChunk;
  chunkReach.assign(static_cast<std::size_t>(chunks), 0);
  for (int ch = 0; ch < chunks; ++ch) {
    std::uint32_t last = 0;
    for (int i = ch * kForceChunk, e = std::min(n, (ch + 1) * kForceChunk); i < e; ++i)
      if (nbMobile.start[i + 1] > nbMobile.start[i]) last = std::max(last, nbMobile.items[nbMobile.start[i + 1] - 1]);
    chunkReach[static_cast<std::size_t>(ch)] = std::max(ch, static_cast<int>(last / kForceChunk));
  }
  listValid = true;
}

}  // namespace gran
