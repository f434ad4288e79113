// SPDX-License-Identifier: MIT
// Set-up of a simulation, its live changes between steps and its accessors. The step itself: step.cpp.
#include "gran/core/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "bed.hpp"
#include "contact_law.hpp"
#include "gran/core/memory.hpp"
#include "gran/core/numeric.hpp"
#include "rng.hpp"
#include "short_number.hpp"
#include "state.hpp"
#include "wrap.hpp"

namespace gran {

using detail::fmt;

// ---------------------------------------------------------------------------------------------------------
// Set-up

void Simulation::Impl::allocate() {
  const auto n = static_cast<std::size_t>(s.n);
  for (auto& a : s.X) a.assign(n, 0.0);
  for (auto& a : s.Z) a.assign(n, 0.0);
  for (auto& a : s.W) a.assign(n, 0.0);
  s.wraps.assign(n, 0);
  s.ids.resize(n);
  std::iota(s.ids.begin(), s.ids.end(), 0u);
  vx.assign(n, 0.0);
  vz.assign(n, 0.0);
  om.assign(n, 0.0);
  fx.assign(n, 0.0);
  fz.assign(n, 0.0);
  tq.assign(n, 0.0);
}

void Simulation::Impl::setGravity() {
  c.gx = -p.gravity * std::sin(p.angle);
  c.gz = -p.gravity * std::cos(p.angle);
}

detail::Body Simulation::Impl::ruleBody(double r) const {
  // Same material: mass scales with area (2D), M at radius R; I by the scenario's rule (physics.md §1.4).
  const double iFactor = p.inertia == Inertia::Disk ? 0.5 : 0.4;
  const double m = p.mass * (r / p.radius) * (r / p.radius);
  return {m, 1.0 / (iFactor * m * r * r)};
}

void Simulation::Impl::ruleBodies() {
  const auto n = static_cast<std::size_t>(s.n);
  c.mass.resize(n);
  c.invInertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const detail::Body b = ruleBody(c.radius[i]);
    c.mass[i] = b.mass;
    c.invInertia[i] = b.invInertia;
  }
}

void Simulation::Impl::initConstants() {
  // c.radius, c.mass and c.invInertia are per disk (set with the disks, stored in checkpoints); the rest is
  // derived from them and the parameters.
  const auto n = static_cast<std::size_t>(s.n);
  c.invMass.resize(n);
  c.meffBed.resize(n);
  c.rMax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = c.mass[i];
    c.invMass[i] = 1.0 / m;
    // physics.md §1.3: literal M_eff = M/2 for every contact; physical M_eff = m for a fixed partner.
    c.meffBed[i] = p.contact.bedMass == BedMassRule::Literal ? 0.5 * m : m;
    c.rMax = std::max(c.rMax, c.radius[i]);
  }
  c.Rs = p.bed.radiusRatio * p.radius;
  c.uniformMeff = n > 0 ? 0.5 * c.mass[0] : 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (c.mass[i] != c.mass[0]) c.uniformMeff = 0.0;
  setGravity();
}

void Simulation::Impl::buildFixedFromBed(double roughness) {
  // Keep the user's fixed disks (after the bed) and replace the bed part.
  std::vector<double> ux(s.fixX.begin() + s.bedCount, s.fixX.end());
  std::vector<double> uz(s.fixZ.begin() + s.bedCount, s.fixZ.end());
  std::vector<double> ur(s.fixR.begin() + s.bedCount, s.fixR.end());
  s.fixX.clear();
  s.fixZ.clear();
  s.fixR.clear();
  s.roughness = roughness;
  const double L0 = p.requestedLength();
  if (p.bed.enabled) {
    const auto bed = detail::buildBed(p.radius, p.bed.radiusRatio * p.radius, roughness, L0, p.bed.drawLength, s.rng);
    s.length = bed.length;
    s.bedNote = bed.note;
    s.fixX = bed.x;
    s.fixZ.assign(bed.x.size(), 0.0);
    s.fixR.assign(bed.x.size(), bed.radius);
    s.bedCount = static_cast<int>(bed.x.size());
  } else {
    s.length = L0;
    s.bedNote = "no bed";
    s.bedCount = 0;
  }
  s.fixX.insert(s.fixX.end(), ux.begin(), ux.end());
  s.fixZ.insert(s.fixZ.end(), uz.begin(), uz.end());
  s.fixR.insert(s.fixR.end(), ur.begin(), ur.end());
  ++s.bedVersion;
  listValid = false;
}

void Simulation::Impl::buildLattice() {
  // physics.md §1.6: square lattice of spacing a, floor(L/a) columns, lowest row at R_S + R + (a - 2R),
  // each coordinate jittered in +-jitter R, from the seed.
  s.n = p.n;
  c.radius.assign(static_cast<std::size_t>(s.n), p.radius);
  allocate();
  auto rng = detail::makeRng(p.seed, detail::Stream::Lattice);
  const double R = p.radius, a = p.init.spacing * R, jit = p.init.jitter * R;
  const int cols = static_cast<int>(clampedFloor(s.length / a, 1, 1 << 30));
  const double colStep = s.length / cols;  // spread the columns over the whole period
  const double z0 = (p.bed.enabled ? c.Rs : 0.0) + R + (a - 2 * R);
  for (int i = 0; i < s.n; ++i) {
    const int row = i / cols, col = i % cols;
    double x = (col + 0.5) * colStep + detail::uniform(rng, -jit, jit);
    double z = z0 + row * a + detail::uniform(rng, -jit, jit);
    x -= s.length * std::floor(x / s.length);
    s.X[0][i] = x;
    s.Z[0][i] = z;
  }
  ruleBodies();
}

void Simulation::Impl::buildExplicit() {
  int n = 0;
  for (const auto& q : p.particles) n += q.fixed ? 0 : 1;
  s.n = n;
  c.radius.clear();
  c.mass.clear();
  c.invInertia.clear();
  allocate();
  int i = 0;
  for (const auto& q : p.particles) {
    const double r = q.radius > 0 ? q.radius : p.radius;
    if (q.fixed) {
      s.fixX.push_back(q.x - s.length * std::floor(q.x / s.length));
      s.fixZ.push_back(q.z);
      s.fixR.push_back(r);
      continue;
    }
    c.radius.push_back(r);
    // Scenario version 2: the particle's own mass and inertia where given, else the rules.
    const detail::Body rule = ruleBody(r);
    const double mass = q.mass > 0 ? q.mass : rule.mass;
    const double iFactor = p.inertia == Inertia::Disk ? 0.5 : 0.4;
    double invI = q.inertia > 0 ? 1.0 / q.inertia : (q.mass > 0 ? 1.0 / (iFactor * mass * r * r) : rule.invInertia);
    if (q.fixedRotation) invI = 0.0;  // infinite inertia: no torque turns it (omega is 0, checked by validate)
    c.mass.push_back(mass);
    c.invInertia.push_back(invI);
    s.X[0][i] = q.x - s.length * std::floor(q.x / s.length);
    s.Z[0][i] = q.z;
    s.X[1][i] = q.vx * s.dt;
    s.Z[1][i] = q.vz * s.dt;
    s.W[1][i] = q.omega * s.dt;
    ++i;
  }
}

void Simulation::Impl::placeObstacles() {
  // Scenario obstacles (version 2) go after the bed and the explicit fixed particles, placed as addFixedDisk
  // places one: mobile disks they overlap are lifted until no contact is deeper than the deepest the state
  // already has (none for the lattice), so a saved scenario with the GUI's obstacles starts without a jolt.
  const double allowed = deepestOverlap().ratio * c.Rs;
  const double L = s.length;
  for (const ObstacleParams& o : p.obstacles) {
    s.fixX.push_back(std::min(o.x - L * std::floor(o.x / L), std::nextafter(L, 0.0)));
    s.fixZ.push_back(o.z);
    s.fixR.push_back(o.radius > 0 ? o.radius : p.radius);
  }
  resolveOverlaps(allowed);
  ++s.bedVersion;
  listValid = false;
}

void Simulation::Impl::checkExplicitParticles() {
  // Indices of the scenario's particles in engine order (mobile, then fixed after the bed), for messages.
  std::vector<int> mobileIdx, fixedIdx(static_cast<std::size_t>(s.bedCount), -1);
  for (std::size_t k = 0; k < p.particles.size(); ++k)
    (p.particles[k].fixed ? fixedIdx : mobileIdx).push_back(static_cast<int>(k));
  Overlap ov = deepestOverlap();
  if (ov.coincident || ov.ratio > p.guard.maxOverlap) {
    const bool bedPartner = ov.jFixed && ov.j < s.bedCount;
    const bool obstacle = ov.jFixed && static_cast<std::size_t>(ov.j) >= fixedIdx.size();  // p.obstacles
    ov.i = mobileIdx[static_cast<std::size_t>(ov.i)];
    if (obstacle)
      ov.j -= static_cast<int>(fixedIdx.size());
    else if (!bedPartner && !ov.jWall)
      ov.j = ov.jFixed ? fixedIdx[static_cast<std::size_t>(ov.j)] : mobileIdx[static_cast<std::size_t>(ov.j)];
    const char* partner = obstacle ? "obstacles" : "particles";
    throw ValidationError(overlapMessage(ov, "particles", bedPartner ? "bed disk" : partner));
  }
  // Disks outside the chute are accepted (x is periodic) but said: a coordinate beyond L is usually a mistake
  // about the chute's length, and a mobile disk below the bed line falls away from the flow.
  int outsideX = 0, below = 0, firstX = -1, firstBelow = -1;
  for (std::size_t k = 0; k < p.particles.size(); ++k) {
    const auto& q = p.particles[k];
    if (q.x < 0 || q.x >= s.length) {
      if (outsideX++ == 0) firstX = static_cast<int>(k);
    }
    if (!q.fixed && p.bed.enabled && q.z < 0) {
      if (below++ == 0) firstBelow = static_cast<int>(k);
    }
  }
  if (outsideX > 0)
    warnings.push_back("particles: " + std::to_string(outsideX) + " disk(s) lie outside the chute 0 <= x < L = " +
                       fmt(s.length) + " m and were wrapped into it (first: particles[" + std::to_string(firstX) +
                       "], x = " + fmt(p.particles[static_cast<std::size_t>(firstX)].x) + " m)");
  if (below > 0)
    warnings.push_back("particles: " + std::to_string(below) +
                       " mobile disk(s) start below the bed-centre line z = 0 "
                       "(first: particles[" +
                       std::to_string(firstBelow) + "], z = " +
                       fmt(p.particles[static_cast<std::size_t>(firstBelow)].z) + " m): they fall away from the flow");
}

Simulation::Simulation(const SimParams& params) : m_impl(std::make_unique<Impl>()) {
  params.validate();
  {
    // Before anything is allocated: an absurd length or N is refused, not ended by std::bad_alloc.
    const MemoryEstimate est = estimateMemory(params);
    std::ostringstream what;
    what << "the scenario (" << est.mobile << " mobile disks, up to " << est.fixed << " fixed disks)";
    checkMemory(est.bytes, what.str());
  }
  Impl& m = *m_impl;
  m.p = params;
  auto& s = m.s;
  s.dt = params.dt;
  s.rng = detail::makeRng(params.seed, detail::Stream::Bed);
  m.c.Rs = params.bed.radiusRatio * params.radius;
  m.buildFixedFromBed(params.bed.roughness);
  if (params.particles.empty())
    m.buildLattice();
  else
    m.buildExplicit();
  m.initConstants();
  if (!s.bedNote.empty() && s.bedNote.find("outside") != std::string::npos) m.warnings.push_back(s.bedNote);
  if (s.length < 2.0 * (2.0 * m.c.rMax + params.skin * params.radius))
    throw ValidationError("length: the chute (L = " + fmt(s.length) + " m) must be at least 2 (2 r_max + skin) = " +
                          fmt(2.0 * (2.0 * m.c.rMax + params.skin * params.radius)) + " m");
  if (!params.obstacles.empty()) m.placeObstacles();
  if (!params.particles.empty()) m.checkExplicitParticles();
  // Gear start (physics.md §1.6): y2 = dt^2/2 g, higher values 0 (free fall is then exact).
  const double h2 = 0.5 * s.dt * s.dt;
  for (int i = 0; i < s.n; ++i) {
    s.X[2][i] = h2 * m.c.gx;
    s.Z[2][i] = h2 * m.c.gz;
  }
  m.rebuildNeighbours(false);
  // Evaluate forces at the initial state so explicit initial contacts start with the right accelerations.
  m.refreshVelocities();
  m.computeForces();
  for (int i = 0; i < s.n; ++i) {
    s.X[2][i] = h2 * m.fx[i] * m.c.invMass[i];
    s.Z[2][i] = h2 * m.fz[i] * m.c.invMass[i];
    s.W[2][i] = h2 * m.tq[i] * m.c.invInertia[i];
  }
  const Stability st = m.stability();
  if (st.ratio > 1.0) {
    std::ostringstream os;
    os << "dt = " << params.dt << " s is above the stability estimate dt_max = " << fmt(st.dtMax) << " s of the "
       << toString(params.scheme) << " scheme (dt/dt_max = " << fmt(st.ratio) << "; physics.md §2.4)";
    if (!params.allowUnstableDt)
      throw ValidationError(os.str() + ": use dt <= " + fmt(0.9 * st.dtMax) +
                            " s, or set allow_unstable_dt to run it anyway");
    m.warnings.push_back(os.str() + "; running anyway because allow_unstable_dt is set: expect a blow-up");
  }
  s.guardTime = s.time();
  s.guardEnergy = energies().translational;
  m.resetBalance();
  m.updateClusters(true);
  m.good = s;
}

void Simulation::Impl::resetBalance() {
  const Energies e = energies();
  s.balanceRef = e.translational + e.rotational + e.potential + e.elastic + e.dissipated;
  s.balancePot = e.potential;
  s.balanceKin = e.translational + e.rotational + e.elastic;
  s.balanceW = e.dissipated;
  s.balanceSet = 1;
}

Simulation::Simulation(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::Simulation(const Simulation& o) : m_impl(std::make_unique<Impl>(*o.m_impl)) {}
Simulation& Simulation::operator=(const Simulation& o) {
  if (this != &o) m_impl = std::make_unique<Impl>(*o.m_impl);
  return *this;
}

void Simulation::Impl::refreshVelocities() {
  const double inv = 1.0 / s.dt;
  for (int i = 0; i < s.n; ++i) {
    vx[i] = s.X[1][i] * inv;
    vz[i] = s.Z[1][i] * inv;
    om[i] = s.W[1][i] * inv;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Live changes

void Simulation::setAngle(double alphaRad) {
  if (!std::isfinite(alphaRad) || std::abs(alphaRad) > M_PI / 2)
    throw ValidationError("angle_deg = " + fmt(alphaRad * 180 / M_PI) + " is out of range: allowed [-90, 90]");
  m_impl->p.angle = alphaRad;  // held once: a rollback by the guard keeps it (DynamicState has no angle)
  // E_pot is measured along the new gravity: the energy balance starts again, also after a rollback.
  m_impl->s.balanceSet = 0;
  m_impl->good.balanceSet = 0;
  m_impl->setGravity();
}

void Simulation::setRoughness(double r) {
  if (!std::isfinite(r) || r < 0 || r > 1)
    throw ValidationError("bed.roughness = " + fmt(r) + " is out of range: allowed [0, 1]");
  Impl& m = *m_impl;
  if (!m.p.bed.enabled) throw ValidationError("bed.roughness: this scenario has no bed (bed.enabled = false)");
  const double oldL = m.s.length;
  m.p.bed.roughness = r;
  m.buildFixedFromBed(r);
  // A new bed may have a different fitted length: stretch x affinely so the periodic order is kept.
  const double scale = m.s.length / oldL;
  for (int i = 0; i < m.s.n; ++i) {
    m.s.X[0][i] = std::min(m.s.X[0][i] * scale, std::nextafter(m.s.length, 0.0));
    m.s.refX[i] *= scale;
  }
  // Lift disks that now overlap the bed (or, after a compression, each other) until no contact is deeper than
  // the state's deepest (the last force pass's), as addFixedDisk does: the change stores no more elastic energy
  // per contact than the pile already holds (issue 3: "moved, never exploded"). A fixed 0.1 max_overlap R_S
  // allowance stored up to 90 J per new contact with the bouncy presets' k_N = 2e5.
  m.resolveOverlaps(m.maxXi);
  m.listValid = false;
  m.rebuildNeighbours(false);
  m.s.balanceSet = 0;  // the state was changed from outside: the energy balance starts again
  m.good = m.s;
  m.energyHistory.clear();
}

void Simulation::Impl::resolveOverlaps(double allowed) {
  // Sequential placement in ascending height: each disk is raised until it overlaps no fixed disk and no
  // already placed (lower) disk by more than `allowed`.
  const int n = s.n;
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return s.Z[0][a] < s.Z[0][b]; });
  const double L = s.length, hL = 0.5 * L;
  // Placed disks binned by x column (each sorted by height) for a cheap search.
  const double cell = 2 * c.rMax + 2 * p.radius;
  // At most 4 n + 16 columns: wider columns only make the search slower, never different (max is exact).
  const int cols = static_cast<int>(clampedFloor(L / cell, 1, 4LL * n + 16));
  std::vector<std::vector<int>> column(static_cast<std::size_t>(cols));
  auto colOf = [&](double x) { return static_cast<int>(clampedFloor(x / L * cols, 0, cols - 1)); };
  // Fixed disks binned too, each into every column a mobile disk it can touch may lie in (reach fixR + rMax,
  // plus a column either side for round-off at the edges): a disk then tests only its own column's fixed
  // disks, and the placed disks of three columns only near its height. Before, every disk tested every fixed
  // disk and every placed disk of three columns: at 1,000,000 disks one obstacle (Shift+click) cost 2 s, all
  // of it here (perf). Only candidates the exact test rejects are skipped, and `need` is a maximum, so the lift
  // is the same to the bit.
  // A placed disk j can push disk i only from |z_i - z_j| < D = r_i + r_j - allowed.
  const auto reachZ = [&](double ri) { return ri + c.rMax + std::max(0.0, -allowed); };
  std::vector<std::vector<int>> fixedColumn(static_cast<std::size_t>(cols));
  const double colWidth = L / cols;
  for (std::size_t k = 0; k < s.fixR.size(); ++k) {
    const double reach = s.fixR[k] + c.rMax;
    const long long span = 2 * static_cast<long long>(std::ceil(reach / colWidth)) + 3;
    const int c0 = colOf(s.fixX[k]);
    if (span >= cols) {
      for (auto& col : fixedColumn) col.push_back(static_cast<int>(k));
      continue;
    }
    const int half = static_cast<int>(span / 2);
    for (int d = -half; d <= half; ++d)
      fixedColumn[static_cast<std::size_t>(((c0 + d) % cols + cols) % cols)].push_back(static_cast<int>(k));
  }
  for (const int i : order) {
    double& zi = s.Z[0][i];
    const double xi = s.X[0][i], ri = c.radius[i];
    const int cx = colOf(xi);
    // Lifted over one disk, a disk may land in another: repeat until it overlaps none. Each pass puts it exactly
    // on top of a different candidate, strictly higher, so there are at most as many passes as candidates
    // (four passes, as before, left disks stacked into one another over a large obstacle).
    // The columns a placed disk that touches this one may lie in: its own and, from three columns, both beside.
    const int nearCount = cols < 3 ? 1 : 3;
    const std::array<int, 3> near{cx, (cx + cols - 1) % cols, (cx + 1) % cols};
    std::size_t candidates = fixedColumn[static_cast<std::size_t>(cx)].size() + 1;
    for (int q = 0; q < nearCount; ++q) candidates += column[static_cast<std::size_t>(near[q])].size();
    for (std::size_t pass = 0; pass < candidates; ++pass) {
      double need = zi;
      auto push = [&](double xj, double zj, double rj) {
        const double D = ri + rj - allowed;
        const double dx = detail::minImage(xi - xj, L, hL);
        if (std::abs(dx) >= D) return;
        const double dz = zi - zj;
        if (dx * dx + dz * dz >= D * D) return;
        need = std::max(need, zj + std::sqrt(D * D - dx * dx));
      };
      for (const int k : fixedColumn[static_cast<std::size_t>(cx)]) push(s.fixX[k], s.fixZ[k], s.fixR[k]);
      for (int q = 0; q < nearCount; ++q) {
        // Only the placed disks within reach in z: the exact test rejects every other one.
        const auto& col = column[static_cast<std::size_t>(near[q])];
        auto j =
            std::lower_bound(col.begin(), col.end(), zi - reachZ(ri), [&](int a, double z) { return s.Z[0][a] < z; });
        for (; j != col.end() && s.Z[0][*j] <= zi + reachZ(ri); ++j) push(s.X[0][*j], s.Z[0][*j], c.radius[*j]);
      }
      if (need <= zi) break;
      zi = need;
    }
    // Each column stays sorted by height: a lifted disk may rise above disks placed after it started lower.
    auto& col = column[static_cast<std::size_t>(cx)];
    col.insert(std::upper_bound(col.begin(), col.end(), zi, [&](double z, int a) { return z < s.Z[0][a]; }), i);
  }
}

void Simulation::setTimeStep(double dt, bool allowUnstable) {
  Impl& m = *m_impl;
  if (!std::isfinite(dt) || dt <= 0 || dt > 10)
    throw ValidationError("dt = " + fmt(dt) + " is out of range: allowed (0, 10] s");
  // dt_max depends on the contacts and the scheme, not on dt: check before touching the state, so a refused
  // change leaves it bit-identical.
  const Stability st = m.stability();
  if (dt > st.dtMax && !allowUnstable)
    throw ValidationError("dt = " + fmt(dt) + " s is above the stability estimate dt_max = " + fmt(st.dtMax) +
                          " s (dt/dt_max = " + fmt(dt / st.dtMax) + "): use dt <= " + fmt(0.9 * st.dtMax) +
                          " s or allow an unstable dt explicitly");
  auto& s = m.s;
  const double old = s.dt;
  m.p.dt = dt;
  m.p.allowUnstableDt = allowUnstable;
  // Nordsieck values scale as dt^k (physics.md §3.1).
  const double q = dt / old;
  double f = 1;
  for (int k = 1; k < 6; ++k) {
    f *= q;
    for (auto& v : s.X[k]) v *= f;
    for (auto& v : s.Z[k]) v *= f;
    if (k < 4)
      for (auto& v : s.W[k]) v *= f;
  }
  s.timeBase = s.time();
  s.stepBase = s.step;
  s.dt = dt;
  m.refreshVelocities();
  m.s.balanceSet = 0;  // the state was changed from outside: the energy balance starts again
  m.good = m.s;
  m.energyHistory.clear();
}

void Simulation::setScheme(Scheme sch) {
  Impl& m = *m_impl;
  if (sch == m.p.scheme) return;
  // Verlet keeps x, v, a in y0..y2: the Gear higher values start again from zero.
  if (sch == Scheme::VelocityVerlet || m.p.scheme == Scheme::VelocityVerlet) {
    for (int k = 3; k < 6; ++k) {
      std::fill(m.s.X[k].begin(), m.s.X[k].end(), 0.0);
      std::fill(m.s.Z[k].begin(), m.s.Z[k].end(), 0.0);
    }
    std::fill(m.s.W[3].begin(), m.s.W[3].end(), 0.0);
  }
  m.p.scheme = sch;
  m.s.balanceSet = 0;
  m.good = m.s;
}

void Simulation::setThreads(int threads) {
  if (threads < 1 || threads > 256)
    throw ValidationError("threads = " + std::to_string(threads) + " is out of range: allowed [1, 256]");
  m_impl->p.threads = threads;
}

void Simulation::setStepProfiling(bool on) { m_impl->profiling = on; }
bool Simulation::stepProfiling() const { return m_impl->profiling; }
StepProfile Simulation::stepProfile() const { return m_impl->profile; }
void Simulation::resetStepProfile() { m_impl->profile = {}; }

void Simulation::setLiveParams(const ContactParams& cp, const ClusterParams& cl, const GuardParams& g,
                               const ProfileParams& pr) {
  SimParams next = m_impl->p;
  next.contact = cp;
  next.cluster = cl;
  next.guard = g;
  next.profile = pr;
  next.validate();
  Impl& m = *m_impl;
  const bool massRule = cp.bedMass != m.p.contact.bedMass;
  // The cluster rows reach lambda (r_i + r_j)/2 + skin as built: a larger reach needs new rows.
  const bool reach = cl.enabled != m.p.cluster.enabled || cl.lambda != m.p.cluster.lambda;
  m.p = next;
  m.s.balanceSet = 0;  // k_N (elastic energy) or the masses may have changed: the balance starts again
  if (massRule) m.initConstants();
  if (reach) m.listValid = false;  // rebuilt at the next step, before the forces and the cluster check
  m.recomputeClusterSummary();
}

// ---------------------------------------------------------------------------------------------------------
// Interaction (the GUI's mouse): external forces and obstacles, between steps

void Simulation::setExternalForce(std::int64_t id, double fx, double fz) {
  Impl& m = *m_impl;
  const int i = m.indexOfId(id);
  if (i < 0)
    throw ValidationError("external force: disk id " + std::to_string(id) + " is unknown: allowed [0, " +
                          std::to_string(m.s.n - 1) + "]");
  if (!std::isfinite(fx) || !std::isfinite(fz))
    throw ValidationError("external force: (" + fmt(fx) + ", " + fmt(fz) + ") N is not finite");
  auto it = std::find_if(m.external.begin(), m.external.end(), [&](const auto& e) { return e.id == id; });
  if (fx == 0 && fz == 0) {
    if (it != m.external.end()) m.external.erase(it);
  } else if (it != m.external.end()) {
    it->fx = fx;
    it->fz = fz;
  } else {
    m.external.push_back({id, i, fx, fz});
  }
  m.s.balanceSet = 0;  // work from outside: the balance starts again once the force is gone
}

void Simulation::clearExternalForces() {
  m_impl->external.clear();
  m_impl->s.balanceSet = 0;
}

DiskState Simulation::disk(std::int64_t id) const {
  const Impl& m = *m_impl;
  const int i = m.indexOfId(id);
  if (i < 0)
    throw ValidationError("disk id " + std::to_string(id) + " is unknown: allowed [0, " + std::to_string(m.s.n - 1) +
                          "]");
  const double invDt = 1.0 / m.s.dt;
  DiskState d;
  d.x = m.s.X[0][i];
  d.z = m.s.Z[0][i];
  d.vx = m.s.X[1][i] * invDt;
  d.vz = m.s.Z[1][i] * invDt;
  d.omega = m.s.W[1][i] * invDt;
  d.radius = m.c.radius[i];
  d.mass = m.c.mass[i];
  return d;
}

void Simulation::Impl::fixedDisksChanged() {
  ++s.bedVersion;
  listValid = false;
  rebuildNeighbours(false);
  s.balanceSet = 0;  // the state was changed from outside: the energy balance starts again
  good = s;
  energyHistory.clear();
}

void Simulation::addFixedDisk(double x, double z, double radius) {
  Impl& m = *m_impl;
  const double R = m.p.radius;
  if (!std::isfinite(x) || !std::isfinite(z))
    throw ValidationError("fixed disk: position (" + fmt(x) + ", " + fmt(z) + ") m is not finite");
  if (!std::isfinite(radius) || radius < 0.01 * R || radius > 100 * R)
    throw ValidationError("fixed disk: radius = " + fmt(radius) + " m is out of range: allowed [0.01 R, 100 R] = [" +
                          fmt(0.01 * R) + ", " + fmt(100 * R) + "] m");
  const double L = m.s.length;
  const double wrapped = std::min(x - L * std::floor(x / L), std::nextafter(L, 0.0));
  m.s.fixX.push_back(wrapped);
  m.s.fixZ.push_back(z);
  m.s.fixR.push_back(radius);
  m.p.obstacles.push_back({wrapped, z, radius});  // part of the scenario: a run built from params() has it
  // Lift the disks it overlaps until they overlap nothing by more than the deepest contact of the state
  // already has (the last force pass's): contacts that exist stay as they are, new ones are no deeper, so the
  // change adds no more elastic energy than the pile holds per contact. (A fixed allowance such as the bed
  // change's 0.1 max_overlap R_S stores 90 J per contact with the bouncy presets' stiff k_N = 2e5: the
  // pillars lesson's pile started 700 J above its energy.)
  m.resolveOverlaps(m.maxXi);
  m.fixedDisksChanged();
}

bool Simulation::removeFixedDiskAt(double x, double z) {
  Impl& m = *m_impl;
  const double L = m.s.length, hL = 0.5 * L;
  for (std::size_t k = m.s.fixR.size(); k-- > static_cast<std::size_t>(m.s.bedCount);) {  // the newest first
    const double dx = detail::minImage(x - m.s.fixX[k], L, hL), dz = z - m.s.fixZ[k];
    if (dx * dx + dz * dz > m.s.fixR[k] * m.s.fixR[k]) continue;
    // The scenario's entry of this disk (the newest equal one; an explicit fixed particle has none).
    auto& obs = m.p.obstacles;
    for (std::size_t o = obs.size(); o-- > 0;) {
      const double ro = obs[o].radius > 0 ? obs[o].radius : m.p.radius;
      const double xo = obs[o].x - L * std::floor(obs[o].x / L);
      if (ro == m.s.fixR[k] && obs[o].z == m.s.fixZ[k] && std::min(xo, std::nextafter(L, 0.0)) == m.s.fixX[k]) {
        obs.erase(obs.begin() + static_cast<std::ptrdiff_t>(o));
        break;
      }
    }
    m.s.fixX.erase(m.s.fixX.begin() + static_cast<std::ptrdiff_t>(k));
    m.s.fixZ.erase(m.s.fixZ.begin() + static_cast<std::ptrdiff_t>(k));
    m.s.fixR.erase(m.s.fixR.begin() + static_cast<std::ptrdiff_t>(k));
    m.fixedDisksChanged();
    return true;
  }
  return false;
}

int Simulation::bedDiskCount() const { return m_impl->s.bedCount; }

// ---------------------------------------------------------------------------------------------------------
// Accessors

const SimParams& Simulation::params() const { return m_impl->p; }
std::int64_t Simulation::stepCount() const { return m_impl->s.step; }
double Simulation::time() const { return m_impl->s.time(); }
double Simulation::length() const { return m_impl->s.length; }
int Simulation::mobileCount() const { return m_impl->s.n; }
std::int64_t Simulation::bedVersion() const { return m_impl->s.bedVersion; }
const ClusterSummary& Simulation::clusters() const { return m_impl->clusters; }
double Simulation::maxOverlapRatio() const { return m_impl->maxXi / m_impl->c.Rs; }
Stability Simulation::stability() const { return m_impl->stability(); }
const std::vector<std::string>& Simulation::warnings() const { return m_impl->warnings; }
std::string Simulation::bedNote() const { return m_impl->s.bedNote; }
int Simulation::contactCount() const { return m_impl->contacts; }

const std::vector<FixedDisk>& Simulation::fixedDisks() const {
  const Impl& m = *m_impl;
  if (m.fixedCacheVersion != m.s.bedVersion || m.fixedCache.size() != m.s.fixR.size()) {
    m.fixedCache.resize(m.s.fixR.size());
    for (std::size_t k = 0; k < m.s.fixR.size(); ++k) m.fixedCache[k] = {m.s.fixX[k], m.s.fixZ[k], m.s.fixR[k]};
    m.fixedCacheVersion = m.s.bedVersion;
  }
  return m.fixedCache;
}

bool Simulation::bodiesByRule() const {
  const Impl& m = *m_impl;
  for (int i = 0; i < m.s.n; ++i) {
    const detail::Body b = m.ruleBody(m.c.radius[i]);
    if (b.mass != m.c.mass[i] || b.invInertia != m.c.invInertia[i]) return false;
  }
  return true;
}

Energies Simulation::energies() const { return m_impl->energies(); }

Energies Simulation::Impl::energies() const {
  const Impl& m = *this;
  Energies e;
  const double invDt = 1.0 / s.dt;
  const double sa = std::sin(m.p.angle), ca = std::cos(m.p.angle);
  for (int i = 0; i < s.n; ++i) {
    const double vxi = s.X[1][i] * invDt, vzi = s.Z[1][i] * invDt, w = s.W[1][i] * invDt;
    const double mi = m.c.mass[i];
    e.translational += 0.5 * mi * (vxi * vxi + vzi * vzi);
    e.px += mi * vxi;
    e.pz += mi * vzi;
    e.meanVx += vxi;
    if (m.c.invInertia[i] > 0) e.rotational += 0.5 * w * w / m.c.invInertia[i];  // 0: fixed_rotation, w = 0
    const double xu = s.X[0][i] + s.wraps[i] * s.length;
    e.potential += mi * m.p.gravity * (s.Z[0][i] * ca + xu * sa);
  }
  // Elastic energy of the contacts, 2/5 k_N xi^2.5 (physics.md §4.7), from the contact law's own overlap and
  // potential (contact_law.hpp).
  const double L = s.length, hL = 0.5 * L, k = m.p.contact.kN;
  auto add = [&](double dx, double dz, double rs) {
    const detail::Overlap ov = detail::overlapOf(dx * dx + dz * dz, rs);
    if (ov.touch) e.elastic += detail::elasticEnergy(k, ov.xi);
  };
  if (m.listValid) {
    for (int i = 0; i < s.n; ++i) {
      for (auto q = m.nbMobile.start[i]; q < m.nbMobile.start[i + 1]; ++q) {
        const auto j = m.nbMobile.items[q];
        add(detail::minImage(s.X[0][i] - s.X[0][j], L, hL), s.Z[0][i] - s.Z[0][j], m.c.radius[i] + m.c.radius[j]);
      }
      for (auto q = m.nbFixed.start[i]; q < m.nbFixed.start[i + 1]; ++q) {
        const auto j = m.nbFixed.items[q];
        add(detail::minImage(s.X[0][i] - s.fixX[j], L, hL), s.Z[0][i] - s.fixZ[j], m.c.radius[i] + s.fixR[j]);
      }
      for (const auto j : m.bigFixed)
        add(detail::minImage(s.X[0][i] - s.fixX[j], L, hL), s.Z[0][i] - s.fixZ[j], m.c.radius[i] + s.fixR[j]);
    }
  }
  // Walls: the same potential of the overlap along the wall's normal (contact_law.hpp, wallGeometry).
  for (const WallParams& w : m.p.walls)
    for (int i = 0; i < s.n; ++i) {
      const double xi = m.c.radius[i] - w.normal * (s.Z[0][i] - w.z);
      if (xi > 0) e.elastic += detail::elasticEnergy(k, xi);
    }
  e.dissipated = s.dissipated;
  if (s.n > 0) e.meanVx /= s.n;
  return e;
}

void Simulation::particles(ParticleData& out) const {
  const auto& s = m_impl->s;
  const auto n = static_cast<std::size_t>(s.n);
  const double invDt = 1.0 / s.dt;
  const auto& rad = m_impl->c.radius;
  const auto& mass = m_impl->c.mass;
  const auto& invI = m_impl->c.invInertia;
  for (auto* v : {&out.x, &out.z, &out.vx, &out.vz, &out.omega, &out.phi, &out.radius, &out.mass, &out.inertia})
    v->resize(n);
  out.id.resize(n);
  // In user order: the disk at engine index i goes to entry ids[i] (reorder.cpp), so callers never see the
  // engine's internal order.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t u = s.ids[i];
    out.x[u] = s.X[0][i];
    out.z[u] = s.Z[0][i];
    out.vx[u] = s.X[1][i] * invDt;
    out.vz[u] = s.Z[1][i] * invDt;
    out.omega[u] = s.W[1][i] * invDt;
    out.phi[u] = s.W[0][i];
    out.radius[u] = rad[i];
    out.mass[u] = mass[i];
    out.inertia[u] = invI[i] > 0 ? 1.0 / invI[i] : std::numeric_limits<double>::infinity();
    out.id[u] = static_cast<std::int64_t>(u);
  }
}

ParticleData Simulation::particles() const {
  ParticleData d;
  particles(d);
  return d;
}

}  // namespace gran
