// SPDX-License-Identifier: MIT
// chute.Simulation (docs/PYTHON.md): construction, stepping, state arrays, live changes, observables, files.
#include "py_simulation.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <thread>

#include "gran/core/observe.hpp"
#include "gran/core/profiles.hpp"
#include "gran/core/scenario.hpp"
#include "gran/io/io.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/presets.hpp"
#include "gran/io/trajectory.hpp"
#include "py_convert.hpp"

namespace chutepy {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

gran::Scheme parseScheme(const std::string& s) {
  if (s == "gear6") return gran::Scheme::Gear6;
  if (s == "gear6-pec2") return gran::Scheme::Gear6PEC2;
  if (s == "verlet") return gran::Scheme::VelocityVerlet;
  throw gran::ValidationError("scheme = '" + s + "' is not one of gear6, gear6-pec2, verlet");
}

/// A whole number of steps for a simulated time, as the CLI's --time (runner.cpp: llround(T / dt)).
std::int64_t stepsFor(double seconds, double dt, const char* field) {
  if (!std::isfinite(seconds) || seconds < 0 || seconds > 1e9)
    throw gran::ValidationError(std::string(field) + " = " + num(seconds) + " is out of range: allowed [0, 1e9] s");
  return static_cast<std::int64_t>(std::llround(seconds / dt));
}

gran::SimParams withOverrides(const gran::SimParams& base, const py::dict& overrides) {
  if (overrides.empty()) return base;
  return gran::parseScenario(jsonDumps(overrides), base);
}

std::unique_ptr<PySimulation> make(const gran::SimParams& p, std::string name) {
  p.validate();
  // Building the bed and the lattice touches no Python object.
  py::gil_scoped_release release;
  return std::make_unique<PySimulation>(gran::Simulation(p), std::move(name));
}

/// The particle order of the engine is its identity order today (ParticleData::id == index); the arrays are
/// returned by id so they stay comparable over time even if the engine ever reorders its storage.
std::vector<std::size_t> idOrder(const gran::ParticleData& d) {
  std::vector<std::size_t> o(d.id.size());
  std::iota(o.begin(), o.end(), std::size_t{0});
  bool identity = true;
  for (std::size_t i = 0; i < o.size() && identity; ++i) identity = d.id[i] == static_cast<std::int64_t>(i);
  if (!identity) std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return d.id[a] < d.id[b]; });
  return o;
}

std::vector<double> permuted(const std::vector<double>& v, const std::vector<std::size_t>& o) {
  std::vector<double> out(o.size());
  for (std::size_t i = 0; i < o.size(); ++i) out[i] = v[o[i]];
  return out;
}

py::array_t<std::int64_t> idsArray(const gran::ParticleData& d, const std::vector<std::size_t>& o) {
  py::array_t<std::int64_t> a(static_cast<py::ssize_t>(o.size()));
  for (std::size_t i = 0; i < o.size(); ++i) a.mutable_data()[i] = d.id[o[i]];
  return a;
}

py::array_t<std::int32_t> clusterArray(const gran::Simulation& sim, const std::vector<std::size_t>& o) {
  const auto& cl = sim.clusters().clusterId;
  py::array_t<std::int32_t> a(static_cast<py::ssize_t>(o.size()));
  for (std::size_t i = 0; i < o.size(); ++i) a.mutable_data()[i] = o[i] < cl.size() ? cl[o[i]] : -1;
  return a;
}

py::dict energyDict(const gran::Simulation& sim) {
  const gran::Energies e = sim.energies();
  py::dict d;
  d["step"] = sim.stepCount();
  d["time"] = sim.time();
  d["translational"] = e.translational;
  d["rotational"] = e.rotational;
  d["potential"] = e.potential;
  d["elastic"] = e.elastic;
  d["dissipated"] = e.dissipated;
  return d;
}

py::dict stabilityDict(const gran::Simulation& sim) {
  const gran::Stability s = sim.stability();
  py::dict d;
  d["lambda_now"] = s.lambdaNow;
  d["omega_now"] = s.omegaNow;
  d["lambda_packing"] = s.lambdaPacking;
  d["dt_max_now"] = s.dtMaxNow;
  d["dt_max_packing"] = s.dtMaxPacking;
  d["dt_max"] = s.dtMax;
  d["ratio"] = s.ratio;
  return d;
}

bool wantFrame(const py::object& asFrame) { return asFrame.is_none() ? pandasAvailable() : asFrame.cast<bool>(); }

/// Applies a dict of live changes (scenario keys, docs/PYTHON.md) to `sim`. Values are checked by the
/// scenario reader on top of the current parameters, so errors name the key as in a scenario file.
void applyLive(gran::Simulation& sim, const py::dict& changes) {
  static const char* live[] = {"angle_deg", "dt",    "allow_unstable_dt", "scheme", "threads", "contact",
                               "cluster",   "guard", "profile",           "bed"};
  bool contactEtc = false, dtChange = false, angle = false, rough = false, scheme = false, threads = false;
  for (const auto& kv : changes) {
    const std::string k = py::str(kv.first);
    if (std::find_if(std::begin(live), std::end(live), [&](const char* s) { return k == s; }) == std::end(live))
      throw gran::ValidationError("scenario key '" + k +
                                  "': not a live parameter (live: angle_deg, dt, allow_unstable_dt, scheme, threads, "
                                  "contact, cluster, guard, profile, bed.roughness); start a new Simulation for it");
    if (k == "bed") {
      if (!py::isinstance<py::dict>(kv.second)) throw gran::ValidationError("scenario key 'bed': expected an object");
      for (const auto& b : py::reinterpret_borrow<py::dict>(kv.second))
        if (py::str(b.first).cast<std::string>() != "roughness")
          throw gran::ValidationError("scenario key 'bed." + py::str(b.first).cast<std::string>() +
                                      "': not a live parameter (of the bed only roughness is)");
      rough = true;
    }
    contactEtc |= k == "contact" || k == "cluster" || k == "guard" || k == "profile";
    dtChange |= k == "dt" || k == "allow_unstable_dt";
    angle |= k == "angle_deg";
    scheme |= k == "scheme";
    threads |= k == "threads";
  }
  const gran::SimParams next = gran::parseScenario(jsonDumps(changes), sim.params());
  if (scheme) sim.setScheme(next.scheme);
  if (dtChange) sim.setTimeStep(next.dt, next.allowUnstableDt);
  if (angle) sim.setAngle(next.angle);
  if (rough) sim.setRoughness(next.bed.roughness);
  if (contactEtc) sim.setLiveParams(next.contact, next.cluster, next.guard, next.profile);
  if (threads) sim.setThreads(next.threads);
}

using Sim = PySimulation;

/// A read-only accessor of the engine's simulation, run with the state lock held.
template <class F>
auto locked(F f) {
  return [f](const Sim& s) {
    Sim::Lock l(s);
    return f(s.sim());
  };
}

}  // namespace

PySimulation::Lock::Lock(const PySimulation& s) : m_lock(s.m_mutex, std::try_to_lock) {
  if (!m_lock.owns_lock()) {
    py::gil_scoped_release release;
    ++s.m_waiting;
    m_lock.lock();
    --s.m_waiting;
  }
}

void PySimulation::advance(std::int64_t end, std::span<gran::Sampler* const> samplers) {
  if (m_stepping.exchange(true)) throw std::runtime_error("this Simulation is already stepping in another thread");
  struct Clear {
    std::atomic<bool>& f;
    ~Clear() { f = false; }
  } clear{m_stepping};
  using Clock = std::chrono::steady_clock;
  std::int64_t s;
  {
    Lock l(*this);
    s = m_sim.stepCount();
  }
  while (s < end) {
    const std::int64_t until = std::min(end, s + m_batch);
    gran::StepResult r;
    double seconds = 0;
    {
      py::gil_scoped_release release;
      while (m_waiting.load() > 0) std::this_thread::yield();  // a reader takes the lock first (header)
      std::lock_guard<std::mutex> l(m_mutex);
      const auto t0 = Clock::now();
      r = gran::stepObserved(m_sim, until, samplers);
      seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      s = m_sim.stepCount();
    }
    if (!r.ok) throw BlowUp(r.message);
    // Ctrl+C sets a flag the interpreter only looks at with the GIL: check it between batches.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    // ~20 ms per batch: Ctrl+C answers within a fraction of a second, and the GIL round trip (a few us) stays
    // far below the 2% overhead budget (BENCHMARKS.md, "Python module").
    if (r.stepsDone == m_batch) {
      const double k = static_cast<double>(r.stepsDone);
      const double want = seconds > 0 ? std::min(0.02 / seconds * k, 2.0 * k) : 2.0 * k;
      m_batch = std::clamp<std::int64_t>(static_cast<std::int64_t>(want), 1, 1 << 20);
    }
  }
}

void bindSimulation(py::module_& m) {
  py::class_<Sim> c(m, "Simulation",
                    "A chute of disks on an inclined bed (Poeschel 1992; physics.md). SI units throughout: lengths "
                    "[m], times [s], velocities [m/s], spins [rad/s], energies [J]. Create one with "
                    "Simulation.from_preset(), from_scenario() or from_checkpoint().");

  // ------------------------------------------------------------------ construction
  c.def_static(
      "from_preset",
      [](const std::string& name, const py::kwargs& overrides) {
        return make(withOverrides(gran::preset(name), overrides), name);
      },
      py::arg("name"),
      "A named scenario (chute.presets()). Keyword arguments override scenario keys on top of it, as in a "
      "scenario file: from_preset('demo', n=100, angle_deg=25, contact={'mu': 0.3}). ValueError names a bad "
      "key or value.");
  c.def_static(
      "from_scenario",
      [](const py::object& src, const py::kwargs& overrides) {
        gran::SimParams p;
        std::string name;
        if (py::isinstance<py::dict>(src)) {
          p = gran::parseScenario(jsonDumps(src));
          name = "dict";
        } else {
          name = pathArg(src);
          p = fileOp([&] { return gran::loadScenario(name); });
        }
        return make(withOverrides(p, overrides), name);
      },
      py::arg("scenario"),
      "From a scenario file (str or os.PathLike; the JSON of README 'Scenario files') or a dict of the same keys "
      "(missing keys keep their defaults). Keyword arguments override keys on top. ValueError for a bad key or "
      "value, OSError for an unreadable file.");
  c.def_static(
      "from_checkpoint",
      [](const py::object& path) {
        const std::string p = pathArg(path);
        auto sim = fileOp([&] {
          py::gil_scoped_release release;
          return gran::loadCheckpoint(p);
        });
        return std::make_unique<Sim>(std::move(sim), "resumed from " + p);
      },
      py::arg("path"),
      "Continues a checkpoint (chute-cli's checkpoint.chk or save_checkpoint()) bit for bit. OSError for an "
      "unreadable, truncated or corrupt file.");
  c.def(
      "copy",
      [](const Sim& s) {
        Sim::Lock l(s);
        return std::make_unique<Sim>(gran::Simulation(s.sim()), s.name());
      },
      "An independent copy of the complete state (stepping both gives the same bits).");
  c.def("__copy__", [](const Sim& s) {
    Sim::Lock l(s);
    return std::make_unique<Sim>(gran::Simulation(s.sim()), s.name());
  });
  c.def("__deepcopy__", [](const Sim& s, const py::dict&) {
    Sim::Lock l(s);
    return std::make_unique<Sim>(gran::Simulation(s.sim()), s.name());
  });

  // ------------------------------------------------------------------ stepping
  c.def(
      "step",
      [](Sim& s, std::int64_t n) {
        if (n < 0) throw gran::ValidationError("n = " + std::to_string(n) + " is out of range: allowed >= 0 steps");
        std::int64_t start;
        {
          Sim::Lock l(s);
          start = s.sim().stepCount();
        }
        s.advance(start + n);
      },
      py::arg("n") = 1,
      "Advances n steps of dt. Releases the GIL while stepping (other Python threads run); Ctrl+C stops it "
      "between batches of ~20 ms with KeyboardInterrupt, keeping the steps done. Raises BlowUpError if the "
      "blow-up guard trips (the state is rolled back to the last good step).");
  c.def(
      "run",
      [](Sim& s, std::optional<double> time, std::optional<std::int64_t> steps, std::optional<double> energyInterval,
         const py::object& asFrame) -> py::object {
        if (time.has_value() == steps.has_value())
          throw gran::ValidationError("run: give exactly one of time= or steps=");
        std::int64_t start, total, every = 0;
        {
          Sim::Lock l(s);
          start = s.sim().stepCount();
          const double dt = s.sim().params().dt;
          if (steps && *steps < 0)
            throw gran::ValidationError("steps = " + std::to_string(*steps) + " is out of range: allowed >= 0");
          total = steps ? *steps : stepsFor(*time, dt, "time");
          if (energyInterval) {
            if (!(*energyInterval > 0) || !std::isfinite(*energyInterval))
              throw gran::ValidationError("energy_interval = " + num(*energyInterval) + " must be > 0 s (or None)");
            every = std::max<std::int64_t>(1, std::llround(*energyInterval / dt));
          }
        }
        const std::int64_t end = start + total;
        if (every == 0) {
          s.advance(end);
          return py::none();
        }
        // Sampled as chute-cli's energy.csv (runner.cpp): at the start, at every multiple of the interval, at
        // the end.
        gran::EnergySampler energy(every, end);
        {
          Sim::Lock l(s);
          energy.observe(s.sim());
        }
        gran::Sampler* const samplers[] = {&energy};
        s.advance(end, samplers);
        const auto& rows = energy.rows();
        const std::size_t n = rows.size();
        py::array_t<std::int64_t> step(static_cast<py::ssize_t>(n));
        py::array_t<std::int32_t> clusters(static_cast<py::ssize_t>(n)), largest(static_cast<py::ssize_t>(n));
        std::vector<double> t(n), tr(n), rot(n), pot(n), el(n), dis(n), frac(n), vxm(n), px(n), pz(n);
        for (std::size_t i = 0; i < n; ++i) {
          const auto& r = rows[i];
          step.mutable_data()[i] = r.step;
          clusters.mutable_data()[i] = r.clusters;
          largest.mutable_data()[i] = r.largestCluster;
          t[i] = r.time, tr[i] = r.translational, rot[i] = r.rotational, pot[i] = r.potential;
          el[i] = r.elastic, dis[i] = r.dissipated, frac[i] = r.clusterFraction;
          vxm[i] = r.meanVx, px[i] = r.px, pz[i] = r.pz;
        }
        py::dict d;
        d["step"] = step;
        d["time"] = array1(t);
        d["translational"] = array1(tr);
        d["rotational"] = array1(rot);
        d["potential"] = array1(pot);
        d["elastic"] = array1(el);
        d["dissipated"] = array1(dis);
        d["clusters"] = clusters;
        d["largest_cluster"] = largest;
        d["cluster_fraction"] = array1(frac);
        d["vx_mean"] = array1(vxm);
        d["p_x"] = array1(px);
        d["p_z"] = array1(pz);
        if (wantFrame(asFrame)) return toFrame(d);
        return d;
      },
      py::kw_only(), py::arg("time") = py::none(), py::arg("steps") = py::none(), py::arg("energy_interval") = 0.01,
      py::arg("as_frame") = py::none(),
      "Advances time [s] (round(time / dt) steps, as chute-cli --time) or a number of steps, sampling the energies "
      "every energy_interval [s] as chute-cli's energy.csv (at the start, at every multiple, at the end). Returns "
      "the series as a pandas DataFrame (as_frame=None: when pandas is installed) or a dict of NumPy arrays: step, "
      "time [s], translational, rotational, potential, elastic, dissipated [J], clusters, largest_cluster, "
      "cluster_fraction, vx_mean [m/s], p_x, p_z [kg m/s]. energy_interval=None: no sampling, returns None. Releases "
      "the GIL; Ctrl+C and blow-ups as "
      "step().");

  // ------------------------------------------------------------------ state (copies)
  c.def_property_readonly("n", locked([](const gran::Simulation& s) { return s.mobileCount(); }),
                          "Number of mobile disks.");
  c.def_property_readonly("step_count", locked([](const gran::Simulation& s) { return s.stepCount(); }),
                          "Steps done since the start of the run.");
  c.def_property_readonly("time", locked([](const gran::Simulation& s) { return s.time(); }), "Simulated time [s].");
  c.def_property_readonly("length", locked([](const gran::Simulation& s) { return s.length(); }),
                          "Fitted chute length L [m] (periodic in x).");
  c.def_property_readonly("radius", locked([](const gran::Simulation& s) { return s.params().radius; }),
                          "Nominal disk radius R [m].");
  c.def_property_readonly(
      "scenario_name", [](const Sim& s) { return s.name(); },
      "Where the run came from: the preset name, the scenario path, 'dict', or the checkpoint.");
  c.def_property_readonly(
      "positions", locked([](const gran::Simulation& s) {
        const auto d = s.particles();
        const auto o = idOrder(d);
        return array2(permuted(d.x, o), permuted(d.z, o));
      }),
      "(N, 2) array of (x, z) [m], a copy. x along the bed in [0, L), z normal to it from the bed-centre line.");
  c.def_property_readonly("velocities", locked([](const gran::Simulation& s) {
                            const auto d = s.particles();
                            const auto o = idOrder(d);
                            return array2(permuted(d.vx, o), permuted(d.vz, o));
                          }),
                          "(N, 2) array of (v_x, v_z) [m/s], a copy. Negative v_x is down the slope.");
  c.def_property_readonly("omega", locked([](const gran::Simulation& s) {
                            const auto d = s.particles();
                            return array1(permuted(d.omega, idOrder(d)));
                          }),
                          "(N,) spins [rad/s], counter-clockwise positive, a copy.");
  c.def_property_readonly("angles", locked([](const gran::Simulation& s) {
                            const auto d = s.particles();
                            return array1(permuted(d.phi, idOrder(d)));
                          }),
                          "(N,) rotation angles phi [rad], a copy.");
  c.def_property_readonly("radii", locked([](const gran::Simulation& s) {
                            const auto d = s.particles();
                            return array1(permuted(d.radius, idOrder(d)));
                          }),
                          "(N,) radii [m], a copy.");
  c.def_property_readonly(
      "ids", locked([](const gran::Simulation& s) {
        const auto d = s.particles();
        return idsArray(d, idOrder(d));
      }),
      "(N,) stable particle ids (int64); every per-particle array is in this order (ascending id).");
  c.def_property_readonly(
      "cluster_ids", locked([](const gran::Simulation& s) {
        const auto d = s.particles();
        return clusterArray(s, idOrder(d));
      }),
      "(N,) cluster index of each disk as of the last cluster check (int32), -1 if in none (physics.md §1.8).");
  c.def("state", locked([](const gran::Simulation& s) {
          const auto d = s.particles();
          const auto o = idOrder(d);
          py::dict out;
          out["step"] = s.stepCount();
          out["time"] = s.time();
          out["ids"] = idsArray(d, o);
          out["positions"] = array2(permuted(d.x, o), permuted(d.z, o));
          out["velocities"] = array2(permuted(d.vx, o), permuted(d.vz, o));
          out["omega"] = array1(permuted(d.omega, o));
          out["angles"] = array1(permuted(d.phi, o));
          out["radii"] = array1(permuted(d.radius, o));
          out["cluster_ids"] = clusterArray(s, o);
          return out;
        }),
        "All per-particle arrays of one instant in one copy: dict with step, time [s], ids, positions (N, 2) [m], "
        "velocities (N, 2) [m/s], omega [rad/s], angles [rad], radii [m], cluster_ids.");
  c.def_property_readonly("bed", locked([](const gran::Simulation& s) {
                            const auto& f = s.fixedDisks();
                            py::array_t<double> a({static_cast<py::ssize_t>(f.size()), py::ssize_t{3}});
                            auto w = a.mutable_unchecked<2>();
                            for (std::size_t i = 0; i < f.size(); ++i) {
                              const auto k = static_cast<py::ssize_t>(i);
                              w(k, 0) = f[i].x, w(k, 1) = f[i].z, w(k, 2) = f[i].radius;
                            }
                            return a;
                          }),
                          "(M, 3) array of the fixed disks' (x, z, radius) [m], a copy.");
  c.def("state_hash", locked([](const gran::Simulation& s) { return s.stateHash(); }),
        "FNV-1a 64 hash of the complete dynamic state (equal hashes: equal bits).");

  // ------------------------------------------------------------------ parameters and live changes
  c.def_property_readonly(
      "scenario", locked([](const gran::Simulation& s) { return jsonLoads(gran::scenarioToJson(s.params())); }),
      "The complete scenario as a dict (every key of a scenario file, with the live changes applied); "
      "Simulation.from_scenario(sim.scenario) starts the same run afresh.");
  c.def(
      "update",
      [](Sim& s, const py::dict& changes) {
        Sim::Lock l(s);
        // On a copy, so a change refused half-way (e.g. dt above the new scheme's limit) leaves nothing applied.
        gran::Simulation trial(s.sim());
        applyLive(trial, changes);
        s.sim() = std::move(trial);
      },
      py::arg("changes"),
      "Applies live changes given as scenario keys, all or none: angle_deg, dt, allow_unstable_dt, scheme, "
      "threads, contact.{k_n, gamma_n, gamma_s, mu, clamp_normal, rotation, lever_arm, bed_mass}, cluster.*, "
      "guard.*, profile.*, bed.roughness. ValueError names a bad key or value; other keys are not live.");
  c.def_property(
      "angle_deg", locked([](const gran::Simulation& s) { return s.params().angle / kDeg; }),
      [](Sim& s, double deg) {
        Sim::Lock l(s);
        s.sim().setAngle(deg * kDeg);
      },
      "Chute inclination [deg], -90..90 (turns gravity; the bed stays).");
  c.def_property(
      "roughness", locked([](const gran::Simulation& s) { return s.params().bed.roughness; }),
      [](Sim& s, double r) {
        Sim::Lock l(s);
        s.sim().setRoughness(r);
      },
      "Bed roughness r in [0, 1] (0 smooth, 1 the paper's rough bed); setting it rebuilds the bed and lifts disks "
      "that would overlap it.");
  c.def_property(
      "dt", locked([](const gran::Simulation& s) { return s.params().dt; }),
      [](Sim& s, double dt) {
        Sim::Lock l(s);
        s.sim().setTimeStep(dt, s.sim().params().allowUnstableDt);
      },
      "Time step [s]. Setting it above stable_time_step() raises ValueError unless the scenario allows an "
      "unstable dt (set_dt(dt, allow_unstable=True)).");
  c.def(
      "set_dt",
      [](Sim& s, double dt, bool allowUnstable) {
        Sim::Lock l(s);
        s.sim().setTimeStep(dt, allowUnstable);
      },
      py::arg("dt"), py::kw_only(), py::arg("allow_unstable") = false,
      "Sets dt [s]; allow_unstable=True accepts a dt above the stability estimate (chute-cli --allow-unstable-dt).");
  c.def_property(
      "scheme", locked([](const gran::Simulation& s) { return std::string(gran::toString(s.params().scheme)); }),
      [](Sim& s, const std::string& name) {
        const gran::Scheme sch = parseScheme(name);
        Sim::Lock l(s);
        s.sim().setScheme(sch);
      },
      "Integrator: 'gear6' (the paper's), 'gear6-pec2', 'verlet'.");
  c.def_property(
      "threads", locked([](const gran::Simulation& s) { return s.params().threads; }),
      [](Sim& s, int t) {
        Sim::Lock l(s);
        s.sim().setThreads(t);
      },
      "Threads for the step, 1..256 (used from 8,192 disks up; results do not depend on it).");
  auto contactProp = [&c](const char* name, double gran::ContactParams::*field, const char* doc) {
    c.def_property(
        name,
        [field](const Sim& s) {
          Sim::Lock l(s);
          return s.sim().params().contact.*field;
        },
        [field](Sim& s, double v) {
          Sim::Lock l(s);
          const gran::SimParams& p = s.sim().params();
          gran::ContactParams cp = p.contact;
          cp.*field = v;
          s.sim().setLiveParams(cp, p.cluster, p.guard, p.profile);
        },
        doc);
  };
  contactProp("k_n", &gran::ContactParams::kN, "Hertz stiffness k_N [N/m^1.5] (F = k_N xi^1.5), 0..1e15.");
  contactProp("gamma_n", &gran::ContactParams::gammaN, "Normal damping rate gamma_N [1/s], 0..1e9.");
  contactProp("gamma_s", &gran::ContactParams::gammaS, "Shear damping rate gamma_S [1/s], 0..1e9.");
  contactProp("mu", &gran::ContactParams::mu, "Coulomb coefficient mu [-], 0..10.");
  c.def_property_readonly("warnings", locked([](const gran::Simulation& s) { return s.warnings(); }),
                          "Warnings about the set-up (e.g. dt above the stability estimate by explicit override).");
  c.def_property_readonly("bed_note", locked([](const gran::Simulation& s) { return s.bedNote(); }),
                          "How the chute length was fitted to the bed (physics.md §1.2).");

  // ------------------------------------------------------------------ where the step's time goes
  c.def_property(
      "step_profiling", locked([](const gran::Simulation& s) { return s.stepProfiling(); }),
      [](Sim& s, bool on) {
        Sim::Lock l(s);
        s.sim().setStepProfiling(on);
      },
      "Times the step's phases while True (a clock read per phase per step; off by default). Results do not "
      "change.");
  c.def("step_profile", locked([](const gran::Simulation& s) {
          const gran::StepProfile p = s.stepProfile();
          py::dict d;
          d["steps"] = p.steps;
          d["predict"] = p.predict;
          d["neighbours"] = p.neighbours;
          d["pairs"] = p.pairs;
          d["correct"] = p.correct;
          d["guard"] = p.guard;
          d["clusters"] = p.clusters;
          d["total"] = p.total();
          return d;
        }),
        "Wall time [s] of the step's phases summed over the steps timed since the last reset_step_profile() "
        "(Box2D's b2Profile): steps, predict, neighbours (list rebuilds), pairs (the pair loop), correct "
        "(reduction and corrector), guard (blow-up guard), clusters, total.");
  c.def(
      "reset_step_profile",
      [](Sim& s) {
        Sim::Lock l(s);
        s.sim().resetStepProfile();
      },
      "Zeroes the step profile's sums.");

  // ------------------------------------------------------------------ observables
  c.def("energy", locked([](const gran::Simulation& s) { return energyDict(s); }),
        "Energies of the mobile disks [J]: translational, rotational, potential, elastic, dissipated (work of the "
        "dashpots and shear forces since the start), with step and time [s].");
  c.def("stability", locked([](const gran::Simulation& s) { return stabilityDict(s); }),
        "The time-step stability estimate (physics.md §2.4): lambda_now, lambda_packing [1/s], omega_now [rad/s], "
        "dt_max_now, dt_max_packing, dt_max [s], ratio = dt / dt_max.");
  c.def("stable_time_step", locked([](const gran::Simulation& s) { return s.stability().dtMax; }),
        "The largest stable dt [s] for the current contacts and a dense pile (stability()['dt_max']).");
  c.def("clusters", locked([](const gran::Simulation& s) {
          const auto d = s.particles();
          const auto& cl = s.clusters();
          py::dict out;
          out["ids"] = clusterArray(s, idOrder(d));
          out["count"] = cl.count;
          out["largest"] = cl.largest;
          out["fraction"] = cl.fraction;
          out["bonded_pairs"] = cl.bondedPairs;
          return out;
        }),
        "The paper's clusters ('blocks', physics.md §1.8) as of the last check: ids (cluster index per disk, -1 = "
        "none), count, largest [disks], fraction of disks in clusters, bonded_pairs.");
  c.def(
      "profile",
      [](Sim& s, std::optional<double> window, std::optional<double> binWidth, const py::object& asFrame) {
        double R, w, bw, dt, sampleInterval;
        std::int64_t start;
        {
          Sim::Lock l(s);
          const auto& p = s.sim().params();
          R = p.radius, dt = p.dt, sampleInterval = p.profile.sampleInterval;
          w = window.value_or(p.profile.window);
          bw = binWidth.value_or(p.profile.binWidth);
          start = s.sim().stepCount();
        }
        if (!std::isfinite(bw) || bw < 0.01 || bw > 100)
          throw gran::ValidationError("bin_width = " + num(bw) + " is out of range: allowed [0.01, 100] R");
        const std::int64_t steps = stepsFor(w, dt, "window");
        gran::HeightProfile prof;
        if (steps == 0) {
          Sim::Lock l(s);
          prof = gran::instantProfile(s.sim(), bw * R);
        } else {
          // Sampled as chute-cli's profile windows (runner.cpp): at the window's first step and every
          // profile.sample_interval after it, to its last step.
          const std::int64_t every = std::max<std::int64_t>(1, std::llround(sampleInterval / dt));
          gran::ProfileWindowSampler sampler(start, start + steps, every, bw * R);
          {
            Sim::Lock l(s);
            sampler.observe(s.sim());
          }
          gran::Sampler* const samplers[] = {&sampler};
          s.advance(start + steps, samplers);
          prof = sampler.accumulator().average();
        }
        return profileObject(prof, R, wantFrame(asFrame));
      },
      py::kw_only(), py::arg("window") = py::none(), py::arg("bin_width") = py::none(),
      py::arg("as_frame") = py::none(),
      "Height profile binned normal to the bed (physics.md §1.7), averaged over the NEXT `window` seconds: the "
      "simulation advances by window (default the scenario's profile.window, 1 s), sampled every "
      "profile.sample_interval as chute-cli's profile files. window=0: the instantaneous profile, no stepping. "
      "bin_width in units of R (default profile.bin_width, 0.5). Columns: h [m], h_R [R], density (area "
      "fraction), vx [m/s] (mass-weighted), cluster (fraction of centres in clusters), temperature [m^2/s^2], "
      "count (mean centres per bin); NaN for empty bins. A pandas DataFrame (window metadata in .attrs) when "
      "pandas is installed and as_frame is not False, else a dict of arrays and the metadata.");

  // ------------------------------------------------------------------ files
  c.def(
      "save_checkpoint",
      [](const Sim& s, const py::object& path) {
        const std::string p = pathArg(path);
        Sim::Lock l(s);
        fileOp([&] { gran::saveCheckpoint(s.sim(), p); });
      },
      py::arg("path"),
      "Writes the complete state (atomically) for a bit-for-bit continuation: Simulation.from_checkpoint(path) or "
      "chute-cli --resume path.");
  c.def(
      "export_lammps",
      [](const Sim& s, const py::object& dir, std::int64_t steps, double thermoInterval, bool profiles) {
        if (steps < 0)
          throw gran::ValidationError("steps = " + std::to_string(steps) + " is out of range: allowed >= 0");
        if (!(thermoInterval > 0))
          throw gran::ValidationError("thermo_interval = " + num(thermoInterval) + " must be > 0 s");
        const std::string d = pathArg(dir);
        Sim::Lock l(s);
        gran::LammpsOptions o;
        o.steps = steps;
        o.thermoInterval = thermoInterval;
        o.profiles = profiles;
        const auto notes = gran::lammpsDeck(s.sim(), o).notes;
        fileOp([&] { gran::writeLammpsDeck(s.sim(), o, d); });
        return notes;
      },
      py::arg("dir"), py::arg("steps") = 1000, py::kw_only(), py::arg("thermo_interval") = 0.01,
      py::arg("profiles") = true,
      "Writes a LAMMPS deck of the current state running `steps` steps (in.chute, chute.data, run.sh, NOTES.txt) "
      "into dir, as chute-cli --export-lammps. Returns the notes on where LAMMPS cannot express the model exactly.");
  c.def(
      "dump",
      [](const Sim& s, const py::object& path, const std::string& format) {
        const gran::TrajectoryFormat f = gran::parseTrajectoryFormat(format);
        const std::string p = pathArg(path);
        Sim::Lock l(s);
        const std::string text = f == gran::TrajectoryFormat::Xyz          ? gran::xyzFrame(s.sim())
                                 : f == gran::TrajectoryFormat::LammpsDump ? gran::lammpsDumpFrame(s.sim())
                                                                           : gran::vtpFrame(s.sim());
        fileOp([&] { gran::writeFileAtomic(p, text); });
      },
      py::arg("path"), py::arg("format") = "xyz",
      "Writes one frame of the current state (atomically): 'xyz' (extended XYZ, OVITO), 'lammps' (dump custom) or "
      "'vtp' (VTK PolyData, ParaView). Mobile disks are species F / type 1, fixed disks B / type 2.");
  c.def("__repr__", [](const Sim& s) {
    Sim::Lock l(s);
    const auto& p = s.sim().params();
    return "<chute.Simulation '" + s.name() + "' N=" + std::to_string(s.sim().mobileCount()) +
           " step=" + std::to_string(s.sim().stepCount()) + " t=" + num(s.sim().time()) +
           " s angle=" + num(p.angle / kDeg) + " deg roughness=" + num(p.bed.roughness) + " dt=" + num(p.dt) + " s>";
  });
}

}  // namespace chutepy
