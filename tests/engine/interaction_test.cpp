// SPDX-License-Identifier: MIT
// The interaction API of Simulation (the GUI's mouse): an external force on one disk, obstacles added and
// removed live. Checked against Newton's second law (a constant force on a free disk: x = x0 + F t^2 / 2m),
// against the contact law (an obstacle stops a disk, removing it restores free motion) and for bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/presets.hpp"
#include "test_helpers.hpp"

namespace {

using namespace gran;
using gran::test::disk;

TEST(Interaction, AConstantForceMovesAFreeDiskAsFOverMPredicts) {
  SimParams p = test::isolated(5.0, 1000.0);
  p.dt = 1e-4;
  p.particles = {disk(100, 50, 0.5, 0), disk(300, 50)};
  for (Scheme s : {Scheme::Gear6, Scheme::VelocityVerlet}) {
    p.scheme = s;
    Simulation sim(p);
    const double m = sim.disk(0).mass, fx = 2.0, fz = -3.0, t = 0.5;
    sim.setExternalForce(0, fx, fz);
    sim.step(static_cast<std::int64_t>(std::lround(t / p.dt)));
    const DiskState d = sim.disk(0), other = sim.disk(1);
    // Constant acceleration a = F/m from (100, 50) at v0 = (0.5, 0). Both schemes integrate a constant force
    // exactly; the only difference is when it starts: a force set between steps enters at the next force
    // evaluation, so the first step still uses the acceleration of the last one (without it). That lag is at
    // most one step: v is short by at most a dt, x by at most a dt t (dt = 1e-4 s: 2e-4 m/s, 1e-4 m here).
    const double ax = fx / m, az = fz / m, tolV = std::hypot(ax, az) * p.dt, tolX = tolV * t;
    EXPECT_NEAR(d.x, 100 + 0.5 * t + 0.5 * ax * t * t, tolX) << toString(s);
    EXPECT_NEAR(d.z, 50 + 0.5 * az * t * t, tolX) << toString(s);
    EXPECT_NEAR(d.vx, 0.5 + ax * t, tolV) << toString(s);
    EXPECT_NEAR(d.vz, az * t, tolV) << toString(s);
    // Far more than round-off: the force really acted for the whole time (0.5 s of 1 m/s^2 or more).
    EXPECT_GT(d.vx - 0.5, 0.99 * ax * t);
    EXPECT_EQ(other.x, 300.0);  // only the disk named by its id feels it
    EXPECT_EQ(other.vz, 0.0);
    // (0, 0) removes it: once the integrator has settled (Gear's higher derivatives take a few dozen steps to
    // follow a jump of the force) the disk coasts at a constant speed.
    sim.setExternalForce(0, 0, 0);
    sim.step(200);
    const double vx = sim.disk(0).vx;
    sim.step(100);
    EXPECT_NEAR(sim.disk(0).vx, vx, 1e-12) << toString(s);
  }
}

TEST(Interaction, ExternalForcesAreRefusedForUnknownDisksAndBadValues) {
  SimParams p = test::isolated();
  p.particles = {disk(100, 50)};
  Simulation sim(p);
  EXPECT_THROW(sim.setExternalForce(1, 1, 0), ValidationError);
  EXPECT_THROW(sim.setExternalForce(-1, 1, 0), ValidationError);
  EXPECT_THROW(sim.setExternalForce(0, NAN, 0), ValidationError);
  EXPECT_THROW(sim.disk(7), ValidationError);
  sim.setExternalForce(0, 1, 0);
  sim.clearExternalForces();
  sim.step(10);
  EXPECT_EQ(sim.disk(0).vx, 0.0);
}

TEST(Interaction, AnAddedObstacleStopsADiskAndItsRemovalRestoresFreeMotion) {
  // A disk moving at +1 m/s along x; an obstacle of the same radius (5 m) placed 5 m ahead of it. Without
  // gravity and with the paper's overdamped contact (gamma_N = 1000 1/s), the disk hits it and stays: its speed
  // along x ends near zero (e = 0 at this speed) and it never passes the obstacle.
  SimParams p = test::isolated(5.0, 1000.0);
  p.dt = 5e-5;
  p.particles = {disk(100, 50, 1.0, 0)};
  Simulation sim(p);
  const int fixed0 = static_cast<int>(sim.fixedDisks().size());
  const auto version = sim.bedVersion();
  sim.addFixedDisk(115, 50, 5.0);
  EXPECT_EQ(static_cast<int>(sim.fixedDisks().size()), fixed0 + 1);
  EXPECT_NE(sim.bedVersion(), version);
  EXPECT_EQ(sim.bedDiskCount(), 0);
  sim.step(static_cast<std::int64_t>(std::lround(15.0 / p.dt)));  // 15 s: a free disk would be at x = 115
  const DiskState hit = sim.disk(0);
  EXPECT_LT(hit.x, 115 - 9.5);  // never through: at most a small overlap with the obstacle (r + r = 10 m)
  EXPECT_GT(hit.x, 104.0);      // it did get there (5 m in 5 s, then stopped)
  EXPECT_LT(std::abs(hit.vx), 0.01);
  // Remove it (a point inside it) and push the disk again: it passes where the obstacle was.
  EXPECT_FALSE(sim.removeFixedDiskAt(130, 50));  // no obstacle there: nothing changes
  EXPECT_EQ(static_cast<int>(sim.fixedDisks().size()), fixed0 + 1);
  EXPECT_TRUE(sim.removeFixedDiskAt(116, 51));
  EXPECT_EQ(static_cast<int>(sim.fixedDisks().size()), fixed0);
  sim.setExternalForce(0, 1.0 * sim.disk(0).mass, 0);  // a = 1 m/s^2 for 1 s
  sim.step(static_cast<std::int64_t>(std::lround(1.0 / p.dt)));
  sim.setExternalForce(0, 0, 0);
  sim.step(200);  // the force leaves with a lag of one step, and Gear settles (see the first test)
  const double v = sim.disk(0).vx;
  EXPECT_NEAR(v, hit.vx + 1.0, 2 * 1.0 * p.dt);
  sim.step(static_cast<std::int64_t>(std::lround(25.0 / p.dt)));
  EXPECT_NEAR(sim.disk(0).vx, v, 1e-12);  // free motion: nothing left of the obstacle
  EXPECT_GT(sim.disk(0).x, 125.0);
}

TEST(Interaction, AnObstacleOnTopOfADiskLiftsItAndTheBedCannotBeRemoved) {
  SimParams p;  // the paper's chute: a rough bed
  p.n = 40;
  Simulation sim(p);
  const int bed = sim.bedDiskCount();
  ASSERT_GT(bed, 0);
  const FixedDisk b = sim.fixedDisks()[3];
  EXPECT_FALSE(sim.removeFixedDiskAt(b.x, b.z));  // a bed disk is not an obstacle
  EXPECT_EQ(static_cast<int>(sim.fixedDisks().size()), bed);
  // An obstacle right on disk 0 of the lattice (no contacts yet): the disks it overlaps are lifted clear of
  // everything, so no elastic energy appears (a fixed 0.1 R_S allowance stored 80 J per new contact here),
  // and the run goes on without a blow-up.
  const DiskState d = sim.disk(0);
  const Energies before = sim.energies();
  sim.addFixedDisk(d.x, d.z, p.radius);
  const Energies after = sim.energies();
  EXPECT_EQ(before.elastic, 0.0);
  EXPECT_LT(after.elastic, 1e-9);            // exactly touching, up to round-off (9e-33 J)
  EXPECT_GT(sim.disk(0).z, d.z + p.radius);  // lifted over the obstacle
  ASSERT_TRUE(sim.step(1).ok);
  EXPECT_LT(sim.maxOverlapRatio(), 0.01);
  EXPECT_TRUE(sim.step(2000).ok);
  EXPECT_THROW(sim.addFixedDisk(d.x, d.z, 0.0), ValidationError);
  EXPECT_THROW(sim.addFixedDisk(d.x, d.z, 1000 * p.radius), ValidationError);
  EXPECT_THROW(sim.addFixedDisk(NAN, d.z, p.radius), ValidationError);
  // The obstacle is state: a copy made through serialize() has it.
  const Simulation copy = Simulation::deserialize(sim.serialize());
  EXPECT_EQ(copy.fixedDisks().size(), sim.fixedDisks().size());
  EXPECT_EQ(copy.stateHash(), sim.stateHash());
}

}  // namespace

namespace {

// A live bed change (the GUI's roughness slider) on a settled pile with the bouncy presets' stiff contacts
// (k_N = 2e5): the disks the new bed overlaps are lifted until no contact is deeper than the pile's deepest
// (the last force pass's xi_max), so every contact after the change stores at most 2/5 k_N xi_max^2.5, and a
// pile of n disks on b bed disks has at most 3 (n + b) contacts (the contact graph of disks is planar).
// That is the tolerance: a few J here, against 720 J (rough -> smooth) and 6300 J (smooth -> rough) that a
// fixed 0.1 R_S allowance stored in a pile holding 0.1 J.
TEST(Interaction, ALiveBedChangeOnASettledBouncyPileAddsNoElasticEnergy) {
  using namespace gran;
  SimParams p = preset("bouncy");
  p.angle = 0;  // no slope: the pile comes to rest and nothing but the change can feed it
  p.n = 60;
  p.length = 20.0;
  for (const double r0 : {1.0, 0.0}) {
    p.bed.roughness = r0;
    Simulation sim(p);
    ASSERT_TRUE(sim.step(100000).ok);  // 20 sqrt(R/g): settled
    const Energies before = sim.energies();
    const double xiMax = sim.maxOverlapRatio() * p.bed.radiusRatio * p.radius;  // the ratio is to R_S
    sim.setRoughness(1.0 - r0);
    const Energies after = sim.energies();
    const int contactsMax = 3 * (p.n + sim.bedDiskCount());
    const double tolerance = contactsMax * 0.4 * p.contact.kN * std::pow(xiMax, 2.5);
    EXPECT_LT(tolerance, 5.0) << r0;  // 2.8 J and 1.6 J
    EXPECT_LE(after.elastic, before.elastic + tolerance) << r0;
    // The pile stays a pile: it takes the new bed without being thrown about.
    ASSERT_TRUE(sim.step(20000).ok) << r0;
    EXPECT_LT(sim.energies().translational, 10.0) << r0;  // 180 J and 2060 J with the fixed allowance
  }
}

}  // namespace

namespace {

// Obstacles are part of the scenario (issue 13: the GUI's Shift+click obstacles were lost by Save scenario and
// Reset): addFixedDisk and removeFixedDiskAt keep params().obstacles, the scenario file (version 2) carries
// them, and a run built from it has the same fixed disks, with the lattice lifted clear of them.
// The lift tests each disk against the fixed disks of its own column only (simulation.cpp resolveOverlaps):
// obstacles across the periodic seam, a large one reaching over many columns, and one on a disk, each placed on
// a lattice with no contact yet, leave no disk overlapping any fixed disk (checked here against all of them,
// through the minimum image) and none overlapping another.
TEST(Interaction, ObstaclesAtTheSeamAndLargeOnesLiftEveryDiskTheyTouch) {
  SimParams p;  // the paper's chute: a rough bed
  p.n = 200;
  Simulation sim(p);
  const double L = sim.length(), R = p.radius;
  sim.addFixedDisk(0.3 * R, sim.disk(0).z, 2 * R);              // straddles x = 0
  sim.addFixedDisk(L - 0.2 * R, sim.disk(5).z + R, R);          // straddles x = L
  sim.addFixedDisk(0.5 * L, sim.disk(100).z, 30 * R);           // reaches over many columns
  sim.addFixedDisk(sim.disk(150).x, sim.disk(150).z, 0.5 * R);  // right on a disk
  const auto minImage = [L](double dx) { return dx - L * std::round(dx / L); };
  const auto fixed = sim.fixedDisks();
  int tested = 0;
  for (int i = 0; i < sim.mobileCount(); ++i) {
    const DiskState a = sim.disk(i);
    for (std::size_t k = static_cast<std::size_t>(sim.bedDiskCount()); k < fixed.size(); ++k) {
      const double dx = minImage(a.x - fixed[k].x), dz = a.z - fixed[k].z;
      EXPECT_GE(std::hypot(dx, dz), (a.radius + fixed[k].radius) * (1 - 1e-12)) << "disk " << i << " obstacle " << k;
      ++tested;
    }
    for (int j = 0; j < i; ++j) {
      const DiskState b = sim.disk(j);
      EXPECT_GE(std::hypot(minImage(a.x - b.x), a.z - b.z), (a.radius + b.radius) * (1 - 1e-12)) << i << " " << j;
    }
  }
  EXPECT_EQ(tested, 4 * sim.mobileCount());
  EXPECT_LT(sim.energies().elastic, 1e-9);
  ASSERT_TRUE(sim.step(200).ok);
}

TEST(Interaction, ObstaclesArePartOfTheScenarioAndARunBuiltFromItHasThem) {
  SimParams p;  // the paper's chute: a rough bed, the lattice
  p.n = 40;
  Simulation sim(p);
  const int bed = sim.bedDiskCount();
  const DiskState d = sim.disk(0);
  sim.addFixedDisk(d.x + sim.length(), d.z, p.radius);  // one period to the right: wrapped into the chute
  ASSERT_EQ(sim.params().obstacles.size(), 1u);
  const FixedDisk placed = sim.fixedDisks().back();
  EXPECT_EQ(sim.params().obstacles[0].x, placed.x);
  EXPECT_EQ(sim.params().obstacles[0].z, placed.z);
  EXPECT_EQ(sim.params().obstacles[0].radius, placed.radius);
  EXPECT_NEAR(placed.x, d.x, 1e-9 * sim.length());
  EXPECT_EQ(sim.params().scenarioVersion(), 2);

  // Written and read back: the same obstacle; a run built from it has the same fixed disks (bed and obstacle)
  // and the lattice disk under it lifted clear (no contact, no elastic energy), as on the live placement.
  const std::string text = scenarioToJson(sim.params());
  EXPECT_NE(text.find("\"obstacles\""), std::string::npos);
  const SimParams q = parseScenario(text);
  ASSERT_EQ(q.obstacles.size(), 1u);
  EXPECT_EQ(q.obstacles[0].x, placed.x);
  Simulation again(q);
  ASSERT_EQ(again.fixedDisks().size(), sim.fixedDisks().size());
  EXPECT_EQ(again.bedDiskCount(), bed);
  EXPECT_EQ(again.fixedDisks().back().x, placed.x);
  EXPECT_EQ(again.fixedDisks().back().z, placed.z);
  EXPECT_EQ(again.fixedDisks().back().radius, placed.radius);
  EXPECT_GT(again.disk(0).z, d.z + p.radius);  // lifted over the obstacle
  EXPECT_LT(again.energies().elastic, 1e-9);
  EXPECT_TRUE(again.step(2000).ok);
  EXPECT_LT(again.maxOverlapRatio(), 0.05);

  // A checkpoint keeps it in its parameters too; removing the obstacle removes its entry (version 1 again).
  const Simulation copy = Simulation::deserialize(again.serialize());
  ASSERT_EQ(copy.params().obstacles.size(), 1u);
  EXPECT_EQ(copy.params().obstacles[0].z, placed.z);
  EXPECT_TRUE(sim.removeFixedDiskAt(placed.x, placed.z));
  EXPECT_TRUE(sim.params().obstacles.empty());
  EXPECT_EQ(sim.params().scenarioVersion(), 1);
  EXPECT_EQ(scenarioToJson(sim.params()).find("obstacles"), std::string::npos);
}

TEST(Interaction, ScenarioObstaclesAreValidatedAndLiftExplicitParticles) {
  // An explicit disk at (100, 50) and an obstacle on it: the disk is lifted until it only touches the obstacle
  // (the scenario's deepest contact before it was 0: the disk alone), radius 0 means R.
  SimParams p = test::isolated(5.0, 1000.0);
  p.particles = {disk(100, 50)};
  p.obstacles = {{100.5, 49, 0}};
  const Simulation sim(p);
  ASSERT_EQ(sim.fixedDisks().size(), 1u);
  EXPECT_EQ(sim.fixedDisks()[0].radius, 5.0);
  const DiskState d = sim.disk(0);
  EXPECT_NEAR(std::hypot(d.x - 100.5, d.z - 49), 10.0, 1e-9);  // touching: r + r
  EXPECT_EQ(d.x, 100.0);                                       // lifted, never moved sideways

  // Bad obstacles are refused with the field named; a version-1 file may not have them.
  auto message = [](const std::string& json) {
    try {
      parseScenario(json);
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(R"({"version": 2, "obstacles": [{"x": 1, "z": 2, "radius": 1e6}]})").find("obstacles[0].radius"),
            std::string::npos);
  EXPECT_NE(message(R"({"version": 2, "obstacles": [{"x": 1}]})").find("obstacles[0]"), std::string::npos);
  EXPECT_NE(message(R"({"version": 2, "obstacles": [{"x": 1, "z": 2, "r": 1}]})").find("obstacles[0].r"),
            std::string::npos);
  EXPECT_NE(message(R"({"version": 1, "obstacles": [{"x": 1, "z": 2}]})").find("\"version\": 2"), std::string::npos);
  EXPECT_EQ(message(R"({"obstacles": [{"x": 1, "z": 2}]})"), "accepted");  // no version: read as the newest
}

}  // namespace
