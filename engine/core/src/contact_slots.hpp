// SPDX-License-Identifier: MIT
// Phase 1 of the force pass as a loop over pair slots, written so the compiler vectorises it (issue 5):
// every listed pair (owner i, partner j) is one slot k; the loop loads both disks by index (gathers),
// takes the minimum image, evaluates contact_law.hpp's law (its two stages, inlined, branch-free) and stores the
// slot's force, torques and dissipated power in separate arrays. Phase 2 (forces.cpp) sums the slots per
// disk in a fixed order. -ffp-contract=off forbids fused multiply-adds, so every instruction set gives the
// same bits (forces_test.cpp runs each and compares state hashes).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "contact_law.hpp"

namespace gran::detail {

/// Compile-time choices of the law (contact_law.hpp's LawOptions) and of the partner kind.
template <bool kLiteral, bool kContactLever, bool kClamp, bool kUniformMass, bool kFixedPartner>
struct SlotConfig {
  static constexpr bool literal = kLiteral, contactLever = kContactLever, clamp = kClamp, uniformMass = kUniformMass,
                        fixedPartner = kFixedPartner;
};

/// What the slot loop reads. Partner arrays (jx, jz, jr) are the mobile arrays or the fixed disks'.
struct SlotInput {
  const std::uint32_t *owner, *partner;
  const double *x, *z, *vx, *vz, *om, *rad, *invMass, *meffBed;
  const double *jx, *jz, *jr;
  double L, kN, gN, gS, mu, uniformMeff;
};

/// Per slot k: force on the owner (fx, fz) at fx[k - fBase], the owner's torque and the dissipated power at
/// ti[k - lBase] and diss[k - lBase], the partner's torque at tj[k] (unused for fixed partners). The bases let
/// the values that only the owner's chunk reads live in a small buffer per chunk that stays in cache
/// (forces.cpp); a base of 0 addresses arrays over all slots.
struct SlotOutput {
  double *fx, *fz, *ti, *tj, *diss;
  std::size_t fBase = 0, lBase = 0;
};

/// The reductions of a slot range that do not depend on the order of summation: the largest overlap and
/// the number of touching pairs (a max and an integer count are exact in any order, so any vector width
/// gives the same result).
struct SlotCounts {
  double maxXi = 0;
  int contacts = 0;
};

template <class C>
[[gnu::always_inline]] inline SlotCounts contactSlots(const SlotInput& in, const SlotOutput& out, std::size_t k0,
                                                      std::size_t k1) {
  const std::uint32_t* __restrict own = in.owner;
  const std::uint32_t* __restrict nb = in.partner;
  const double* __restrict x = in.x;
  const double* __restrict z = in.z;
  const double* __restrict vx = in.vx;
  const double* __restrict vz = in.vz;
  const double* __restrict om = in.om;
  const double* __restrict rad = in.rad;
  const double* __restrict im = in.invMass;
  const double* __restrict meffBed = in.meffBed;
  const double* __restrict jx = in.jx;
  const double* __restrict jz = in.jz;
  const double* __restrict jr = in.jr;
  double* __restrict ofx = out.fx;
  double* __restrict ofz = out.fz;
  double* __restrict oti = out.ti;
  double* __restrict otj = out.tj;
  double* __restrict odiss = out.diss;
  const std::size_t fb = out.fBase, lb = out.lBase;
  const double L = in.L, hL = 0.5 * in.L;
  const ContactConstants law{in.kN, in.gN, in.gS, in.mu};
  const double uniformMeff = in.uniformMeff;
  double maxXi = 0.0;
  int contacts = 0;
#pragma omp simd reduction(max : maxXi) reduction(+ : contacts)
  for (std::size_t k = k0; k < k1; ++k) {
    const std::uint32_t i = own[k], j = nb[k];
    // Minimum image: positions are within [0, L) up to one step's drift, so |dx| < 1.5 L and one shift is
    // exact (cell_grid.hpp's minImage gives the same value there). The shift is selected, then applied, so
    // no arithmetic is conditional (if-conversion would otherwise need masked instructions).
    double dx = x[i] - jx[j];
    dx -= dx > hL ? L : 0.0;
    dx += dx < -hL ? L : 0.0;
    const double dz = z[i] - jz[j];
    ContactGeometry g;
    const bool touch = contactGeometry<C>(dx, dz, rad[i], jr[j], g);
    double dvx, dvz, wj, meff;
    if constexpr (C::fixedPartner) {
      dvx = vx[i];
      dvz = vz[i];
      wj = 0.0;
      meff = meffBed[i];
    } else {
      dvx = vx[i] - vx[j];
      dvz = vz[i] - vz[j];
      wj = om[j];
      meff = C::uniformMass ? uniformMeff : 1.0 / (im[i] + im[j]);
    }
    ContactOutput o;
    contactForces<C>(g, touch, dvx, dvz, om[i], wj, meff, law, o);
    ofx[k - fb] = o.fx;
    ofz[k - fb] = o.fz;
    oti[k - lb] = o.ti;
    if constexpr (!C::fixedPartner) otj[k] = o.tj;
    odiss[k - lb] = o.dissipation;
    maxXi = std::max(maxXi, o.xi);
    contacts += touch ? 1 : 0;
  }
  return {maxXi, contacts};
}

/// Sum of v[k0..k1) in a fixed pattern: four interleaved partial sums, added in a fixed order. Written out,
/// so the result is the same for any vector width (the compiler may keep the four sums in one register).
inline double fixedOrderSum(const double* __restrict v, std::size_t k0, std::size_t k1) {
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
  std::size_t k = k0;
  for (; k + 4 <= k1; k += 4) {
    a0 += v[k];
    a1 += v[k + 1];
    a2 += v[k + 2];
    a3 += v[k + 3];
  }
  for (; k < k1; ++k) a0 += v[k];
  return (a0 + a1) + (a2 + a3);
}

}  // namespace gran::detail
