// SPDX-License-Identifier: MIT
// What the two halves of chute.Simulation's binding share: py_simulation.cpp (construction, stepping, live
// changes) and py_simulation_views.cpp (state arrays, observables, files).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "gran/core/params.hpp"
#include "py_convert.hpp"
#include "py_simulation.hpp"

namespace chutepy {

using Sim = PySimulation;

inline constexpr double kDeg = M_PI / 180.0;

inline std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

/// A whole number of steps for a simulated time, as the CLI's --time (runner.cpp: llround(T / dt)).
inline std::int64_t stepsFor(double seconds, double dt, const char* field) {
  if (!std::isfinite(seconds) || seconds < 0 || seconds > 1e9)
    throw gran::ValidationError(std::string(field) + " = " + num(seconds) + " is out of range: allowed [0, 1e9] s");
  return static_cast<std::int64_t>(std::llround(seconds / dt));
}

/// as_frame=None means "a DataFrame when pandas is installed".
inline bool wantFrame(const py::object& asFrame) {
  return asFrame.is_none() ? pandasAvailable() : asFrame.cast<bool>();
}

/// A read-only accessor of the engine's simulation, run with the state lock held.
template <class F>
auto locked(F f) {
  return [f](const Sim& s) {
    Sim::Lock l(s);
    return f(s.sim());
  };
}

/// Binds the read-only half of chute.Simulation (py_simulation_views.cpp).
void bindSimulationViews(py::class_<PySimulation>& c);

}  // namespace chutepy
