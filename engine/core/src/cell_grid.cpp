// SPDX-License-Identifier: MIT
#include "cell_grid.hpp"

#include <algorithm>
#include <limits>

#include "gran/core/numeric.hpp"

namespace gran::detail {

void CellGrid::build(const double* x, const double* z, std::size_t n, double L, double cell) {
  // More columns than 4 n + 16 only add empty cells; fewer (wider) columns stay correct because a column is
  // never narrower than `cell`. Every conversion is clamped in double first (issue 11: no undefined casts).
  const auto colCap = static_cast<long long>(std::min<std::size_t>(4 * n + 16, 1u << 30));
  m_nx = static_cast<int>(clampedFloor(L / cell, 1, colCap));
  if (m_nx < 3) m_nx = 1;  // with 2 columns the periodic neighbours would coincide
  const double cw = L / m_nx;
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (std::size_t i = 0; i < n; ++i) {
    zmin = std::min(zmin, z[i]);
    zmax = std::max(zmax, z[i]);
  }
  if (n == 0) zmin = zmax = 0;
  // Cap the rows so a particle thrown far up cannot make the grid huge (folding into the top row is exact).
  const double span = zmax - zmin;
  const long long cap = static_cast<long long>(4 * n / static_cast<std::size_t>(m_nx) + 16);
  m_nz = std::isfinite(span) ? static_cast<int>(clampedFloor(span / cell + 1.0, 1, cap)) : 1;
  const std::size_t cells = static_cast<std::size_t>(m_nx) * m_nz;
  m_start.assign(cells + 1, 0);
  m_cellOf.resize(n);
  m_items.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // A non-finite coordinate lands in a valid cell (the guard stops such a state; the grid must not crash).
    const double xw = x[i] - L * std::floor(x[i] / L);
    const int cx = static_cast<int>(clampedFloor(xw / cw, 0, m_nx - 1));
    const double fz = (z[i] - zmin) / cell;
    const int cz = std::isnan(fz) ? m_nz - 1 : static_cast<int>(clampedFloor(fz, 0, m_nz - 1));
    const std::uint32_t c = static_cast<std::uint32_t>(cz * m_nx + cx);
    m_cellOf[i] = c;
    ++m_start[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) m_start[c + 1] += m_start[c];
  std::vector<std::uint32_t> fill(m_start.begin(), m_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) m_items[fill[m_cellOf[i]]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::cellAtRank(std::size_t k) const {
  // m_start is non-decreasing: the first cell c with m_start[c] >= k.
  const auto it = std::lower_bound(m_start.begin(), m_start.end() - 1, static_cast<std::uint32_t>(k));
  return static_cast<int>(it - m_start.begin());
}

void PairRows::assign(std::size_t rows, const Pairs& pairs) { assign(rows, std::vector<const Pairs*>{&pairs}); }

void PairRows::assign(std::size_t rows, const std::vector<const Pairs*>& parts) {
  start.assign(rows + 1, 0);
  std::size_t total = 0;
  for (const Pairs* part : parts) {
    total += part->size();
    for (const auto& p : *part) ++start[p.first + 1];
  }
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  items.resize(total);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const Pairs* part : parts)
    for (const auto& p : *part) items[fill[p.first]++] = p.second;
}

}  // namespace gran::detail
