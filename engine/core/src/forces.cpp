// SPDX-License-Identifier: MIT
// The force pass, in two phases so that results do not depend on the number of threads (issue 5):
//  1. every listed pair slot (mobile-mobile, each pair once; mobile-fixed) is evaluated on its own by the
//     vectorised slot loop (contact_slots.hpp), which stores its force, torques and power and reduces the
//     chunk's largest overlap and contact count;
//  2. every disk sums gravity (and an external force, Simulation::setExternalForce), its own slots in ascending
//     order, its fixed-disk slots, the very large fixed disks, the walls, and the reactions of the pairs where it
//     is the partner, in ascending owner order; then the
//     step's corrector runs on the chunk (the `tail` callback), while its data are in cache.
// Both phases are split into fixed chunks of disks (phase 1 takes the slots those disks own); one thread sweeps
// the chunks running both phases on each in turn, threads do the same on their own blocks (thread_pool.hpp;
// docs/ARCHITECTURE.md, "Spatial order"); scalar sums (dissipated power, contact count) are reduced chunk by chunk in chunk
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
// Blocks of chunks per thread in the threaded force pass (see forcePass): more than one, so that a thread
// the OS deschedules on a busy machine holds up only its current block, the others taking the rest.
constexpr int kBlocksPerThread = 4;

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
// The values of a chunk's slots that only its own phase 2 reads: the owner's torque of the mobile slots and
// everything of the fixed-disk slots. `own` addresses them as at[k - base] (a per-thread buffer) or over all
// slots (base 0; a boundary chunk of the threaded pass, whose phase 2 runs after the other blocks' phase 1).
struct OwnSlots {
  const double* ti;  // mobile slots: owner's torque, ti[k - mBase]
  std::size_t mBase;
  const double *fx, *fz, *t;  // fixed slots: fx[k - fBase] ...
  std::size_t fBase;
};

template <class Law>
void gatherChunk(Simulation::Impl& m, const detail::ContactConstants& law, int ch, const OwnSlots& own, Sums& sums) {
  const auto& s = m.s;
  const auto& c = m.c;
  const double* __restrict mass = c.mass.data();
  const double* __restrict mfx = m.slotM.fx.data();
  const double* __restrict mfz = m.slotM.fz.data();
  const double* __restrict mti = own.ti;
  const double* __restrict mtj = m.slotM.tj.data();
  const double* __restrict bfx = own.fx;
  const double* __restrict bfz = own.fz;
  const double* __restrict bti = own.t;
  const std::size_t mb = own.mBase, fb = own.fBase;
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
    tq[i] += mti[k - mb];
  }
  for (std::uint32_t k = m.nbFixed.start[i0], e = m.nbFixed.start[i1]; k < e; ++k) {
    const std::uint32_t i = bOwner[k];
    fx[i] += bfx[k - fb];
    fz[i] += bfz[k - fb];
    tq[i] += bti[k - fb];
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

void resizeSlots(Simulation::Impl::SlotArrays& a, std::size_t n, bool mobile, bool ownerValues) {
  if (mobile) {
    a.fx.resize(n);
    a.fz.resize(n);
    a.tj.resize(n);
  }
  if (ownerValues) {
    if (!mobile) {
      a.fx.resize(n);
      a.fz.resize(n);
    }
    a.ti.resize(n);
    a.diss.resize(n);
  }
}

template <bool kLiteral, bool kContactLever, bool kClamp, bool kUniform>
void forcePass(Simulation::Impl& m, const std::function<void(std::size_t, std::size_t)>* tail) {
  using MobileCfg = detail::SlotConfig<kLiteral, kContactLever, kClamp, kUniform, false>;
  using FixedCfg = detail::SlotConfig<kLiteral, kContactLever, kClamp, kUniform, true>;
  auto& s = m.s;
  const auto& c = m.c;
  const auto& law = m.p.contact;
  const int n = s.n;
  const int chunks = (n + kChunk - 1) / kChunk;
  detail::ThreadPool* pool = chunks < 2 ? nullptr : m.stepPool();
  // Arrays over all slots for what other chunks read (partner forces and torques); the owner-only values
  // need them only for the threaded pass's boundary chunks (below).
  resizeSlots(m.slotM, m.nbMobile.items.size(), true, pool != nullptr);
  if (pool) resizeSlots(m.slotF, m.nbFixed.items.size(), false, true);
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
  using BigLaw = detail::LawOptions<kLiteral, kContactLever, kClamp>;
  const detail::ContactConstants big{law.kN, law.gammaN, law.gammaS, law.mu};
  m.chunkSums.resize(static_cast<std::size_t>(chunks));
  Sums* chunkSums = m.chunkSums.data();
  const std::uint32_t* mStart = m.nbMobile.start.data();
  const std::uint32_t* bStart = m.nbFixed.start.data();
  // Where a chunk's slots go: partner forces and torques always into the arrays over all slots (another
  // chunk's phase 2 reads them as reactions); what only the chunk's own phase 2 reads into a buffer of this
  // thread that is reused chunk after chunk, so it stays in cache and never travels to memory (issue 15),
  // unless `local` is false (a boundary chunk of the threaded pass). The values are the same either way.
  // One buffer per block (m.slotScratch): a block's chunks run one after another on one thread.
  using Scratch = Simulation::Impl::SlotScratch;
  const int blocks = pool ? std::max(1, std::min(pool->size() * kBlocksPerThread, chunks)) : 1;
  m.slotScratch.resize(static_cast<std::size_t>(blocks));
  struct Views {
    SlotOutput outM, outF;
    OwnSlots own;
  };
  auto views = [&](int ch, bool local, Scratch& buf) {
    const int i0 = ch * kChunk, i1 = std::min(n, (ch + 1) * kChunk);
    const std::size_t mk0 = mStart[i0], mk1 = mStart[i1], bk0 = bStart[i0], bk1 = bStart[i1];
    Views v;
    if (local) {
      auto grow = [](std::vector<double>& a, std::size_t need) {
        if (a.size() < need) a.resize(need);
      };
      grow(buf.mti, mk1 - mk0);
      grow(buf.mdiss, mk1 - mk0);
      for (auto* a : {&buf.bfx, &buf.bfz, &buf.bti, &buf.bdiss}) grow(*a, bk1 - bk0);
      v.outM = {m.slotM.fx.data(), m.slotM.fz.data(), buf.mti.data(), m.slotM.tj.data(), buf.mdiss.data(), 0, mk0};
      v.outF = {buf.bfx.data(), buf.bfz.data(), buf.bti.data(), nullptr, buf.bdiss.data(), bk0, bk0};
    } else {
      v.outM = {m.slotM.fx.data(), m.slotM.fz.data(), m.slotM.ti.data(), m.slotM.tj.data(), m.slotM.diss.data(), 0, 0};
      v.outF = {m.slotF.fx.data(), m.slotF.fz.data(), m.slotF.ti.data(), nullptr, m.slotF.diss.data(), 0, 0};
    }
    v.own = {v.outM.ti, v.outM.lBase, v.outF.fx, v.outF.fz, v.outF.ti, v.outF.fBase};
    return v;
  };
  // Phase 1 also reduces its chunk's overlap, contact count and power (the power in a fixed order, counted
  // from the chunk's first slot whatever the buffer).
  auto phase1 = [&](int ch, bool local, Scratch& buf) {
    const int i0 = ch * kChunk, i1 = std::min(n, (ch + 1) * kChunk);
    const Views v = views(ch, local, buf);
    const SlotCounts a = slots<MobileCfg>(inM, v.outM, mStart[i0], mStart[i1]);
    const SlotCounts b = slots<FixedCfg>(inF, v.outF, bStart[i0], bStart[i1]);
    Sums& sums = chunkSums[ch];
    sums.maxXi = std::max(a.maxXi, b.maxXi);
    sums.contacts = a.contacts + b.contacts;
    sums.diss = detail::fixedOrderSum(v.outM.diss + (mStart[i0] - v.outM.lBase), 0, mStart[i1] - mStart[i0]) +
                detail::fixedOrderSum(v.outF.diss + (bStart[i0] - v.outF.lBase), 0, bStart[i1] - bStart[i0]);
  };
  auto phase2 = [&](int ch, bool local, Scratch& buf) {
    gatherChunk<BigLaw>(m, big, ch, views(ch, local, buf).own, chunkSums[ch]);
    if (tail) (*tail)(static_cast<std::size_t>(ch) * kChunk, static_cast<std::size_t>(std::min(n, (ch + 1) * kChunk)));
  };
  if (!pool) {
    // One thread: both phases in one sweep, chunk by chunk (phase 1 of chunk c, then phase 2 of chunk c), so
    // each chunk's slots, state and partners are still in cache when they are summed and corrected, and the
    // slot arrays never make a round trip through memory (issue 15). The order is legal and changes no bit:
    // phase 1 of chunk c reads only disks i >= c's first disk and partners j > i, which no earlier chunk's
    // phase 2 (or tail) writes; phase 2 of chunk c needs the slots of owners i <= its disks (own slots and
    // reactions of owners i < j), all evaluated by then. The profile reads the clock twice per chunk here.
    Scratch& buf = m.slotScratch[0];
    for (int ch = 0; ch < chunks; ++ch) {
      phase1(ch, true, buf);
      m.lap(&StepProfile::pairs);
      phase2(ch, true, buf);
      m.lap(&StepProfile::correct);
    }
  } else {
    // Threads: the same sweep on each thread's own block of chunks. Only a chunk with a partner beyond its
    // block (chunkReach, neighbours.cpp) must be evaluated before the next block's disks move, and its slots
    // are the reactions that block needs: those chunks run first (phase A, all blocks in parallel); then each
    // block sweeps its chunks as above (phase B). A non-boundary chunk's partners all lie in its own block,
    // ahead of the sweep, and every reaction a chunk needs comes from its own block (swept before it) or from
    // an earlier block's boundary chunks (phase A). Which chunks are boundary chunks depends on the thread
    // count; what each chunk computes, and the order of every sum, do not. There are kBlocksPerThread blocks
    // per thread: each thread starts on its own run of blocks and takes the unstarted blocks of a thread the
    // OS has descheduled (thread_pool.hpp), which one block per thread could not.
    auto blockBegin = [&](int t) { return static_cast<int>(static_cast<long long>(chunks) * t / blocks); };
    std::vector<char>& early = m.chunkEarly;
    early.assign(static_cast<std::size_t>(chunks), 0);
    detail::runChunks(pool, blocks, [&](int t) {
      const int e = blockBegin(t + 1);
      for (int ch = blockBegin(t); ch < e; ++ch)
        if (m.chunkReach[static_cast<std::size_t>(ch)] >= e) {
          early[static_cast<std::size_t>(ch)] = 1;
          phase1(ch, false, m.slotScratch[static_cast<std::size_t>(t)]);  // not local: the buffer is unused
        }
    });
    m.lap(&StepProfile::pairs);
    detail::runChunks(pool, blocks, [&](int t) {
      Scratch& buf = m.slotScratch[static_cast<std::size_t>(t)];
      for (int ch = blockBegin(t), e = blockBegin(t + 1); ch < e; ++ch) {
        const bool local = !early[static_cast<std::size_t>(ch)];
        if (local) phase1(ch, true, buf);
        phase2(ch, local, buf);
      }
    });
    m.lap(&StepProfile::correct);
  }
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
