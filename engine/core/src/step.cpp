// SPDX-License-Identifier: MIT
// The step pipeline (docs/ARCHITECTURE.md, "The step"): predict (fused with the neighbour-list check),
// rebuild neighbours when a disk moved more than half the skin, forces with the corrector fused into each
// chunk's tail (twice for P(EC)^2), wrap and finite check, clusters, and the blow-up guard that rolls the
// state back to the last good copy (physics.md §2.5).
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "gran/core/simulation.hpp"
#include "integrator.hpp"
#include "short_number.hpp"
#include "state.hpp"
#include "wrap.hpp"

namespace gran {

using detail::Family;
using detail::fmt;

StepResult Simulation::step(std::int64_t count) {
  Impl& m = *m_impl;
  auto& s = m.s;
  StepResult res;
  const auto n = static_cast<std::size_t>(s.n);
  // Per-chunk results of the parallel phases, reduced in chunk order (moved counts and finite checks only).
  const std::size_t chunk = Impl::kForceChunk;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::size_t> moved(chunks);
  std::vector<std::size_t> nonFinite(chunks);
  bool predicted = false;  // the state is already predicted for the coming step (fused into the last corrector)
  // Phase times (StepProfile): a lap ends at each phase boundary; forces.cpp ends the pairs and correct laps.
  struct Timing {
    Simulation::Impl& m;
    explicit Timing(Simulation::Impl& im) : m(im) { m.timing = m.profiling; }
    ~Timing() { m.timing = false; }
  } timing(m);
  for (std::int64_t k = 0; k < count; ++k) {
    m.startLap();
    const double dt = s.dt, invDt = 1.0 / dt, h2 = 0.5 * dt * dt;
    const bool verlet = m.p.scheme == Scheme::VelocityVerlet;
    const bool pec2 = m.p.scheme == Scheme::Gear6PEC2;
    detail::ThreadPool* pool = m.stepPool();
    // The three coordinate families on a sub-range [b, e) of the disks (element-wise, so any split gives
    // the same numbers).
    auto families = [&](std::size_t b, std::size_t e, auto&& op) {
      const std::size_t len = e - b;
      Family<6> fx{{s.X[0].data() + b, s.X[1].data() + b, s.X[2].data() + b, s.X[3].data() + b, s.X[4].data() + b,
                    s.X[5].data() + b},
                   m.vx.data() + b,
                   m.fx.data() + b,
                   m.c.invMass.data() + b,
                   len};
      Family<6> fz{{s.Z[0].data() + b, s.Z[1].data() + b, s.Z[2].data() + b, s.Z[3].data() + b, s.Z[4].data() + b,
                    s.Z[5].data() + b},
                   m.vz.data() + b,
                   m.fz.data() + b,
                   m.c.invMass.data() + b,
                   len};
      Family<4> fw{{s.W[0].data() + b, s.W[1].data() + b, s.W[2].data() + b, s.W[3].data() + b},
                   m.om.data() + b,
                   m.tq.data() + b,
                   m.c.invInertia.data() + b,
                   len};
      op(fx);
      op(fz);
      op(fw);
    };
    // Predictor, fused with the neighbour-list check of its chunk (one pass, no serial sweep). After a step
    // whose corrector already predicted this one (below), only the list check is left.
    auto predictChunk = [&](std::size_t b, std::size_t e) {
      if (verlet)
        families(b, e, [&](auto& f) { detail::verletFirst(f, invDt); });
      else
        families(b, e, [&](auto& f) { detail::gearPredict(f, invDt); });
      moved[b / chunk] = m.listValid ? m.movedIn(b, e) : 0;
    };
    if (!predicted) {
      detail::runChunks(pool, static_cast<int>(chunks), [&](int c) {
        const std::size_t b = c * chunk;
        predictChunk(b, std::min(n, b + chunk));
      });
    }
    predicted = false;
    std::size_t movedTotal = 0;
    for (const std::size_t v : moved) movedTotal += v;
    m.lap(&StepProfile::predict);
    if (!m.listValid || movedTotal > 0) {
      m.rebuildNeighbours(false);
      m.lap(&StepProfile::neighbours);
    }
    // Each chunk's corrector runs as soon as its forces are complete; the last pass also wraps x into [0, L)
    // (derivatives are unaffected) and checks for non-finite values. When nothing between this step and the
    // next reads the state (not the batch's last step, no cluster check, no energy guard test), the chunk
    // also predicts the next step while its data are in cache: the state is read and written once per step
    // instead of twice, and the arithmetic and its order are the same as predicting at the next step's start.
    const std::int64_t after = s.step + 1;
    const bool fuse = k + 1 < count && !m.clusterCheckDue(after) && !m.guardCheckDue(s.timeAt(after));
    const double L = s.length;
    auto wrapAndCheck = [&](std::size_t b, std::size_t e) {
      nonFinite[b / chunk] = detail::countNonFinite(s.X[0].data() + b, s.Z[0].data() + b, s.W[1].data() + b, e - b);
      detail::wrapPeriodic(s.X[0].data() + b, s.wraps.data() + b, e - b, L);
    };
    const std::function<void(std::size_t, std::size_t)> correctLast = [&](std::size_t b, std::size_t e) {
      if (verlet)
        families(b, e, [&](auto& f) { detail::verletSecond(f, h2, invDt); });
      else
        families(b, e, [&](auto& f) { detail::gearCorrect(f, h2, invDt); });
      wrapAndCheck(b, e);
      if (fuse) predictChunk(b, e);  // the rows are valid here (rebuilt above if needed)
    };
    if (pec2) {
      // First corrector pass, then forces at the corrected state and the second pass (not the paper's scheme).
      const std::function<void(std::size_t, std::size_t)> correctFirst = [&](std::size_t b, std::size_t e) {
        families(b, e, [&](auto& f) { detail::gearCorrect(f, h2, invDt); });
      };
      m.computeForces(&correctFirst);
    }
    m.computeForces(&correctLast);
    s.dissipated += m.dissPower * dt;
    ++s.step;
    std::size_t bad = 0;
    for (const std::size_t v : nonFinite) bad += v;
    std::string why;
    if (bad > 0) {
      why = "non-finite positions or spins";
    } else if (m.maxXi > m.p.guard.maxOverlap * m.c.Rs) {
      why = "an overlap of " + fmt(m.maxXi / m.c.Rs) + " R_S (limit guard.max_overlap = " + fmt(m.p.guard.maxOverlap) +
            " R_S)";
    } else {
      m.lap(&StepProfile::guard);
      m.updateClusters(false);
      m.lap(&StepProfile::clusters);
      m.guardCheck(why);  // fills `why` on an energy jump
    }
    if (!why.empty()) {
      const std::int64_t badStep = s.step;
      const double badTime = s.time();
      s = m.good;  // roll back to the last state that passed the guard
      m.listValid = false;
      m.rebuildNeighbours(true);
      m.refreshVelocities();
      m.recomputeClusterSummary();
      const Stability st = m.stability();
      std::ostringstream os;
      os << "Blow-up detected at step " << badStep << " (t = " << fmt(badTime) << " s): " << why << ". ";
      // The diagnosis says what the numbers say: above the estimate, or close to it (the estimate is
      // approximate and dense contacts lower the limit), never "at or above" for a dt below it.
      const std::string apply = " (the dt setting; chute-cli --dt, also together with --resume)";
      if (st.ratio >= 1.0)
        os << "Likely cause: dt = " << s.dt << " s is above the stability estimate dt_max ~ " << fmt(st.dtMax)
           << " s of the " << toString(m.p.scheme) << " scheme (dt/dt_max = " << fmt(st.ratio)
           << "; the damping gamma_N makes the contacts stiff, physics.md §2.4). Try dt = " << fmt(0.8 * st.dtMax)
           << " s" << apply << ", or the gear6-pec2 scheme. ";
      else if (st.ratio > 0.8)
        os << "Likely cause: dt = " << s.dt << " s is close to the stability estimate dt_max ~ " << fmt(st.dtMax)
           << " s of the " << toString(m.p.scheme) << " scheme (dt/dt_max = " << fmt(st.ratio)
           << "; the estimate is approximate, and dense contacts lower the limit, physics.md §2.4). Try dt = "
           << fmt(0.6 * st.dtMax) << " s" << apply << ". ";
      else if (why.rfind("an overlap", 0) == 0)
        os << "The time step looks stable (dt/dt_max = " << fmt(st.ratio)
           << "), so the overlap is probably physical: the contacts are too soft for the load (raise k_N or R), "
              "or the initial particles overlap; raise guard.max_overlap to accept it. ";
      else
        os << "The time step looks stable (dt/dt_max = " << fmt(st.ratio)
           << "): check for overlapping initial particles or extreme parameters; a smaller dt (" << fmt(0.5 * s.dt)
           << " s" << apply << ") may help. ";
      os << "The state was rolled back to step " << s.step << " (t = " << fmt(s.time()) << " s).";
      res.ok = false;
      res.message = os.str();
      m.lap(&StepProfile::guard);
      if (m.timing) ++m.profile.steps;
      return res;
    }
    m.lap(&StepProfile::guard);
    if (m.timing) ++m.profile.steps;
    predicted = fuse;
    ++res.stepsDone;
  }
  return res;
}

bool Simulation::Impl::guardCheck(std::string& why) {
  // Every 1/8 of the window: compare E_tr with its value one window ago (physics.md §2.5 item 3), and keep a
  // copy of the state as the rollback point when all is well.
  const double t = s.time();
  const double win = p.guard.energyJumpWindow;
  if (!guardCheckDue(t)) return true;
  double e = 0, step2 = 0;
  for (int i = 0; i < s.n; ++i) {
    const double v1 = s.X[1][i], v2 = s.Z[1][i];
    e += 0.5 * c.mass[i] * (v1 * v1 + v2 * v2);
    step2 = std::max(step2, v1 * v1 + v2 * v2);
  }
  e /= s.dt * s.dt;
  // A disk moving more than guard.max_overlap R_S per step can pass through another between steps, and
  // would soon wrap the periodic counters absurdly often (issue 11): the same limit the input is held to.
  const double maxStep = p.guard.maxOverlap * c.Rs;
  if (!(step2 <= maxStep * maxStep)) {
    why = "a disk moved " + fmt(std::sqrt(step2)) +
          " m in one step, more than guard.max_overlap R_S = " + fmt(maxStep) +
          " m (disks would pass through each other between steps)";
    return false;
  }
  // Floor: the scale of the potential energy of the pile, so free fall from rest never trips the guard.
  const double floorE = s.n * p.mass * std::max(p.gravity, 1e-12) * p.radius;
  energyHistory.push_back({t, e});
  double ref = e;
  for (const auto& h : energyHistory)
    if (t - h[0] <= win * (1 + 1e-9)) ref = std::min(ref, h[1]);
  while (!energyHistory.empty() && t - energyHistory.front()[0] > win * 1.5) energyHistory.erase(energyHistory.begin());
  if (!std::isfinite(e) || e > p.guard.energyJumpFactor * std::max(ref, floorE)) {
    why = "the translational energy jumped to " + fmt(e) + " J, more than " + fmt(p.guard.energyJumpFactor) +
          " x its value within the last " + fmt(win) + " s";
    return false;
  }
  // Energy balance (physics.md §4 case 8): E_mech + W_diss stays at its starting value in a stable run; an
  // unstable step creates energy that the dashpots then dissipate, which no jump in E_tr needs to show.
  if (s.balanceSet == 0 || !external.empty()) {  // an external force does work the balance does not count
    resetBalance();
  } else {
    const Energies en = energies();
    const double mech = en.translational + en.rotational + en.potential + en.elastic;
    const double err = mech + en.dissipated - s.balanceRef;
    const double turnover = (en.dissipated - s.balanceW) + std::abs(en.potential - s.balancePot) + en.translational +
                            en.rotational + en.elastic + s.balanceKin;
    const double roundoff = 1e-9 * (std::abs(s.balanceRef) + std::abs(en.potential) + floorE);
    if (!(std::abs(err) <= p.guard.energyBalance * turnover + roundoff)) {
      why = "the energy balance broke: E_mech + W_diss = " + fmt(mech + en.dissipated) + " J against " +
            fmt(s.balanceRef) + " J at the start (" + (err > 0 ? "+" : "") + fmt(err) + " J, " +
            fmt(std::abs(err) / std::max(turnover, 1e-300)) + " of the " + fmt(turnover) +
            " J turned over; limit guard.energy_balance = " + fmt(p.guard.energyBalance) + ", physics.md §4 case 8)";
      return false;
    }
  }
  s.guardTime = t;
  s.guardEnergy = e;
  good = s;
  return true;
}

}  // namespace gran
