// SPDX-License-Identifier: MIT
// Checks of a state before it runs (issue 11): the exact deepest overlap of the current positions (a new
// scenario or a restored checkpoint must not start beyond the guard, or with coincident centres whose
// contact normal is 0/0), and every field of a restored checkpoint (finite, in range, consistent with its
// header). A checksum only proves the bytes are the ones written, not that they describe a state.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cell_grid.hpp"
#include "state.hpp"

namespace gran {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

[[noreturn]] void badField(const std::string& field, const std::string& why) {
  throw ValidationError("state field '" + field + "': " + why);
}

template <class V>
void allFinite(const V& v, const std::string& field) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) badField(field + "[" + std::to_string(i) + "]", "is not a finite number");
}

}  // namespace

Simulation::Impl::Overlap Simulation::Impl::deepestOverlap() const {
  Overlap worst;
  const int n = s.n;
  const double L = s.length, hL = 0.5 * L;
  // Mobile disks and the small fixed disks in one grid of cell 2 r_max (no skin: current positions only);
  // fixed disks larger than that are tested against every mobile disk.
  std::vector<double> x(s.X[0].begin(), s.X[0].end()), z(s.Z[0].begin(), s.Z[0].end()), r(c.radius);
  std::vector<int> fixedOf;
  std::vector<std::size_t> big;
  double rMax = c.rMax;
  for (std::size_t k = 0; k < s.fixR.size(); ++k) {
    if (s.fixR[k] > 2.0 * c.rMax) {
      big.push_back(k);
      continue;
    }
    x.push_back(s.fixX[k]);
    z.push_back(s.fixZ[k]);
    r.push_back(s.fixR[k]);
    fixedOf.push_back(static_cast<int>(k));
    rMax = std::max(rMax, s.fixR[k]);
  }
  auto test = [&](int i, double dx, double dz, double rs, int j, bool jFixed) {
    const double d2 = dx * dx + dz * dz;
    if (!(d2 < rs * rs)) return;
    const double d = std::sqrt(d2);
    const bool same = d <= 1e-12 * rs;
    const double ratio = (rs - d) / c.Rs;
    if ((same && !worst.coincident) || (same == worst.coincident && ratio > worst.ratio)) {
      worst = {ratio, i, j, jFixed, same};
    }
  };
  detail::CellGrid cells;
  cells.build(x.data(), z.data(), x.size(), L, 2.0 * rMax);
  const auto un = static_cast<std::uint32_t>(n);
  cells.forEachCandidate([&](std::uint32_t a, std::uint32_t b) {
    if (a >= un && b >= un) return;
    if (a > b) std::swap(a, b);
    const bool fixedB = b >= un;
    test(static_cast<int>(a), detail::minImage(x[a] - x[b], L, hL), z[a] - z[b], r[a] + r[b],
         fixedB ? fixedOf[b - un] : static_cast<int>(b), fixedB);
  });
  for (const std::size_t k : big)
    for (int i = 0; i < n; ++i)
      test(i, detail::minImage(x[i] - s.fixX[k], L, hL), z[i] - s.fixZ[k], c.radius[i] + s.fixR[k], static_cast<int>(k),
           true);
  for (std::size_t k = 0; k < p.walls.size(); ++k)
    for (int i = 0; i < n; ++i) {
      const double xi = c.radius[i] - p.walls[k].normal * (z[i] - p.walls[k].z);
      if (xi > 0 && !worst.coincident && xi / c.Rs > worst.ratio)
        worst = {xi / c.Rs, i, static_cast<int>(k), false, false, true};
    }
  return worst;
}

std::string Simulation::Impl::overlapMessage(const Overlap& o, const std::string& mobileName,
                                             const std::string& fixedName) const {
  std::ostringstream os;
  const std::string a = mobileName + "[" + std::to_string(o.i) + "]";
  const std::string b = (o.jWall    ? std::string("walls")
                         : o.jFixed ? fixedName
                                    : mobileName) +
                        "[" + std::to_string(o.j) + "]";
  if (o.coincident) {
    os << a << " and " << b << " have the same centre (x = " << num(s.X[0][o.i]) << " m, z = " << num(s.Z[0][o.i])
       << " m): their contact direction is undefined; move one of them";
  } else {
    os << a << " and " << b << " overlap by " << num(o.ratio)
       << " R_S, more than guard.max_overlap = " << num(p.guard.maxOverlap)
       << " R_S: the first step would stop as a blow-up; move them apart or raise "
       << "guard.max_overlap";
  }
  return os.str();
}

std::string unstableDtMessage(const Stability& st, const SimParams& p, double dt) {
  std::ostringstream os;
  os << "dt = " << dt << " s is above the stability estimate dt_max = " << num(st.dtMax) << " s of the "
     << toString(p.scheme) << " scheme (dt/dt_max = " << num(st.ratio) << "; physics.md §2.4)";
  return os.str();
}

void Simulation::Impl::validateRestored() const {
  const auto n = static_cast<std::size_t>(s.n);
  if (s.n < 1) badField("n", "a state needs at least one mobile disk, it has " + std::to_string(s.n));
  if (p.n != s.n)
    badField("n", "the header says n = " + std::to_string(p.n) + " but the state holds " + std::to_string(s.n) +
                      " mobile disks");
  bool sizes = c.radius.size() == n && s.wraps.size() == n && s.refX.size() == n && s.refZ.size() == n &&
               s.fixX.size() == s.fixR.size() && s.fixZ.size() == s.fixR.size();
  for (auto& a : s.X) sizes = sizes && a.size() == n;
  for (auto& a : s.Z) sizes = sizes && a.size() == n;
  for (auto& a : s.W) sizes = sizes && a.size() == n;
  if (!sizes) badField("arrays", "the per-disk arrays do not all hold n = " + std::to_string(n) + " values");
  // Numbers that must equal the header's (a live change sets both).
  if (!(std::isfinite(s.dt) && s.dt > 0)) badField("dt", "is not a positive finite number");
  if (s.dt != p.dt)
    badField("dt", "the state's dt = " + num(s.dt) + " s differs from the header's " + num(p.dt) + " s");
  if (!(s.roughness >= 0 && s.roughness <= 1)) badField("roughness", "is outside [0, 1]");
  if (p.bed.enabled && s.roughness != p.bed.roughness)
    badField("roughness",
             "the state's bed roughness " + num(s.roughness) + " differs from the header's " + num(p.bed.roughness));
  // Geometry.
  const double minL = 2.0 * (2.0 * c.rMax + p.skin * p.radius);
  if (!(std::isfinite(s.length) && s.length >= minL && s.length <= 2e9))
    badField("length", "L = " + num(s.length) + " m is outside [2 (2 r_max + skin), 2e9] = [" + num(minL) + ", 2e9] m");
  for (std::size_t i = 0; i < n; ++i)
    if (!(c.radius[i] >= 0.01 * p.radius && c.radius[i] <= 100 * p.radius))
      badField("radius[" + std::to_string(i) + "]",
               "r = " + num(c.radius[i]) + " m is outside [0.01 R, 100 R] with R = " + num(p.radius) + " m");
  if (s.bedCount < 0 || static_cast<std::size_t>(s.bedCount) > s.fixR.size())
    badField("bed_count", std::to_string(s.bedCount) + " is outside [0, " + std::to_string(s.fixR.size()) +
                              "] (the number of fixed disks)");
  if (!p.bed.enabled && s.bedCount != 0) badField("bed_count", "the header has no bed but the state counts bed disks");
  const double Rs = p.bed.radiusRatio * p.radius;
  for (std::size_t k = 0; k < s.fixR.size(); ++k) {
    const std::string f = "fixed[" + std::to_string(k) + "]";
    if (!(std::isfinite(s.fixX[k]) && s.fixX[k] >= 0 && s.fixX[k] <= s.length))
      badField(f + ".x", "x = " + num(s.fixX[k]) + " m is outside the chute [0, L]");
    if (!(std::abs(s.fixZ[k]) <= 1e12)) badField(f + ".z", "is not a finite number within +-1e12 m");
    if (static_cast<int>(k) < s.bedCount ? s.fixR[k] != Rs : !(s.fixR[k] >= 0.01 * p.radius && s.fixR[k] <= 1e12))
      badField(f + ".radius", "r = " + num(s.fixR[k]) + " m is not " +
                                  (static_cast<int>(k) < s.bedCount ? "the bed radius R_S = " + num(Rs) + " m"
                                                                    : "within [0.01 R, 1e12 m]"));
  }
  // Positions, derivatives, speeds.
  for (int k = 0; k < 6; ++k) {
    allFinite(s.X[k], "x" + std::to_string(k));
    allFinite(s.Z[k], "z" + std::to_string(k));
    if (k < 4) allFinite(s.W[k], "phi" + std::to_string(k));
  }
  allFinite(s.refX, "ref_x");
  allFinite(s.refZ, "ref_z");
  const double maxStep = p.guard.maxOverlap * Rs;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.X[0][i] >= 0 && s.X[0][i] <= s.length))
      badField("x0[" + std::to_string(i) + "]", "x = " + num(s.X[0][i]) + " m is outside the chute [0, L]");
    if (!(std::abs(s.Z[0][i]) <= 1e15)) badField("z0[" + std::to_string(i) + "]", "is beyond +-1e15 m");
    if (std::hypot(s.X[1][i], s.Z[1][i]) > maxStep)
      badField("x1[" + std::to_string(i) + "]", "the disk moves " + num(std::hypot(s.X[1][i], s.Z[1][i])) +
                                                    " m per step, more than guard.max_overlap R_S = " + num(maxStep) +
                                                    " m");
    if (!(std::abs(static_cast<double>(s.wraps[i])) < 4e18))
      badField("wraps[" + std::to_string(i) + "]", "out of range");
  }
  // Counters and times.
  if (s.step < 0) badField("step", "is negative");
  if (s.stepBase < 0 || s.stepBase > s.step) badField("step_base", "is outside [0, step]");
  if (!(std::isfinite(s.timeBase) && s.timeBase >= 0)) badField("time_base", "is not a finite time >= 0");
  const double t = s.time();
  if (!std::isfinite(t)) badField("time", "is not finite");
  if (!std::isfinite(s.dissipated)) badField("dissipated", "is not finite");
  if (s.lastClusterCheck < -1 || s.lastClusterCheck > s.step) badField("last_cluster_check", "is outside [-1, step]");
  if (!(std::isfinite(s.guardTime) && s.guardTime <= t * (1 + 1e-12) + 1e-12))
    badField("guard_time", "is not a finite time <= the state's time");
  if (!(std::isfinite(s.guardEnergy) && s.guardEnergy >= 0)) badField("guard_energy", "is not a finite energy >= 0");
  if (s.bedVersion < 0) badField("bed_version", "is negative");
  if (s.balanceSet != 0 && !(std::isfinite(s.balanceRef) && std::isfinite(s.balancePot) &&
                             std::isfinite(s.balanceKin) && s.balanceKin >= 0 && std::isfinite(s.balanceW)))
    badField("energy_balance", "the reference energies are not finite");
  for (std::size_t k = 0; k < s.timers.size(); ++k) {
    const auto& tm = s.timers[k];
    const auto i = tm.key >> 32, j = tm.key & 0xffffffffu;
    if (!(i < j && j < n) || (k > 0 && tm.key <= s.timers[k - 1].key) ||
        !(std::isfinite(tm.since) && tm.since <= t * (1 + 1e-12) + 1e-12))
      badField("pair_timer[" + std::to_string(k) + "]",
               "not a pair i < j < n in ascending order with a start time <= t");
  }
  for (std::size_t k = 0; k < energyHistory.size(); ++k)
    if (!std::isfinite(energyHistory[k][0]) || !std::isfinite(energyHistory[k][1]))
      badField("energy_history[" + std::to_string(k) + "]", "is not finite");
}

}  // namespace gran
