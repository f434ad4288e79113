// SPDX-License-Identifier: MIT
// Height profiles (physics.md §1.7; conventions.md, "Height profiles"): density from the exact area of each
// disk inside each bin, velocities mass-weighted with sums over the whole window.
#include "gran/core/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gran/core/numeric.hpp"
#include "gran/core/simulation.hpp"

namespace gran {
namespace {

// Area of the part of a disk of radius r centred at 0 that lies below height y.
double areaBelow(double y, double r) {
  const double u = std::clamp(y / r, -1.0, 1.0);
  return r * r * (u * std::sqrt(1.0 - u * u) + std::asin(u) + 0.5 * M_PI);
}

}  // namespace

double diskStripArea(double zc, double r, double a, double b) {
  if (b <= a) return 0.0;
  return std::max(0.0, areaBelow(b - zc, r) - areaBelow(a - zc, r));
}

ProfileAccumulator::ProfileAccumulator(double binWidth) : m_binWidth(binWidth) {}

void ProfileAccumulator::clear() {
  m_samples = 0;
  m_skipped = 0;
  for (auto* v : {&m_area, &m_mass, &m_px, &m_count, &m_clustered, &m_m2, &m_vsq}) v->clear();
}

void ProfileAccumulator::setBinWidth(double w) {
  m_binWidth = w;
  clear();
}

void ProfileAccumulator::grow(std::size_t bins) {
  if (bins <= m_area.size()) return;
  for (auto* v : {&m_area, &m_mass, &m_px, &m_count, &m_clustered, &m_m2, &m_vsq}) v->resize(bins, 0.0);
}

void ProfileAccumulator::add(const Simulation& sim) {
  const ParticleData d = sim.particles();
  const auto& cl = sim.clusters().clusterId;
  const double w = m_binWidth;
  const double mass0 = sim.params().mass, R = sim.params().radius;
  if (m_samples == 0) m_tStart = sim.time();
  m_tEnd = sim.time();
  m_length = sim.length();
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const double z = d.z[i], r = d.radius[i];
    if (!std::isfinite(z) || z + r <= 0.0) continue;
    const double m = i < d.mass.size() ? d.mass[i] : mass0 * (r / R) * (r / R);
    // Area into every bin the disk touches (h >= 0 only). The bin indices are compared in double before any
    // conversion (issue 11: a disk far up at a fine bin width made an out-of-range index).
    if ((z + r) / w >= static_cast<double>(kMaxBins)) {
      ++m_skipped;  // counted and reported (profileCsv), never binned out of range
      continue;
    }
    const auto b0 = static_cast<std::size_t>(clampedFloor((z - r) / w, 0, kMaxBins - 1));
    const auto b1 = static_cast<std::size_t>(clampedFloor((z + r) / w, 0, kMaxBins - 1));
    grow(b1 + 1);
    for (std::size_t b = b0; b <= b1; ++b) m_area[b] += diskStripArea(z, r, b * w, (b + 1) * w);
    if (z < 0) continue;
    const auto bc = static_cast<std::size_t>(clampedFloor(z / w, 0, kMaxBins - 1));
    m_mass[bc] += m;
    m_px[bc] += m * d.vx[i];
    m_vsq[bc] += m * (d.vx[i] * d.vx[i] + d.vz[i] * d.vz[i]);
    m_m2[bc] += m * d.vz[i];
    m_count[bc] += 1.0;
    if (i < cl.size() && cl[i] >= 0) m_clustered[bc] += 1.0;
  }
  ++m_samples;
}

HeightProfile ProfileAccumulator::average() const {
  HeightProfile p;
  p.binWidth = m_binWidth;
  p.length = m_length;
  p.samples = m_samples;
  p.tStart = m_tStart;
  p.tEnd = m_tEnd;
  p.skipped = m_skipped;
  p.maxHeight = kMaxBins * m_binWidth;
  if (m_samples == 0) return p;
  // Trim empty bins at the top.
  std::size_t bins = m_area.size();
  while (bins > 0 && m_area[bins - 1] <= 0.0 && m_count[bins - 1] <= 0.0) --bins;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double s = m_samples;
  for (std::size_t b = 0; b < bins; ++b) {
    p.h.push_back((b + 0.5) * m_binWidth);
    p.density.push_back(m_area[b] / (s * m_length * m_binWidth));
    p.count.push_back(m_count[b] / s);
    if (m_mass[b] > 0) {
      const double u = m_px[b] / m_mass[b], uz = m_m2[b] / m_mass[b];
      p.vx.push_back(u);
      p.cluster.push_back(m_clustered[b] / m_count[b]);
      // T = <|v - u|^2>/2 with u the bin's mean velocity over the window (2D).
      p.temperature.push_back(std::max(0.0, 0.5 * (m_vsq[b] / m_mass[b] - u * u - uz * uz)));
    } else {
      p.vx.push_back(nan);
      p.cluster.push_back(nan);
      p.temperature.push_back(nan);
    }
  }
  return p;
}

HeightProfile instantProfile(const Simulation& sim, double binWidth) {
  ProfileAccumulator acc(binWidth);
  acc.add(sim);
  return acc.average();
}

}  // namespace gran
