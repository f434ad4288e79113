// SPDX-License-Identifier: MIT
// Flat walls (scenario version 2): the contact law against a fixed disk of infinite radius (physics.md §1.3),
// physics.md §4 case 2 on a wall, agreement with the old stand-in (a fixed disk of radius 1e7 R), a lid, and
// the inspector.
#include <gtest/gtest.h>

#include <cmath>

#include "gran/core/inspect.hpp"
#include "gran/core/simulation.hpp"
#include "test_helpers.hpp"

namespace {

using namespace gran;
using gran::test::disk;
using gran::test::kDeg;

constexpr double kR = 5.0, kG = 9.81, kK = 100.0;

SimParams onWall(double alpha, double gammaN, double z0) {
  SimParams p;
  p.radius = kR;
  p.bed.enabled = false;
  p.length = 100 * kR;
  p.angle = alpha;
  p.contact.gammaN = gammaN;
  p.dt = 1e-4;
  p.cluster.enabled = false;
  p.walls = {WallParams{0.0, 1}};
  p.particles = {disk(250, z0)};
  return p;
}

}  // namespace

// physics.md §4 case 2 on a wall: xi = (M g cos(alpha)/k_N)^(2/3) = 0.204066 m after the transient, to 1e-6.
// gamma_N = 30 1/s (near critical): the paper's 1000 would leave a creep with a 7 s time constant.
TEST(Wall, StaticOverlapAt20DegreesAfterTransient) {
  const double alpha = 20 * kDeg;
  Simulation sim(onWall(alpha, 30, kR));  // dropped touching, from rest
  ASSERT_TRUE(sim.step(50000).ok);        // 5 s
  const double expect = std::pow(kG * std::cos(alpha) / kK, 2.0 / 3.0);
  EXPECT_NEAR(expect, 0.204066, 1e-6);
  EXPECT_NEAR((kR - sim.particles().z[0]) / expect, 1.0, 1e-6);
  EXPECT_EQ(sim.contactCount(), 1);
}

// The wall is the limit of a fixed disk of infinite radius: a disk rolling on the wall and one rolling on a
// fixed disk of radius 1e7 R (the old stand-in) move alike, within the big disk's curvature (v^2/rho ~ 3e-7 g).
TEST(Wall, AgreesWithAVeryLargeFixedDisk) {
  const double alpha = 20 * kDeg, xi0 = std::pow(kG * std::cos(alpha) / kK, 2.0 / 3.0);
  Simulation wall(onWall(alpha, 1000, kR - xi0));
  SimParams big = onWall(alpha, 1000, 0);
  big.walls.clear();
  const double Rb = 1e7 * kR;
  big.particles = {disk(250, -Rb, 0, 0, 0, Rb, true), disk(250, kR - xi0)};
  Simulation disk(big);
  ASSERT_TRUE(wall.step(20000).ok);
  ASSERT_TRUE(disk.step(20000).ok);
  const auto a = wall.particles(), b = disk.particles();
  EXPECT_NEAR(a.vx[0] / b.vx[0], 1.0, 1e-6);
  EXPECT_NEAR(a.omega[0] / b.omega[0], 1.0, 1e-6);
  EXPECT_LT(a.vx[0], -1.0);  // it did roll down-slope
}

// A lid (normal -1) reflects a disk moving up; without damping the energy, wall contact included, is conserved.
TEST(Wall, LidReflectsAndConservesEnergyWithoutDamping) {
  SimParams p = gran::test::isolated();
  p.contact.gammaN = 0;
  p.contact.gammaS = 0;
  p.dt = 1e-4;
  p.cluster.enabled = false;
  p.walls = {WallParams{20.0, -1}};
  p.particles = {disk(100, 14, 0.3, 1.0, 0.2)};
  Simulation sim(p);
  const auto energy = [&] {
    const Energies e = sim.energies();
    return e.translational + e.rotational + e.potential + e.elastic + e.dissipated;
  };
  const double E0 = energy();
  double maxEl = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(sim.step(100).ok);
    maxEl = std::max(maxEl, sim.energies().elastic);
    EXPECT_NEAR(energy(), E0, 1e-6 * E0);
  }
  EXPECT_GT(maxEl, 0.1 * E0);  // the contact happened and its energy was counted
  const auto d = sim.particles();
  EXPECT_NEAR(d.vz[0], -1.0, 1e-5);  // e = 1 to Gear-6 accuracy at t_c/3000
  EXPECT_DOUBLE_EQ(d.vx[0], 0.3);    // no shear force (gamma_S = 0): v_x and omega untouched
  EXPECT_DOUBLE_EQ(d.omega[0], 0.2);
}

// The inspector lists the wall contact with the step's law: at rest on a level wall F_N = M g.
TEST(Wall, InspectorShowsTheWallContact) {
  const double xi0 = std::pow(kG / kK, 2.0 / 3.0);
  SimParams p = onWall(0, 1000, kR - xi0);
  Simulation sim(p);
  const auto contacts = contactsOf(sim, 0);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_TRUE(contacts[0].wall);
  EXPECT_EQ(contacts[0].other, 0);
  EXPECT_NEAR(contacts[0].overlap, xi0, 1e-12);
  EXPECT_NEAR(contacts[0].fn, kG, 1e-9);
  EXPECT_NEAR(contacts[0].fz, kG, 1e-9);
}
