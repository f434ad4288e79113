// SPDX-License-Identifier: MIT
// Restitution of the damped Hertz contact (physics.md §4 case 5), and its inverse.
#include "gran/core/restitution.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

namespace gran {
namespace {

struct State {
  double xi, v;  // overlap [m], d xi / dt [m/s]
};

}  // namespace

double hertzRestitution(double kN, double mRed, double gammaN, double v, bool clamp) {
  if (!(v > 0) || !(kN > 0) || !(mRed > 0) || !(gammaN >= 0)) return std::nan("");
  const double a = kN / mRed;
  // physics.md §2.2: elastic contact time t_c = 3.2181 (m/k)^0.4 v^-0.2 sets the step.
  const double tc = 3.2181 * std::pow(mRed / kN, 0.4) * std::pow(v, -0.2);
  const double h = tc / 4000.0;
  auto accel = [&](const State& s) {
    const double x = std::max(s.xi, 0.0);
    // m xi'' = -F_N with F_N = k xi^1.5 + gamma_N M_eff xi' (dxi/dt = -v_n).
    double f = a * x * std::sqrt(x) + gammaN * s.v;
    if (clamp) f = std::max(f, 0.0);
    return -f;
  };
  State s{0.0, v};
  const long maxSteps = 50L * 4000L;
  for (long i = 0; i < maxSteps; ++i) {
    const State k1{s.v, accel(s)};
    const State s2{s.xi + 0.5 * h * k1.xi, s.v + 0.5 * h * k1.v};
    const State k2{s2.v, accel(s2)};
    const State s3{s.xi + 0.5 * h * k2.xi, s.v + 0.5 * h * k2.v};
    const State k3{s3.v, accel(s3)};
    const State s4{s.xi + h * k3.xi, s.v + h * k3.v};
    const State k4{s4.v, accel(s4)};
    const State next{s.xi + h / 6 * (k1.xi + 2 * k2.xi + 2 * k3.xi + k4.xi),
                     s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
    if (i > 0 && next.xi <= 0) {
      // The contact ends between the two steps: interpolate the exit speed linearly in xi.
      const double f = s.xi / (s.xi - next.xi);
      return std::abs(s.v + f * (next.v - s.v)) / v;
    }
    s = next;
  }
  return 0.0;  // still in contact: overdamped, no rebound
}

double gammaNForRestitution(double e, double kN, double mRed, double v, bool clamp) {
  if (!(e > 0 && e < 1)) {
    std::ostringstream os;
    os << "contact.restitution = " << e << " is out of range: allowed (0, 1)";
    throw ValidationError(os.str());
  }
  // Scale: the weak-damping limit 1 - e = 1.6352 gamma xi_max / v (physics.md §4 case 5).
  const double xiMax = std::pow(1.25 * mRed * v * v / kN, 0.4);
  double lo = 0, hi = v / xiMax;
  for (int i = 0; i < 80 && hertzRestitution(kN, mRed, hi, v, clamp) > e; ++i) {
    lo = hi;
    hi *= 2;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-10 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (hertzRestitution(kN, mRed, mid, v, clamp) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double restitutionSpeed(const SimParams& p) {
  return p.contact.restitutionSpeed > 0 ? p.contact.restitutionSpeed : std::sqrt(p.gravity * p.radius);
}

double restitutionOf(const SimParams& p) {
  // Memoised: every scenario, manifest and provenance block quotes the restitution, and for an overdamped
  // contact (the paper's, physics.md §2.2) each evaluation integrates all 50 contact times (~4 ms), which
  // made up most of a short run's start-up CPU. The key is every input, so the value is the same bits.
  using Key = std::tuple<double, double, double, double, bool>;
  static std::mutex mutex;
  static std::map<Key, double> cache;
  const Key key{p.contact.kN, 0.5 * p.mass, p.contact.gammaN, restitutionSpeed(p), p.contact.clampNormal};
  if (!std::isfinite(std::get<0>(key) + std::get<1>(key) + std::get<2>(key) + std::get<3>(key)))
    return std::apply(hertzRestitution, key);  // NaN would break the map's ordering
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const double e = std::apply(hertzRestitution, key);
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 256) cache.clear();  // bounded: a sweep or a GUI session sees many parameter sets
  cache.emplace(key, e);
  return e;
}

void applyRestitution(SimParams& p) {
  if (!std::isfinite(p.contact.restitution)) return;
  if (!(restitutionSpeed(p) > 0))
    throw ValidationError(
        "contact.restitution_speed: needed (> 0 m/s) when gravity is 0, since the default "
        "reference speed sqrt(g R) is then 0");
  if (!(p.contact.kN > 0)) throw ValidationError("contact.restitution: needs contact.k_n > 0");
  p.contact.gammaN = gammaNForRestitution(p.contact.restitution, p.contact.kN, 0.5 * p.mass, restitutionSpeed(p),
                                          p.contact.clampNormal);
}

}  // namespace gran
