// SPDX-License-Identifier: MIT
// Scenario version 2 (issue 12 item 7): per-particle mass, inertia and fixed_rotation, flat walls; version-1
// scenarios and version-1/2 checkpoints read as before and give the same bits; energy rows carry momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gran/core/observe.hpp"
#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"
#include "gran/io/tile.hpp"
#include "test_helpers.hpp"

namespace {

using namespace gran;
using gran::test::disk;
using gran::test::isolated;

std::string errorOf(const std::string& json) {
  try {
    parseScenario(json);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

// Two disks of unequal mass, head-on, no damping (physics.md §4 case 4 with m_1 != m_2).
SimParams unequalPair(double m1, double m2) {
  SimParams p = isolated();
  p.contact.gammaN = 0;
  p.contact.gammaS = 0;
  p.dt = 1e-4;
  p.cluster.enabled = false;
  ParticleInit a = disk(100, 50, 0.5), b = disk(100 + 2 * p.radius + 0.01, 50, -0.5);
  a.mass = m1;
  b.mass = m2;
  p.particles = {a, b};
  return p;
}

}  // namespace

TEST(ScenarioV2, WriterKeepsVersion1FilesByteIdenticalAndWritesVersion2OnlyForNewKeys) {
  SimParams p;
  const std::string v1 = scenarioToJson(p);
  EXPECT_NE(v1.find("\"version\": 1"), std::string::npos);
  EXPECT_EQ(v1.find("walls"), std::string::npos);
  p.particles = {disk(10, 10)};
  const std::string withList = scenarioToJson(p);
  EXPECT_EQ(withList.find("\"mass\"", withList.find("\"particles\"")), std::string::npos);  // a version-1 line
  EXPECT_EQ(p.scenarioVersion(), 1);
  p.particles[0].mass = 2;
  EXPECT_EQ(p.scenarioVersion(), 2);
  EXPECT_NE(scenarioToJson(p).find("\"version\": 2"), std::string::npos);
  p.particles[0].mass = 0;
  p.walls = {WallParams{1.5, -1}};
  EXPECT_NE(scenarioToJson(p).find("\"version\": 2"), std::string::npos);
}

TEST(ScenarioV2, RoundTripOfBodiesAndWalls) {
  const std::string text = R"({"version": 2, "radius": 5, "bed": {"enabled": false}, "length": 200,
    "walls": [{"z": 0, "normal": 1}, {"z": 80, "normal": -1}],
    "particles": [{"x": 10, "z": 6, "mass": 2.5, "inertia": 40},
                  {"x": 30, "z": 6, "fixed_rotation": true},
                  {"x": 50, "z": 6}]})";
  const SimParams p = parseScenario(text);
  ASSERT_EQ(p.walls.size(), 2u);
  EXPECT_EQ(p.walls[1].z, 80);
  EXPECT_EQ(p.walls[1].normal, -1);
  ASSERT_EQ(p.particles.size(), 3u);
  EXPECT_EQ(p.particles[0].mass, 2.5);
  EXPECT_EQ(p.particles[0].inertia, 40);
  EXPECT_TRUE(p.particles[1].fixedRotation);
  EXPECT_FALSE(p.particles[2].hasBody());
  const SimParams q = parseScenario(scenarioToJson(p));
  EXPECT_EQ(scenarioToJson(q), scenarioToJson(p));
  Simulation sim(p);
  const auto d = sim.particles();
  EXPECT_EQ(d.mass[0], 2.5);
  EXPECT_EQ(d.inertia[0], 40);
  EXPECT_TRUE(std::isinf(d.inertia[1]));
  EXPECT_EQ(d.mass[2], 1.0);
  EXPECT_EQ(d.inertia[2], 0.5 * 25);
  EXPECT_FALSE(sim.bodiesByRule());
}

TEST(ScenarioV2, BadInputNamesTheKey) {
  EXPECT_NE(errorOf(R"({"version": 1, "walls": [{"z": 0}]})").find("'walls': needs \"version\": 2"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1, "particles": [{"x": 1, "z": 9, "mass": 2}]})").find("particles[0].mass"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"walls": [{"z": 0, "normal": 0}]})").find("walls[0].normal"), std::string::npos);
  EXPECT_NE(errorOf(R"({"walls": [{"z": 0, "normal": 2}]})").find("walls[0].normal"), std::string::npos);
  EXPECT_NE(errorOf(R"({"walls": [{"normal": 1}]})").find("needs \"z\""), std::string::npos);
  EXPECT_NE(errorOf(R"({"walls": {"z": 0}})").find("expected an array of walls"), std::string::npos);
  EXPECT_NE(errorOf(R"({"particles": [{"x": 1, "z": 9, "mass": -1}]})").find("particles[0].mass"), std::string::npos);
  EXPECT_NE(errorOf(R"({"particles": [{"x": 1, "z": 9, "inertia": 1e40}]})").find("particles[0].inertia"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"particles": [{"x": 1, "z": 9}, {"x": 1, "z": 0, "fixed": true, "mass": 3}]})")
                .find("mobile disks only"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"particles": [{"x": 1, "z": 9, "fixed_rotation": true, "omega": 1}]})").find("never spins"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"particles": [{"x": 1, "z": 9, "fixed_rotation": true, "inertia": 3}]})").find("not both"),
            std::string::npos);
  // A disk that starts deep in a wall is refused like one deep in another disk, naming the wall.
  SimParams p = isolated();
  p.walls = {WallParams{0, 1}};
  p.particles = {disk(10, 0.5)};
  try {
    Simulation sim(p);
    ADD_FAILURE() << "accepted a disk 4.5 m deep in a wall";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("walls[0]"), std::string::npos) << e.what();
  }
}

// Given explicitly, the rule's own values give the rule's bits: the per-particle path is the rule's arithmetic.
TEST(ScenarioV2, ExplicitRuleValuesGiveTheRuleBits) {
  const SimParams rule = gran::test::densePile(3);
  SimParams given = rule;
  for (auto& q : given.particles) {
    if (q.fixed) continue;
    const double r = q.radius > 0 ? q.radius : rule.radius;
    q.mass = rule.mass * (r / rule.radius) * (r / rule.radius);
  }
  SimParams sphere = rule;
  sphere.inertia = Inertia::Sphere;
  SimParams sphereGiven = rule;
  for (auto& q : sphereGiven.particles) {
    if (q.fixed) continue;
    const double r = q.radius > 0 ? q.radius : rule.radius, m = rule.mass * (r / rule.radius) * (r / rule.radius);
    q.mass = m;
    q.inertia = 0.4 * m * r * r;
  }
  Simulation a(rule), b(given), c(sphere), d(sphereGiven);
  ASSERT_TRUE(a.step(3000).ok && b.step(3000).ok && c.step(3000).ok && d.step(3000).ok);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_EQ(c.stateHash(), d.stateHash());
  EXPECT_NE(a.stateHash(), c.stateHash());
}

// Unequal masses: momentum is conserved to round-off, M_eff = m_1 m_2/(m_1 + m_2) makes the elastic collision
// end at the classical velocities (v1' = ((m1 - m2) v1 + 2 m2 v2)/(m1 + m2)), and energySample's p_x is sum m v.
TEST(ScenarioV2, UnequalMassesCollideClassically) {
  const double m1 = 3, m2 = 1;
  Simulation sim(unequalPair(m1, m2));
  const EnergySample before = energySample(sim);
  EXPECT_DOUBLE_EQ(before.px, m1 * 0.5 - m2 * 0.5);
  EXPECT_DOUBLE_EQ(before.meanVx, 0.0);
  ASSERT_TRUE(sim.step(30000).ok);  // 3 s: the contact lasts about 0.4 s
  const EnergySample after = energySample(sim);
  EXPECT_NEAR(after.px, before.px, 1e-12);
  EXPECT_NEAR(after.pz, 0.0, 1e-12);
  const auto d = sim.particles();
  const double v1 = ((m1 - m2) * 0.5 + 2 * m2 * -0.5) / (m1 + m2), v2 = ((m2 - m1) * -0.5 + 2 * m1 * 0.5) / (m1 + m2);
  EXPECT_NEAR(d.vx[0], v1, 1e-4);  // Gear-6 at t_c/4000 (physics.md §4 case 4: |e - 1| ~ 1e-6)
  EXPECT_NEAR(d.vx[1], v2, 1e-4);
  EXPECT_NEAR(after.meanVx, 0.5 * (d.vx[0] + d.vx[1]), 1e-15);
}

// Checkpoint version 3 stores every disk's mass and inertia: a restored run continues bit for bit.
TEST(ScenarioV2, CheckpointKeepsPerParticleBodies) {
  SimParams p = unequalPair(3, 1);
  p.particles[1].fixedRotation = true;
  p.walls = {WallParams{40, 1}};
  p.gravity = 9.81;
  Simulation a(p);
  ASSERT_TRUE(a.step(5000).ok);
  Simulation b = checkpointFromBytes(checkpointBytes(a), "'v3.chk'");
  EXPECT_EQ(b.stateHash(), a.stateHash());
  EXPECT_FALSE(b.bodiesByRule());
  EXPECT_EQ(b.particles().mass[0], 3.0);
  EXPECT_TRUE(std::isinf(b.particles().inertia[1]));
  ASSERT_TRUE(a.step(5000).ok);
  ASSERT_TRUE(b.step(5000).ok);
  EXPECT_EQ(b.stateHash(), a.stateHash());
  EXPECT_EQ(b.particles().omega[1], 0.0);
  // Tiling keeps them too.
  const SimParams t = tiledScenario(a, 2);
  ASSERT_EQ(t.particles.size(), 4u);
  EXPECT_EQ(t.particles[2].mass, 3.0);
  EXPECT_TRUE(t.particles[3].fixedRotation);
  EXPECT_EQ(t.walls.size(), 1u);
}

// tests/engine/data/smoke_v2_step{2000,3000}.chk were written by the build before version 3 (main at 21f0ba8,
// `chute-cli --preset smoke --steps 2000`, then `--resume` for 1000 more steps). Read by this build, the first,
// stepped 1000 times, must be the second bit for bit: old checkpoints load and continue as they did.
TEST(ScenarioV2, Version2CheckpointContinuesAsTheOldBuildDid) {
  Simulation a = loadCheckpoint(std::string(GRAN_TEST_DATA) + "/smoke_v2_step2000.chk");
  const Simulation b = loadCheckpoint(std::string(GRAN_TEST_DATA) + "/smoke_v2_step3000.chk");
  EXPECT_TRUE(a.bodiesByRule());
  ASSERT_EQ(a.stepCount(), 2000);
  ASSERT_EQ(b.stepCount(), 3000);
  ASSERT_TRUE(a.step(1000).ok);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  // Written again (version 3) and read back: the same state and the same continuation.
  Simulation c = checkpointFromBytes(checkpointBytes(b), "'rewritten.chk'");
  Simulation d = b;
  EXPECT_EQ(c.stateHash(), d.stateHash());
  ASSERT_TRUE(c.step(500).ok && d.step(500).ok);
  EXPECT_EQ(c.stateHash(), d.stateHash());
}
