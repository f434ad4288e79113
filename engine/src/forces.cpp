// SPDX-License-Identifier: MIT
// The force pass, in two phases so that results do not depend on the number of threads (issue 5):
//  1. every disk i sums gravity, its own pairs (each listed mobile pair is evaluated once, by its owner i)
//     and its fixed-disk contacts; the reaction on the partner is stored in the pair's slot;
//  2. every disk adds the reactions of the pairs where it is the partner, in a fixed order.
// Each phase is split into fixed chunks of disks (run on the pool, thread_pool.hpp); scalar sums (dissipated power, contact count) are reduced
// chunk by chunk in chunk order. Threads only decide who computes a chunk, never the order of a sum, so one
// thread and many give bit-identical states. The pair arithmetic is contact_law.hpp's evaluateContact,
// written out for speed; tests check the two agree.
#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "state.hpp"

namespace gran {
namespace {

using detail::minImage;

constexpr int kChunk = 512;  // disks per chunk: fixed, so the reduction order is fixed

using Sums = Simulation::Impl::ForceSums;

template <bool kLiteral, bool kContactLever, bool kClamp>
struct PairKernel {
  double kN, gN, gS, mu;

  // One contact; returns false if not touching. (fxo, fzo) is the force on i, tio and tjo the torques.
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
  const std::uint32_t* __restrict inStart = m.nbIncoming.start.data();
  const std::uint32_t* __restrict inItems = m.nbIncoming.items.data();
  const std::uint32_t* __restrict bStart = m.nbFixed.start.data();
  const std::uint32_t* __restrict bItems = m.nbFixed.items.data();
  const double* __restrict bx = s.fixX.data();
  const double* __restrict bz = s.fixZ.data();
  const double* __restrict br = s.fixR.data();
  const std::size_t pairs = m.nbMobile.items.size();
  m.pairF.resize(3 * pairs);
  double* __restrict pf = m.pairF.data();
  const double uniformMeff = c.uniformMeff;
  const double gx = c.gx, gz = c.gz;
  const int chunks = (n + kChunk - 1) / kChunk;
  m.chunkSums.resize(static_cast<std::size_t>(chunks));
  Sums* chunkSums = m.chunkSums.data();

  // Phase 1, per disk i of a chunk (only i's own entries are written, so chunks are independent): gravity,
  // i's own pairs in ascending partner order, its fixed-disk contacts; each pair's reaction on the partner
  // goes into the pair's slot (zeros when not touching).
  auto pairPhase = [&](int ch) {
    Sums sums;
    const int i1 = std::min(n, (ch + 1) * kChunk);
    for (int i = ch * kChunk; i < i1; ++i) {
      const double xi = x[i], zi = z[i], vxi = vx[i], vzi = vz[i], wi = om[i], ri = rad[i], imi = im[i];
      double fxi = mass[i] * gx, fzi = mass[i] * gz, ti = 0.0;
      for (std::uint32_t k = mStart[i]; k < mStart[i + 1]; ++k) {
        const std::uint32_t j = mItems[k];
        double* slot = pf + 3 * k;
        // Equal masses (the paper's case) skip the division; the branch is the same for every pair.
        const double meff = uniformMeff > 0 ? uniformMeff : 1.0 / (imi + im[j]);
        double fxo, fzo, tio, tjo;
        if (law(minImage(xi - x[j], L, hL), zi - z[j], vxi - vx[j], vzi - vz[j], wi, om[j], ri, rad[j], meff, fxo,
                fzo, tio, tjo, sums)) {
          fxi += fxo;
          fzi += fzo;
          ti += tio;
          slot[0] = fxo;
          slot[1] = fzo;
          slot[2] = tjo;
        } else {
          slot[0] = slot[1] = slot[2] = 0.0;
        }
      }
      auto fixedContact = [&](std::uint32_t j) {
        double fxo, fzo, tio, tjo;
        if (law(minImage(xi - bx[j], L, hL), zi - bz[j], vxi, vzi, wi, 0.0, ri, br[j], meffBed[i], fxo, fzo, tio, tjo,
                sums)) {
          fxi += fxo;
          fzi += fzo;
          ti += tio;
        }
      };
      for (std::uint32_t k = bStart[i]; k < bStart[i + 1]; ++k) fixedContact(bItems[k]);
      for (const std::uint32_t j : m.bigFixed) fixedContact(j);
      fx[i] = fxi;
      fz[i] = fzi;
      tq[i] = ti;
    }
    chunkSums[ch] = sums;
  };
  // Phase 2: each disk adds the reactions of the pairs where it is the partner, in ascending owner order.
  auto gatherPhase = [&](int ch) {
    const int i1 = std::min(n, (ch + 1) * kChunk);
    for (int i = ch * kChunk; i < i1; ++i) {
      double fxi = fx[i], fzi = fz[i], ti = tq[i];
      for (std::uint32_t q = inStart[i]; q < inStart[i + 1]; ++q) {
        const double* slot = pf + 3 * inItems[q];
        fxi -= slot[0];
        fzi -= slot[1];
        ti += slot[2];
      }
      fx[i] = fxi;
      fz[i] = fzi;
      tq[i] = ti;
    }
  };
  // Phase 2 reads the slots of phase 1: the pool's run() returns only when every chunk is done.
  detail::ThreadPool* pool = m.pool.get(m.p.threads);
  detail::runChunks(pool, chunks, pairPhase);
  detail::runChunks(pool, chunks, gatherPhase);
  Sums total;
  for (int k = 0; k < chunks; ++k) {
    total.maxXi = std::max(total.maxXi, chunkSums[k].maxXi);
    total.diss += chunkSums[k].diss;
    total.contacts += chunkSums[k].contacts;
  }
  m.maxXi = total.maxXi;
  m.dissPower = total.diss;
  m.contacts = total.contacts;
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
