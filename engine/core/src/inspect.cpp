// SPDX-License-Identifier: MIT
#include "gran/core/inspect.hpp"

#include <cmath>

#include "contact_law.hpp"

namespace gran {

std::vector<DiskContact> contactsOf(const Simulation& sim, int index) {
  std::vector<DiskContact> out;
  if (index < 0 || index >= sim.mobileCount()) return out;
  const ParticleData d = sim.particles();
  const SimParams& p = sim.params();
  const double L = sim.length();
  const auto i = std::size_t(index);
  // Each disk's own mass (the scenario's rule unless given per disk); M_eff as in the step (physics.md §1.3).
  const double mi = d.mass[i];
  const double meffBed = p.contact.bedMass == BedMassRule::Literal ? 0.5 * mi : mi;
  const detail::ContactLaw law{p.contact.kN,
                               p.contact.gammaN,
                               p.contact.gammaS,
                               p.contact.mu,
                               p.contact.clampNormal,
                               p.contact.rotation == RotationConvention::PaperLiteral,
                               p.contact.leverArm == LeverArm::ContactPoint};
  auto minImage = [L](double dx) { return L > 0 ? dx - L * std::round(dx / L) : dx; };
  auto add = [&](bool fixed, int other, const detail::ContactInput& in) {
    const detail::ContactResult o = detail::evaluateContact(in, law);
    if (!o.touching) return;
    out.push_back({fixed, other, o.xi, o.fn, o.ft, o.fx, o.fz});
  };
  for (std::size_t j = 0; j < d.x.size(); ++j) {
    if (j == i) continue;
    const double mj = d.mass[j];
    add(false, int(j),
        {minImage(d.x[i] - d.x[j]), d.z[i] - d.z[j], d.vx[i] - d.vx[j], d.vz[i] - d.vz[j], d.omega[i], d.omega[j],
         d.radius[i], d.radius[j], 1.0 / (1.0 / mi + 1.0 / mj)});
  }
  const auto& fixed = sim.fixedDisks();
  for (std::size_t j = 0; j < fixed.size(); ++j)
    add(true, int(j),
        {minImage(d.x[i] - fixed[j].x), d.z[i] - fixed[j].z, d.vx[i], d.vz[i], d.omega[i], 0.0, d.radius[i],
         fixed[j].radius, meffBed});
  // Walls (other = the wall's index in params().walls): the step's law on the wall's geometry.
  for (std::size_t k = 0; k < p.walls.size(); ++k) {
    const detail::ContactResult o = detail::evaluateWallContact(d.z[i], p.walls[k].z, p.walls[k].normal, d.radius[i],
                                                                d.vx[i], d.vz[i], d.omega[i], meffBed, law);
    if (o.touching) out.push_back({true, static_cast<int>(k), o.xi, o.fn, o.ft, o.fx, o.fz, true});
  }
  return out;
}

}  // namespace gran
