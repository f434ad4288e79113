// SPDX-License-Identifier: MIT
// physics.md §4 case 17 (issue 12 item 6): the Bagnold test on synthetic profiles (it passes and it fails). The
// case on the model (the non-overdamped preset's steady flows on the rough bed) is a study with its criteria
// fixed before the runs: docs/reproduction/case17_bagnold.md, scripts/case17_bagnold.py.
#include <gtest/gtest.h>

#include <cmath>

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
  // A sliding plug (uniform v_x, as the bouncy preset's crystal in the study): no shear, nothing explained.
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
