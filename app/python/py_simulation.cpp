// SPDX-License-Identifier: MIT
// chute.Simulation (docs/PYTHON.md): construction, stepping and live changes; the state arrays, observables and
// files are bound in py_simulation_views.cpp.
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
#include "py_simulation_detail.hpp"

namespace chutepy {
namespace {

gran::Scheme parseScheme(const std::string& s) {
  if (s == "gear6") return gran::Scheme::Gear6;
  if (s == "gear6-pec2") return gran::Scheme::Gear6PEC2;
  if (s == "verlet") return gran::Scheme::VelocityVerlet;
  throw gran::ValidationError("scheme = '" + s + "' is not one of gear6, gear6-pec2, verlet");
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

  bindSimulationViews(c);  // state arrays, observables, files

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
  c.def("__repr__", [](const Sim& s) {
    Sim::Lock l(s);
    const auto& p = s.sim().params();
    return "<chute.Simulation '" + s.name() + "' N=" + std::to_string(s.sim().mobileCount()) +
           " step=" + std::to_string(s.sim().stepCount()) + " t=" + num(s.sim().time()) +
           " s angle=" + num(p.angle / kDeg) + " deg roughness=" + num(p.bed.roughness) + " dt=" + num(p.dt) + " s>";
  });
}

}  // namespace chutepy
