// SPDX-License-Identifier: MIT
// The paper's block rule (Pöschel 1992, §3.2; physics.md §1.8): two disks that have stayed within lambda R
// of each other continuously for T_c are bonded; clusters are the connected components (union-find).
// Pairs are checked every cluster.checkInterval, so a bond time is late by at most that interval, and an
// excursion beyond lambda R shorter than it can be missed; the interval is written into every export.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "state.hpp"

namespace gran {
namespace {

struct UnionFind {
  std::vector<int> parent, size;
  explicit UnionFind(int n) : parent(n), size(n, 1) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  }
};

std::int64_t checkSteps(const SimParams& p, double dt) {
  return std::max<std::int64_t>(1, std::llround(p.cluster.checkInterval / dt));
}

}  // namespace

bool Simulation::Impl::clusterCheckDue(std::int64_t k) const {
  return p.cluster.enabled && (s.lastClusterCheck < 0 || k - s.lastClusterCheck >= checkSteps(p, s.dt));
}

void Simulation::Impl::updateClusters(bool force) {
  if (!p.cluster.enabled) {
    s.timers.clear();
    recomputeClusterSummary();
    return;
  }
  if (!force && !clusterCheckDue(s.step)) return;
  s.lastClusterCheck = s.step;
  const int n = s.n;
  const double now = s.time();
  const double L = s.length, hL = 0.5 * L;
  const double lam = p.cluster.lambda;
  // Candidates come from the neighbour rows (force rows plus cluster rows reach lambda (r_i + r_j)/2 + skin,
  // neighbours.cpp), valid while no particle has moved half a skin; rows are sorted, so keys come out sorted.
  if (needsRebuild()) rebuildNeighbours(false);
  const double* x = s.X[0].data();
  const double* z = s.Z[0].data();
  // Per chunk of disks (the force pass's chunks, on the pool; issue 15: no serial sweep at large N), the keys
  // of its rows' pairs within lambda (r_i + r_j)/2, then merged with the chunk's previous timers: a pair still
  // inside keeps its entry time, a new pair starts now, a pair that left is erased (its next entry restarts
  // the clock). Keys of chunk c lie in [i0 << 32, i1 << 32), so chunks are independent and their results,
  // concatenated in chunk order, are sorted: the same timers for any thread count.
  const int chunks = (n + kForceChunk - 1) / kForceChunk;
  chunkTimers.resize(static_cast<std::size_t>(chunks));
  detail::runChunks(stepPool(), chunks, [&](int ch) {
    const int i0 = ch * kForceChunk, i1 = std::min(n, (ch + 1) * kForceChunk);
    auto& next = chunkTimers[static_cast<std::size_t>(ch)];
    next.clear();
    const std::uint64_t lo = static_cast<std::uint64_t>(i0) << 32;
    std::size_t o =
        static_cast<std::size_t>(std::lower_bound(s.timers.begin(), s.timers.end(), lo,
                                                  [](const auto& t, std::uint64_t k) { return t.key < k; }) -
                                 s.timers.begin());
    for (int i = i0; i < i1; ++i) {
      const double xi = x[i], zi = z[i], ri = c.radius[i];
      auto consider = [&](std::uint32_t j) {
        const double cut = 0.5 * lam * (ri + c.radius[j]);
        const double dx = detail::minImage(xi - x[j], L, hL), dz = zi - z[j];
        if (!(dx * dx + dz * dz < cut * cut)) return;
        const std::uint64_t k = (static_cast<std::uint64_t>(i) << 32) | j;
        while (o < s.timers.size() && s.timers[o].key < k) ++o;
        const bool kept = o < s.timers.size() && s.timers[o].key == k;
        next.push_back({k, kept ? s.timers[o].since : now});
      };
      // The force rows and the cluster rows are each sorted: merge them so the keys stay sorted.
      std::uint32_t a = nbMobile.start[i], b = nbCluster.start[i];
      const std::uint32_t aEnd = nbMobile.start[i + 1], bEnd = nbCluster.start[i + 1];
      while (a < aEnd || b < bEnd) {
        if (b == bEnd || (a < aEnd && nbMobile.items[a] < nbCluster.items[b]))
          consider(nbMobile.items[a++]);
        else
          consider(nbCluster.items[b++]);
      }
    }
  });
  std::vector<detail::PairTimer>& next = timerScratch;
  next.clear();
  for (const auto& part : chunkTimers) next.insert(next.end(), part.begin(), part.end());
  s.timers.swap(next);
  recomputeClusterSummary();
}

void Simulation::Impl::recomputeClusterSummary() {
  const int n = s.n;
  const double now = s.time();
  // Bonded once the pair has been together for T_c; the tolerance absorbs the rounding of step * dt.
  const double tc = p.cluster.persistence - 1e-6 * s.dt;
  UnionFind uf(n);
  std::int64_t bonded = 0;
  for (const auto& t : s.timers) {
    if (now - t.since >= tc) {
      uf.unite(static_cast<int>(t.key >> 32), static_cast<int>(t.key & 0xffffffffu));
      ++bonded;
    }
  }
  ClusterSummary& out = clusters;
  out.clusterId.assign(static_cast<std::size_t>(n), -1);
  out.count = 0;
  out.largest = 0;
  out.bondedPairs = bonded;
  std::vector<int> rootId(static_cast<std::size_t>(n), -1);
  int members = 0;
  // In user order (reorder.cpp): entry u is the disk with user id u, and clusters are numbered in order of
  // their lowest user id, so neither the ids nor the numbering depend on the engine's internal order.
  std::vector<std::uint32_t> at(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) at[s.ids[i]] = static_cast<std::uint32_t>(i);
  for (int u = 0; u < n; ++u) {
    const int r = uf.find(static_cast<int>(at[u]));
    if (uf.size[r] < p.cluster.minClusterSize) continue;
    if (rootId[r] < 0) {
      rootId[r] = out.count++;
      out.largest = std::max(out.largest, uf.size[r]);
    }
    out.clusterId[u] = rootId[r];
    ++members;
  }
  out.fraction = n > 0 ? static_cast<double>(members) / n : 0.0;
}

}  // namespace gran
