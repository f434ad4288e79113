// SPDX-License-Identifier: MIT
// The mouse drag's spring (the Box2D testbed's mouse joint): a damped spring from the picked disk to the
// pointer, applied as an external force (gran::Simulation::setExternalForce). Its stiffness and damping are
// scaled to the disk's mass, so every disk follows the pointer with the same frequency and damping ratio:
// k = m w^2, c = 2 zeta m w. w is a few times the chute's own time scale sqrt(R/g) and is capped so that the
// spring is resolved by the time step (w dt <= 0.05); the force is renewed every `every` steps, few enough
// that the force held in between moves the disk by a small part of a spring period (w every dt <= 0.02).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ui {

struct DragSpring {
  double omega = 0;   ///< angular frequency [rad/s]
  double zeta = 0.7;  ///< damping ratio [-] (Box2D's default)
  double mass = 0;    ///< the dragged disk's mass [kg]
  /// The spring's pull is capped at this [N]: 100 m g. Against the damping that lets a disk follow the pointer
  /// at up to 100 g / (2 zeta w), about 4 R/s, and it presses a disk into a pile no deeper than k_N xi^1.5 =
  /// 100 m g allows (0.23 R with the paper's constants, far below the guard's R_S).
  double maxForce = 0;
  std::int64_t every = 1;  ///< steps between renewals of the force

  /// For a disk of `mass` in a run with nominal radius R [m], gravity g [m/s^2] and time step dt [s].
  static DragSpring make(double mass, double R, double g, double dt) {
    DragSpring s;
    const double T = std::sqrt(R / std::max(g, 1e-12 * R));  // the chute's time scale (g = 0: very long)
    s.omega = std::min(4.0 * M_PI / std::max(T, 1e-300), 0.05 / dt);
    s.mass = mass;
    s.maxForce = 100.0 * mass * std::max(g, 1.0 * R / (T * T));
    s.every = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(0.02 / (s.omega * dt))));
    return s;
  }
  /// The force [N] on a disk displaced by (dx, dz) = target - position [m] and moving at (vx, vz) [m/s]:
  /// the spring's pull, capped at maxForce, plus the damping, not capped (a capped damping cannot brake a disk
  /// that a long pull has made fast: it overshot the pointer by many radii). The damping is stable as held
  /// between renewals: 2 zeta w every dt <= 0.03.
  void force(double dx, double dz, double vx, double vz, double& fx, double& fz) const {
    const double k = mass * omega * omega, c = 2.0 * zeta * mass * omega;
    fx = k * dx;
    fz = k * dz;
    const double f = std::hypot(fx, fz);
    if (f > maxForce) {
      fx *= maxForce / f;
      fz *= maxForce / f;
    }
    fx -= c * vx;
    fz -= c * vz;
  }
};

}  // namespace ui
