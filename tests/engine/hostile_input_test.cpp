// SPDX-License-Identifier: MIT
// Issue 11 (reliability), classes 1, 2, 4 and 9 at the engine's level: unbounded float -> integer conversions,
// checkpoint payloads with a correct checksum but a wrong state, JSON errors that name the key, duplicate keys,
// empty particle lists, particles outside the chute, coincident disks, too-fast disks, the memory estimate.
// Built with ASan + UBSan by scripts/test.sh, so "no crash" includes "no undefined behaviour".
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cell_grid.hpp"
#include "gran/core/memory.hpp"
#include "gran/core/numeric.hpp"
#include "gran/core/profiles.hpp"
#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"
#include "state.hpp"
#include "test_helpers.hpp"
#include "wrap.hpp"

namespace {

using namespace gran;
using gran::test::disk;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return std::string("V:") + e.what();
  } catch (const std::exception& e) {
    return std::string("E:") + e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& needle) { return s.find(needle) != std::string::npos; }

SimParams smallPile() {
  SimParams p;
  p.n = 30;
  p.radius = 5;
  p.length = 15 * p.radius;
  p.bed.roughness = 1.0;
  p.angle = 25 * M_PI / 180;
  p.init.spacing = 2.05;
  p.init.jitter = 0.02;
  return p;
}

}  // namespace

// --- class 1: float -> integer conversions ---------------------------------------------------------------

TEST(Conversions, NumericHelpersNeverConvertOutOfRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(clampedFloor(nan, 0, 9), 0);
  EXPECT_EQ(clampedFloor(inf, 0, 9), 9);
  EXPECT_EQ(clampedFloor(-inf, 0, 9), 0);
  EXPECT_EQ(clampedFloor(1e300, 0, 9), 9);
  EXPECT_EQ(clampedFloor(3.7, 0, 9), 3);
  EXPECT_FALSE(roundedInRange(1e19, 0, std::numeric_limits<std::int64_t>::max()));
  EXPECT_FALSE(roundedInRange(nan, 0, 10));
  EXPECT_EQ(*roundedInRange(2.5, 0, 10), 3);  // as std::llround
  EXPECT_EQ(clampedRound(1e300, 1, 100), 100);
  EXPECT_EQ(clampedRound(-5, 1, 100), 1);
}

// The issue's crash: a tiny R, a fine profile bin and one disk very high made an out-of-range bin index.
TEST(Conversions, ProfileOfAFarDiskDoesNotIndexOutOfRange) {
  SimParams p = test::isolated(1e-6, 1e-3);
  p.profile.binWidth = 0.01;
  p.particles = {disk(1e-4, 5e-6), disk(5e-4, 1e11)};
  Simulation sim(p);
  ProfileAccumulator acc(p.profile.binWidth * p.radius);
  acc.add(sim);
  const HeightProfile h = acc.average();
  EXPECT_EQ(h.skipped, 1);  // the far disk is counted, not binned
  ASSERT_FALSE(h.h.empty());
  EXPECT_LT(h.h.back(), 1e-4);
}

TEST(Conversions, CellGridTakesNonFiniteAndHugeCoordinates) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x = {1.0, nan, inf, -inf, 1e300, -1e300, 5.0};
  const std::vector<double> z = {1.0, 2.0, nan, 1e300, -1e300, inf, 3.0};
  detail::CellGrid g;
  g.build(x.data(), z.data(), x.size(), 10.0, 1.0);
  int pairs = 0;
  g.forEachCandidate([&](std::uint32_t a, std::uint32_t b) {
    EXPECT_LT(a, x.size());
    EXPECT_LT(b, x.size());
    ++pairs;
  });
  EXPECT_GE(pairs, 0);
  // A chute of 1e9 m with micrometre disks: the column count is capped, not overflowed.
  g.build(x.data(), z.data(), 1, 1e9, 1e-6);
  EXPECT_LE(g.nx(), 4 * 1 + 16);
}

TEST(Conversions, WrapCounterIs64BitAndNeverOverflows) {
  std::vector<double> x = {25.0, -1e300, std::numeric_limits<double>::quiet_NaN(), 3e10};
  std::vector<std::int64_t> w = {std::numeric_limits<std::int64_t>::max(), 0, 0, 0};
  detail::wrapPeriodic(x.data(), w.data(), x.size(), 10.0);
  EXPECT_EQ(w[0], std::numeric_limits<std::int64_t>::max());  // saturated, not wrapped around
  EXPECT_EQ(w[1], 0);                                         // absurd: left for the guard
  EXPECT_EQ(w[3], 3'000'000'000LL);                           // beyond 32 bits
  EXPECT_GE(x[0], 0.0);
  EXPECT_LT(x[0], 10.0);
}

// A disk at 1e12 m/s overflowed the 32-bit wrap counter; it also jumps over other disks between steps.
TEST(Conversions, TooFastDiskIsRefusedNamingTheParticle) {
  SimParams p = test::isolated();
  p.particles = {disk(10, 10), disk(100, 10, 1e12, 0)};
  const std::string m = messageOf([&] { Simulation sim(p); });
  EXPECT_TRUE(has(m, "V:particles[1]")) << m;
  EXPECT_TRUE(has(m, "allowed |v| <=")) << m;
}

TEST(Conversions, MobileDiskCentredOnAFixedDiskIsRefused) {
  SimParams p = test::isolated();
  p.particles = {disk(50, 20), disk(50, 20, 0, 0, 0, 0, true)};
  const std::string m = messageOf([&] { Simulation sim(p); });
  EXPECT_TRUE(has(m, "V:particles[0] and particles[1] have the same centre")) << m;
  // A deep (not coincident) overlap is refused against guard.max_overlap.
  p.particles = {disk(50, 20), disk(52, 20)};
  const std::string d = messageOf([&] { Simulation sim(p); });
  EXPECT_TRUE(has(d, "guard.max_overlap")) << d;
  EXPECT_TRUE(has(d, "particles[0] and particles[1]")) << d;
}

// --- class 9: particles outside the chute, empty lists, duplicate keys ------------------------------------

TEST(Scenario, ParticlesOutsideTheChuteAreWarnedAbout) {
  SimParams p;
  p.radius = 5;
  p.length = 200;
  p.particles = {disk(50, 30), disk(450, 30), disk(120, -40)};
  Simulation sim(p);
  std::string all;
  for (const auto& w : sim.warnings()) all += w + "\n";
  EXPECT_TRUE(has(all, "outside the chute")) << all;
  EXPECT_TRUE(has(all, "particles[1]")) << all;
  EXPECT_TRUE(has(all, "below the bed-centre line")) << all;
  EXPECT_TRUE(has(all, "particles[2]")) << all;
}

TEST(Scenario, JsonErrorsNameTheKey) {
  auto msg = [](const std::string& json) { return messageOf([&] { parseScenario(json); }); };
  EXPECT_TRUE(has(msg(R"({"dt": 1e999})"), "V:scenario key 'dt'")) << msg(R"({"dt": 1e999})");
  EXPECT_TRUE(has(msg(R"({"particles": [{"x": 1, "z": 2}, {"x": 1e999, "z": 1}]})"), "'particles[1].x'"))
      << msg(R"({"particles": [{"x": 1, "z": 2}, {"x": 1e999, "z": 1}]})");
  EXPECT_TRUE(has(msg(R"({"contact": {"mu": 0.3, "mu": 0.9}})"), "'contact.mu': duplicate key"))
      << msg(R"({"contact": {"mu": 0.3, "mu": 0.9}})");
  EXPECT_TRUE(has(msg(R"({"n": 10, "n": 20})"), "'n': duplicate key"));
  EXPECT_TRUE(has(msg(R"({"particles": []})"), "'particles': the list is empty")) << msg(R"({"particles": []})");
  EXPECT_TRUE(has(msg(R"({"dt": 1e-5,})"), "V:scenario: not valid JSON")) << msg(R"({"dt": 1e-5,})");
  EXPECT_TRUE(has(msg(R"({"dt": 1e-5,})"), "line 1")) << msg(R"({"dt": 1e-5,})");
  // The same key in two different objects is not a duplicate.
  EXPECT_EQ(msg(R"({"bed": {"enabled": true}, "cluster": {"enabled": true}})"), "");
}

TEST(Scenario, FileErrorsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("chute_hostile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "big.json");
    f << R"({"radius": 1e999})";
  }
  const std::string m = messageOf([&] { loadScenario((dir / "big.json").string()); });
  EXPECT_TRUE(has(m, "V:" + (dir / "big.json").string())) << m;
  EXPECT_TRUE(has(m, "'radius'")) << m;
  const std::string d = messageOf([&] { loadScenario(dir.string()); });
  EXPECT_TRUE(has(d, "V:") && has(d, "is a folder")) << d;
  const std::string c = messageOf([&] { loadCheckpoint(dir.string()); });
  EXPECT_TRUE(has(c, "V:") && has(c, "is a folder")) << c;
  std::filesystem::remove_all(dir);
}

// --- class 4: memory estimate ---------------------------------------------------------------------------

TEST(Memory, AbsurdLengthIsRefusedBeforeAllocating) {
  SimParams p;
  p.radius = 1e-6;
  p.length = 1e9;  // a rough bed of ~1e15 disks
  p.n = 10;
  const std::string m = messageOf([&] { Simulation sim(p); });
  EXPECT_TRUE(has(m, "V:the scenario")) << m;
  EXPECT_TRUE(has(m, "--max-memory")) << m;
  // A limit set by the caller is honoured, and the default comes back.
  const MemoryEstimate demo = estimateMemory(SimParams{});
  setMemoryLimit(demo.bytes * 0.5);
  EXPECT_THROW(Simulation{SimParams{}}, ValidationError);
  setMemoryLimit(0);
  EXPECT_NO_THROW(Simulation{SimParams{}});
  EXPECT_GT(memoryLimit(), 1e8);
}

// --- class 2: checkpoint payloads with a correct checksum ----------------------------------------------

namespace {

// Serialises a pile after `edit` changed its state or header, and returns the decoder's complaint.
std::string tampered(const std::function<void(Simulation::Impl&)>& edit) {
  Simulation sim(smallPile());
  EXPECT_TRUE(sim.step(400).ok);
  edit(sim.impl());
  return messageOf([&] { Simulation::deserialize(sim.serialize()); });
}

}  // namespace

TEST(CheckpointPayload, EveryDecodedValueIsValidated) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(tampered([](Simulation::Impl&) {}), "");
  struct Case {
    const char* what;
    std::function<void(Simulation::Impl&)> edit;
    const char* needle;
  };
  const std::vector<Case> cases = {
      {"NaN radius", [nan](Simulation::Impl& m) { m.c.radius[3] = nan; }, "'radius[3]'"},
      {"infinite radius", [inf](Simulation::Impl& m) { m.c.radius[0] = inf; }, "'radius[0]'"},
      {"negative radius", [](Simulation::Impl& m) { m.c.radius[1] = -5; }, "'radius[1]'"},
      {"NaN time", [nan](Simulation::Impl& m) { m.s.timeBase = nan; }, "'time_base'"},
      {"infinite length", [inf](Simulation::Impl& m) { m.s.length = inf; }, "'length'"},
      {"dt differs from the header", [](Simulation::Impl& m) { m.s.dt = 10; }, "'dt'"},
      {"bed count", [](Simulation::Impl& m) { m.s.bedCount = 100000; }, "'bed_count'"},
      {"NaN position", [nan](Simulation::Impl& m) { m.s.Z[0][2] = nan; }, "'z0[2]'"},
      {"position outside the chute", [](Simulation::Impl& m) { m.s.X[0][2] = -40; }, "'x0[2]'"},
      {"Gear derivative", [inf](Simulation::Impl& m) { m.s.X[4][5] = inf; }, "'x4[5]'"},
      {"too fast", [](Simulation::Impl& m) { m.s.X[1][0] = 100; }, "'x1[0]'"},
      {"pair timer",
       [](Simulation::Impl& m) {
         m.s.timers.push_back({(5ULL << 32) | 2ULL, 0.0});
       },
       "'pair_timer"},
      {"step base", [](Simulation::Impl& m) { m.s.stepBase = m.s.step + 5; }, "'step_base'"},
      {"bed radius", [](Simulation::Impl& m) { m.s.fixR[0] *= 2; }, "'fixed[0].radius'"},
      {"coincident disks",
       [](Simulation::Impl& m) {
         m.s.X[0][1] = m.s.X[0][0];
         m.s.Z[0][1] = m.s.Z[0][0];
       },
       "same centre"},
  };
  for (const auto& c : cases) {
    const std::string m = tampered(c.edit);
    EXPECT_TRUE(has(m, "V:")) << c.what << ": " << m;
    EXPECT_TRUE(has(m, c.needle)) << c.what << ": " << m;
  }
}

// The header (the scenario JSON inside the payload) must agree with the state.
TEST(CheckpointPayload, HeaderMustAgreeWithTheState) {
  Simulation sim(smallPile());
  ASSERT_TRUE(sim.step(400).ok);
  auto edited = [&](const std::string& from, const std::string& to) {
    auto bytes = sim.serialize();
    std::string text(bytes.begin(), bytes.end());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(from.size(), to.size());
    std::memcpy(bytes.data() + at, to.data(), to.size());
    return messageOf([&] { Simulation::deserialize(bytes); });
  };
  const std::string n = edited("\"n\":30", "\"n\":31");
  EXPECT_TRUE(has(n, "V:state field 'n'")) << n;
  const std::string r = edited("\"radius\":5.0", "\"radius\":9.0");
  EXPECT_TRUE(has(r, "V:state field 'fixed[0].radius'")) << r;
  const std::string dt = edited("\"dt\":5e-05", "\"dt\":6e-05");
  EXPECT_TRUE(has(dt, "V:state field 'dt'")) << dt;
  const std::string bad = edited("\"k_n\":100.0", "\"k_n\":-10.0");
  EXPECT_TRUE(has(bad, "V:header: contact.k_n")) << bad;
}

TEST(CheckpointPayload, UnstableDtWithoutTheOverrideIsRefused) {
  SimParams p = smallPile();
  p.dt = 1e-3;
  p.allowUnstableDt = true;
  Simulation sim(p);
  auto bytes = sim.serialize();
  EXPECT_NO_THROW(Simulation::deserialize(bytes));  // the override travels with the header
  sim.impl().p.allowUnstableDt = false;
  const std::string m = messageOf([&] { Simulation::deserialize(sim.serialize()); });
  EXPECT_TRUE(has(m, "V:state: dt = 0.001 s is above the stability estimate")) << m;
}

// Version 1 stored the wrap counters as 32-bit integers: such a file still loads, with the same state. (The
// payload below is built from a version-3 one; tests/engine/scenario_v2_test.cpp reads a real version-2 file.)
TEST(CheckpointPayload, Version1WithThirtyTwoBitWrapsStillLoads) {
  Simulation sim(smallPile());
  ASSERT_TRUE(sim.step(3000).ok);
  const auto v2 = sim.serialize();
  // Walk the layout of serialize.cpp: version, header string, n, 16 double arrays, then the wrap counters.
  std::size_t pos = 4;
  std::uint64_t len;
  std::memcpy(&len, v2.data() + pos, 8);
  pos += 8 + len + 4;
  for (int a = 0; a < 16; ++a) {
    std::memcpy(&len, v2.data() + pos, 8);
    pos += 8 + len * 8;
  }
  std::memcpy(&len, v2.data() + pos, 8);
  ASSERT_EQ(len, static_cast<std::uint64_t>(sim.mobileCount()));
  std::vector<unsigned char> v1(v2.begin(), v2.begin() + static_cast<std::ptrdiff_t>(pos + 8));
  for (std::uint64_t i = 0; i < len; ++i) {
    std::int64_t w;
    std::memcpy(&w, v2.data() + pos + 8 + i * 8, 8);
    const auto w32 = static_cast<std::int32_t>(w);
    const auto* b = reinterpret_cast<const unsigned char*>(&w32);
    v1.insert(v1.end(), b, b + 4);
  }
  // Version 1 also had no energy balance reference (5 x 8 bytes before the RNG text, the radii, the history)
  // and, like version 2, no masses and inverse inertias (version 3: two arrays after the radii).
  std::ostringstream rng;
  rng << sim.impl().s.rng;
  const std::size_t rngRadii = 8 + rng.str().size() + 8 + len * 8, bodies = 2 * (8 + len * 8);
  const std::size_t history = 8 + sim.impl().energyHistory.size() * 16;
  const std::size_t balance = v2.size() - rngRadii - bodies - history - 40;
  v1.insert(v1.end(), v2.begin() + static_cast<std::ptrdiff_t>(pos + 8 + len * 8),
            v2.begin() + static_cast<std::ptrdiff_t>(balance));
  v1.insert(v1.end(), v2.begin() + static_cast<std::ptrdiff_t>(balance + 40),
            v2.begin() + static_cast<std::ptrdiff_t>(balance + 40 + rngRadii));
  v1.insert(v1.end(), v2.end() - static_cast<std::ptrdiff_t>(history), v2.end());
  const std::uint32_t one = 1;
  std::memcpy(v1.data(), &one, 4);
  const Simulation back = Simulation::deserialize(v1);
  EXPECT_EQ(back.stateHash(), sim.stateHash());
}
