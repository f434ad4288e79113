// SPDX-License-Identifier: MIT
// The paper's contact law for one pair, written once (physics.md §1.3, Pöschel eqs. 3-7 corrected):
//   F_N = k_N xi^1.5 - gamma_N M_eff v_n
//   F_t = -sign(v_t) min(gamma_S M_eff |v_t|, mu |F_N|)
//   F_i = F_N n + F_t t,  tau_i = -l_i F_t,  tau_j = -l_j F_t   (sum convention)
// n points from j to i, t = (-n_z, n_x), spins counter-clockwise positive. The elastic energy of a contact,
// 2/5 k_N xi^2.5, is the potential of the elastic force k_N xi^1.5 (physics.md §4.7).
//
// In the manner of LAMMPS GRANULAR's sub-model kernels: contactLaw<C>() (its two stages contactGeometry
// and contactForces) is the only place the law is written. It is always inlined and branch-free (a pair that does not touch computes finite garbage that a
// select turns into zeros), so the same function body is the vectorised slot loop (contact_slots.hpp), the
// very large fixed disks' scalar path (forces.cpp) and evaluateContact() for tests; elasticForce() and
// elasticEnergy() are shared with Simulation::energies(). With -ffp-contract=off every caller gets the same
// bits on every instruction set (IEEE sqrt and division are exact roundings).
#pragma once

#include <cmath>

namespace gran::detail {

/// One pair's relative state.
struct ContactInput {
  double dx, dz;    ///< x_i - x_j (minimum image) [m]
  double dvx, dvz;  ///< v_i - v_j [m/s]
  double wi, wj;    ///< spins [rad/s]
  double ri, rj;    ///< radii [m]
  double meff;      ///< effective mass [kg]
};

/// The law's constants.
struct ContactConstants {
  double kN, gammaN, gammaS, mu;
};

/// The law's options at compile time (params.hpp's ContactParams: clamp_normal, rotation, lever_arm).
template <bool kLiteral, bool kContactLever, bool kClamp>
struct LawOptions {
  static constexpr bool literal = kLiteral;            ///< paper_literal rotation convention
  static constexpr bool contactLever = kContactLever;  ///< lever arms r - xi/2
  static constexpr bool clamp = kClamp;                ///< F_N := max(F_N, 0)
};

/// The law's result; every field is 0 when the pair does not touch. (Only doubles: a bool member would
/// make GCC keep the struct in memory inside the vectorised slot loop, which then stays scalar for AVX2.)
struct ContactOutput {
  double xi = 0;          ///< overlap [m]
  double fx = 0, fz = 0;  ///< force on i [N]; j gets the opposite
  double ti = 0, tj = 0;  ///< torques on i and j [N m]
  double fn = 0, ft = 0, vn = 0, vt = 0;
  double dissipation = 0;  ///< power removed by the dashpot and the shear force [W], >= 0 unless clamped
};

/// Elastic (Hertz) normal force k_N xi^1.5 [N].
[[gnu::always_inline]] inline double elasticForce(double kN, double xi) { return kN * xi * std::sqrt(xi); }
/// Its potential, 2/5 k_N xi^2.5 [J]: elasticForce = d/dxi elasticEnergy.
[[gnu::always_inline]] inline double elasticEnergy(double kN, double xi) { return 0.4 * kN * xi * xi * std::sqrt(xi); }
/// A pair's distance and overlap xi = r_i + r_j - d (0 when it does not touch).
struct Overlap {
  bool touch;
  double d, xi;
};
[[gnu::always_inline]] inline Overlap overlapOf(double d2, double rs) {
  const bool touch = d2 < rs * rs;
  const double d = std::sqrt(d2);
  const double xiRaw = rs - d;
  return {touch, d, touch ? xiRaw : 0.0};  // xi = 0 keeps sqrt(xi) finite in lanes that do not touch
}

/// The law's first stage, the pair's geometry: overlap, unit normal n = d / |d| and lever arms.
struct ContactGeometry {
  double xi, nx, nz, li, lj;
};
template <class C>
[[gnu::always_inline]] inline bool contactGeometry(double dx, double dz, double ri, double rj, ContactGeometry& g) {
  const Overlap ov = overlapOf(dx * dx + dz * dz, ri + rj);
  const double inv = 1.0 / ov.d;
  g.xi = ov.xi;
  g.nx = dx * inv;
  g.nz = dz * inv;
  g.li = C::contactLever ? ri - 0.5 * ov.xi : ri;
  g.lj = C::contactLever ? rj - 0.5 * ov.xi : rj;
  return ov.touch;
}

/// The first stage for a flat wall z = zw with unit normal (0, normal), normal = +-1 (params.hpp WallParams):
/// the wall is a fixed disk of infinite radius, so the overlap is r_i minus the centre's distance from the
/// line, n is the wall's normal and the wall's lever arm is 0 (it never spins; an infinite r_j times
/// omega_j = 0 would be 0/0).
template <class C>
[[gnu::always_inline]] inline bool wallGeometry(double zi, double zw, double normal, double ri, ContactGeometry& g) {
  const double dist = normal * (zi - zw);
  const bool touch = dist < ri;
  g.xi = touch ? ri - dist : 0.0;
  g.nx = 0.0;
  g.nz = normal;
  g.li = C::contactLever ? ri - 0.5 * g.xi : ri;
  g.lj = 0.0;
  return touch;
}

/// The law's second stage: forces, torques and power from the geometry and the relative motion. Every
/// output is selected to 0 when the pair does not touch.
template <class C>
[[gnu::always_inline]] inline void contactForces(const ContactGeometry& g, bool touch, double dvx, double dvz,
                                                 double wi, double wj, double meff, const ContactConstants& k,
                                                 ContactOutput& o) {
  const double vn = dvx * g.nx + dvz * g.nz;
  const double vtLin = dvz * g.nx - dvx * g.nz;
  const double vt = C::literal ? vtLin + (g.li * wi - g.lj * wj) : vtLin - (g.li * wi + g.lj * wj);
  const double elastic = elasticForce(k.kN, g.xi);
  double fn = elastic - k.gammaN * meff * vn;
  if constexpr (C::clamp) fn = fn < 0.0 ? 0.0 : fn;  // std::max(fn, 0.0), as a select
  const double cap = k.mu * std::abs(fn);
  double ft = -k.gammaS * meff * vt;
  ft = ft < -cap ? -cap : (cap < ft ? cap : ft);  // std::clamp(ft, -cap, cap), as selects
  const double fx = fn * g.nx - ft * g.nz;
  const double fz = fn * g.nz + ft * g.nx;
  const double ti = C::literal ? g.li * ft : -g.li * ft;
  const double tj = -g.lj * ft;
  // Contact power F_N v_n + F_t v_t; its elastic part is -d/dt elasticEnergy.
  const double diss = -(fn - elastic) * vn - ft * vt;
  o.xi = g.xi;
  o.fx = touch ? fx : 0.0;
  o.fz = touch ? fz : 0.0;
  o.ti = touch ? ti : 0.0;
  o.tj = touch ? tj : 0.0;
  o.fn = touch ? fn : 0.0;
  o.ft = touch ? ft : 0.0;
  o.vn = touch ? vn : 0.0;
  o.vt = touch ? vt : 0.0;
  o.dissipation = touch ? diss : 0.0;
}

/// The law: fills `o` and returns whether the pair touches. Branch-free: vectorises inside `#pragma omp
/// simd` loops, where `o` lives in registers. (The vectorised slot loop calls the two stages itself, loading
/// the velocities between them: loaded before the geometry they would stay live across its sqrt and
/// division, and the extra register pressure cost 5% of the loop's instructions with AVX2.)
template <class C>
[[gnu::always_inline]] inline bool contactLaw(const ContactInput& in, const ContactConstants& k, ContactOutput& o) {
  ContactGeometry g;
  const bool touch = contactGeometry<C>(in.dx, in.dz, in.ri, in.rj, g);
  contactForces<C>(g, touch, in.dvx, in.dvz, in.wi, in.wj, in.meff, k, o);
  return touch;
}

/// The scalar result of evaluateContact: the law's output and whether the pair touches.
struct ContactResult : ContactOutput {
  bool touching = false;
};

/// The law with its options chosen at run time (tests and cross-checks).
struct ContactLaw {
  double kN, gammaN, gammaS, mu;
  bool clamp;         ///< F_N := max(F_N, 0)
  bool literal;       ///< paper_literal rotation convention
  bool contactLever;  ///< lever arms r - xi/2
};

inline ContactResult evaluateContact(const ContactInput& in, const ContactLaw& law) {
  const ContactConstants k{law.kN, law.gammaN, law.gammaS, law.mu};
  const int key = (law.literal ? 4 : 0) | (law.contactLever ? 2 : 0) | (law.clamp ? 1 : 0);
  ContactResult r;
  switch (key) {
    case 0: r.touching = contactLaw<LawOptions<false, false, false>>(in, k, r); break;
    case 1: r.touching = contactLaw<LawOptions<false, false, true>>(in, k, r); break;
    case 2: r.touching = contactLaw<LawOptions<false, true, false>>(in, k, r); break;
    case 3: r.touching = contactLaw<LawOptions<false, true, true>>(in, k, r); break;
    case 4: r.touching = contactLaw<LawOptions<true, false, false>>(in, k, r); break;
    case 5: r.touching = contactLaw<LawOptions<true, false, true>>(in, k, r); break;
    case 6: r.touching = contactLaw<LawOptions<true, true, false>>(in, k, r); break;
    default: r.touching = contactLaw<LawOptions<true, true, true>>(in, k, r); break;
  }
  return r;
}

/// The law against a flat wall (wallGeometry) with its options chosen at run time (the inspector, tests).
inline ContactResult evaluateWallContact(double zi, double zw, double normal, double ri, double vx, double vz,
                                         double wi, double meff, const ContactLaw& law) {
  const ContactConstants k{law.kN, law.gammaN, law.gammaS, law.mu};
  ContactResult r;
  auto run = [&](auto opts) {
    using C = decltype(opts);
    ContactGeometry g;
    r.touching = wallGeometry<C>(zi, zw, normal, ri, g);
    contactForces<C>(g, r.touching, vx, vz, wi, 0.0, meff, k, r);
  };
  const int key = (law.literal ? 4 : 0) | (law.contactLever ? 2 : 0) | (law.clamp ? 1 : 0);
  switch (key) {
    case 0: run(LawOptions<false, false, false>{}); break;
    case 1: run(LawOptions<false, false, true>{}); break;
    case 2: run(LawOptions<false, true, false>{}); break;
    case 3: run(LawOptions<false, true, true>{}); break;
    case 4: run(LawOptions<true, false, false>{}); break;
    case 5: run(LawOptions<true, false, true>{}); break;
    case 6: run(LawOptions<true, true, false>{}); break;
    default: run(LawOptions<true, true, true>{}); break;
  }
  return r;
}

}  // namespace gran::detail
