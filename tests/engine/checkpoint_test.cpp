// SPDX-License-Identifier: MIT
// Determinism (same seed, same state hash) and checkpoints: a restored run continues bit-for-bit; bad files
// are rejected with a clear std::runtime_error.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <bit>
#include <stdexcept>

#include "gran/io/io.hpp"
#include "gran/core/simulation.hpp"
#include "state.hpp"

namespace {

using namespace gran;

// A small pile on the rough bed that lands within the test: contacts, wraps and cluster timers all evolve.
SimParams smallPile(std::uint64_t seed) {
  SimParams p;
  p.n = 40;
  p.radius = 5;
  p.length = 15 * p.radius;
  p.bed.roughness = 1.0;
  p.angle = 25 * M_PI / 180;
  p.init.spacing = 2.05;
  p.init.jitter = 0.02;
  p.seed = seed;
  p.cluster.persistence = 0.05;  // short, so bonds and clusters exist within the run
  return p;
}

std::string tempDir() {
  auto d = std::filesystem::temp_directory_path() / ("chute_ckpt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

std::string errorOf(const std::vector<unsigned char>& bytes) {
  try {
    checkpointFromBytes(bytes, "'test.chk'");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Determinism, SameSeedSameHashDifferentSeedDifferentHash) {
  Simulation a(smallPile(1)), b(smallPile(1)), c(smallPile(2));
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_NE(a.stateHash(), c.stateHash());
  ASSERT_TRUE(a.step(12000).ok);
  ASSERT_TRUE(b.step(12000).ok);
  ASSERT_TRUE(c.step(12000).ok);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_NE(a.stateHash(), c.stateHash());
  EXPECT_GT(a.contactCount(), 10);
  // The hash sees every bit: a change of one ulp in one coordinate changes it.
  Simulation d(a);
  EXPECT_EQ(d.stateHash(), a.stateHash());
  d.impl().s.X[0][7] = std::nextafter(d.impl().s.X[0][7], 1e9);
  EXPECT_NE(d.stateHash(), a.stateHash());
  // A copy continues identically; stepping in chunks equals stepping at once.
  Simulation e(a);
  ASSERT_TRUE(a.step(1000).ok);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(e.step(100).ok);
  EXPECT_EQ(a.stateHash(), e.stateHash());
}

// forces.cpp promises that the number of threads never changes a sum's order: 1 and 2 threads are bit-identical.
TEST(Determinism, ThreadCountDoesNotChangeTheResult) {
  SimParams p = smallPile(5);
  p.n = 300;  // enough disks for several chunks per thread
  p.length = 40 * p.radius;
  Simulation one(p);
  p.threads = 2;
  Simulation two(p);
  p.threads = 3;
  Simulation three(p);
  ASSERT_TRUE(one.step(12000).ok);
  ASSERT_TRUE(two.step(12000).ok);
  ASSERT_TRUE(three.step(12000).ok);
  EXPECT_GT(one.contactCount(), 50);
  EXPECT_EQ(one.stateHash(), two.stateHash());
  EXPECT_EQ(one.stateHash(), three.stateHash());
  EXPECT_EQ(one.energies().dissipated, two.energies().dissipated);
}

TEST(Checkpoint, RestoredRunContinuesBitForBit) {
  Simulation sim(smallPile(3));
  ASSERT_TRUE(sim.step(3000).ok);  // step k
  sim.setAngle(22 * M_PI / 180);   // live changes are part of the state
  sim.setTimeStep(4e-5);
  ASSERT_TRUE(sim.step(500).ok);
  const auto bytes = checkpointBytes(sim);
  const std::string dir = tempDir();
  const std::string path = dir + "/state.chk";
  saveCheckpoint(sim, path);

  Simulation fromBytes = checkpointFromBytes(bytes, "memory");
  Simulation fromFile = loadCheckpoint(path);
  EXPECT_EQ(fromBytes.stateHash(), sim.stateHash());
  EXPECT_EQ(fromFile.stateHash(), sim.stateHash());
  EXPECT_EQ(fromFile.stepCount(), sim.stepCount());
  EXPECT_EQ(fromFile.time(), sim.time());

  ASSERT_TRUE(sim.step(2000).ok);  // continue to k + m
  ASSERT_TRUE(fromBytes.step(2000).ok);
  ASSERT_TRUE(fromFile.step(2000).ok);
  EXPECT_EQ(fromBytes.stateHash(), sim.stateHash());
  EXPECT_EQ(fromFile.stateHash(), sim.stateHash());
  EXPECT_EQ(fromFile.clusters().bondedPairs, sim.clusters().bondedPairs);
  EXPECT_GT(sim.clusters().bondedPairs, 0);  // the pair timers were in the checkpoint and mattered
  const auto e1 = sim.energies(), e2 = fromFile.energies();
  EXPECT_EQ(e1.translational, e2.translational);
  EXPECT_EQ(e1.dissipated, e2.dissipated);
  EXPECT_EQ(e1.potential, e2.potential);
  const auto p1 = sim.particles(), p2 = fromFile.particles();
  EXPECT_EQ(p1.x, p2.x);
  EXPECT_EQ(p1.omega, p2.omega);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, BadFilesGiveClearErrors) {
  Simulation sim(smallPile(4));
  ASSERT_TRUE(sim.step(200).ok);
  const auto good = checkpointBytes(sim);
  ASSERT_EQ(errorOf(good), "");

  auto truncated = good;
  truncated.resize(good.size() - 17);
  EXPECT_NE(errorOf(truncated).find("truncated"), std::string::npos) << errorOf(truncated);
  auto header = good;
  header.resize(10);
  EXPECT_NE(errorOf(header).find("truncated"), std::string::npos) << errorOf(header);
  EXPECT_NE(errorOf({}).find("truncated"), std::string::npos);

  for (const std::size_t at : {good.size() / 2, good.size() - 1, std::size_t{40}}) {
    auto flipped = good;
    flipped[at] ^= 0x10;
    EXPECT_NE(errorOf(flipped).find("checksum"), std::string::npos) << "byte " << at << ": " << errorOf(flipped);
  }
  auto magic = good;
  magic[0] = 'X';
  EXPECT_NE(errorOf(magic).find("magic"), std::string::npos) << errorOf(magic);
  auto version = good;
  version[8] = static_cast<unsigned char>(version[8] + 1);
  EXPECT_NE(errorOf(version).find("version"), std::string::npos) << errorOf(version);
  auto trailing = good;
  trailing.push_back(0);
  EXPECT_FALSE(errorOf(trailing).empty());
  // Every message names the file.
  EXPECT_NE(errorOf(magic).find("test.chk"), std::string::npos);

  // Files: a missing file and a truncated file on disk; the error names the path.
  const std::string dir = tempDir();
  EXPECT_THROW(loadCheckpoint(dir + "/missing.chk"), std::runtime_error);
  {
    std::ofstream out(dir + "/short.chk", std::ios::binary);
    out.write(reinterpret_cast<const char*>(good.data()), static_cast<std::streamsize>(good.size() / 3));
  }
  try {
    loadCheckpoint(dir + "/short.chk");
    ADD_FAILURE() << "truncated file accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.chk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // A failed save leaves the previous file intact (atomic write).
  saveCheckpoint(sim, dir + "/keep.chk");
  EXPECT_THROW(saveCheckpoint(sim, dir + "/no_such_dir/x.chk"), std::runtime_error);
  EXPECT_EQ(loadCheckpoint(dir + "/keep.chk").stateHash(), sim.stateHash());
  std::filesystem::remove_all(dir);
}

// A checkpoint written before issue 15 (state version 2, no user ids): data/smoke_state_v2.chk is the
// `smoke` preset after 30,000 steps, written by `chute-cli --preset smoke --steps 30000` built from main at
// 21f0ba8 (release preset); the hashes and energy bits below were printed by that same build after loading it
// and stepping 2,000 more steps. Exact bits: below Impl::kMinReorderDisks nothing reorders and the engine
// is deterministic, so the new engine must continue it exactly as the old one did. They pin this toolchain
// (GCC 12, x86-64, -ffp-contract=off); regenerate them only with a build of 21f0ba8, never from this code.
TEST(Checkpoint, VersionTwoFileFromBeforeReorderingLoadsAndContinuesBitForBit) {
  Simulation sim = loadCheckpoint(std::string(GRAN_TEST_DATA) + "/smoke_state_v2.chk");
  EXPECT_EQ(sim.stepCount(), 30000);
  EXPECT_EQ(sim.stateHash(), 0x61f23b17e147427aULL);
  for (std::size_t k = 0; k < sim.impl().s.ids.size(); ++k) ASSERT_EQ(sim.impl().s.ids[k], k);
  ASSERT_TRUE(sim.step(2000).ok);
  EXPECT_EQ(sim.stateHash(), 0x9394413eb69d1b7fULL);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(sim.energies().translational), 0x40ba7336ac250238ULL);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(sim.energies().dissipated), 0x4077723e81354ed7ULL);
  // Written again, it is a version-3 file that loads to the same state.
  const Simulation again = checkpointFromBytes(checkpointBytes(sim), "memory");
  EXPECT_EQ(again.stateHash(), sim.stateHash());
}
