// SPDX-License-Identifier: MIT
// chute.presets(), chute.figures(), chute.reproduce(): the engine's named scenarios and the paper's study
// (docs/REPRODUCTION.md) from Python. reproduce() runs the figure's scenario for real, through the same
// Recorder and criteria as `chute-cli reproduce` and the GUI's Reproduce menu (gran/study/figure_run.hpp).
#include "py_study.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "gran/io/presets.hpp"
#include "gran/study/bagnold.hpp"
#include "gran/study/recorder.hpp"
#include "gran/study/reproduce.hpp"
#include "py_convert.hpp"

namespace chutepy {
namespace {

namespace repro = gran::repro;

py::list presetList() {
  py::list out;
  for (const auto& p : gran::presets()) {
    py::dict d;
    d["name"] = p.name;
    d["title"] = p.title;
    d["description"] = p.description;
    d["suggested_time"] = p.suggestedTime;
    out.append(d);
  }
  return out;
}

const char* kindName(repro::FigureKind k) {
  switch (k) {
    case repro::FigureKind::Energy: return "energy";
    case repro::FigureKind::Snapshot: return "snapshot";
    case repro::FigureKind::Density: return "density";
    case repro::FigureKind::Velocity: return "velocity";
    case repro::FigureKind::ClusterDensity: return "cluster_density";
  }
  return "?";
}

py::dict figureDict(const repro::FigureInfo& f) {
  py::dict d;
  d["number"] = f.number;
  d["scenario"] = repro::scenario(f.scenario).key;
  d["kind"] = kindName(f.kind);
  d["time"] = f.time;
  d["title"] = f.title;
  d["caption"] = f.caption;
  d["criteria"] = f.criteria;
  return d;
}

py::list figureList() {
  py::list out;
  for (const auto& f : repro::figures()) out.append(figureDict(f));
  return out;
}

/// One scenario run to `horizon` [s] (capped at its duration) with the GIL released; Ctrl+C stops it
/// (KeyboardInterrupt) and `progress(time, end_time)` is called about once a second if given.
repro::ScenarioRun runLeg(repro::ScenarioId id, const repro::Options& opt, double horizon, const py::object& progress) {
  const gran::SimParams p = repro::scenarioParams(id, opt);
  bool interrupted = false;
  std::unique_ptr<py::error_already_set> callbackError;
  repro::ScenarioRun run;
  {
    py::gil_scoped_release release;
    gran::Simulation sim(p);
    repro::Recorder rec(id, opt, p);
    const std::int64_t end = std::min(rec.endStep(), static_cast<std::int64_t>(std::llround(horizon / p.dt)));
    const double tEnd = static_cast<double>(end) * p.dt;
    auto last = std::chrono::steady_clock::now();
    const auto started = std::chrono::steady_clock::now();
    const gran::StepResult r = rec.run(sim, end, [&](const gran::Simulation& s) {
      const auto now = std::chrono::steady_clock::now();
      // Signals are looked at every ~50 ms of wall time: the GIL round trip stays negligible.
      if (now - last < std::chrono::milliseconds(50)) return true;
      const bool report = !progress.is_none() && now - started > std::chrono::seconds(1);
      last = now;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        return false;
      }
      if (report) {
        try {
          progress(s.time(), tEnd);
        } catch (py::error_already_set& e) {
          callbackError = std::make_unique<py::error_already_set>(std::move(e));
          return false;
        }
      }
      return true;
    });
    run = rec.finish(sim, r.ok && sim.stepCount() >= end);
    run.ok = r.ok;
    run.message = r.message;
    run.warnings = sim.warnings();
    run.steps = rec.stepsRun();
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!run.ok) run.meta.emplace_back("stopped", run.message);
  }
  if (interrupted) throw py::error_already_set();
  if (callbackError) throw std::move(*callbackError);
  return run;
}

py::dict reproduceFigure(int number, bool quick, double timeScale, std::optional<double> dt,
                         std::optional<double> radius, std::optional<std::string> scheme,
                         std::optional<std::string> inertia, std::optional<std::string> bedMass, bool allowUnstable,
                         const py::object& outDir, bool images, const py::object& progress) {
  const repro::FigureInfo& fig = repro::figure(number);
  repro::Options opt;
  if (!(timeScale > 0 && timeScale <= 1))
    throw gran::ValidationError("time_scale = " + std::to_string(timeScale) + " is out of range: allowed (0, 1]");
  opt.quick = quick;
  opt.timeScale = timeScale;
  opt.dt = dt;
  opt.radius = radius;
  if (scheme) {
    if (*scheme == "gear6")
      opt.scheme = gran::Scheme::Gear6;
    else if (*scheme == "gear6-pec2")
      opt.scheme = gran::Scheme::Gear6PEC2;
    else if (*scheme == "verlet")
      opt.scheme = gran::Scheme::VelocityVerlet;
    else
      throw gran::ValidationError("scheme = '" + *scheme + "' is not one of gear6, gear6-pec2, verlet");
  }
  if (inertia) {
    if (*inertia != "disk" && *inertia != "sphere")
      throw gran::ValidationError("inertia = '" + *inertia + "' is not one of disk, sphere");
    opt.inertia = *inertia == "disk" ? gran::Inertia::Disk : gran::Inertia::Sphere;
  }
  if (bedMass) {
    if (*bedMass != "literal" && *bedMass != "physical")
      throw gran::ValidationError("bed_mass = '" + *bedMass + "' is not one of literal, physical");
    opt.bedMass = *bedMass == "literal" ? gran::BedMassRule::Literal : gran::BedMassRule::Physical;
  }
  opt.allowUnstableDt = allowUnstable;
  opt.images = images;
  opt.label = "python";
  const repro::FigurePlan plan = repro::figurePlan(fig, opt);  // validates the options

  std::optional<repro::ScenarioRun> ref;
  if (plan.smoothReferenceHorizon > 0)
    ref = runLeg(repro::ScenarioId::Smooth20, opt, plan.smoothReferenceHorizon, progress);
  repro::ScenarioRun run = runLeg(fig.scenario, opt, plan.horizon, progress);
  repro::evaluate(run, opt, ref ? &*ref : nullptr);

  py::list files;
  if (!outDir.is_none()) {
    opt.outDir = pathArg(outDir);
    for (const auto& f : fileOp([&] { return repro::writeFigure(fig, run, opt); })) files.append(f);
  }
  py::list results;
  for (const auto& r : repro::figureResults(fig, run)) results.append(resultDict(r));
  py::dict out = figureDict(fig);
  out["quick"] = quick;
  out["time_scale"] = timeScale;
  out["criteria"] = results;
  out["ok"] = run.ok;
  out["message"] = run.message;
  out["steps"] = run.steps;
  out["t_end"] = run.tEnd;
  out["wall_seconds"] = run.wallSeconds + (ref ? ref->wallSeconds : 0.0);
  out["dt"] = run.params.dt;
  out["dt_over_dt_max"] = run.dtOverDtMax;
  out["warnings"] = run.warnings;
  out["files"] = files;
  return out;
}

// physics.md §4 case 17's test on a profile from Simulation.profile() (a DataFrame, or the dict of
// as_frame=False): the engine's bagnoldFit, the one the C++ tests check.
py::dict bagnoldFitDict(const py::object& profile, double radius, double minR2, double maxSpread) {
  if (!std::isfinite(radius) || radius <= 0)
    throw gran::ValidationError("radius = " + std::to_string(radius) + " is out of range: allowed > 0 [m]");
  const bool frame = py::hasattr(profile, "attrs");
  const py::object meta = frame ? profile.attr("attrs") : profile;
  auto column = [&](const char* key) {
    py::object c = profile[py::str(key)];
    if (frame) c = c.attr("to_numpy")();
    return c.cast<std::vector<double>>();
  };
  gran::HeightProfile p;
  p.binWidth = meta[py::str("bin_width")].cast<double>();
  p.h = column("h");
  p.density = column("density");
  p.vx = column("vx");
  p.count = column("count");
  if (p.density.size() != p.h.size() || p.vx.size() != p.h.size() || p.count.size() != p.h.size())
    throw gran::ValidationError("profile: the columns h, density, vx and count differ in length");
  const repro::BagnoldFit f = repro::bagnoldFit(p, radius, minR2, maxSpread);
  py::dict d;
  d["bulk_density"] = f.bulkDensity;
  d["surface"] = f.surface;
  d["amplitude"] = f.amplitude;
  d["r2"] = f.r2;
  d["density_spread"] = f.densitySpread;
  d["bins"] = f.bins;
  d["bagnold"] = f.bagnold;
  d["flat"] = f.flat;
  d["reason"] = f.reason;
  return d;
}

}  // namespace

void bindStudy(py::module_& m) {
  m.def("bagnold_fit", &bagnoldFitDict, py::arg("profile"), py::arg("radius"), py::kw_only(), py::arg("min_r2") = 0.95,
        py::arg("max_spread") = 0.05,
        "physics.md §4 case 17 on a height profile from Simulation.profile(): the least-squares fit |v_x| = A "
        "(H^1.5 - (H - h)^1.5) over the bins 2 R above the base to 2 R below the surface H (the top of the highest "
        "bin with at least half the bulk density). Returns bulk_density, surface [m], amplitude, r2, "
        "density_spread (max |density/mean - 1| over those bins), bins, bagnold (r2 >= min_r2), flat "
        "(density_spread <= max_spread) and reason ('' when a fit was possible). radius: R [m].");
  m.def("presets", &presetList,
        "The named scenarios in menu order: list of dicts with name, title, description and suggested_time [s] "
        "(a full run's simulated time).");
  m.def("figures", &figureList,
        "Poeschel 1992's Figs. 3-17 as reproduced here (docs/REPRODUCTION.md): number, scenario, kind, time [s], "
        "title, caption (verbatim) and the ids of the criteria (physics.md §5) that test it.");
  m.def("reproduce", &reproduceFigure, py::arg("figure"), py::kw_only(), py::arg("quick") = false,
        py::arg("time_scale") = 1.0, py::arg("dt") = py::none(), py::arg("radius") = py::none(),
        py::arg("scheme") = py::none(), py::arg("inertia") = py::none(), py::arg("bed_mass") = py::none(),
        py::arg("allow_unstable_dt") = false, py::arg("out_dir") = py::none(), py::arg("images") = true,
        py::arg("progress") = py::none(),
        "Runs the scenario behind one of the paper's figures (3..17) as far as the figure's criteria need (the "
        "whole run for those on the energy series; Fig. 14 first runs the smooth-bed reference to 90 s) and "
        "evaluates them as chute-cli reproduce does. Returns the figure's entry of chute.figures() with "
        "'criteria' replaced by a list of result dicts (id, claim, verdict, reason, values: {name: {value, unit, "
        "note}}) and the run's ok, message, steps, t_end [s], wall_seconds, dt [s], dt_over_dt_max, warnings, "
        "files. A full run takes minutes (Fig. 6: 90.5 s simulated at N = 400); quick=True (times x 1/4) and "
        "time_scale in (0, 1] shorten every time, for checking the pipeline only: verdicts are then not "
        "meaningful. dt, radius, scheme, inertia ('disk'/'sphere'), bed_mass ('literal'/'physical') are the "
        "study's sensitivity overrides. out_dir: also write the figure's CSV (and SVG/PNG if images). "
        "progress(t, t_end) is called about once a second. Releases the GIL; Ctrl+C stops it.");
}

}  // namespace chutepy
