// SPDX-License-Identifier: MIT
#include "gran/study/bagnold.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gran::repro {

BagnoldFit bagnoldFit(const HeightProfile& p, double radius, double minR2, double maxSpread) {
  BagnoldFit f;
  const std::size_t nb = p.h.size();
  std::vector<double> above;
  for (std::size_t b = 0; b < nb; ++b)
    if (p.h[b] > 2 * radius && p.count[b] > 0) above.push_back(p.density[b]);
  if (above.empty()) {
    f.reason = "no disks above 2 R";
    return f;
  }
  std::sort(above.begin(), above.end());
  f.bulkDensity = above[above.size() / 2];
  for (std::size_t b = 0; b < nb; ++b)
    if (p.density[b] >= 0.5 * f.bulkDensity) f.surface = p.h[b] + 0.5 * p.binWidth;
  const double H = f.surface;
  // Least squares through the origin: |v_x| = A g(h), g = H^1.5 - (H - h)^1.5 (no slip at h = 0, as [S01]).
  double gg = 0, gv = 0, sv = 0, svv = 0, sd = 0;
  std::vector<std::size_t> use;
  for (std::size_t b = 0; b < nb; ++b) {
    const double h = p.h[b];
    if (h < 2 * radius || h > H - 2 * radius || !(p.count[b] > 0) || !std::isfinite(p.vx[b])) continue;
    use.push_back(b);
    const double g = std::pow(H, 1.5) - std::pow(H - h, 1.5), v = std::abs(p.vx[b]);
    gg += g * g;
    gv += g * v;
    sv += v;
    svv += v * v;
    sd += p.density[b];
  }
  f.bins = static_cast<int>(use.size());
  if (f.bins < 3) {
    f.reason = "fewer than 3 bulk bins between 2 R above the base and 2 R below the surface";
    return f;
  }
  f.amplitude = gv / gg;
  const double n = f.bins, mean = sv / n, ssTot = svv - n * mean * mean;
  double ssRes = 0;
  for (const std::size_t b : use) {
    const double g = std::pow(H, 1.5) - std::pow(H - p.h[b], 1.5), r = std::abs(p.vx[b]) - f.amplitude * g;
    ssRes += r * r;
  }
  // A profile without shear (ssTot ~ 0: a sliding plug) explains nothing: R^2 is then -inf or very negative.
  f.r2 = ssTot > 0 ? 1 - ssRes / ssTot : -INFINITY;
  const double meanDensity = sd / n;
  for (const std::size_t b : use) f.densitySpread = std::max(f.densitySpread, std::abs(p.density[b] / meanDensity - 1));
  f.bagnold = f.r2 >= minR2;
  f.flat = f.densitySpread <= maxSpread;
  return f;
}

}  // namespace gran::repro
