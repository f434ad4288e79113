// SPDX-License-Identifier: MIT
// The latest-wins mailbox between the simulation thread and the GUI (run under TSan in CI).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "gran/core/frame.hpp"
#include "gran/io/presets.hpp"
#include "state.hpp"

TEST(FrameMailbox, ConsumerSeesMonotonicCompleteFrames) {
  gran::FrameMailbox box;
  EXPECT_EQ(box.latest(), nullptr);
  std::atomic<bool> done{false};
  constexpr std::uint64_t kFrames = 2000;
  std::thread producer([&] {
    for (std::uint64_t k = 1; k <= kFrames; ++k) {
      auto f = std::make_shared<gran::Frame>();
      f->serial = k;
      f->x.assign(64, static_cast<float>(k));  // contents tied to the serial: a torn frame would show
      box.publish(std::move(f));
    }
    done = true;
  });
  std::uint64_t last = 0, seen = 0;
  while (!done || last < kFrames) {
    const auto f = box.latest();
    if (!f) continue;
    ASSERT_GE(f->serial, last);
    for (const float v : f->x) ASSERT_EQ(v, static_cast<float>(f->serial));
    if (f->serial != last) ++seen;
    last = f->serial;
  }
  producer.join();
  EXPECT_EQ(last, kFrames);  // the newest frame wins
  EXPECT_GE(seen, 1u);
}

TEST(FrameMailbox, FillFrameCopiesTheState) {
  gran::Simulation sim(gran::preset("smoke"));
  ASSERT_TRUE(sim.step(2000).ok);
  gran::Frame f;
  gran::fillFrame(sim, f);
  const auto d = sim.particles();
  ASSERT_EQ(f.x.size(), d.x.size());
  EXPECT_EQ(f.bedX.size(), sim.fixedDisks().size());
  EXPECT_EQ(f.step, sim.stepCount());
  EXPECT_FLOAT_EQ(f.z[5], static_cast<float>(d.z[5]));
  EXPECT_EQ(f.clusterId.size(), d.x.size());
  EXPECT_DOUBLE_EQ(f.energies.translational, sim.energies().translational);
}

TEST(FrameMailbox, MarkShownMarksTheFrameAsShown) {
  gran::FrameMailbox box;
  EXPECT_TRUE(box.consumed());  // nothing published yet: the producer may publish
  auto f = std::make_shared<gran::Frame>();
  f->serial = 1;
  box.publish(f);
  EXPECT_FALSE(box.consumed());
  EXPECT_EQ(box.latest()->serial, 1u);
  EXPECT_FALSE(box.consumed());  // latest() (status bar, charts) does not count as shown
  box.markShown(box.latest()->serial);
  EXPECT_EQ(box.latest()->serial, 1u);
  EXPECT_TRUE(box.consumed());
  auto g = std::make_shared<gran::Frame>();
  g->serial = 2;
  box.publish(g);
  EXPECT_FALSE(box.consumed());  // a new frame waits to be taken
}

TEST(FrameMailbox, MarkShownCountsOnlyTheNewestFrame) {
  gran::FrameMailbox box;
  auto f = std::make_shared<gran::Frame>();
  f->serial = 7;
  box.publish(f);
  EXPECT_EQ(box.latest()->serial, 7u);
  EXPECT_FALSE(box.consumed());  // looked at, not yet drawn
  auto g = std::make_shared<gran::Frame>();
  g->serial = 8;
  box.publish(g);
  box.markShown(7);  // drawn late: frame 8 arrived meanwhile and still waits
  EXPECT_FALSE(box.consumed());
  box.markShown(8);
  EXPECT_TRUE(box.consumed());
}

TEST(FrameMailbox, FillFrameReusesDiagnosticsAndAnUnchangedBed) {
  gran::Simulation sim(gran::preset("smoke"));
  ASSERT_TRUE(sim.step(500).ok);
  gran::Frame first;
  gran::fillFrame(sim, first);
  ASSERT_TRUE(sim.step(500).ok);
  // Marked diagnostics: a reused frame copies them instead of recomputing.
  first.energies.translational = -1.0;
  first.stability.ratio = -2.0;
  first.bedX.assign(first.bedX.size(), 12345.f);
  gran::Frame second;
  gran::fillFrame(sim, second, &first);
  EXPECT_EQ(second.energies.translational, -1.0);
  EXPECT_EQ(second.stability.ratio, -2.0);
  EXPECT_EQ(second.bedX, first.bedX);       // same bedVersion: the bed is copied from the earlier frame
  EXPECT_EQ(second.step, sim.stepCount());  // the particles are always fresh
  const auto d = sim.particles();
  EXPECT_FLOAT_EQ(second.x[7], static_cast<float>(d.x[7]));
  // A rebuilt bed is read from the simulation again.
  sim.setRoughness(0.0);
  gran::Frame third;
  gran::fillFrame(sim, third, &first);
  EXPECT_NE(third.bedVersion, first.bedVersion);
  ASSERT_FALSE(third.bedX.empty());
  EXPECT_NE(third.bedX[0], 12345.f);
  // Without reuse everything is computed.
  gran::Frame fourth;
  gran::fillFrame(sim, fourth);
  EXPECT_DOUBLE_EQ(fourth.energies.translational, sim.energies().translational);
  EXPECT_EQ(fourth.stability.ratio, sim.stability().ratio);
}

TEST(FrameMailbox, FrameIsTheParticlesInUserOrderWhenTheEngineReordered) {
  // fillFrame writes the frame straight from the state (not through particles()): with the disks in spatial
  // order (reorder.cpp; forced here at 400 disks) every entry must still be the user's disk, rounded to float.
  gran::Simulation sim(gran::preset("paper-rough-20"));
  sim.impl().reorderMinDisks = 0;
  sim.impl().reorderEvery = 1;
  ASSERT_TRUE(sim.step(20000).ok);  // 1 s: the lattice has fallen and flows, the rows have been rebuilt
  const auto& ids = sim.impl().s.ids;
  bool permuted = false;
  for (std::size_t i = 0; i < ids.size(); ++i) permuted = permuted || ids[i] != i;
  ASSERT_TRUE(permuted);  // otherwise this test would not test the user order
  gran::Frame f;
  gran::fillFrame(sim, f);
  const auto d = sim.particles();
  const auto& cl = sim.clusters().clusterId;
  ASSERT_EQ(f.x.size(), d.x.size());
  for (std::size_t u = 0; u < d.x.size(); ++u) {
    EXPECT_EQ(f.x[u], static_cast<float>(d.x[u]));
    EXPECT_EQ(f.z[u], static_cast<float>(d.z[u]));
    EXPECT_EQ(f.vx[u], static_cast<float>(d.vx[u]));
    EXPECT_EQ(f.vz[u], static_cast<float>(d.vz[u]));
    EXPECT_EQ(f.omega[u], static_cast<float>(d.omega[u]));
    EXPECT_EQ(f.phi[u], static_cast<float>(d.phi[u]));
    EXPECT_EQ(f.r[u], static_cast<float>(d.radius[u]));
    EXPECT_EQ(f.clusterId[u], u < cl.size() ? cl[u] : -1);
  }
}
