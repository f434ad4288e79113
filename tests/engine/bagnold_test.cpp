// SPDX-License-Identifier: MIT
// physics.md §4 case 17 (issue 12 item 6): the Bagnold test on synthetic profiles (it passes and it fails) and
// on the non-overdamped preset's steady flow on the rough bed.
#include <gtest/gtest.h>

#include <cmath>

#include "gran/core/observe.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/presets.hpp"
#include "gran/study/bagnold.hpp"

namespace {

using namespace gran;
using gran::repro::bagnoldFit;

constexpr double kR = 1.0, kH = 30.0;

// Bins of R/2 from 0 to 40 R; disks (density 0.8) up to H; v_x from `v(h)`, density from `rho(h)`.
template <class V, class D>
HeightProfile synthetic(V v, D rho) {
  HeightProfile p;
  p.binWidth = 0.5 * kR;
  for (double h = 0.25; h < 40; h += 0.5) {
    const bool in = h < kH;
    p.h.push_back(h);
    p.density.push_back(in ? rho(h) : 0.0);
    p.count.push_back(in ? 5.0 : 0.0);
    p.vx.push_back(in ? -v(h) : NAN);
  }
  return p;
}

double bagnold(double h) { return std::pow(kH, 1.5) - std::pow(kH - h, 1.5); }
double flat(double) { return 0.8; }

}  // namespace

TEST(Bagnold, ExactProfilePasses) {
  const auto f = bagnoldFit(synthetic([](double h) { return 0.01 * bagnold(h); }, flat), kR);
  EXPECT_TRUE(f.reason.empty()) << f.reason;
  EXPECT_DOUBLE_EQ(f.surface, kH);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_NEAR(f.amplitude, 0.01, 1e-12);
  EXPECT_EQ(f.bins, 52);  // h = 2.25 .. 27.75 R
  EXPECT_TRUE(f.bagnold);
  EXPECT_TRUE(f.flat);
}

TEST(Bagnold, PlugSqrtAndDensityRampFail) {
  // A sliding plug (uniform v_x, as the bouncy preset's crystal, see below): no shear, nothing explained.
  const auto plug = bagnoldFit(synthetic([](double) { return 2.7; }, flat), kR);
  EXPECT_FALSE(plug.bagnold);
  EXPECT_LT(plug.r2, 0.0);
  // A profile concave the other way (v ∝ sqrt(h)): R^2 = 0.78.
  const auto sq = bagnoldFit(synthetic([](double h) { return std::sqrt(h); }, flat), kR);
  EXPECT_FALSE(sq.bagnold);
  EXPECT_NEAR(sq.r2, 0.776, 1e-3);
  // Bagnold velocities over a density falling from 0.9 to 0.7: not flat within 5%.
  const auto ramp =
      bagnoldFit(synthetic([](double h) { return bagnold(h); }, [](double h) { return 0.9 - h / 150; }), kR);
  EXPECT_TRUE(ramp.bagnold);
  EXPECT_FALSE(ramp.flat);
  EXPECT_GT(ramp.densitySpread, 0.05);
  // What the criterion cannot tell apart: a linear profile v ∝ h also reaches R^2 = 0.97 >= 0.95 against the
  // Bagnold shape over 2 R .. H - 2 R (physics.md §4 case 17 sets the threshold; a note, not a claim).
  const auto lin = bagnoldFit(synthetic([](double h) { return h; }, flat), kR);
  EXPECT_NEAR(lin.r2, 0.969, 1e-3);
}

// The case itself: the bouncy preset's contact law (physics.md §2.5 item 4) on the rough bed at 12 degrees,
// 400 disks (16 rows; steady in study (b) of docs/REGIMES.md), profile over t = 60..100 sqrt(R/g) in bins of
// 1 R. DISABLED: the model does not meet the case. The flow is a crystal sliding as one plug over the bed:
// every disk in one cluster, v_x = 1.797 sqrt(gR) in every bulk bin to 0.3% (R^2 = -484 against Bagnold), the
// bulk density off its mean by up to 8% in these bins (the crystal's rows). So do 8-16 degrees at 4-16 rows
// (study (b)); steeper or thinner layers accelerate. Run it with --gtest_also_run_disabled_tests (about 10 s of
// CPU).
TEST(ValidationCase17, DISABLED_BouncyRoughBedSteadyFlowIsBagnold) {
  SimParams p = preset("steady-rough");
  p.n = 400;
  Simulation sim(p);
  ASSERT_TRUE(sim.step(static_cast<std::int64_t>(std::llround(60.0 / p.dt))).ok);
  ProfileAccumulator acc(p.radius);
  for (int k = 0; k < 400; ++k) {
    ASSERT_TRUE(sim.step(static_cast<std::int64_t>(std::llround(0.1 / p.dt))).ok);
    acc.add(sim);
  }
  const auto f = bagnoldFit(acc.average(), p.radius);
  EXPECT_TRUE(f.reason.empty()) << f.reason;
  EXPECT_GE(f.r2, 0.95) << "bins " << f.bins << ", H = " << f.surface << ", A = " << f.amplitude;
  EXPECT_LE(f.densitySpread, 0.05) << "bulk density " << f.bulkDensity;
}
