// SPDX-License-Identifier: MIT
// Time-step stability (physics.md §2.4, §2.5). The limit is computed, not tabulated: the integrator kernels
// of integrator.hpp are applied to the linear test equation x'' = -lambda x' - omega^2 x, the amplification
// matrix is assembled column by column, and its spectral radius is bisected to 1.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "integrator.hpp"
#include "state.hpp"

namespace gran {
namespace {

using detail::Family;

// One step of scheme s on a single coordinate in Nordsieck form, with dt = 1 (the map depends only on
// lambda dt and omega dt, so h = dt is folded into l = lambda dt and w = omega dt).
void stepLinear(Scheme s, double y[6], double l, double w) {
  double v = 0, f = 0;
  const double one = 1.0;
  Family<6> fam{{&y[0], &y[1], &y[2], &y[3], &y[4], &y[5]}, &v, &f, &one, 1};
  auto force = [&] { f = -l * v - w * w * y[0]; };  // acceleration with dt = 1
  switch (s) {
    case Scheme::Gear6:
      detail::gearPredict(fam, 1.0);
      force();
      detail::gearCorrect(fam, 0.5, 1.0);
      break;
    case Scheme::Gear6PEC2:
      detail::gearPredict(fam, 1.0);
      force();
      detail::gearCorrect(fam, 0.5, 1.0);
      force();
      detail::gearCorrect(fam, 0.5, 1.0);
      break;
    case Scheme::VelocityVerlet:
      detail::verletFirst(fam, 1.0);
      force();
      detail::verletSecond(fam, 0.5, 1.0);
      break;
  }
}

double spectralRadius(Scheme s, double l, double w) {
  const int dim = s == Scheme::VelocityVerlet ? 3 : 6;
  Eigen::MatrixXd A(dim, dim);
  for (int col = 0; col < dim; ++col) {
    double y[6] = {0, 0, 0, 0, 0, 0};
    y[col] = 1.0;
    stepLinear(s, y, l, w);
    for (int row = 0; row < dim; ++row) A(row, col) = y[row];
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

double stableTimeStep(Scheme s, double lambda, double omega) {
  if (!(lambda > 0) && !(omega > 0)) return std::numeric_limits<double>::infinity();
  // The spectral radius grows with dt beyond the limit; bracket, then bisect on the scaled step.
  const double rate = std::max(lambda, 0.0) + std::max(omega, 0.0);
  auto unstable = [&](double dt) { return spectralRadius(s, lambda * dt, omega * dt) > 1.0 + 1e-9; };
  double lo = 1e-4 / rate, hi = 1.0 / rate;
  while (!unstable(hi) && hi < 1e3 / rate) {
    lo = hi;
    hi *= 2;
  }
  while (unstable(lo) && lo > 1e-12 / rate) {
    hi = lo;
    lo *= 0.5;
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return lo;
}

double dampingStabilityLimit(Scheme s) { return stableTimeStep(s, 1.0, 0.0); }

Stability Simulation::Impl::stability() const {
  Stability st;
  const auto& cp = p.contact;
  const int n = s.n;
  const double L = s.length, hL = 0.5 * L;
  const double R = p.radius, M = p.mass;
  const double iFactor = p.inertia == Inertia::Disk ? 0.5 : 0.4;
  // Per particle: sum over its contacts of gamma_N M_eff / m (damping) and of dF/dxi / m (stiffness); the
  // tangential-rotational rate per contact gamma_S M_eff (1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j).
  std::vector<double> lam(static_cast<std::size_t>(n), 0.0), w2(static_cast<std::size_t>(n), 0.0);
  double lamT = 0;
  const double* x = s.X[0].data();
  const double* z = s.Z[0].data();
  auto contact = [&](int i, double dx, double dz, double rj, double meff, double imj, double rr_Ij, int j) {
    const double rs = c.radius[i] + rj, d2 = dx * dx + dz * dz;
    if (d2 >= rs * rs) return;
    const double xi = rs - std::sqrt(d2);
    const double cn = cp.gammaN * meff, kn = 1.5 * cp.kN * std::sqrt(xi);
    lam[i] += cn * c.invMass[i];
    w2[i] += kn * c.invMass[i];
    if (j >= 0) {
      lam[j] += cn * c.invMass[j];
      w2[j] += kn * c.invMass[j];
    }
    const double ri = c.radius[i];
    lamT = std::max(lamT, cp.gammaS * meff * (c.invMass[i] + imj + ri * ri * c.invInertia[i] + rr_Ij));
  };
  if (listValid) {
    for (int i = 0; i < n; ++i) {
      for (std::uint32_t k = nbMobile.start[i]; k < nbMobile.start[i + 1]; ++k) {
        const auto j = nbMobile.items[k];
        contact(i, detail::minImage(x[i] - x[j], L, hL), z[i] - z[j], c.radius[j], 1.0 / (c.invMass[i] + c.invMass[j]),
                c.invMass[j], c.radius[j] * c.radius[j] * c.invInertia[j], static_cast<int>(j));
      }
      auto fixedContact = [&](std::uint32_t j) {
        contact(i, detail::minImage(x[i] - s.fixX[j], L, hL), z[i] - s.fixZ[j], s.fixR[j], c.meffBed[i], 0.0, 0.0, -1);
      };
      for (std::uint32_t k = nbFixed.start[i]; k < nbFixed.start[i + 1]; ++k) fixedContact(nbFixed.items[k]);
      for (const auto j : bigFixed) fixedContact(j);
    }
  }
  // Walls: a fixed disk of infinite radius (physics.md §1.3); the overlap along the wall's normal.
  for (const WallParams& wall : p.walls)
    for (int i = 0; i < n; ++i) {
      const double xi = c.radius[i] - wall.normal * (z[i] - wall.z);
      if (!(xi > 0)) continue;
      const double cn = cp.gammaN * c.meffBed[i], kn = 1.5 * cp.kN * std::sqrt(xi);
      lam[i] += cn * c.invMass[i];
      w2[i] += kn * c.invMass[i];
      const double ri = c.radius[i];
      lamT = std::max(lamT, cp.gammaS * c.meffBed[i] * (c.invMass[i] + ri * ri * c.invInertia[i]));
    }
  for (int i = 0; i < n; ++i) {
    st.lambdaNow = std::max(st.lambdaNow, lam[i]);
    st.omegaNow = std::max(st.omegaNow, std::sqrt(w2[i]));
  }
  st.lambdaNow = std::max(st.lambdaNow, lamT);
  st.dtMaxNow = stableTimeStep(p.scheme, st.lambdaNow, st.omegaNow);

  // A priori: a dense hexagonal pile, 6 contacts per disk (physics.md §2.4 table); a bottom disk has 2 bed
  // contacts and 4 flow contacts. Stiffness from the hydrostatic load at the base, doubled for force chains.
  const double meffFF = 0.5 * M;
  const double meffB = p.contact.bedMass == BedMassRule::Literal ? 0.5 * M : M;
  // Contacts a disk can have at most: 6 in a hexagonal pile, fewer in a tiny system.
  const double flowNb = std::min(6.0, std::max(0.0, n - 1.0));
  const double bedNb = s.fixR.empty() ? 0.0 : std::min(2.0, static_cast<double>(s.fixR.size()));
  const double lamFlow = flowNb * cp.gammaN * meffFF / M;
  const double lamBase = (bedNb * cp.gammaN * meffB + std::min(4.0, flowNb) * cp.gammaN * meffFF) / M;
  const double lamTan = (flowNb + bedNb > 0) ? cp.gammaS * meffFF * (2.0 / M + 2.0 / iFactor / M) : 0.0;
  st.lambdaPacking = std::max({lamFlow, lamBase, lamTan});
  const double layers = std::max(1.0, n * 2.0 * R / std::max(L, 2 * R) / 1.0);
  const double load = 2.0 * layers * M * p.gravity / (2.0 * std::cos(M_PI / 6));
  const double xiBase = cp.kN > 0 ? std::pow(load / cp.kN, 2.0 / 3.0) : 0.0;
  const double omegaPacking = std::sqrt((flowNb + bedNb > 0 ? 6.0 : 0.0) * 1.5 * cp.kN * std::sqrt(xiBase) / M);
  st.dtMaxPacking = stableTimeStep(p.scheme, st.lambdaPacking, omegaPacking);
  st.dtMax = std::min(st.dtMaxNow, st.dtMaxPacking);
  st.ratio = s.dt / st.dtMax;
  return st;
}

}  // namespace gran
