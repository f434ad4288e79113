// SPDX-License-Identifier: MIT
#include "gran/io/tile.hpp"

#include <cmath>
#include <string>

#include "gran/core/memory.hpp"

namespace gran {

SimParams tiledScenario(const Simulation& base, int k) {
  if (k < 1 || k > 100000)
    throw ValidationError("tile = " + std::to_string(k) + " is out of range: allowed [1, 100000]");
  // k copies of every disk: refused with the estimate before the particle list is built (issue 11, class 4).
  const double mobile = static_cast<double>(k) * base.mobileCount();
  const double fixed = static_cast<double>(k) * static_cast<double>(base.fixedDisks().size());
  checkMemory(estimateMemoryBytes(mobile, fixed) + (mobile + fixed) * 2.0 * sizeof(ParticleInit),
              "--tile " + std::to_string(k) + " (" + std::to_string(static_cast<long long>(mobile)) + " mobile disks)");
  const ParticleData d = base.particles();
  const double L = base.length();
  SimParams t = base.params();
  t.bed.enabled = false;
  t.length = k * L;
  t.particles.clear();
  t.particles.reserve(static_cast<std::size_t>(k) * (d.x.size() + base.fixedDisks().size()));
  // Disks with their own mass or inertia (scenario version 2) keep them; disks by the rules stay by the rules,
  // so a tiled ordinary state has the same bits as before.
  const bool own = !base.bodiesByRule();
  for (int c = 0; c < k; ++c) {
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      ParticleInit q{d.x[i] + c * L, d.z[i], d.vx[i], d.vz[i], d.omega[i], d.radius[i], false};
      if (own) {
        q.mass = d.mass[i];
        q.fixedRotation = std::isinf(d.inertia[i]);
        q.inertia = q.fixedRotation ? 0.0 : d.inertia[i];
      }
      t.particles.push_back(q);
    }
    for (const auto& b : base.fixedDisks()) t.particles.push_back({b.x + c * L, b.z, 0, 0, 0, b.radius, true});
  }
  return t;
}

}  // namespace gran
