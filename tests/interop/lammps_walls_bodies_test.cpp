// SPDX-License-Identifier: MIT
// Scenario version 2 in the LAMMPS deck (issue 12): flat walls as fix wall/gran, each disk's own mass as its
// per-atom density, its own inertia as the integrator of its group (nve/sphere disc, nve/sphere, or nve for
// fixed_rotation). Checked against chute's contact law, an analytic motion, and chute's own trajectories.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "contact_law.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/trajectory.hpp"
#include "interop_util.hpp"
#include "lammps_run.hpp"

namespace {

using gran::BedMassRule;
using gran::ParticleInit;
using gran::SimParams;
using gran::WallParams;

constexpr double R = 20;

SimParams flat() {
  SimParams p;
  p.radius = R;
  p.gravity = 0;
  p.angle = 0;
  p.bed.enabled = false;
  p.length = 2000;
  p.allowUnstableDt = true;
  return p;
}

ParticleInit disk(double x, double z, double vx, double vz, double omega, double mass = 0) {
  ParticleInit q;
  q.x = x;
  q.z = z;
  q.vx = vx;
  q.vz = vz;
  q.omega = omega;
  q.radius = R;
  q.mass = mass;
  return q;
}

gran::detail::ContactLaw lawOf(const SimParams& p) {
  return {p.contact.kN, p.contact.gammaN, p.contact.gammaS, p.contact.mu, p.contact.clampNormal, false, false};
}

struct WallCase {
  const char* name;
  WallParams wall;
  ParticleInit a;
  BedMassRule bedMass;
  bool clamp;
};

// One disk against a floor or a lid: at rest, approaching, sliding (Coulomb cap), rolling (viscous shear),
// leaving fast (the dashpot attracts: F_N < 0) with and without the clamp, both bed-mass rules, own masses.
// LAMMPS 29 Sep 2021's fix wall/gran uses the full radius in v_t and in the torque, as chute's default lever.
TEST(LammpsWallsBodies, WallForcesAndTorquesAgreeToRoundOff) {
  const std::vector<WallCase> cases = {
      {"floor_rest", {0, 1}, disk(100, R - 0.9, 0, 0, 0, 3.0), BedMassRule::Literal, false},
      {"floor_approach", {0, 1}, disk(100, R - 0.5, 0.7, -0.2, 0), BedMassRule::Literal, false},
      {"floor_sliding", {0, 1}, disk(100, R - 0.6, 3.0, 0, 0.2, 0.4), BedMassRule::Literal, false},
      {"floor_rolling", {0, 1}, disk(100, R - 0.6, 0.01, 0, 0.001, 2.5), BedMassRule::Literal, false},
      {"floor_physical", {0, 1}, disk(100, R - 0.5, 0.7, -0.2, 0.01, 2.5), BedMassRule::Physical, false},
      {"lid", {300, -1}, disk(100, 300 - R + 0.6, -0.4, 0.3, -0.01, 0.7), BedMassRule::Literal, false},
      {"lid_sliding_physical", {300, -1}, disk(100, 300 - R + 0.6, 2.0, 0.1, 0.05), BedMassRule::Physical, false},
      {"floor_leaving", {0, 1}, disk(100, R - 0.05, 0.5, 3.0, 0, 3.0), BedMassRule::Literal, false},
      {"floor_leaving_clamped", {0, 1}, disk(100, R - 0.05, 0.5, 3.0, 0, 3.0), BedMassRule::Literal, true},
  };
  for (const auto& c : cases) {
    SimParams p = flat();
    p.walls = {c.wall};
    p.particles = {c.a};
    p.contact.bedMass = c.bedMass;
    p.contact.clampNormal = c.clamp;
    const gran::Simulation sim(p);
    const auto lmp = interop::lammpsForces(sim, std::string("wall_") + c.name);
    ASSERT_EQ(lmp.size(), 1u) << c.name;
    const double m = sim.particles().mass[0];
    const double meff = c.bedMass == BedMassRule::Literal ? 0.5 * m : m;
    const auto o =
        gran::detail::evaluateWallContact(c.a.z, c.wall.z, c.wall.normal, R, c.a.vx, c.a.vz, c.a.omega, meff, lawOf(p));
    ASSERT_TRUE(o.touching) << c.name;
    const double scale = std::max(std::hypot(o.fx, o.fz), p.contact.kN * std::pow(o.xi, 1.5));
    EXPECT_NEAR(lmp.at(1).fx, o.fx, 1e-11 * scale) << c.name;
    EXPECT_NEAR(lmp.at(1).fy, o.fz, 1e-11 * scale) << c.name;
    EXPECT_NEAR(lmp.at(1).tq, o.ti, 1e-11 * scale * R) << c.name;
    const std::string name = c.name;
    if (name.find("sliding") != std::string::npos) EXPECT_DOUBLE_EQ(std::abs(o.ft), p.contact.mu * std::abs(o.fn));
    if (name == "floor_rolling") EXPECT_LT(std::abs(o.ft), p.contact.mu * std::abs(o.fn));
    if (name == "floor_leaving") EXPECT_LT(o.fn, 0.0);
    if (name == "floor_leaving_clamped") EXPECT_EQ(o.fn, 0.0);
  }
}

struct PairCase {
  const char* name;
  ParticleInit a, b;
  BedMassRule bedMass;
};

// Disks with their own masses: between disks damping mass_velocity gives chute's reduced mass; against the
// frozen bed eta_n0 = gamma_N/2 (literal) or gamma_N (physical) with LAMMPS's m_eff = m_i. A far disk of
// another mass makes the masses non-uniform, so the deck takes the per-mass path in every case.
TEST(LammpsWallsBodies, PairForcesWithOwnMassesAgreeToRoundOff) {
  const double Rs = 0.66 * R;
  ParticleInit bed = disk(100, 0, 0, 0, 0);
  bed.radius = Rs;
  bed.fixed = true;
  const std::vector<PairCase> cases = {
      {"unequal_pair", disk(100, 100, 0.7, -0.2, 0.01, 3.0), disk(100 + 2 * R - 0.5, 101, -0.4, 0.1, -0.02, 0.5),
       BedMassRule::Literal},
      {"bed_literal", disk(100.5, R + Rs - 0.4, 2.0, -0.1, 0.05, 2.5), bed, BedMassRule::Literal},
      {"bed_physical", disk(100.5, R + Rs - 0.4, 2.0, -0.1, 0.05, 2.5), bed, BedMassRule::Physical},
      {"bed_rolling", disk(100.5, R + Rs - 0.4, 0.01, 0, 0.0004, 0.3), bed, BedMassRule::Literal},
  };
  for (const auto& c : cases) {
    SimParams p = flat();
    p.contact.bedMass = c.bedMass;
    p.particles = {c.a, c.b, disk(1500, 500, 0, 0, 0, 7.0)};
    const gran::Simulation sim(p);
    const auto lmp = interop::lammpsForces(sim, std::string("mass_") + c.name);
    ASSERT_EQ(lmp.size(), 3u) << c.name;
    const auto d = sim.particles();
    // LAMMPS ids: mobile disks first (a = 1, the far disk next), then the fixed ones.
    const double ma = d.mass[0];
    const double meff =
        c.b.fixed ? (c.bedMass == BedMassRule::Literal ? 0.5 * ma : ma) : 1.0 / (1.0 / ma + 1.0 / d.mass[1]);
    const gran::detail::ContactInput in{c.a.x - c.b.x,   c.a.z - c.b.z, c.a.vx - c.b.vx,
                                        c.a.vz - c.b.vz, c.a.omega,     c.b.omega,
                                        c.a.radius,      c.b.radius,    meff};
    const auto o = gran::detail::evaluateContact(in, lawOf(p));
    ASSERT_TRUE(o.touching) << c.name;
    const double scale = std::hypot(o.fx, o.fz);
    EXPECT_NEAR(lmp.at(1).fx, o.fx, 1e-11 * scale) << c.name;
    EXPECT_NEAR(lmp.at(1).fy, o.fz, 1e-11 * scale) << c.name;
    // Between disks LAMMPS applies the tangential force at r - delta/2 (SCALING.md).
    EXPECT_NEAR(lmp.at(1).tq, -(c.a.radius - 0.5 * o.xi) * o.ft, 1e-11 * scale * R) << c.name;
    if (!c.b.fixed) EXPECT_NEAR(lmp.at(2).fx, -o.fx, 1e-11 * scale) << c.name;
    EXPECT_EQ(lmp.at(c.b.fixed ? 2 : 3).fx, 0.0) << c.name << ": the far disk touches nothing";
  }
}

// Disks spinning or sliding on a floor at alpha = 0, started at their equilibrium overlap xi = (m g/k_N)^(2/3):
// F_N = m g exactly, the contact slides (F_t = mu m g, constant), so v_x = v0 - mu g t and
// omega = omega0 - r mu m g t / I hold exactly until the slip ends (t* = r omega0/(3 mu g) = 0.68 s for the
// disc, 0.58 s for the sphere factor; the fixed-rotation disk slides until v_x ~ 0.03 m/s at 2.0 s). Velocity
// Verlet is exact for constant forces. One deck holds two disc inertias, a 2/5 inertia and a fixed_rotation disk,
// each of its own mass, so the three integrator groups and the per-atom densities run together; its data file
// comes back through the importer with the same masses.
TEST(LammpsWallsBodies, DisksSlidingOnAWallFollowTheAnalyticMotion) {
  SimParams p = flat();
  p.gravity = 9.81;
  p.scheme = gran::Scheme::VelocityVerlet;
  p.dt = 5e-5;
  p.walls = {{0, 1}};
  const double g = p.gravity, mu = p.contact.mu, w0 = 0.5, v2 = 4.0;
  // Two disc inertias (LAMMPS ids 1:2, a range in the group command), a 2/5 inertia, a fixed_rotation disk.
  const std::vector<double> mass = {3.0, 2.2, 0.7, 1.6}, factor = {0.5, 0.5, 0.4, 0.0}, x0 = {200, 500, 800, 1400};
  auto eqOverlap = [&](double m) { return std::pow(m * g / p.contact.kN, 2.0 / 3.0); };
  p.particles.clear();
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const bool spins = factor[i] > 0;
    ParticleInit q = disk(x0[i], R - eqOverlap(mass[i]), spins ? 0.0 : v2, 0, spins ? w0 : 0.0, mass[i]);
    if (spins) q.inertia = factor[i] * mass[i] * R * R;
    q.fixedRotation = !spins;
    p.particles.push_back(q);
  }
  gran::Simulation sim(p);
  const gran::Simulation start = sim;
  const std::int64_t steps = 8000;  // 0.4 s
  const double T = steps * p.dt;
  ASSERT_TRUE(sim.step(steps).ok);
  std::string log, dir;
  const auto lmp = interop::lammpsRun(start, steps, "wall_sliding", &log, &dir);
  ASSERT_EQ(lmp.size(), mass.size()) << log;
  const auto d = sim.particles();
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const double v0 = factor[i] > 0 ? 0.0 : v2;
    // The slip is backwards for the spinning disks (the contact point moves at +r omega) and forwards for the
    // sliding one: the friction is -mu m g along x in all three.
    const double vx = v0 - mu * g * T, x = p.particles[i].x + v0 * T - 0.5 * mu * g * T * T;
    const double w = factor[i] > 0 ? w0 - mu * g * T / (factor[i] * R) : 0.0;
    const auto& l = lmp.at(static_cast<long long>(i) + 1);
    const std::string who = "disk " + std::to_string(i);
    EXPECT_NEAR(d.vx[i], vx, 1e-10) << who << " chute";
    EXPECT_NEAR(l[2], vx, 1e-10) << who << " LAMMPS";
    EXPECT_NEAR(d.x[i], x, 1e-8) << who << " chute";
    EXPECT_NEAR(l[0], x, 1e-8) << who << " LAMMPS";
    EXPECT_NEAR(d.omega[i], w, 1e-11) << who << " chute";
    EXPECT_NEAR(l[4], w, 1e-11) << who << " LAMMPS";
    EXPECT_NEAR(d.z[i], p.particles[i].z, 1e-9) << who << " chute: F_N = m g";
    EXPECT_NEAR(l[1], p.particles[i].z, 1e-9) << who << " LAMMPS: F_N = m g";
  }
  EXPECT_EQ(lmp.at(4)[4], 0.0) << "fixed_rotation: nve never spins the disk";
  // The deck's thermo at step 0: E_tr and E_rot (v_erot: 5/4 x erotate/sphere for the disc group only).
  const auto rows = interop::thermoRows(log);
  ASSERT_FALSE(rows.empty()) << log;
  const auto e0 = start.energies();
  EXPECT_NEAR(rows[0][2], e0.translational, 1e-12 * e0.translational);
  EXPECT_NEAR(rows[0][3], e0.rotational, 1e-12 * e0.rotational);
  // The LAMMPS state comes back with each disk's mass (--mass file with mixed densities).
  gran::LammpsMass fromFile;
  fromFile.rule = gran::LammpsMass::Rule::File;
  const auto back = gran::importLammpsData(dir + "/final.data", p, 1, fromFile);
  ASSERT_EQ(back.params.particles.size(), mass.size());
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const auto& q = back.params.particles[i];
    EXPECT_NEAR(q.mass != 0 ? q.mass : back.params.mass, mass[i], 1e-12 * mass[i]) << "disk " << i;
    EXPECT_NEAR(q.x, lmp.at(static_cast<long long>(i) + 1)[0], 1e-9) << "disk " << i;
  }
}

// Fixed-rotation disks of three masses on a floor: the first slides into the second, the second into the third,
// the third into a frozen disk; the weakly damped impacts send them back and forth for 3 s. Their spins stay 0,
// so the torque lever (the one difference between the two codes' laws) never enters: the trajectories must
// agree to accumulated round-off, as in FreeFallAndImpactsAgreeWithVelocityVerlet.
TEST(LammpsWallsBodies, OwnMassesAndFixedRotationAgreeWithVelocityVerlet) {
  SimParams p = flat();
  p.gravity = 9.81;
  p.scheme = gran::Scheme::VelocityVerlet;
  p.dt = 5e-5;
  p.contact.gammaN = 1.0;  // e ~ 0.85: the impacts bounce
  p.contact.gammaS = 0.3;
  p.contact.mu = 0.1;
  p.walls = {{0, 1}};
  const std::vector<double> mass = {0.5, 1.0, 3.0};
  p.particles.clear();
  for (std::size_t i = 0; i < 3; ++i) {
    ParticleInit q = disk(100 + 45.0 * i, R - std::pow(mass[i] * p.gravity / p.contact.kN, 2.0 / 3.0),
                          i == 0 ? 8.0 : 0.0, 0, 0, mass[i]);
    q.fixedRotation = true;
    p.particles.push_back(q);
  }
  ParticleInit bump = disk(235, R, 0, 0, 0);
  bump.fixed = true;
  p.particles.push_back(bump);
  gran::Simulation sim(p);
  const gran::Simulation start = sim;
  const std::int64_t steps = 60000;  // 3 s
  ASSERT_TRUE(sim.step(steps).ok);
  const auto lmp = interop::lammpsRun(start, steps, "own_masses");
  ASSERT_EQ(lmp.size(), 4u);
  const auto d = sim.particles();
  double worst = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& l = lmp.at(static_cast<long long>(i) + 1);
    for (const double e : {l[0] - d.x[i], l[1] - d.z[i], l[2] - d.vx[i], l[3] - d.vz[i]})
      worst = std::max(worst, std::abs(e));
    EXPECT_EQ(l[4], 0.0) << "disk " << i;
    EXPECT_EQ(d.omega[i], 0.0) << "disk " << i;
  }
  std::cout << "[ measured ] largest |LAMMPS - chute| in x, z, vx, vz after 3 s: " << worst << "\n";
  EXPECT_LT(worst, 1e-9);  // measured 4.5e-12 (m, m/s): accumulated round-off
  // The impacts happened: the heaviest disk was pushed into the frozen one and is moving or has moved.
  EXPECT_GT(std::abs(d.x[2] - p.particles[2].x) + std::abs(d.vx[2]), 0.1);
}

// What the deck cannot hold is refused, naming the disk and the allowed values.
TEST(LammpsWallsBodies, InertiaLammpsCannotHoldIsRefused) {
  SimParams p = flat();
  ParticleInit q = disk(100, 100, 0, 0, 0, 2.0);
  q.inertia = 0.3 * 2.0 * R * R;
  p.particles = {disk(300, 100, 0, 0, 0), q};
  const gran::Simulation sim(p);
  try {
    gran::lammpsDeck(sim, gran::LammpsOptions{});
    FAIL() << "an inertia of 0.3 m r^2 was exported";
  } catch (const gran::ValidationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mobile disk 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("moment of inertia"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fixed_rotation"), std::string::npos) << msg;
  }
}

}  // namespace
