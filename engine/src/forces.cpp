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

// Everything a chunk of the force pass reads or writes. The phases copy it into locals first: locals whose
// address is never taken stay in registers, where captured references forced a reload per pair (the
// compiler cannot rule out that a force store aliases them).
struct PassData {
  const double *x, *z, *vx, *vz, *om, *rad, *im, *mass, *meffBed, *bx, *bz, *br;
  double *fx, *fz, *tq, *pf;
  const std::uint32_t *mStart, *mItems, *inStart, *inItems, *bStart, *bItems, *big;
  std::size_t bigCount;
  double L, uniformMeff, gx, gz;
  int n;
};

// Phase 1, per disk i of a chunk (only i's own entries are written, so chunks are independent): gravity,
// i's own pairs in ascending partner order, its fixed-disk contacts; each pair's reaction on the partner goes
// into the pair's slot (zeros when not touching).
template <bool kLiteral, bool kContactLever, bool kClamp>
Sums pairChunk(const PassData& d, const PairKernel<kLiteral, kContactLever, kClamp> law, int ch) {
  const double* __restrict x = d.x;
  const double* __restrict z = d.z;
  const double* __restrict vx = d.vx;
  const double* __restrict vz = d.vz;
  const double* __restrict om = d.om;
  const double* __restrict rad = d.rad;
  const double* __restrict im = d.im;
  const double* __restrict mass = d.mass;
  const double* __restrict meffBed = d.meffBed;
  const double* __restrict bx = d.bx;
  const double* __restrict bz = d.bz;
  const double* __restrict br = d.br;
  double* __restrict fx = d.fx;
  double* __restrict fz = d.fz;
  double* __restrict tq = d.tq;
  double* __restrict pf = d.pf;
  const std::uint32_t* __restrict mStart = d.mStart;
  const std::uint32_t* __restrict mItems = d.mItems;
  const std::uint32_t* __restrict bStart = d.bStart;
  const std::uint32_t* __restrict bItems = d.bItems;
  const std::uint32_t* __restrict big = d.big;
  const std::size_t bigCount = d.bigCount;
  const double L = d.L, hL = 0.5 * d.L, uniformMeff = d.uniformMeff, gx = d.gx, gz = d.gz;
  Sums sums;
  const int i1 = std::min(d.n, (ch + 1) * kChunk);
  for (int i = ch * kChunk; i < i1; ++i) {
    const double xi = x[i], zi = z[i], vxi = vx[i], vzi = vz[i], wi = om[i], ri = rad[i], imi = im[i];
    double fxi = mass[i] * gx, fzi = mass[i] * gz, ti = 0.0;
    for (std::uint32_t k = mStart[i]; k < mStart[i + 1]; ++k) {
      const std::uint32_t j = mItems[k];
      double* slot = pf + 3 * k;
      // Equal masses (the paper's case) skip the division; the branch is the same for every pair.
      const double meff = uniformMeff > 0 ? uniformMeff : 1.0 / (imi + im[j]);
      double fxo, fzo, tio, tjo;
      if (law(minImage(xi - x[j], L, hL), zi - z[j], vxi - vx[j], vzi - vz[j], wi, om[j], ri, rad[j], meff, fxo, fzo,
              tio, tjo, sums)) {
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
    for (std::size_t k = 0; k < bigCount; ++k) fixedContact(big[k]);
    fx[i] = fxi;
    fz[i] = fzi;
    tq[i] = ti;
  }
  return sums;
}

// Phase 2: each disk adds the reactions of the pairs where it is the partner, in ascending owner order.
void gatherChunk(const PassData& d, int ch) {
  double* __restrict fx = d.fx;
  double* __restrict fz = d.fz;
  double* __restrict tq = d.tq;
  const double* __restrict pf = d.pf;
  const std::uint32_t* __restrict inStart = d.inStart;
  const std::uint32_t* __restrict inItems = d.inItems;
  const int i1 = std::min(d.n, (ch + 1) * kChunk);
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
}

template <bool kLiteral, bool kContactLever, bool kClamp>
void forcePass(Simulation::Impl& m) {
  auto& s = m.s;
  const auto& c = m.c;
  const int n = s.n;
  const PairKernel<kLiteral, kContactLever, kClamp> law{m.p.contact.kN, m.p.contact.gammaN, m.p.contact.gammaS,
                                                        m.p.contact.mu};
  m.pairF.resize(3 * m.nbMobile.items.size());
  const PassData d{s.X[0].data(),        s.Z[0].data(),         m.vx.data(),          m.vz.data(),
                   m.om.data(),          c.radius.data(),       c.invMass.data(),     c.mass.data(),
                   c.meffBed.data(),     s.fixX.data(),         s.fixZ.data(),        s.fixR.data(),
                   m.fx.data(),          m.fz.data(),           m.tq.data(),          m.pairF.data(),
                   m.nbMobile.start.data(), m.nbMobile.items.data(), m.nbIncoming.start.data(),
                   m.nbIncoming.items.data(), m.nbFixed.start.data(), m.nbFixed.items.data(), m.bigFixed.data(),
                   m.bigFixed.size(),    s.length,              c.uniformMeff,        c.gx,
                   c.gz,                 n};
  const int chunks = (n + kChunk - 1) / kChunk;
  m.chunkSums.resize(static_cast<std::size_t>(chunks));
  Sums* chunkSums = m.chunkSums.data();
  // Phase 2 reads the slots of phase 1: the pool's run() returns only when every chunk is done.
  detail::ThreadPool* pool = m.pool.get(m.p.threads);
  detail::runChunks(pool, chunks, [&](int ch) { chunkSums[ch] = pairChunk(d, law, ch); });
  detail::runChunks(pool, chunks, [&](int ch) { gatherChunk(d, ch); });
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
