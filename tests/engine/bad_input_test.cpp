// SPDX-License-Identifier: MIT
// Bad input of every kind named in issue 2: SimParams::validate, scenario JSON, the unstable dt, chute-cli's
// exit codes and messages, and a successful short CLI run with its output files.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <sstream>

#include "gran/core/params.hpp"
#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"
#include "test_files.hpp"

namespace {

using namespace gran;

std::string validationMessage(const SimParams& p) {
  try {
    p.validate();
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

std::string scenarioMessage(const std::string& json) {
  try {
    parseScenario(json);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

using gran::test::freshDir;

struct CliResult {
  int exitCode = -1;
  std::string err;
};

// Runs chute-cli with stdout discarded and stderr captured.
CliResult runCli(const std::string& args, const std::string& dir) {
  const std::string errFile = dir + "/stderr.txt";
  const std::string cmd = std::string("'") + CHUTE_CLI + "' " + args + " >/dev/null 2>'" + errFile + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = gran::test::slurp(errFile);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (const char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(Validate, NamesTheField) {
  const SimParams ok;
  EXPECT_EQ(validationMessage(ok), "");
  struct Case {
    std::function<void(SimParams&)> edit;
    std::string field;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
      {[](SimParams& p) { p.contact.mu = -0.1; }, "contact.mu"},
      {[](SimParams& p) { p.contact.kN = -1; }, "contact.k_n"},
      {[](SimParams& p) { p.contact.gammaN = -1; }, "contact.gamma_n"},
      {[nan](SimParams& p) { p.contact.gammaS = nan; }, "contact.gamma_s"},
      {[](SimParams& p) { p.radius = 0; }, "radius"},
      {[](SimParams& p) { p.n = 0; }, "n"},
      {[](SimParams& p) { p.dt = 0; }, "dt"},
      {[](SimParams& p) { p.dt = -1e-5; }, "dt"},
      {[](SimParams& p) { p.angle = 100 * M_PI / 180; }, "angle_deg"},
      {[](SimParams& p) { p.bed.roughness = 1.5; }, "bed.roughness"},
      {[](SimParams& p) { p.bed.radiusRatio = 0; }, "bed.radius_ratio"},
      {[](SimParams& p) { p.cluster.lambda = 0.5; }, "cluster.lambda"},
      {[](SimParams& p) { p.cluster.minClusterSize = 1; }, "cluster.min_size"},
      {[](SimParams& p) { p.init.spacing = 1.5; }, "init.spacing"},
      {[](SimParams& p) { p.guard.maxOverlap = 0; }, "guard.max_overlap"},
      {[](SimParams& p) { p.profile.binWidth = 0; }, "profile.bin_width"},
      {[](SimParams& p) { p.threads = 0; }, "threads"},
      {[](SimParams& p) { p.length = 1.0; }, "length"},
      {[nan](SimParams& p) {
         p.particles = {ParticleInit{0, 0}, ParticleInit{nan, 0}};
       },
       "particles[1].x"},
      {[](SimParams& p) {
         p.particles = {ParticleInit{0, 0, 0, 0, 0, -1, false}};
       },
       "particles[0].radius"},
      {[](SimParams& p) {
         p.particles = {ParticleInit{0, 0, 0, 0, 0, 0, true}};
       },
       "particles"},
  };
  for (const auto& c : cases) {
    SimParams p;
    c.edit(p);
    const std::string msg = validationMessage(p);
    EXPECT_EQ(msg.rfind(c.field, 0), 0u) << "expected a message starting with '" << c.field << "', got '" << msg << "'";
    // The Simulation refuses it too.
    EXPECT_THROW(Simulation{p}, ValidationError) << c.field;
  }
  SimParams p;
  p.contact.mu = 11;
  EXPECT_NE(validationMessage(p).find("allowed [0, 10]"), std::string::npos) << validationMessage(p);
}

TEST(Scenario, RejectsUnknownKeysWrongTypesAndBadValues) {
  auto expectKey = [](const std::string& json, const std::string& needle) {
    const std::string msg = scenarioMessage(json);
    EXPECT_NE(msg.find(needle), std::string::npos) << json << " -> '" << msg << "'";
  };
  expectKey(R"({"contact": {"foo": 1}})", "'contact.foo'");
  expectKey(R"({"contact": {"foo": 1}})", "unknown key");
  expectKey(R"({"bogus": true})", "'bogus'");
  expectKey(R"({"dt": "fast"})", "'dt'");
  expectKey(R"({"dt": "fast"})", "number");
  expectKey(R"({"n": 12.5})", "'n'");
  expectKey(R"({"bed": {"enabled": 1}})", "'bed.enabled'");
  expectKey(R"({"scheme": "rk4"})", "'scheme'");
  expectKey(R"({"contact": 3})", "'contact'");
  expectKey(R"({"particles": [{"x": 1}]})", "'particles[0]'");
  expectKey(R"({"particles": [{"x": 1, "z": 2, "spin": 3}]})", "'particles[0].spin'");
  expectKey(R"({"contact": {"mu": -1}})", "contact.mu");
  expectKey(R"({"angle_deg": 95})", "angle_deg");
  expectKey(R"({"bed": {"roughness": 2}})", "bed.roughness");
  expectKey(R"({"n": 0})", "'n'");
  expectKey(R"({"version": 3})", "'version'");  // 1 and 2 are read
  expectKey(R"({"dt": 1e-5,})", "JSON");
  expectKey("{", "JSON");
  expectKey("[1, 2]", "object");
  EXPECT_THROW(parseScenario("not json"), ValidationError);
  EXPECT_THROW(loadScenario("/nonexistent/scenario.json"), std::runtime_error);
}

// The writer and the reader agree: every key round-trips.
TEST(Scenario, RoundTrip) {
  SimParams p;
  p.n = 123;
  p.radius = 7.5;
  p.angle = 17 * M_PI / 180;
  p.contact.mu = 0.35;
  p.contact.clampNormal = true;
  p.contact.rotation = RotationConvention::PaperLiteral;
  p.contact.leverArm = LeverArm::ContactPoint;
  p.contact.bedMass = BedMassRule::Physical;
  p.inertia = Inertia::Sphere;
  p.bed.roughness = 0.4;
  p.scheme = Scheme::Gear6PEC2;
  p.dt = 3e-5;
  p.cluster.minClusterSize = 3;
  p.seed = 987654321;
  p.particles = {ParticleInit{1, 2, 3, 4, 5, 6, false}, ParticleInit{7, 8, 0, 0, 0, 0, true}};
  const SimParams q = parseScenario(scenarioToJson(p));
  EXPECT_EQ(q.n, p.n);
  EXPECT_EQ(q.radius, p.radius);
  EXPECT_NEAR(q.angle, p.angle, 1e-15);
  EXPECT_EQ(q.contact.mu, p.contact.mu);
  EXPECT_EQ(q.contact.clampNormal, true);
  EXPECT_EQ(q.contact.rotation, RotationConvention::PaperLiteral);
  EXPECT_EQ(q.contact.leverArm, LeverArm::ContactPoint);
  EXPECT_EQ(q.contact.bedMass, BedMassRule::Physical);
  EXPECT_EQ(q.inertia, Inertia::Sphere);
  EXPECT_EQ(q.bed.roughness, 0.4);
  EXPECT_EQ(q.scheme, Scheme::Gear6PEC2);
  EXPECT_EQ(q.dt, 3e-5);
  EXPECT_EQ(q.cluster.minClusterSize, 3);
  EXPECT_EQ(q.seed, p.seed);
  ASSERT_EQ(q.particles.size(), 2u);
  EXPECT_EQ(q.particles[0].omega, 5);
  EXPECT_EQ(q.particles[0].radius, 6);
  EXPECT_TRUE(q.particles[1].fixed);
}

// physics.md §2.4: the paper's dt = 1e-3 s is rejected with the paper's parameters unless explicitly allowed.
TEST(UnstableDt, RejectedUnlessAllowed) {
  SimParams p;
  p.n = 60;
  p.radius = 5;
  p.dt = 1e-3;
  try {
    Simulation sim(p);
    ADD_FAILURE() << "dt = 1e-3 accepted";
  } catch (const ValidationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dt_max"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allow_unstable_dt"), std::string::npos) << msg;
  }
  p.allowUnstableDt = true;
  Simulation sim(p);
  ASSERT_FALSE(sim.warnings().empty());
  EXPECT_NE(sim.warnings().front().find("dt_max"), std::string::npos);
  EXPECT_GT(sim.stability().ratio, 1.0);
  // The live change is guarded the same way, and a refused change leaves dt as it was.
  p.dt = 5e-5;
  p.allowUnstableDt = false;
  Simulation ok(p);
  EXPECT_THROW(ok.setTimeStep(1e-3), ValidationError);
  EXPECT_EQ(ok.params().dt, 5e-5);
  EXPECT_EQ(ok.stability().ratio, Simulation(p).stability().ratio);
}

// A refused live dt change must change nothing (like a refused checkpoint), so that a run in which a user tried
// an unstable dt stays bit-identical to one in which they did not.
TEST(UnstableDt, RefusedLiveChangeLeavesStateBitIdentical) {
  SimParams p;
  p.n = 60;
  p.radius = 5;
  Simulation ok(p);
  ASSERT_TRUE(ok.step(3000).ok);  // moving: non-zero derivatives
  const auto before = ok.stateHash();
  EXPECT_THROW(ok.setTimeStep(1e-3), ValidationError);
  EXPECT_EQ(ok.stateHash(), before);
}

// physics.md §2.5 item 3: the literal dt = 1 ms on a settling pile blows up; the engine stops, says why (naming
// dt and dt_max) and rolls back to the last good state.
TEST(BlowUpGuard, LiteralPaperDtStopsAndRollsBack) {
  SimParams p;
  p.n = 60;
  p.radius = 5;
  p.angle = 0;
  p.dt = 1e-3;
  p.allowUnstableDt = true;
  Simulation sim(p);
  const auto r = sim.step(30000);  // 30 s: far more than it takes to land
  ASSERT_FALSE(r.ok) << "no blow-up detected at dt = 1e-3 s";
  EXPECT_LT(r.stepsDone, 30000);
  EXPECT_NE(r.message.find("dt"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("dt_max"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("rolled back"), std::string::npos) << r.message;
  const auto d = sim.particles();
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    ASSERT_TRUE(std::isfinite(d.x[i]) && std::isfinite(d.z[i]) && std::isfinite(d.vx[i]) && std::isfinite(d.vz[i]))
        << "particle " << i;
  }
  EXPECT_LE(sim.stepCount(), r.stepsDone + 1);
  // The same pile at the default dt settles without a blow-up (so the guard is not a false alarm).
  p.dt = 5e-5;
  p.allowUnstableDt = false;
  Simulation stable(p);
  const auto s = stable.step(40000);  // 2 s
  EXPECT_TRUE(s.ok) << s.message;
}

TEST(Cli, BadFlagsExitNonZeroWithOneLineReason) {
  const std::string dir = freshDir("cli_bad");
  {
    std::ofstream bad(dir + "/bad.json");
    bad << R"({"contact": {"foo": 1}})";
  }
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"--preset smoke --steps 10 --angle 100 --out '" + dir + "/o1'", "angle"},
      {"--preset nope --steps 10 --out '" + dir + "/o2'", "nope"},
      {"--scenario '" + dir + "/missing.json' --steps 10 --out '" + dir + "/o3'", "missing.json"},
      {"--scenario '" + dir + "/bad.json' --steps 10 --out '" + dir + "/o4'", "contact.foo"},
      {"--preset smoke --steps 10 --dt 1e-3 --out '" + dir + "/o5'", "dt_max"},
      {"--preset smoke --steps 10 --time 1 --out '" + dir + "/o6'", "--time"},
  };
  for (const auto& c : cases) {
    const CliResult r = runCli(c.args, dir);
    EXPECT_NE(r.exitCode, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_NE(runCli("--bogus", dir).exitCode, 0);
  EXPECT_NE(runCli("--steps notanumber", dir).exitCode, 0);
  std::filesystem::remove_all(dir);
}

TEST(Cli, SmokeRunWritesEnergyCsvAndCheckpoint) {
  const std::string dir = freshDir("cli_ok");
  const CliResult r = runCli("--preset smoke --steps 200 -q --out '" + dir + "/out'", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream csv(dir + "/out/energy.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  int meta = 0;
  std::string header;
  while (std::getline(csv, line)) {
    if (line.rfind("# ", 0) == 0) {
      ++meta;
      continue;
    }
    header = line;
    break;
  }
  EXPECT_GE(meta, 3);
  EXPECT_NE(header.find("t[s]"), std::string::npos) << header;
  EXPECT_NE(header.find("E_tr[J]"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(csv, line)) rows += !line.empty();
  EXPECT_GE(rows, 2);
  ASSERT_TRUE(std::filesystem::exists(dir + "/out/checkpoint.chk"));
  const Simulation sim = loadCheckpoint(dir + "/out/checkpoint.chk");
  EXPECT_EQ(sim.stepCount(), 200);
  EXPECT_EQ(sim.mobileCount(), 60);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/scenario.json"));
  std::filesystem::remove_all(dir);
}

// A checkpoint continues with its own parameters; only the thread count may change, and it never changes the
// result (issue 5). A physics override is refused with a one-line reason.
TEST(Cli, ResumeTakesThreadsAndRefusesPhysicsOverrides) {
  const std::string dir = freshDir("cli_resume");
  ASSERT_EQ(runCli("--preset smoke --steps 100 -q --out '" + dir + "/a'", dir).exitCode, 0);
  const std::string ck = "'" + dir + "/a/checkpoint.chk'";
  for (const char* t : {"1", "2"}) {
    const CliResult r =
        runCli("--resume " + ck + " --threads " + t + " --steps 100 -q --out '" + dir + "/t" + t + "'", dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const Simulation one = loadCheckpoint(dir + "/t1/checkpoint.chk");
  const Simulation two = loadCheckpoint(dir + "/t2/checkpoint.chk");
  EXPECT_EQ(one.stepCount(), 200);
  EXPECT_EQ(two.params().threads, 2);
  EXPECT_EQ(one.stateHash(), two.stateHash());
  const CliResult bad = runCli("--resume " + ck + " --angle 10 --steps 10 --out '" + dir + "/b'", dir);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("--resume"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}
