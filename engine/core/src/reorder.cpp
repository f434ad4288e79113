// SPDX-License-Identifier: MIT
// Spatial reordering of the mobile disks (issue 15; docs/ARCHITECTURE.md, "Spatial order"): every
// Impl::reorderEvery-th neighbour rebuild of a step, large systems renumber their disks along a Morton
// (Z-order) curve over the neighbour grid's cells, so that a disk's partners sit close to it in memory and
// the force pass's loads of partner data stay in cache at any N. Every per-disk array follows the
// permutation; `DynamicState::ids` keeps each disk's user id (its index in the scenario or lattice), and
// everything the engine shows outside (particles(), clusters(), checkpoints through the ids) is in user order.
// The permutation is a function of the positions and the current order only (a total order: the Morton key,
// then the current index), so every thread count and instruction set sorts alike.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "gran/core/numeric.hpp"
#include "state.hpp"

namespace gran {
namespace {

/// Spreads the low 32 bits of v over the even bits of a 64-bit word (Morton interleaving).
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0xffffffffULL;
  v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
  v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
  v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | (v << 2)) & 0x3333333333333333ULL;
  v = (v | (v << 1)) & 0x5555555555555555ULL;
  return v;
}

/// out[k] = in[perm[k]].
template <class T>
void gather(std::vector<T>& v, const std::vector<std::uint32_t>& perm, std::vector<T>& scratch) {
  if (v.size() != perm.size()) return;  // an array not sized per disk (e.g. empty scratch): nothing to follow
  scratch.resize(v.size());
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = v[perm[k]];
  v.swap(scratch);
}

}  // namespace

bool Simulation::Impl::reorderDue() const {
  return reorderEvery > 0 && s.n >= reorderMinDisks && s.rebuilds % reorderEvery == 0;
}

std::vector<std::uint32_t> Simulation::Impl::mortonOrder() const {
  const auto n = static_cast<std::size_t>(s.n);
  // Cells of the neighbour grid's size (2 r_max + skin; neighbours.cpp), x wrapped into [0, L), z from the
  // lowest disk. NaN or far-away coordinates are clamped into the key's range (clampedFloor): the order is
  // then merely less local, never undefined.
  const double cell = 2.0 * c.rMax + p.skin * p.radius;
  double zmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) zmin = std::min(zmin, s.Z[0][i]);
  if (!std::isfinite(zmin)) zmin = 0;
  const double L = s.length;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = s.X[0][i] - L * std::floor(s.X[0][i] / L);
    const auto cx = static_cast<std::uint64_t>(clampedFloor(x / cell, 0, 0xffffffffLL));
    const auto cz = static_cast<std::uint64_t>(clampedFloor((s.Z[0][i] - zmin) / cell, 0, 0xffffffffLL));
    keyed[i] = {spreadBits(cx) | (spreadBits(cz) << 1), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());  // (key, current index): a total order, so the result is unique
  std::vector<std::uint32_t> perm(n);
  for (std::size_t k = 0; k < n; ++k) perm[k] = keyed[k].second;
  return perm;
}

void Simulation::Impl::permuteConstants(const std::vector<std::uint32_t>& perm) {
  std::vector<double> t;
  for (auto* v : {&c.radius, &c.mass, &c.invMass, &c.invInertia, &c.meffBed}) gather(*v, perm, t);
  for (auto* v : {&vx, &vz, &om, &fx, &fz, &tq}) gather(*v, perm, t);
}

void Simulation::Impl::applyPermutation(const std::vector<std::uint32_t>& perm) {
  std::vector<double> t;
  for (auto& a : s.X) gather(a, perm, t);
  for (auto& a : s.Z) gather(a, perm, t);
  for (auto& a : s.W) gather(a, perm, t);
  gather(s.refX, perm, t);
  gather(s.refZ, perm, t);
  std::vector<std::int64_t> t64;
  gather(s.wraps, perm, t64);
  std::vector<std::uint32_t> t32;
  gather(s.ids, perm, t32);
  permuteConstants(perm);
  // Pair timers follow their disks: key (i, j) with i < j in the new numbering, sorted again by key.
  std::vector<std::uint32_t> inv(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) inv[perm[k]] = static_cast<std::uint32_t>(k);
  for (auto& tm : s.timers) {
    const std::uint32_t a = inv[tm.key >> 32], b = inv[tm.key & 0xffffffffu];
    tm.key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  }
  std::sort(s.timers.begin(), s.timers.end(), [](const auto& x, const auto& y) { return x.key < y.key; });
  listValid = false;
}

void Simulation::Impl::followOrderOf(const std::vector<std::uint32_t>& targetIds,
                                     const std::vector<std::uint32_t>& currentIds) {
  // The constants are in the order of `currentIds`; bring them into that of `targetIds` (after a rollback to
  // a state saved before a reordering).
  if (targetIds == currentIds) return;
  std::vector<std::uint32_t> at(currentIds.size());
  for (std::size_t k = 0; k < currentIds.size(); ++k) at[currentIds[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::uint32_t> perm(targetIds.size());
  for (std::size_t k = 0; k < targetIds.size(); ++k) perm[k] = at[targetIds[k]];
  permuteConstants(perm);
}

void Simulation::Impl::reorder() { applyPermutation(mortonOrder()); }

bool Simulation::Impl::identityOrder() const {
  for (std::size_t k = 0; k < s.ids.size(); ++k)
    if (s.ids[k] != k) return false;
  return true;
}

}  // namespace gran
