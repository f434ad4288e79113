// SPDX-License-Identifier: MIT
// Issue 15: the spatial reordering of the disks (reorder.cpp) changes where each disk lives in memory, never
// the physics or what callers see. A reordered run stays on the same trajectory as an unreordered one up to
// round-off (the per-disk force sums run in another order), reports every disk under its user id (particles(),
// clusters, the inspector), is bit-identical for any thread count and instruction set, and continues
// bit-for-bit from a checkpoint and after a rollback. Large systems reorder by themselves
// (Impl::kMinReorderDisks); these tests force it on small ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "gran/core/inspect.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"
#include "gran/io/tile.hpp"
#include "gran/io/trajectory.hpp"
#include "isa.hpp"
#include "state.hpp"

namespace {

using namespace gran;

// A polydisperse pile (radii 0.8-1.2 R, so a disk's radius, mass and inertia must follow it) on the rough
// bed at 25 degrees, given as explicit particles in a row-major lattice: the Morton order differs from it.
SimParams polydispersePile(int cols, int rows) {
  SimParams p;
  p.radius = 5;
  p.length = cols * 2.45 * p.radius;
  p.bed.roughness = 1.0;
  p.angle = 25 * M_PI / 180;
  p.cluster.persistence = 0.05;  // short, so bonds form within the test
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> r(0.8, 1.2), j(-0.05, 0.05);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      ParticleInit q;
      q.x = (col + 0.5) * 2.45 * p.radius + j(rng) * p.radius;
      q.z = (2.0 + row * 2.45) * p.radius;
      q.radius = r(rng) * p.radius;
      p.particles.push_back(q);
    }
  return p;
}

void reorderAlways(Simulation& sim) {
  sim.impl().reorderMinDisks = 0;
  sim.impl().reorderEvery = 1;
}

bool identity(const Simulation& sim) {
  const auto& ids = sim.impl().s.ids;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] != k) return false;
  return true;
}

// Pair timers as a set of (user id, user id, entry time).
std::set<std::tuple<std::uint32_t, std::uint32_t, double>> timersByUserId(const Simulation& sim) {
  std::set<std::tuple<std::uint32_t, std::uint32_t, double>> out;
  const auto& s = sim.impl().s;
  for (const auto& t : s.timers) {
    const std::uint32_t a = s.ids[t.key >> 32], b = s.ids[t.key & 0xffffffffu];
    out.insert({std::min(a, b), std::max(a, b), t.since});
  }
  return out;
}

// A landed, flowing pile (both copies identical), then one copy reordered at every rebuild.
struct Pair {
  Simulation plain, sorted;
};
Pair landedPair() {
  Simulation base(polydispersePile(30, 12));  // 360 disks
  EXPECT_TRUE(base.step(20000).ok);
  Pair p{base, base};
  reorderAlways(p.sorted);
  p.sorted.impl().listValid = false;  // rebuild (and so reorder) at the next step
  return p;
}

}  // namespace

TEST(Reorder, SameTrajectoryToRoundOffUnderUserIds) {
  Pair p = landedPair();
  const std::int64_t rebuilds0 = p.sorted.impl().s.rebuilds;
  ASSERT_TRUE(p.plain.step(2000).ok);
  ASSERT_TRUE(p.sorted.step(2000).ok);
  ASSERT_FALSE(identity(p.sorted)) << "the pile must have been reordered";
  ASSERT_GE(p.sorted.impl().s.rebuilds - rebuilds0, 2) << "reordered more than once";
  EXPECT_GT(p.plain.contactCount(), 40) << "a flowing pile with contacts";
  const ParticleData a = p.plain.particles(), b = p.sorted.particles();
  ASSERT_EQ(a.x.size(), b.x.size());
  const double R = p.plain.params().radius;
  double dxMax = 0, dvMax = 0, vScale = 0;
  for (std::size_t u = 0; u < a.x.size(); ++u) {
    EXPECT_EQ(b.id[u], static_cast<std::int64_t>(u));
    EXPECT_EQ(a.radius[u], b.radius[u]) << "disk " << u << " must keep its radius";
    dxMax = std::max({dxMax, std::abs(a.x[u] - b.x[u]), std::abs(a.z[u] - b.z[u])});
    dvMax = std::max({dvMax, std::abs(a.vx[u] - b.vx[u]), std::abs(a.vz[u] - b.vz[u])});
    vScale = std::max({vScale, std::abs(a.vx[u]), std::abs(a.vz[u])});
  }
  // Round-off of the summation order, grown over 2,000 steps of a dense pile: far below any physical scale,
  // far above zero only if the order of the sums changed (it did: the states are not bit-identical).
  EXPECT_LT(dxMax, 1e-9 * R);
  std::printf("reordered vs plain after 2,000 steps: max |dx| = %.3g R, max |dv| = %.3g m/s (v scale %.3g m/s)\n",
              dxMax / R, dvMax, vScale);
  EXPECT_LT(dvMax, 1e-9 * std::max(vScale, 1.0));
  EXPECT_NE(p.plain.stateHash(), p.sorted.stateHash());
  const Energies ea = p.plain.energies(), eb = p.sorted.energies();
  EXPECT_NEAR(eb.translational, ea.translational, 1e-9 * ea.translational);
  EXPECT_NEAR(eb.rotational, ea.rotational, 1e-9 * std::max(ea.rotational, 1e-9 * ea.translational));
  EXPECT_NEAR(eb.potential, ea.potential, 1e-12 * std::abs(ea.potential));
  EXPECT_NEAR(eb.elastic, ea.elastic, 1e-6 * ea.elastic);
  EXPECT_NEAR(eb.dissipated, ea.dissipated, 1e-9 * ea.dissipated);
  // The same contacts, pair timers and clusters, by user id.
  EXPECT_EQ(p.sorted.contactCount(), p.plain.contactCount());
  EXPECT_EQ(timersByUserId(p.sorted), timersByUserId(p.plain));
  EXPECT_GT(p.plain.clusters().bondedPairs, 0);
  EXPECT_EQ(p.sorted.clusters().clusterId, p.plain.clusters().clusterId);
  EXPECT_EQ(p.sorted.clusters().count, p.plain.clusters().count);
  for (const int u : {0, 17, 200, 359}) {
    const auto ca = contactsOf(p.plain, u), cb = contactsOf(p.sorted, u);
    ASSERT_EQ(ca.size(), cb.size()) << "disk " << u;
    for (std::size_t k = 0; k < ca.size(); ++k) {
      EXPECT_EQ(ca[k].fixed, cb[k].fixed);
      EXPECT_EQ(ca[k].other, cb[k].other) << "the inspector names partners by user id";
      EXPECT_NEAR(ca[k].fn, cb[k].fn, 1e-6 * std::abs(ca[k].fn) + 1e-12);
    }
  }
}

// The LAMMPS dump's atom lines as (id, type, radius, cluster): the columns that must not depend on the order.
static std::vector<std::string> dumpIdentity(const Simulation& sim) {
  std::istringstream in(lammpsDumpFrame(sim));
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string id, type, x, y, z, vx, vy, vz, radius, omega, cluster;
    f >> id >> type >> x >> y >> z >> vx >> vy >> vz >> radius >> omega >> cluster;
    out.push_back(id + " " + type + " " + radius + " " + cluster);
  }
  return out;
}

TEST(Reorder, ExportsReportUserIds) {
  Pair p = landedPair();
  ASSERT_TRUE(p.plain.step(500).ok);
  ASSERT_TRUE(p.sorted.step(500).ok);
  ASSERT_FALSE(identity(p.sorted));
  const auto a = dumpIdentity(p.plain), b = dumpIdentity(p.sorted);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(p.plain.mobileCount()) + p.plain.fixedDisks().size());
  EXPECT_EQ(a, b);
}

TEST(Reorder, CheckpointRoundTripKeepsThePermutationAndContinuesBitForBit) {
  Pair p = landedPair();
  ASSERT_TRUE(p.sorted.step(500).ok);
  ASSERT_FALSE(identity(p.sorted));
  Simulation back = checkpointFromBytes(checkpointBytes(p.sorted), "memory");
  EXPECT_EQ(back.impl().s.ids, p.sorted.impl().s.ids);
  EXPECT_EQ(back.stateHash(), p.sorted.stateHash());
  EXPECT_EQ(back.particles().x, p.sorted.particles().x);
  EXPECT_EQ(back.clusters().clusterId, p.sorted.clusters().clusterId);
  reorderAlways(back);  // the schedule's parameters are the engine's, not the state's
  ASSERT_TRUE(back.step(3000).ok);
  ASSERT_TRUE(p.sorted.step(3000).ok);
  EXPECT_EQ(back.stateHash(), p.sorted.stateHash());
  EXPECT_EQ(back.energies().dissipated, p.sorted.energies().dissipated);
}

TEST(Reorder, RollbackToAStateBeforeTheReorderingRestoresItsOrderAndConstants) {
  Simulation sim(polydispersePile(30, 12));
  ASSERT_TRUE(sim.step(5000).ok);
  Simulation reference = sim;
  auto& m = sim.impl();
  m.good = m.s;  // the rollback point: the unreordered state
  reorderAlways(sim);
  m.listValid = false;
  ASSERT_TRUE(sim.step(1).ok);
  ASSERT_FALSE(identity(sim));
  m.s.X[0][5] = std::nan("");  // a blow-up at the next step
  EXPECT_FALSE(sim.step(1).ok);
  EXPECT_TRUE(identity(sim));
  EXPECT_EQ(sim.stateHash(), reference.stateHash());
  EXPECT_EQ(m.c.radius, reference.impl().c.radius);
  EXPECT_EQ(m.c.invMass, reference.impl().c.invMass);
  EXPECT_EQ(m.c.invInertia, reference.impl().c.invInertia);
}

TEST(Reorder, BitIdenticalForAnyThreadCountAndInstructionSet) {
  Pair p = landedPair();
  SimParams t = tiledScenario(p.plain, 24);  // 8,640 disks: above Impl::kMinParallelDisks
  std::uint64_t reference = 0;
  std::vector<detail::Isa> isas{detail::Isa::Base};
  for (const auto isa : {detail::Isa::Avx2, detail::Isa::Avx512})
    if (static_cast<int>(isa) <= static_cast<int>(detail::bestIsa())) isas.push_back(isa);
  struct Restore {
    ~Restore() { detail::setIsa(detail::bestIsa()); }
  } restore;
  for (const int threads : {1, 2, 3}) {
    for (const auto isa : isas) {
      if (threads > 1 && isa != detail::bestIsa()) continue;  // ISAs on one thread, threads on the best ISA
      ASSERT_TRUE(detail::setIsa(isa));
      SimParams q = t;
      q.threads = threads;
      Simulation sim(q);
      reorderAlways(sim);
      sim.impl().listValid = false;
      ASSERT_TRUE(sim.step(150).ok);
      ASSERT_FALSE(identity(sim));
      ASSERT_EQ(sim.impl().pool.pool != nullptr, threads > 1);
      if (reference == 0)
        reference = sim.stateHash();
      else
        EXPECT_EQ(sim.stateHash(), reference) << threads << " threads, ISA " << static_cast<int>(isa);
    }
  }
}

TEST(Reorder, SmallSystemsKeepTheirOrderByDefault) {
  Simulation sim(polydispersePile(30, 12));
  ASSERT_LT(sim.mobileCount(), Simulation::Impl::kMinReorderDisks);
  ASSERT_TRUE(sim.step(20000).ok);
  EXPECT_GT(sim.impl().s.rebuilds, 0);
  EXPECT_TRUE(identity(sim));
}

TEST(Reorder, ACheckpointWhoseIdsAreNotAPermutationIsRefused) {
  Simulation sim(polydispersePile(30, 12));
  ASSERT_TRUE(sim.step(100).ok);
  sim.impl().s.ids[0] = sim.impl().s.ids[1];
  try {
    Simulation::deserialize(sim.serialize());
    FAIL() << "a duplicated user id must be refused";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("ids[1]"), std::string::npos) << e.what();
  }
}

TEST(Reorder, DisksAreAddressedByUserIdAfterAReordering) {
  Pair p = landedPair();
  ASSERT_TRUE(p.sorted.step(300).ok);
  ASSERT_FALSE(identity(p.sorted));
  const ParticleData d = p.sorted.particles();
  for (const int u : {0, 1, 100, 359}) {
    const DiskState s = p.sorted.disk(u);
    EXPECT_EQ(s.x, d.x[u]);
    EXPECT_EQ(s.z, d.z[u]);
    EXPECT_EQ(s.radius, d.radius[u]);
  }
  // An external force on user id 100 acts on that disk, wherever the engine keeps it: the same push in the
  // reordered and the plain run moves the disk alike (to round-off).
  ASSERT_TRUE(p.plain.step(300).ok);
  Simulation unpushed = p.plain;
  ASSERT_TRUE(unpushed.step(200).ok);
  p.plain.setExternalForce(100, 0, 50 * p.plain.disk(100).mass * 9.81);
  p.sorted.setExternalForce(100, 0, 50 * p.sorted.disk(100).mass * 9.81);
  ASSERT_TRUE(p.plain.step(200).ok);
  ASSERT_TRUE(p.sorted.step(200).ok);
  EXPECT_NEAR(p.sorted.disk(100).z, p.plain.disk(100).z, 1e-9 * p.plain.params().radius);
  EXPECT_NEAR(p.sorted.disk(100).vz, p.plain.disk(100).vz, 1e-9 * std::max(1.0, std::abs(p.plain.disk(100).vz)));
  EXPECT_GT(p.plain.disk(100).vz, unpushed.disk(100).vz + 1.0) << "the push must have moved the disk up";
}
