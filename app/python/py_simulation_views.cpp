// SPDX-License-Identifier: MIT
// chute.Simulation (docs/PYTHON.md), its read-only half: state arrays (copies, in disk-id order), the energies,
// stability, clusters, step profile and height profiles, and the files a simulation writes. Construction,
// stepping and live changes: py_simulation.cpp.
#include <pybind11/stl.h>

#include <algorithm>
#include <numeric>

#include "gran/core/observe.hpp"
#include "gran/core/profiles.hpp"
#include "gran/core/scenario.hpp"
#include "gran/io/io.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/trajectory.hpp"
#include "py_convert.hpp"
#include "py_simulation_detail.hpp"

namespace chutepy {
namespace {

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
}  // namespace

void bindSimulationViews(py::class_<PySimulation>& c) {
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
}

}  // namespace chutepy
