// SPDX-License-Identifier: MIT
// The latest-wins mailbox between the simulation thread and the GUI (run under TSan in CI).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "gran/frame.hpp"
#include "gran/presets.hpp"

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
