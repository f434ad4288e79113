// SPDX-License-Identifier: MIT
// Uniform cell grid, periodic in x, open in z: candidate pairs in O(N) (physics.md §4.16 tests it against
// brute force). Cells are at least `cell` wide, so every pair closer than `cell` is in the same or an
// adjacent cell. Rows beyond a cap are folded into the top row: slower for a few high flyers, never wrong.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace gran::detail {

class CellGrid {
public:
  /// Bins points [0, n). x is taken modulo L.
  void build(const double* x, const double* z, std::size_t n, double L, double cell);

  /// Calls f(a, b) once for every unordered pair of points in the same or adjacent cells (a != b).
  template <class F>
  void forEachCandidate(F&& f) const {
    forEachCandidateInCells(0, cells(), f);
  }
  /// The pairs of forEachCandidate whose first cell (in the order cz * nx + cx) lies in [c0, c1), in the same
  /// order: calls over consecutive ranges, concatenated, give forEachCandidate's sequence exactly.
  template <class F>
  void forEachCandidateInCells(int c0, int c1, F&& f) const {
    const int nx = m_nx, nz = m_nz;
    for (int c = c0; c < c1; ++c) {
      const int cz = c / nx, cx = c - cz * nx;
      const std::uint32_t b0 = m_start[c], b1 = m_start[c + 1];
      for (std::uint32_t p = b0; p < b1; ++p)
        for (std::uint32_t q = p + 1; q < b1; ++q) f(m_items[p], m_items[q]);
      // half stencil: (+1,0), (-1,+1), (0,+1), (+1,+1); x periodic
      int nb[4];
      int count = 0;
      if (nx >= 3) {
        const int xp = (cx + 1) % nx, xm = (cx + nx - 1) % nx;
        nb[count++] = cz * nx + xp;
        if (cz + 1 < nz) {
          nb[count++] = (cz + 1) * nx + xm;
          nb[count++] = (cz + 1) * nx + cx;
          nb[count++] = (cz + 1) * nx + xp;
        }
      } else if (cz + 1 < nz) {
        nb[count++] = (cz + 1) * nx + cx;
      }
      for (int k = 0; k < count; ++k) {
        const std::uint32_t e0 = m_start[nb[k]], e1 = m_start[nb[k] + 1];
        for (std::uint32_t p = b0; p < b1; ++p)
          for (std::uint32_t q = e0; q < e1; ++q) f(m_items[p], m_items[q]);
      }
    }
  }
  int cells() const { return m_nx * m_nz; }
  /// The first cell whose points start at or after point rank k of the binned order: cell ranges
  /// [cellAtRank(k n / P), cellAtRank((k + 1) n / P)) split the points evenly.
  int cellAtRank(std::size_t k) const;

  int nx() const { return m_nx; }
  int nz() const { return m_nz; }

private:
  int m_nx = 1, m_nz = 1;
  std::vector<std::uint32_t> m_start, m_items, m_cellOf;
};

/// Minimum-image difference along the periodic x axis.
inline double minImage(double dx, double L, double halfL) {
  if (dx > halfL) return dx - L * std::floor((dx + halfL) / L);
  if (dx < -halfL) return dx + L * std::floor((halfL - dx) / L);
  return dx;
}

/// Compressed rows: the partners of row i are items[start[i] .. start[i+1]).
struct PairRows {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> items;
  std::size_t size() const { return items.size(); }
  using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
  /// Builds from (row, item) pairs, stable in the order given (so the result is deterministic).
  void assign(std::size_t rows, const Pairs& pairs);
  /// The same from the concatenation of parts[0], parts[1], ... (without building it).
  void assign(std::size_t rows, const std::vector<const Pairs*>& parts);
};

}  // namespace gran::detail
