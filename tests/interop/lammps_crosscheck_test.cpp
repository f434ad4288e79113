// SPDX-License-Identifier: MIT
// Cross-validation against LAMMPS (issue 6 item 3): the same configurations run through Debian's `lmp` with
// the deck chute exports, compared with chute's own contact law and integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "contact_law.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/presets.hpp"
#include "gran/core/simulation.hpp"
#include "interop_util.hpp"
#include "lammps_run.hpp"

namespace {

using gran::ParticleInit;
using gran::SimParams;
using interop::lammpsForces;
using interop::lammpsRun;

SimParams twoBody() {
  SimParams p;
  p.radius = 20;
  p.gravity = 0;
  p.angle = 0;
  p.bed.enabled = false;
  p.length = 2000;
  p.allowUnstableDt = true;
  return p;
}

struct PairCase {
  const char* name;
  ParticleInit a, b;
};

// Contact configurations: overlap at rest, approach, sliding (Coulomb cap active), rolling (viscous shear),
// and a disk sliding on a fixed bed disk.
TEST(LammpsCrossCheck, PairForcesAndTorquesAgreeToRoundOff) {
  const double R = 20, Rs = 0.66 * R;
  const std::vector<PairCase> cases = {
      {"overlap", {100, 100, 0, 0, 0, R, false}, {100 + 2 * R - 0.9, 100.3, 0, 0, 0, R, false}},
      {"approach", {100, 100, 0.7, -0.2, 0, R, false}, {100 + 2 * R - 0.5, 101, -0.4, 0.1, 0, R, false}},
      {"sliding", {100, 100, 0, 3.0, 0, R, false}, {100 + 2 * R - 0.6, 100, 0, -3.0, 0, R, false}},
      {"rolling", {100, 100, 0, 0, 0.004, R, false}, {100 + 2 * R - 0.6, 100.5, 0, 0, 0.003, R, false}},
      {"bed", {100.5, R + Rs - 0.4, 2.0, -0.1, 0.05, R, false}, {100, 0, 0, 0, 0, Rs, true}},
  };
  for (const auto& c : cases) {
    SimParams p = twoBody();
    p.particles = {c.a, c.b};
    const gran::Simulation sim(p);
    const auto lmp = lammpsForces(sim, std::string("pair_") + c.name);
    ASSERT_EQ(lmp.size(), 2u) << c.name;
    // chute's side: the pure contact law with the paper's M_eff = M/2 (LAMMPS: damping velocity, eta = gamma_N M/2).
    gran::detail::ContactInput in{c.a.x - c.b.x,   c.a.z - c.b.z, c.a.vx - c.b.vx,
                                  c.a.vz - c.b.vz, c.a.omega,     c.b.omega,
                                  c.a.radius,      c.b.radius,    0.5};
    const gran::detail::ContactLaw law{p.contact.kN, p.contact.gammaN, p.contact.gammaS, p.contact.mu, false, false,
                                       false};
    const auto o = gran::detail::evaluateContact(in, law);
    ASSERT_TRUE(o.touching) << c.name;
    const double scale = std::hypot(o.fx, o.fz);
    EXPECT_NEAR(lmp.at(1).fx, o.fx, 1e-11 * scale) << c.name;
    EXPECT_NEAR(lmp.at(1).fy, o.fz, 1e-11 * scale) << c.name;
    // LAMMPS applies the tangential force at r - delta/2 (chute's default lever is r; docs/MODEL.md): the torque
    // must be chute's times (r - xi/2)/r, to round-off.
    const double lever = c.a.radius - 0.5 * o.xi;
    EXPECT_NEAR(lmp.at(1).tq, -lever * o.ft, 1e-11 * std::abs(o.ft) * R + 1e-300) << c.name;
    if (!c.b.fixed) {
      EXPECT_NEAR(lmp.at(2).fx, -o.fx, 1e-11 * scale) << c.name;
      EXPECT_NEAR(lmp.at(2).tq, -(c.b.radius - 0.5 * o.xi) * o.ft, 1e-11 * std::abs(o.ft) * R + 1e-300) << c.name;
    }
    if (std::string(c.name) == "sliding") EXPECT_DOUBLE_EQ(std::abs(o.ft), p.contact.mu * std::abs(o.fn));
    if (std::string(c.name) == "rolling") EXPECT_LT(std::abs(o.ft), p.contact.mu * std::abs(o.fn));
  }
}

// Free fall and head-on impacts: three disks stacked exactly above a fixed bed disk fall, hit and settle.
// All contact normals are vertical, so there is no shear and the lever-arm difference does not enter: the two
// velocity Verlet implementations must agree to accumulated round-off.
TEST(LammpsCrossCheck, FreeFallAndImpactsAgreeWithVelocityVerlet) {
  SimParams p = twoBody();
  p.gravity = 9.81;
  p.scheme = gran::Scheme::VelocityVerlet;
  p.dt = 5e-5;
  p.allowUnstableDt = false;
  const double R = 20, Rs = 0.66 * R;
  p.particles = {{500, Rs + R + 5, 0, 0, 0, R, false},
                 {500, Rs + 3 * R + 12, 0, -1.0, 0, R, false},
                 {500, Rs + 5 * R + 20, 0, 0.5, 0, R, false},
                 {500, 0, 0, 0, 0, Rs, true}};
  gran::Simulation sim(p);
  const gran::Simulation start = sim;
  const std::int64_t steps = 60000;  // 3 s: the fall, the impacts and the start of the settling
  ASSERT_TRUE(sim.step(steps).ok);
  const auto lmp = lammpsRun(start, steps, "freefall");
  const auto d = sim.particles();
  ASSERT_EQ(lmp.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& l = lmp.at(static_cast<long long>(i) + 1);
    EXPECT_NEAR(l[0], d.x[i], 1e-9) << "disk " << i;
    EXPECT_NEAR(l[1], d.z[i], 1e-7) << "disk " << i;  // m: accumulated round-off over 60,000 steps with impacts
    EXPECT_NEAR(l[3], d.vz[i], 1e-7) << "disk " << i;
  }
  // The impacts happened (the disks rest on each other), so the test is not free fall only.
  EXPECT_LT(d.z[0], Rs + R);
}

// A flowing chute and a settling pile: chaotic trajectories diverge, so compare ensemble observables.
TEST(LammpsCrossCheck, FlowingChuteAndSettlingPileAgreeInEnsembleObservables) {
  SimParams p = gran::preset("paper-rough-20");
  p.scheme = gran::Scheme::VelocityVerlet;
  gran::Simulation base(p);
  ASSERT_TRUE(base.step(80000).ok);  // 4 s: landed and flowing
  for (const double angleDeg : {20.0, 0.0}) {
    gran::Simulation sim = base;
    sim.setAngle(angleDeg * M_PI / 180);
    const gran::Simulation start = sim;
    // Flowing: 2 s; settling at alpha = 0: 6 s, long enough to come nearly to rest.
    const int samples = angleDeg > 0 ? 40 : 120;
    const std::int64_t steps = 1000LL * samples;
    // chute: E_tr and the mean height sampled every 0.05 s over the last half.
    std::vector<double> eOurs, hOurs;
    for (int k = 0; k < samples; ++k) {
      ASSERT_TRUE(sim.step(1000).ok);
      if (k >= samples / 2) {
        eOurs.push_back(sim.energies().translational);
        const auto d = sim.particles();
        double h = 0;
        for (const double z : d.z) h += z;
        hOurs.push_back(h / d.z.size());
      }
    }
    std::string log;
    lammpsRun(start, steps, angleDeg > 0 ? "flow" : "settle", &log);
    std::vector<double> eL, hL;
    for (const auto& row : interop::thermoRows(log)) {
      const auto step = static_cast<long long>(row[0]);
      if (step > steps / 2 && step % 1000 == 0) {
        eL.push_back(row[2]);
        hL.push_back(row[4]);
      }
    }
    ASSERT_EQ(eL.size(), eOurs.size()) << log;
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return s / v.size();
    };
    auto sd = [&](const std::vector<double>& v) {
      const double m = mean(v);
      double s = 0;
      for (double x : v) s += (x - m) * (x - m);
      return std::sqrt(s / (v.size() - 1));
    };
    const double e1 = mean(eOurs), e2 = mean(eL), h1 = mean(hOurs), h2 = mean(hL);
    // The trajectories diverge (the flow is chaotic and the two codes differ in the torque lever arm, an
    // O(xi/R) ~ 1-5% change of torques that only enters E_tr through the ~3% rotational share), so the window
    // means may differ by their statistical error: the standard error of the mean of the sampled deviations
    // between the two series (samples 0.05 s apart, nearly independent in a dense flow), with a floor of 3%
    // of E_tr for the lever-arm difference.
    std::vector<double> diff(eOurs.size());
    for (std::size_t k = 0; k < diff.size(); ++k) diff[k] = eOurs[k] - eL[k];
    const double eTol = std::max(3 * sd(diff) / std::sqrt(static_cast<double>(diff.size())), 0.03 * std::max(e1, e2));
    std::cout << "[ measured ] angle " << angleDeg << ": <E_tr> chute " << e1 << " J, LAMMPS " << e2 << " J (tol "
              << eTol << "); <h> chute " << h1 << " m, LAMMPS " << h2 << " m\n";
    EXPECT_NEAR(e1, e2, eTol);
    EXPECT_NEAR(h1, h2, 0.01 * h1);  // mean height of the centres within 1% (the pile's packing)
    if (angleDeg == 0.0) {
      // Without static friction the pile glides on the bed and is braked by the capped shear (at most mu g):
      // from ~26 m/s that takes ~5 s, so over the last 3 s of the 6 s E_tr has fallen well below the start.
      EXPECT_LT(e1, 0.25 * start.energies().translational) << "the pile should be coming to rest";
      EXPECT_LT(e2, 0.25 * start.energies().translational) << "the LAMMPS pile should be coming to rest";
    }
  }
}

}  // namespace
