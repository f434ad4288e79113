// SPDX-License-Identifier: MIT
// The complete dynamic state as bytes, for checkpoints: a restored run continues bit-for-bit because the
// neighbour rows are rebuilt from the stored reference positions (same pairs, same order, same sums).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "gran/core/scenario.hpp"
#include "state.hpp"

namespace gran {
namespace {

// Version 2: the wrap counters are 64-bit (issue 11: a 32-bit counter could overflow) and the energy balance's
// reference is stored. Version 3: every disk's mass and inverse moment of inertia follow its radius (scenario
// version 2 gives them per disk). Versions 1 and 2 are still read; their disks get the scenario's rules, as
// when they were written.
constexpr std::uint32_t kStateVersion = 3;

class Writer {
public:
  std::vector<unsigned char> out;
  template <class T>
  void pod(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    if (v.empty()) return;
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    out.insert(out.end(), p, p + v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
  /// The hash's layout (stateHash): the version-1 layout, so hashes taken before the format change still
  /// compare; wrap counters as 32 bits (a hash may lose bits), no balance reference (a guard setting).
  bool hashLayout = false;
  void wraps(std::vector<std::int64_t>& w) {
    if (!hashLayout) return vec(w);
    std::vector<std::int32_t> w32(w.begin(), w.end());
    vec(w32);
  }
  template <class S>
  void balance(S& s) {
    if (hashLayout) return;
    pod(s.balanceRef);
    pod(s.balancePot);
    pod(s.balanceKin);
    pod(s.balanceW);
    pod(s.balanceSet);
  }
};

class Reader {
public:
  Reader(const std::vector<unsigned char>& b) : m_b(b) {}
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(&v, m_b.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v, std::uint64_t expect = ~0ULL) {
    std::uint64_t n;
    pod(n);
    if (expect != ~0ULL && n != expect) throw std::runtime_error("state: array length mismatch");
    if (n > (m_b.size() - m_pos) / sizeof(T)) throw std::runtime_error("state: truncated array");
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), m_b.data() + m_pos, n * sizeof(T));  // data() may be null when empty
    m_pos += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n;
    pod(n);
    need(n);
    s.assign(reinterpret_cast<const char*>(m_b.data() + m_pos), n);
    m_pos += n;
  }
  bool done() const { return m_pos == m_b.size(); }
  /// Version 1 stored the wrap counters as 32-bit integers.
  bool legacyWraps = false;
  /// Version 1 had no energy balance reference: it is taken again at the first guard check.
  template <class S>
  void balance(S& s) {
    if (legacyWraps) {
      s.balanceSet = 0;
      return;
    }
    pod(s.balanceRef);
    pod(s.balancePot);
    pod(s.balanceKin);
    pod(s.balanceW);
    pod(s.balanceSet);
  }
  void wraps(std::vector<std::int64_t>& w) {
    if (!legacyWraps) return vec(w);
    std::vector<std::int32_t> w32;
    vec(w32);
    w.assign(w32.begin(), w32.end());
  }

private:
  void need(std::uint64_t n) {
    if (n > m_b.size() - m_pos) throw std::runtime_error("state: truncated");
  }
  const std::vector<unsigned char>& m_b;
  std::size_t m_pos = 0;
};

// `angle` is the parameters' angle (held once, in SimParams), stored here too so the checkpoint keeps its
// exact bits (the scenario JSON holds it in degrees) and the byte layout of earlier checkpoints.
template <class IO, class S>
void dynamic(IO& io, S& s, double& angle) {
  io.pod(s.n);
  for (auto& a : s.X) io.vec(a);
  for (auto& a : s.Z) io.vec(a);
  for (auto& a : s.W) io.vec(a);
  io.wraps(s.wraps);
  io.vec(s.refX);
  io.vec(s.refZ);
  io.vec(s.timers);
  io.vec(s.fixX);
  io.vec(s.fixZ);
  io.vec(s.fixR);
  io.pod(s.bedCount);
  io.pod(s.length);
  io.str(s.bedNote);
  io.pod(s.roughness);
  io.pod(s.bedVersion);
  io.pod(s.step);
  io.pod(s.stepBase);
  io.pod(s.timeBase);
  io.pod(s.dt);
  io.pod(angle);
  io.pod(s.dissipated);
  io.pod(s.lastClusterCheck);
  io.pod(s.guardTime);
  io.pod(s.guardEnergy);
  io.balance(s);
}

std::string rngText(const std::mt19937_64& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

}  // namespace

std::vector<unsigned char> Simulation::serialize() const {
  const Impl& m = *m_impl;
  Writer w;
  w.pod(kStateVersion);
  // The explicit initial particles are not needed to continue (the dynamic state holds every disk) and would
  // double a large checkpoint: the restored run's params() have an empty `particles` list.
  SimParams header = m.p;
  header.particles.clear();
  header.n = m.s.n > 0 ? m.s.n : header.n;
  w.str(scenarioToJson(header, -1));
  auto s = m.s;  // dynamic() takes mutable references for both directions
  double angle = m.p.angle;
  dynamic(w, s, angle);
  w.str(rngText(m.s.rng));
  w.vec(m.c.radius);
  w.vec(m.c.mass);
  w.vec(m.c.invInertia);
  w.vec(m.energyHistory);
  return w.out;
}

Simulation Simulation::deserialize(const std::vector<unsigned char>& bytes) {
  Reader r(bytes);
  std::uint32_t version;
  r.pod(version);
  if (version < 1 || version > kStateVersion)
    throw std::runtime_error("state: format version " + std::to_string(version) + " is not supported (expected 1 to " +
                             std::to_string(kStateVersion) + ")");
  r.legacyWraps = version == 1;
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  std::string json;
  r.str(json);
  try {
    m.p = parseScenario(json);
    m.p.validate();
  } catch (const ValidationError& e) {
    throw ValidationError(std::string("header: ") + e.what());
  }
  auto& s = m.s;
  double angle = 0;
  dynamic(r, s, angle);
  m.p.angle = angle;  // exact, where the JSON's degrees may differ in the last bit
  m.p.validate();
  std::string rng;
  r.str(rng);
  std::istringstream is(rng);
  is >> s.rng;
  if (!is) throw std::runtime_error("state: bad random-number state");
  r.vec(m.c.radius);
  const bool bodies = version >= 3;
  if (bodies) {
    r.vec(m.c.mass);
    r.vec(m.c.invInertia);
  }
  r.vec(m.energyHistory);
  if (!r.done()) throw std::runtime_error("state: trailing bytes");
  const auto n = static_cast<std::uint64_t>(std::max(s.n, 0));
  // Every decoded value is checked before it is used (issue 11, class 2): the constants below divide by the
  // radii, the grid bins the positions, and the step trusts the counters.
  if (m.c.radius.size() == n)
    for (std::size_t i = 0; i < n; ++i)
      m.c.rMax = std::max(m.c.rMax, std::isfinite(m.c.radius[i]) ? m.c.radius[i] : 0.0);
  m.validateRestored();
  if (!bodies) {
    m.ruleBodies();
  } else {
    if (m.c.mass.size() != n || m.c.invInertia.size() != n)
      throw ValidationError(
          "state field 'mass': the per-disk masses and inertias do not hold n = " + std::to_string(n) + " values");
    for (std::size_t i = 0; i < n; ++i) {
      if (!(m.c.mass[i] >= 1e-9 && m.c.mass[i] <= 1e9))
        throw ValidationError("state field 'mass[" + std::to_string(i) + "]': is outside [1e-9, 1e9] kg");
      if (!(m.c.invInertia[i] >= 0 && std::isfinite(m.c.invInertia[i])))
        throw ValidationError("state field 'inverse_inertia[" + std::to_string(i) +
                              "]': is not a finite number >= 0 (0: fixed_rotation)");
    }
  }
  m.vx.assign(n, 0.0);
  m.vz.assign(n, 0.0);
  m.om.assign(n, 0.0);
  m.fx.assign(n, 0.0);
  m.fz.assign(n, 0.0);
  m.tq.assign(n, 0.0);
  m.initConstants();
  // The same checks as a new scenario: no coincident or too deep overlaps (with 10 % slack: the state after
  // the last corrector may lie slightly beyond the overlap its last force evaluation passed), and a stable dt.
  const auto ov = m.deepestOverlap();
  if (ov.coincident || ov.ratio > 1.1 * m.p.guard.maxOverlap)
    throw ValidationError("state: " + m.overlapMessage(ov, "mobile disk", "fixed disk"));
  m.rebuildNeighbours(true);
  // The a-priori limit of a dense pile, as for a new scenario; the limit of the current contacts may dip
  // below dt for a moment in a stable run, and the guard watches that.
  Stability st = m.stability();
  st.dtMax = st.dtMaxPacking;
  st.ratio = s.dt / st.dtMax;
  if (st.ratio > 1.0 && !m.p.allowUnstableDt)
    throw ValidationError("state: " + unstableDtMessage(st, m.p, s.dt) +
                          ", and the header does not set allow_unstable_dt");
  m.refreshVelocities();
  m.recomputeClusterSummary();
  m.good = s;
  return Simulation(std::move(impl));
}

std::uint64_t Simulation::stateHash() const {
  const Impl& m = *m_impl;
  Writer w;
  w.hashLayout = true;
  auto s = m.s;
  double angle = m.p.angle;
  dynamic(w, s, angle);
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  for (const unsigned char b : w.out) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace gran
