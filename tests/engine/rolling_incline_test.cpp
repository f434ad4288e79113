// SPDX-License-Identifier: MIT
// A disk on an inclined flat wall (issue 12 item 7) against the model's analytic motion, in both regimes.
//
// The set-up: one disk of radius r, mass m, inertia I on the wall z = 0 (normal +z); gravity tilted by theta
// (physics.md §1.1: g_x = -g sin(theta), g_z = -g cos(theta)). The wall is a fixed disk of infinite radius
// (physics.md §1.3): n = (0, 1), t = (-1, 0), lever arm l = r (lever_arm = radius), M_eff = m/2 (bed_mass =
// literal). Started at the equilibrium overlap xi0 = (m g cos(theta)/k_N)^(2/3) with v_z = 0, the normal motion
// never starts (F_N = m g cos(theta) exactly and the tangential force has no z-component), so F_N is constant.
//
// Slip (the law's v_t): s = v_t = v.t - l omega = -v_x - l omega. The equations are
//   m dv_x/dt = -m g sin(theta) - F_t,    I domega/dt = -l F_t,
//   so ds/dt = g sin(theta) + F_t (1/m + l^2/I).
// The shear force is viscous, capped by Coulomb (physics.md §1.3): F_t = -sign(s) min(gamma_S M_eff |s|, mu F_N).
// There is no static friction, so "rolling" cannot mean s = 0: the viscous force needs a slip.
//
// Viscous ("rolling") regime: ds/dt = g sin(theta) - kappa s with kappa = gamma_S M_eff (1/m + l^2/I), so from
// rest s(t) = s* (1 - e^(-kappa t)) with the steady slip s* = g sin(theta)/kappa, and
//   v_x(t) = -g sin(theta) t + (gamma_S M_eff/m) s* (t - (1 - e^(-kappa t))/kappa),
//   omega(t) = (l gamma_S M_eff/I) s* (t - (1 - e^(-kappa t))/kappa).
// Once e^(-kappa t) has died out, dv_x/dt = -g sin(theta)/(1 + I/(m l^2)): the rolling-without-slipping
// acceleration (2/3 g sin(theta) for a disk), although the contact point creeps at the constant slip s*.
// The cap holds while gamma_S M_eff s* <= mu F_N, i.e. tan(theta) <= mu (1 + m l^2/I): the classical rolling
// criterion mu >= tan(theta)/(1 + m r^2/I) (tan(theta)/3 for a disk).
//
// Sliding regime (tan(theta) > mu (1 + m l^2/I)): s grows as above until gamma_S M_eff s = mu F_N, at
// s_c = mu F_N/(gamma_S M_eff), reached at t_c = -ln(1 - s_c/s*)/kappa. From then on F_t = -mu F_N, s keeps
// growing and
//   dv_x/dt = -g (sin(theta) - mu cos(theta)),   domega/dt = l mu m g cos(theta)/I.
//
// fixed_rotation (omega = 0 for ever, l^2/I = 0): kappa = gamma_S M_eff/m, s = -v_x, so the disk creeps at
// the terminal speed v_x = -g sin(theta)/kappa = -2 g sin(theta)/gamma_S when tan(theta) <= mu, and slides at
// dv_x/dt = -g (sin(theta) - mu cos(theta)) otherwise.
//
// Tolerance 1e-5 relative (issue 12). Gear-6 at dt = 2e-5 s resolves 1/kappa = 2.2 ms with 110 steps; the
// kink of the force at t_c costs O(dt^2) in the sliding case.
#include <gtest/gtest.h>

#include <cmath>

#include "gran/core/simulation.hpp"
#include "test_helpers.hpp"

namespace {

using namespace gran;
using gran::test::disk;
using gran::test::kDeg;

constexpr double kR = 5.0, kG = 9.81, kK = 100.0, kGammaS = 300.0, kM = 1.0;

struct Incline {
  double theta, mu;
  double inertia = 0;          // per-particle I [kg m^2]; 0: the disk rule m r^2/2
  bool fixedRotation = false;  // per-particle flag
};

SimParams onWall(const Incline& c) {
  SimParams p;
  p.radius = kR;
  p.mass = kM;
  p.bed.enabled = false;
  p.length = 200 * kR;
  p.angle = c.theta;
  p.contact.kN = kK;
  p.contact.gammaN = 1000;
  p.contact.gammaS = kGammaS;
  p.contact.mu = c.mu;
  p.dt = 2e-5;
  p.cluster.enabled = false;
  p.walls = {WallParams{0.0, 1}};
  const double xi0 = std::pow(kM * kG * std::cos(c.theta) / kK, 2.0 / 3.0);
  ParticleInit q = disk(100, kR - xi0);
  q.inertia = c.inertia;
  q.fixedRotation = c.fixedRotation;
  p.particles = {q};
  return p;
}

struct Motion {
  double vx, omega;
};

// The analytic motion above, for the disk's I (infinite when fixedRotation).
Motion analytic(const Incline& c, double t) {
  const double I = c.fixedRotation ? INFINITY : (c.inertia > 0 ? c.inertia : 0.5 * kM * kR * kR);
  const double lI = c.fixedRotation ? 0.0 : kR / I;  // l/I
  const double meff = 0.5 * kM, fn = kM * kG * std::cos(c.theta);
  const double kappa = kGammaS * meff * (1 / kM + kR * lI);  // l^2/I = l * (l/I)
  const double sStar = kG * std::sin(c.theta) / kappa, sCap = c.mu * fn / (kGammaS * meff);
  auto viscous = [&](double tt) {
    const double integral = sStar * (tt - (1 - std::exp(-kappa * tt)) / kappa);  // int_0^t s dt'
    return Motion{-kG * std::sin(c.theta) * tt + kGammaS * meff / kM * integral, lI * kGammaS * meff * integral};
  };
  if (sStar <= sCap) return viscous(t);
  const double tc = -std::log(1 - sCap / sStar) / kappa;
  if (t <= tc) return viscous(t);
  const Motion m0 = viscous(tc);
  return {m0.vx - kG * (std::sin(c.theta) - c.mu * std::cos(c.theta)) * (t - tc), m0.omega + lI * c.mu * fn * (t - tc)};
}

// Runs the disk and compares v_x and omega with analytic() at every 0.05 s up to 1 s, to 1e-5 of |v_x|.
void expectAnalyticMotion(const Incline& c, const char* what) {
  Simulation sim(onWall(c));
  const double E0 = [&] {
    const Energies e = sim.energies();
    return e.translational + e.rotational + e.potential + e.elastic + e.dissipated;
  }();
  for (int k = 1; k <= 20; ++k) {
    ASSERT_TRUE(sim.step(2500).ok) << what;
    const double t = sim.time();
    const auto d = sim.particles();
    const Motion a = analytic(c, t);
    EXPECT_NEAR(d.vx[0], a.vx, 1e-5 * std::abs(a.vx)) << what << " at t = " << t;
    EXPECT_NEAR(d.omega[0], a.omega, 1e-5 * std::abs(a.vx) / kR + 1e-300) << what << " at t = " << t;
    if (c.fixedRotation) EXPECT_EQ(d.omega[0], 0.0) << what;
  }
  // The wall's shear and dashpot work is in W_diss: E_mech + W is conserved (physics.md §4 case 8). W adds the
  // step's dissipated power times dt (a first-order quadrature: 1e-5 of the energy turned over here; case 8
  // asks 1e-3).
  const Energies e = sim.energies();
  const double E1 = e.translational + e.rotational + e.potential + e.elastic + e.dissipated;
  EXPECT_NEAR(E1 - E0, 0.0, 1e-4 * (e.translational + e.rotational + e.dissipated)) << what;
}

}  // namespace

TEST(RollingIncline, ViscousRegimeRollsAtTheRollingAccelerationWithSteadySlip) {
  const Incline c{20 * kDeg, 0.5};
  ASSERT_LT(std::tan(c.theta), 3 * c.mu);  // the viscous regime's condition for a disk
  expectAnalyticMotion(c, "disk, 20 deg, mu 0.5");
  // The long-time statements, separately: acceleration -(2/3) g sin(theta), slip s* = g sin(theta)/kappa.
  Simulation sim(onWall(c));
  ASSERT_TRUE(sim.step(25000).ok);  // 0.5 s = 225 / kappa: the transient is gone
  const auto a = sim.particles();
  ASSERT_TRUE(sim.step(25000).ok);
  const auto b = sim.particles();
  const double acc = (b.vx[0] - a.vx[0]) / 0.5;
  EXPECT_NEAR(acc / (-kG * std::sin(c.theta) / (1 + 0.5)), 1.0, 1e-5);
  const double kappa = kGammaS * 0.5 * kM * (1 / kM + 2 / kM);  // 1.5 gamma_S for a disk, M_eff = m/2
  const double slip = -b.vx[0] - kR * b.omega[0];
  EXPECT_NEAR(slip / (kG * std::sin(c.theta) / kappa), 1.0, 1e-5);
}

TEST(RollingIncline, CoulombRegimeSlidesAtGSinMinusMuCos) {
  const Incline c{30 * kDeg, 0.1};
  ASSERT_GT(std::tan(c.theta), 3 * c.mu);  // the sliding regime's condition for a disk
  expectAnalyticMotion(c, "disk, 30 deg, mu 0.1");
  Simulation sim(onWall(c));
  ASSERT_TRUE(sim.step(25000).ok);
  const auto a = sim.particles();
  ASSERT_TRUE(sim.step(25000).ok);
  const auto b = sim.particles();
  const double acc = (b.vx[0] - a.vx[0]) / 0.5, wdot = (b.omega[0] - a.omega[0]) / 0.5;
  EXPECT_NEAR(acc / (-kG * (std::sin(c.theta) - c.mu * std::cos(c.theta))), 1.0, 1e-5);
  EXPECT_NEAR(wdot / (kR * c.mu * kM * kG * std::cos(c.theta) / (0.5 * kM * kR * kR)), 1.0, 1e-5);
}

// Per-particle inertia (scenario version 2): a ring, I = m r^2, rolls at g sin(theta)/2 and slides above
// tan(theta) = 2 mu.
TEST(RollingIncline, PerParticleInertiaRingRollsAndSlides) {
  expectAnalyticMotion({20 * kDeg, 0.5, kM * kR * kR}, "ring, 20 deg, mu 0.5");
  expectAnalyticMotion({30 * kDeg, 0.2, kM * kR * kR}, "ring, 30 deg, mu 0.2");  // tan 30 = 0.577 > 0.4
}

// Per-particle fixed_rotation: omega stays exactly 0; creep at 2 g sin(theta)/gamma_S when tan(theta) <= mu,
// sliding otherwise.
TEST(RollingIncline, FixedRotationCreepsOrSlides) {
  expectAnalyticMotion({20 * kDeg, 0.5, 0, true}, "fixed rotation, 20 deg, mu 0.5");
  expectAnalyticMotion({20 * kDeg, 0.2, 0, true}, "fixed rotation, 20 deg, mu 0.2");  // tan 20 = 0.364 > 0.2
  Simulation sim(onWall({20 * kDeg, 0.5, 0, true}));
  ASSERT_TRUE(sim.step(50000).ok);
  EXPECT_NEAR(sim.particles().vx[0] / (-2 * kG * std::sin(20 * kDeg) / kGammaS), 1.0, 1e-5);
}
