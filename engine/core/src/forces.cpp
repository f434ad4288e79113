// SPDX-License-Identifier: MIT
// The force pass, in two phases so that results do not depend on the number of threads (issue 5):
//  1. every listed pair slot (mobile-mobile, each pair once; mobile-fixed) is evaluated on its own by the
//     vectorised slot loop (contact_slots.hpp), which stores its force, torques and power and reduces the
//     chunk's largest overlap and contact count;
//  2. every disk sums gravity (and an external force, Simulation::setExternalForce), its own slots in ascending
//     order, its fixed-disk slots, the very large fixed disks, the walls, and the reactions of the pairs where it
//     is the partner, in ascending owner order; then the
//     step's corrector runs on the chunk (the `tail` callback), while its data are in cache.
// Both phases are split into fixed chunks of disks (phase 1 takes the slots those disks own) and run on the
// pool (thread_pool.hpp); scalar sums (dissipated power, contact count) are reduced chunk by chunk in chunk
// order. Threads only decide who computes a chunk, never the order of a sum, so one thread and many give
// bit-identical states. Both the slot loop and the large fixed disks evaluate contact_law.hpp's contactLaw;
// tests check the pass against the law summed by brute force over all pairs.
#include <algorithm>
#include <cmath>

#include "contact_law.hpp"
#include "contact_slots.hpp"
#include "isa.hpp"
#include "state.hpp"

namespace gran {
namespace {

using detail::minImage;
using detail::SlotCounts;
using detail::SlotInput;
using detail::SlotOutput;

constexpr int kChunk = Simulation::Impl::kForceChunk;

using Sums = Simulation::Impl::ForceSums;

// The slot loop compiled for the baseline and, on x86-64, for AVX2 and AVX-512, chosen by the process-wide
// instruction set (isa.hpp). The arithmetic is the same in all three (no FMA, exact sqrt and division), so
// every machine gets the same bits; only the width of the vectors differs. The AVX-512 version prefers
// 512-bit vectors (GCC's default for these targets is 256).
template <class C>
SlotCounts slotsBase(const SlotInput& in, const SlotOutput& out, std::size_t k0, std::size_t k1) {
  return detail::contactSlots<C>(in, out, k0, k1);
}
#ifdef GRAN_ISA_DISPATCH
template <class C>
__attribute__((target("avx2"))) SlotCounts slotsAvx2(const SlotInput& in, const SlotOutput& out, std::size_t k0,
                                                     std::size_t k1) {
  return detail::contactSlots<C>(in, out, k0, k1);
}
template <class C>
__attribute__((target("avx512f,avx512vl,avx512dq,prefer-vector-width=512"))) SlotCounts slotsAvx512(
    const SlotInput& in, const SlotOutput& out, std::size_t k0, std::size_t k1) {
  return detail::contactSlots<C>(in, out, k0, k1);
}
#endif

template <class C>
SlotCounts slots(const SlotInput& in, const SlotOutput& out, std::size_t k0, std::size_t k1) {
#ifdef GRAN_ISA_DISPATCH
  const detail::Isa isa = detail::activeIsa();
  if (isa == detail::Isa::Avx512) return slotsAvx512<C>(in, out, k0, k1);
  if (isa == detail::Isa::Avx2) return slotsAvx2<C>(in, out, k0, k1);
#endif
  return slotsBase<C>(in, out, k0, k1);
}

// The same law (contact_law.hpp), scalar, for the few fixed disks too large for the grid (checked against
// every mobile disk).
template <class Law>
inline bool bigContact(const detail::ContactConstants& law, double dx, double dz, double vxi, double vzi, double wi,
                       double ri, double rj, double meff, double& fxo, double& fzo, double& tio, Sums& sums) {
  detail::ContactOutput o;
  if (!detail::contactLaw<Law>({dx, dz, vxi, vzi, wi, 0.0, ri, rj, meff}, law, o)) return false;
  fxo = o.fx;
  fzo = o.fz;
  tio = o.ti;
  sums.maxXi = std::max(sums.maxXi, o.xi);
  sums.diss += o.dissipation;
  ++sums.contacts;
  return true;
}

// Phase 2 for the disks of chunk ch (each disk writes only its own entries, so chunks are independent).
// Every disk's sum runs in one fixed order: gravity, its own slots (ascending), its fixed-disk slots, the very
// large fixed disks, then the reactions of the slots where it is the partner (ascending owner). The sums are
// flat passes over the chunk's slot ranges, adding into the disk's entry: slots are sorted by owner and
// incoming entries by partner, then owner, so each disk receives its terms in exactly that order, without a
// short, unpredictable loop per disk (whose exits cost more than the additions).
// Adds the very large fixed disks' contacts to `sums`.
template <class Law>
void gatherChunk(Simulation::Impl& m, const detail::ContactConstants& law, int ch, Sums& sums) {
  const auto& s = m.s;
  const auto& c = m.c;
  const double* __restrict mass = c.mass.data();
  const double* __restrict mfx = m.slotM.fx.data();
  const double* __restrict mfz = m.slotM.fz.data();
  const double* __restrict mti = m.slotM.ti.data();
  const double* __restrict mtj = m.slotM.tj.data();
  const double* __restrict bfx = m.slotF.fx.data();
  const double* __restrict bfz = m.slotF.fz.data();
  const double* __restrict bti = m.slotF.ti.data();
  const std::uint32_t* __restrict mOwner = m.mobileOwner.data();
  const std::uint32_t* __restrict bOwner = m.fixedOwner.data();
  const std::uint32_t* __restrict inRow = m.incomingRow.data();
  const std::uint32_t* __restrict inItems = m.nbIncoming.items.data();
  double* __restrict fx = m.fx.data();
  double* __restrict fz = m.fz.data();
  double* __restrict tq = m.tq.data();
  const double gx = c.gx, gz = c.gz, L = s.length, hL = 0.5 * s.length;
  const int i0 = ch * kChunk, i1 = std::min(s.n, (ch + 1) * kChunk);
  for (int i = i0; i < i1; ++i) {
    fx[i] = mass[i] * gx;
    fz[i] = mass[i] * gz;
    tq[i] = 0.0;
  }
  for (const auto& e : m.external)  // the GUI's spring drag (Simulation::setExternalForce); usually none
    if (e.index >= i0 && e.index < i1) {
      fx[e.index] += e.fx;
      fz[e.index] += e.fz;
    }
  for (std::uint32_t k = m.nbMobile.start[i0], e = m.nbMobile.start[i1]; k < e; ++k) {
    const std::uint32_t i = mOwner[k];
    fx[i] += mfx[k];
    fz[i] += mfz[k];
    tq[i] += mti[k];
  }
  for (std::uint32_t k = m.nbFixed.start[i0], e = m.nbFixed.start[i1]; k < e; ++k) {
    const std::uint32_t i = bOwner[k];
    fx[i] += bfx[k];
    fz[i] += bfz[k];
    tq[i] += bti[k];
  }
  if (!m.bigFixed.empty()) {
    for (int i = i0; i < i1; ++i) {
      const double xi = s.X[0][i], zi = s.Z[0][i];
      for (const std::uint32_t j : m.bigFixed) {
        double fxo, fzo, tio;
        if (bigContact<Law>(law, minImage(xi - s.fixX[j], L, hL), zi - s.fixZ[j], m.vx[i], m.vz[i], m.om[i],
                            c.radius[i], s.fixR[j], c.meffBed[i], fxo, fzo, tio, sums)) {
          fx[i] += fxo;
          fz[i] += fzo;
          tq[i] += tio;
        }
      }
    }
  }
  // Flat walls (scenario version 2): the same law's second stage on the wall's geometry (contact_law.hpp).
  for (const WallParams& w : m.p.walls) {
    for (int i = i0; i < i1; ++i) {
      detail::ContactGeometry g;
      if (!detail::wallGeometry<Law>(s.Z[0][i], w.z, w.normal, c.radius[i], g)) continue;
      detail::ContactOutput o;
      detail::contactForces<Law>(g, true, m.vx[i], m.vz[i], m.om[i], 0.0, c.meffBed[i], law, o);
      fx[i] += o.fx;
      fz[i] += o.fz;
      tq[i] += o.ti;
      sums.maxXi = std::max(sums.maxXi, o.xi);
      sums.diss += o.dissipation;
      ++sums.contacts;
    }
  }
  for (std::uint32_t q = m.nbIncoming.start[i0], e = m.nbIncoming.start[i1]; q < e; ++q) {
    const std::uint32_t j = inRow[q], k = inItems[q];
    fx[j] -= mfx[k];
    fz[j] -= mfz[k];
    tq[j] += mtj[k];
  }
}

void resizeSlots(Simulation::Impl::SlotArrays& a, std::size_t n, bool withTj) {
  a.fx.resize(n);
  a.fz.resize(n);
  a.ti.resize(n);
  if (withTj) a.tj.resize(n);
  a.diss.resize(n);
}

template <bool kLiteral, bool kContactLever, bool kClamp, bool kUniform>
void forcePass(Simulation::Impl& m, const std::function<void(std::size_t, std::size_t)>* tail) {
  using MobileCfg = detail::SlotConfig<kLiteral, kContactLever, kClamp, kUniform, false>;
  using FixedCfg = detail::SlotConfig<kLiteral, kContactLever, kClamp, kUniform, true>;
  auto& s = m.s;
  const auto& c = m.c;
  const auto& law = m.p.contact;
  const int n = s.n;
  resizeSlots(m.slotM, m.nbMobile.items.size(), true);
  resizeSlots(m.slotF, m.nbFixed.items.size(), false);
  const SlotInput inM{m.mobileOwner.data(),
                      m.nbMobile.items.data(),
                      s.X[0].data(),
                      s.Z[0].data(),
                      m.vx.data(),
                      m.vz.data(),
                      m.om.data(),
                      c.radius.data(),
                      c.invMass.data(),
                      c.meffBed.data(),
                      s.X[0].data(),
                      s.Z[0].data(),
                      c.radius.data(),
                      s.length,
                      law.kN,
                      law.gammaN,
                      law.gammaS,
                      law.mu,
                      c.uniformMeff};
  SlotInput inF = inM;
  inF.owner = m.fixedOwner.data();
  inF.partner = m.nbFixed.items.data();
  inF.jx = s.fixX.data();
  inF.jz = s.fixZ.data();
  inF.jr = s.fixR.data();
  const SlotOutput outM{m.slotM.fx.data(), m.slotM.fz.data(), m.slotM.ti.data(), m.slotM.tj.data(),
                        m.slotM.diss.data()};
  const SlotOutput outF{m.slotF.fx.data(), m.slotF.fz.data(), m.slotF.ti.data(), nullptr, m.slotF.diss.data()};
  using BigLaw = detail::LawOptions<kLiteral, kContactLever, kClamp>;
  const detail::ContactConstants big{law.kN, law.gammaN, law.gammaS, law.mu};
  const int chunks = (n + kChunk - 1) / kChunk;
  m.chunkSums.resize(static_cast<std::size_t>(chunks));
  Sums* chunkSums = m.chunkSums.data();
  const std::uint32_t* mStart = m.nbMobile.start.data();
  const std::uint32_t* bStart = m.nbFixed.start.data();
  // Phase 1 also reduces its chunk's overlap, contact count and power (the power in a fixed order).
  auto phase1 = [&](int ch) {
    const int i0 = ch * kChunk, i1 = std::min(n, (ch + 1) * kChunk);
    const SlotCounts a = slots<MobileCfg>(inM, outM, mStart[i0], mStart[i1]);
    const SlotCounts b = slots<FixedCfg>(inF, outF, bStart[i0], bStart[i1]);
    Sums& sums = chunkSums[ch];
    sums.maxXi = std::max(a.maxXi, b.maxXi);
    sums.contacts = a.contacts + b.contacts;
    sums.diss = detail::fixedOrderSum(outM.diss, mStart[i0], mStart[i1]) +
                detail::fixedOrderSum(outF.diss, bStart[i0], bStart[i1]);
  };
  // Phase 2 reads the slots of phase 1: the pool's run() returns only when every chunk is done.
  detail::ThreadPool* pool = m.stepPool();
  detail::runChunks(pool, chunks, phase1);
  m.lap(&StepProfile::pairs);
  detail::runChunks(pool, chunks, [&](int ch) {
    gatherChunk<BigLaw>(m, big, ch, chunkSums[ch]);
    if (tail) (*tail)(static_cast<std::size_t>(ch) * kChunk, static_cast<std::size_t>(std::min(n, (ch + 1) * kChunk)));
  });
  m.lap(&StepProfile::correct);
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

void Simulation::Impl::computeForces(const std::function<void(std::size_t, std::size_t)>* tail) {
  for (auto& e : external) e.index = indexOfId(e.id);  // disks may have been reordered since it was set
  const bool lit = p.contact.rotation == RotationConvention::PaperLiteral;
  const bool lever = p.contact.leverArm == LeverArm::ContactPoint;
  const bool clamp = p.contact.clampNormal;
  const bool uniform = c.uniformMeff > 0;
  const int key = (lit ? 8 : 0) | (lever ? 4 : 0) | (clamp ? 2 : 0) | (uniform ? 1 : 0);
  switch (key) {
    case 0: forcePass<false, false, false, false>(*this, tail); break;
    case 1: forcePass<false, false, false, true>(*this, tail); break;
    case 2: forcePass<false, false, true, false>(*this, tail); break;
    case 3: forcePass<false, false, true, true>(*this, tail); break;
    case 4: forcePass<false, true, false, false>(*this, tail); break;
    case 5: forcePass<false, true, false, true>(*this, tail); break;
    case 6: forcePass<false, true, true, false>(*this, tail); break;
    case 7: forcePass<false, true, true, true>(*this, tail); break;
    case 8: forcePass<true, false, false, false>(*this, tail); break;
    case 9: forcePass<true, false, false, true>(*this, tail); break;
    case 10: forcePass<true, false, true, false>(*this, tail); break;
    case 11: forcePass<true, false, true, true>(*this, tail); break;
    case 12: forcePass<true, true, false, false>(*this, tail); break;
    case 13: forcePass<true, true, false, true>(*this, tail); break;
    case 14: forcePass<true, true, true, false>(*this, tail); break;
    default: forcePass<true, true, true, true>(*this, tail); break;
  }
}

}  // namespace gran
