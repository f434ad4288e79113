// SPDX-License-Identifier: MIT
// The force pass: gravity, then every contact in the neighbour rows (mobile-mobile, mobile-bed), then the
// large fixed disks. The pair arithmetic is contact_law.hpp's evaluateContact, written out so the compiler
// keeps i's sums in registers; tests/engine/forces_test.cpp checks the two agree.
#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "state.hpp"

namespace gran {
namespace {

using detail::minImage;

struct Sums {
  double maxXi = 0, diss = 0;
  int contacts = 0;
};

template <bool kLiteral, bool kContactLever, bool kClamp>
struct PairKernel {
  double kN, gN, gS, mu;

  // One contact between i and a partner with velocity (vjx, vjz), spin wj, radius rj.
  // Returns true if touching; accumulates force/torque on i into (fx, fz, ti) and returns j's torque.
  inline bool operator()(double dx, double dz, double dvx, double dvz, double wi, double wj, double ri,
                         double rj, double meff, double& fxo, double& fzo, double& tio, double& tjo,
                         Sums& sums) const {
    const double d2 = dx * dx + dz * dz;
    const double rs = ri + rj;
    if (d2 >= rs * rs) return false;
    const double d = std::sqrt(d2);
    const double inv = 1.0 / d;
    const double xi = rs - d;
    const double nx = dx * inv, nz = dz * inv;
    const double li = kContactLever ? ri - 0.5 * xi : ri;
    const double lj = kContactLever ? rj - 0.5 * xi : rj;
    const double vn = dvx * nx + dvz * nz;
    const double vtLin = dvz * nx - dvx * nz;
    const double vt = kLiteral ? vtLin + (li * wi - lj * wj) : vtLin - (li * wi + lj * wj);
    const double elastic = kN * xi * std::sqrt(xi);
    double fn = elastic - gN * meff * vn;
    if constexpr (kClamp) fn = std::max(fn, 0.0);
    const double cap = mu * std::abs(fn);
    const double ft = std::clamp(-gS * meff * vt, -cap, cap);
    fxo = fn * nx - ft * nz;
    fzo = fn * nz + ft * nx;
    if constexpr (kLiteral) {
      tio = li * ft;
      tjo = -lj * ft;
    } else {
      tio = -li * ft;
      tjo = -lj * ft;
    }
    sums.maxXi = std::max(sums.maxXi, xi);
    sums.diss += -(fn - elastic) * vn - ft * vt;
    ++sums.contacts;
    return true;
  }
};

template <bool kLiteral, bool kContactLever, bool kClamp>
void forcePass(Simulation::Impl& m) {
  auto& s = m.s;
  const auto& c = m.c;
  const int n = s.n;
  const double L = s.length, hL = 0.5 * L;
  const PairKernel<kLiteral, kContactLever, kClamp> law{m.p.contact.kN, m.p.contact.gammaN,
                                                        m.p.contact.gammaS, m.p.contact.mu};
  const double* __restrict x = s.X[0].data();
  const double* __restrict z = s.Z[0].data();
  const double* __restrict vx = m.vx.data();
  const double* __restrict vz = m.vz.data();
  const double* __restrict om = m.om.data();
  const double* __restrict rad = c.radius.data();
  const double* __restrict im = c.invMass.data();
  const double* __restrict mass = c.mass.data();
  const double* __restrict meffBed = c.meffBed.data();
  double* __restrict fx = m.fx.data();
  double* __restrict fz = m.fz.data();
  double* __restrict tq = m.tq.data();
  const std::uint32_t* __restrict mStart = m.nbMobile.start.data();
  const std::uint32_t* __restrict mItems = m.nbMobile.items.data();
  const std::uint32_t* __restrict bStart = m.nbFixed.start.data();
  const std::uint32_t* __restrict bItems = m.nbFixed.items.data();
  const double* __restrict bx = s.fixX.data();
  const double* __restrict bz = s.fixZ.data();
  const double* __restrict br = s.fixR.data();

  const double uniformMeff = c.uniformMeff;
  // Gravity, tilted (physics.md §1.1): F = m (-g sin a, -g cos a).
  for (int i = 0; i < n; ++i) {
    fx[i] = mass[i] * c.gx;
    fz[i] = mass[i] * c.gz;
    tq[i] = 0.0;
  }
  Sums sums;
  for (int i = 0; i < n; ++i) {
    const double xi = x[i], zi = z[i], vxi = vx[i], vzi = vz[i], wi = om[i], ri = rad[i], imi = im[i];
    double fxi = 0, fzi = 0, ti = 0;
    for (std::uint32_t k = mStart[i]; k < mStart[i + 1]; ++k) {
      const std::uint32_t j = mItems[k];
      double fxo, fzo, tio, tjo;
      // Equal masses (the paper's case) skip the division; the branch is the same for every pair.
      const double meff = uniformMeff > 0 ? uniformMeff : 1.0 / (imi + im[j]);
      if (law(minImage(xi - x[j], L, hL), zi - z[j], vxi - vx[j], vzi - vz[j], wi, om[j], ri, rad[j], meff, fxo,
              fzo, tio, tjo, sums)) {
        fxi += fxo;
        fzi += fzo;
        ti += tio;
        fx[j] -= fxo;
        fz[j] -= fzo;
        tq[j] += tjo;
      }
    }
    for (std::uint32_t k = bStart[i]; k < bStart[i + 1]; ++k) {
      const std::uint32_t j = bItems[k];
      double fxo, fzo, tio, tjo;
      if (law(minImage(xi - bx[j], L, hL), zi - bz[j], vxi, vzi, wi, 0.0, ri, br[j], meffBed[i], fxo, fzo, tio,
              tjo, sums)) {
        fxi += fxo;
        fzi += fzo;
        ti += tio;
      }
    }
    for (const std::uint32_t j : m.bigFixed) {
      double fxo, fzo, tio, tjo;
      if (law(minImage(xi - bx[j], L, hL), zi - bz[j], vxi, vzi, wi, 0.0, ri, br[j], meffBed[i], fxo, fzo, tio,
              tjo, sums)) {
        fxi += fxo;
        fzi += fzo;
        ti += tio;
      }
    }
    fx[i] += fxi;
    fz[i] += fzi;
    tq[i] += ti;
  }
  m.maxXi = sums.maxXi;
  m.dissPower = sums.diss;
  m.contacts = sums.contacts;
}

}  // namespace

void Simulation::Impl::computeForces() {
  const bool lit = p.contact.rotation == RotationConvention::PaperLiteral;
  const bool lever = p.contact.leverArm == LeverArm::ContactPoint;
  const bool clamp = p.contact.clampNormal;
  const int key = (lit ? 4 : 0) | (lever ? 2 : 0) | (clamp ? 1 : 0);
  switch (key) {
    case 0: forcePass<false, false, false>(*this); break;
    case 1: forcePass<false, false, true>(*this); break;
    case 2: forcePass<false, true, false>(*this); break;
    case 3: forcePass<false, true, true>(*this); break;
    case 4: forcePass<true, false, false>(*this); break;
    case 5: forcePass<true, false, true>(*this); break;
    case 6: forcePass<true, true, false>(*this); break;
    default: forcePass<true, true, true>(*this); break;
  }
}

}  // namespace gran
