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
  // Candidates per piece of the grid (consecutive cell ranges holding about equal numbers of points), on the
  // pool from kMinParallelDisks: each piece's pairs come out in forEachCandidate's order, and the rows are
  // assigned from the pieces in piece order, so the rows are the same for any number of pieces (threads).
  detail::ThreadPool* workers = stepPool();
  const int pieces = workers ? std::min(grid.cells(), kRebuildPiecesPerThread * workers->size()) : 1;
  rebuildPieces.resize(static_cast<std::size_t>(pieces));
  const std::size_t points = allX.size();
  const auto un = static_cast<std::uint32_t>(n);
  detail::runChunks(workers, pieces, [&](int k) {
    RebuildPiece& out = rebuildPieces[static_cast<std::size_t>(k)];
    out.mobile.clear();
    out.fixed.clear();
    out.cluster.clear();
    const int c0 = grid.cellAtRank(points * static_cast<std::size_t>(k) / static_cast<std::size_t>(pieces));
    const int c1 = k + 1 == pieces
                       ? grid.cells()
                       : grid.cellAtRank(points * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(pieces));
    grid.forEachCandidateInCells(c0, c1, [&](std::uint32_t a, std::uint32_t b) {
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
          out.mobile.emplace_back(a, b);
        else
          out.fixed.emplace_back(a, gridFixed[b - un]);
        return;
      }
      const double clusterCut = clusterReach * (ra + rb) + skinAbs;
      if (b < un && d2 < clusterCut * clusterCut) out.cluster.emplace_back(a, b);
    });
  });
  std::vector<const detail::PairRows::Pairs*> mobileParts, fixedParts, clusterParts;
  for (const RebuildPiece& piece : rebuildPieces) {
    mobileParts.push_back(&piece.mobile);
    fixedParts.push_back(&piece.fixed);
    clusterParts.push_back(&piece.cluster);
  }
  nbMobile.assign(static_cast<std::size_t>(n), mobileParts);
  nbFixed.assign(static_cast<std::size_t>(n), fixedParts);
  nbCluster.assign(static_cast<std::size_t>(n), clusterParts);
  // Per chunk of the force pass's rows (on the pool; each row is its own): partners in ascending order
  // (deterministic, cache-friendlier, and the cluster keys come out sorted), the owner of every slot for the
  // force pass's loop over slots, and the last chunk that holds a partner of one of the chunk's disks (a
  // sorted row's last item is its largest partner): the threaded force pass evaluates chunks reaching into the
  // next block first (forces.cpp).
  mobileOwner.resize(nbMobile.items.size());
  fixedOwner.resize(nbFixed.items.size());
  const int chunks = (n + kForceChunk - 1) / kForceChunk;
  chunkReach.assign(static_cast<std::size_t>(chunks), 0);
  detail::runChunks(workers, chunks, [&](int ch) {
    std::uint32_t last = 0;
    for (int i = ch * kForceChunk, e = std::min(n, (ch + 1) * kForceChunk); i < e; ++i) {
      const std::uint32_t m0 = nbMobile.start[i], m1 = nbMobile.start[i + 1];
      std::sort(nbMobile.items.begin() + m0, nbMobile.items.begin() + m1);
      std::sort(nbCluster.items.begin() + nbCluster.start[i], nbCluster.items.begin() + nbCluster.start[i + 1]);
      for (std::uint32_t k = m0; k < m1; ++k) mobileOwner[k] = static_cast<std::uint32_t>(i);
      for (std::uint32_t k = nbFixed.start[i]; k < nbFixed.start[i + 1]; ++k)
        fixedOwner[k] = static_cast<std::uint32_t>(i);
      if (m1 > m0) last = std::max(last, nbMobile.items[m1 - 1]);
    }
    chunkReach[static_cast<std::size_t>(ch)] = std::max(ch, static_cast<int>(last / kForceChunk));
  });
  // Incoming slots: for each partner j, the slots k of pairs (i, j) in ascending i (rows are visited in
  // order), and the row (j) of each entry; a transposition of nbMobile, counted and filled in place.
  nbIncoming.start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const std::uint32_t j : nbMobile.items) ++nbIncoming.start[j + 1];
  for (int j = 0; j < n; ++j) nbIncoming.start[j + 1] += nbIncoming.start[j];
  nbIncoming.items.resize(nbMobile.items.size());
  incomingRow.resize(nbMobile.items.size());
  {
    std::vector<std::uint32_t> fill(nbIncoming.start.begin(), nbIncoming.start.end() - 1);
    for (std::uint32_t k = 0; k < nbMobile.items.size(); ++k) {
      const std::uint32_t j = nbMobile.items[k], q = fill[j]++;
      nbIncoming.items[q] = k;
      incomingRow[q] = j;
    }
  }
  listValid = true;
}

}  // namespace gran
