// SPDX-License-Identifier: MIT
// chute-cli: headless batch runs of a preset or a scenario file (Qt-free).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <utility>

#include "cli_exit.hpp"
#include "gran/io/io.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/tile.hpp"
#include "gran/io/trajectory.hpp"
#include "gran/io/presets.hpp"
#include "gran/io/runner.hpp"
#include "gran/io/scenario_file.hpp"
#include "gran/core/memory.hpp"
#include "gran/core/numeric.hpp"
#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "reproduce_cli.hpp"
#include "sweep_cli.hpp"

namespace {

std::string presetList() {
  std::ostringstream os;
  for (const auto& p : gran::presets()) os << "  " << p.name << ": " << p.title << "\n";
  return os.str();
}

void progressBar(const gran::RunProgress& p, bool tty) {
  const double frac = p.totalSteps > 0 ? static_cast<double>(p.step) / p.totalSteps : 1.0;
  const double eta = p.stepsPerSecond > 0 ? (p.totalSteps - p.step) / p.stepsPerSecond : 0;
  char line[256];
  if (tty) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar.resize(width, '-');
    std::snprintf(line, sizeof line, "\r[%s] %5.1f%%  t = %8.3f s  %9.0f steps/s  ETA %6.0f s  dt/dt_max %.2f ",
                  bar.c_str(), 100 * frac, p.time, p.stepsPerSecond, eta, p.dtOverDtMax);
    std::fputs(line, stderr);
    if (p.step >= p.totalSteps) std::fputs("\n", stderr);
  } else {
    std::snprintf(line, sizeof line, "progress %5.1f%% step %lld/%lld t=%.3f s %.0f steps/s ETA %.0f s\n", 100 * frac,
                  static_cast<long long>(p.step), static_cast<long long>(p.totalSteps), p.time, p.stepsPerSecond, eta);
    std::fputs(line, stderr);
  }
  std::fflush(stderr);
}

// The step profile after a run (--profile): wall time per phase, its share and the time per step.
void printStepProfile(const gran::StepProfile& p) {
  const double total = p.total();
  std::printf("step profile: %lld steps, %.3f s in the step (wall time on the stepping thread)\n",
              static_cast<long long>(p.steps), total);
  const std::pair<const char*, double> rows[] = {{"predict", p.predict}, {"neighbour rebuild", p.neighbours},
                                                 {"pair loop", p.pairs}, {"reduction+corrector", p.correct},
                                                 {"guard", p.guard},     {"clusters", p.clusters}};
  for (const auto& [name, t] : rows)
    std::printf("  %-20s %10.4f s %6.1f %% %10.2f us/step\n", name, t, total > 0 ? 100 * t / total : 0.0,
                p.steps > 0 ? 1e6 * t / static_cast<double>(p.steps) : 0.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  // `chute-cli reproduce ...`: the paper's figures and criteria (app/reproduce_cli.cpp).
  if (argc >= 2 && std::string(argv[1]) == "reproduce") return reproduceMain(argc - 1, argv + 1);
  // `chute-cli sweep ...`: parameter sweeps into a results database (app/sweep_cli.cpp, docs/SWEEPS.md).
  if (argc >= 2 && std::string(argv[1]) == "sweep") return sweepMain(argc - 1, argv + 1);
  CLI::App app{
      "chute-cli: 2D molecular dynamics of disks flowing down an inclined chute (Poeschel 1992).\n"
      "Runs a preset or a scenario file and writes energy.csv, profile_*.csv, scenario.json and\n"
      "checkpoint.chk into the output folder.\n\nPresets:\n" +
      presetList()};
  // One-line reasons for bad flags (exit code 2 from CLI11's parse errors, 0 for --help).
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("error: ") + e.what() + "\n"; });
  app.set_version_flag("--version", std::string("chute-cli ") + GRAN_VERSION);
  std::string presetName, scenarioPath, resume, outDir;
  double time = -1;
  long long steps = -1;
  std::optional<double> angle, roughness, dt, radius;
  std::optional<int> n, threads;
  std::optional<std::string> seed;
  std::optional<std::string> bed, scheme;
  app.footer(
      "Exit codes: 0 success, 1 file error, 2 bad input, 3 the run blew up (see the message).\n"
      "Example: chute-cli --preset paper-smooth-20 --time 120 --profile-at 90,110 --out out/smooth\n"
      "The paper's figures: chute-cli reproduce --all --out DIR  (see chute-cli reproduce --help)\n"
      "Parameter sweeps: chute-cli sweep SPEC.json --db FILE.sqlite  (see chute-cli sweep --help)");
  bool allowUnstable = false, quiet = false, listPresets = false, printScenario = false, noCheckpoint = false;
  double energyInterval = 0.01;
  std::vector<double> profileAt;
  std::optional<double> binWidth, window;

  auto* src = app.add_option_group("source", "what to run (one of)");
  src->add_option("--preset", presetName, "a named scenario (see --list-presets)");
  src->add_option("--scenario", scenarioPath, "a scenario JSON file");
  src->add_option("--resume", resume, "continue from a checkpoint file");
  src->require_option(0, 1);
  app.add_option("--time", time, "simulated time to run [s]");
  app.add_option("--steps", steps, "steps to run (instead of --time)");
  app.add_option("--out", outDir, "output folder (default out/<preset>)");
  app.add_option("--angle", angle, "chute angle [deg], -90..90");
  app.add_option("--roughness", roughness, "bed roughness r in [0, 1] (0 smooth, 1 the paper's rough bed)");
  app.add_option("--bed", bed, "bed kind: smooth (r = 0) or rough (r = 1)")->check(CLI::IsMember({"smooth", "rough"}));
  app.add_option("--n", n, "number of disks");
  app.add_option("--radius", radius, "disk radius R [m]");
  app.add_option("--seed", seed, "random seed (bed and initial lattice), 0..18446744073709551615");
  std::optional<std::string> massOpt;
  app.add_option("--mass", massOpt,
                 "mass M of a disk of radius R [kg]; with --import-lammps the mobile disks' mass: KG, or 'file' for "
                 "the file's density x 4/3 pi r^3, per disk when the densities differ (default: the scenario's mass)");
  std::optional<double> maxMemory;
  app.add_option("--max-memory", maxMemory,
                 "refuse a run that needs more memory than this [GB] (default: half the RAM)");
  app.add_option("--dt", dt, "time step [s]");
  app.add_option("--scheme", scheme, "integrator: gear6 (the paper's), gear6-pec2, verlet")
      ->check(CLI::IsMember({"gear6", "gear6-pec2", "verlet"}));
  app.add_flag("--allow-unstable-dt", allowUnstable, "run even if dt is above the stability estimate (warns)");
  app.add_option("--threads", threads, "threads for the step (used from 8,192 disks up; results do not depend on it)");
  app.add_option("--energy-interval", energyInterval, "sampling interval of energy.csv [s]");
  app.add_option("--profile-at", profileAt, "extra height profiles centred on these times [s]")->delimiter(',');
  app.add_option("--bin-width", binWidth, "profile bin width [R]");
  app.add_option("--window", window, "profile averaging window [s]");
  app.add_flag("--no-checkpoint", noCheckpoint, "do not write checkpoint.chk");
  double checkpointEvery = 300;
  app.add_option("--checkpoint-every", checkpointEvery,
                 "also write checkpoint.chk (and energy.csv so far) every S seconds of wall-clock time, so a kill "
                 "loses at most that (default 300; 0: only at the start and the end)");
  long long dumpEvery = 0;
  std::vector<std::string> dumpFormats;
  std::string importLammps;
  app.add_option("--dump-every", dumpEvery, "write a trajectory frame every K steps (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--dump-format", dumpFormats, "trajectory formats: xyz (OVITO), lammps (dump custom), vtp (ParaView)")
      ->delimiter(',')
      ->check(CLI::IsMember({"xyz", "lammps", "dump", "vtp", "vtk"}));
  app.add_option("--import-lammps", importLammps,
                 "start from a 2D LAMMPS data file (atom_style sphere; type 1 mobile, other types fixed); physics "
                 "parameters come from --preset/--scenario");
  int tile = 1;
  std::string exportLammps;
  app.add_option("--tile", tile, "replicate the starting state K times along the chute (same depth, K x longer)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--export-lammps", exportLammps,
                 "write a LAMMPS deck (data file, in.chute, run.sh) of the starting state running --steps/--time, "
                 "and exit");
  bool profile = false;
  app.add_flag("--profile", profile,
               "time the step's phases (predict, neighbour rebuild, pair loop, reduction+corrector, guard, "
               "clusters) and print them after the run");
  app.add_flag("--quiet,-q", quiet, "no progress output");
  app.add_flag("--list-presets", listPresets, "list the presets and exit");
  app.add_flag("--print-scenario", printScenario, "print the scenario JSON that would run, and exit");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parseErrorExit(app, e);
  }
  if (listPresets) {
    for (const auto& p : gran::presets())
      std::cout << p.name << "\t" << p.title << "\n    " << p.description << "\n    full run: " << p.suggestedTime
                << " s\n";
    return 0;
  }
  // Flags checked before anything runs (issue 11, classes 3 and 9): every message names the flag and the range.
  try {
    if (app.count("--out") && outDir.empty())
      throw gran::ValidationError("--out: the output folder is empty; give a folder name");
    if (app.count("--steps") && steps < 0)
      throw gran::ValidationError("--steps = " + std::to_string(steps) + " is out of range: allowed >= 0");
    if (app.count("--time") && !(time >= 0 && time <= 1e9))
      throw gran::ValidationError("--time = " + std::to_string(time) + " is out of range: allowed [0, 1e9] s");
    if (!(checkpointEvery >= 0 && checkpointEvery <= 1e9))
      throw gran::ValidationError("--checkpoint-every = " + std::to_string(checkpointEvery) +
                                  " is out of range: allowed [0, 1e9] s (0: only at the start and the end)");
    if (!(energyInterval > 0 && energyInterval <= 1e9))
      throw gran::ValidationError("--energy-interval = " + std::to_string(energyInterval) +
                                  " is out of range: allowed (0, 1e9] s");
    for (const double t : profileAt)
      if (!(t >= 0 && t <= 1e9))
        throw gran::ValidationError("--profile-at " + std::to_string(t) + " is out of range: allowed [0, 1e9] s");
    if (maxMemory) {
      if (!(*maxMemory > 0 && *maxMemory <= 1e6))
        throw gran::ValidationError("--max-memory = " + std::to_string(*maxMemory) +
                                    " is out of range: allowed (0, 1e6] GB");
      gran::setMemoryLimit(*maxMemory * 1e9);
    }
    if (massOpt && *massOpt != "file") {
      char* end = nullptr;
      const double m = std::strtod(massOpt->c_str(), &end);
      if (massOpt->empty() || *end != '\0' || !(m >= 1e-9 && m <= 1e9))
        throw gran::ValidationError("--mass = '" + *massOpt +
                                    "': allowed a mass in [1e-9, 1e9] kg, or 'file' (with "
                                    "--import-lammps)");
    }
    if (massOpt && *massOpt == "file" && importLammps.empty())
      throw gran::ValidationError("--mass file: only with --import-lammps (the mass from the data file's density)");
    if (seed) {
      // CLI11 would read "-1" as 2^64 - 1: digits only, and the full unsigned 64-bit range.
      const std::string& t = *seed;
      unsigned long long v = 0;
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
        throw gran::ValidationError("--seed = '" + t + "': allowed an integer in [0, 18446744073709551615]");
    }
  } catch (const gran::ValidationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    gran::RunSpec spec;
    if (!resume.empty()) {
      spec.resumeFrom = resume;
      spec.scenarioName = "resumed from " + resume;
      if (angle || roughness || bed || n || radius || seed || massOpt ||
          ((scheme || binWidth || window) && app.count("--tile") == 0))
        throw gran::ValidationError(
            "--resume: a checkpoint continues with its own physics and numerics; of the "
            "parameter overrides only --threads and --dt apply to it (--dt rescales the "
            "Gear values, as a live change does; --scheme, --bin-width and --window apply "
            "together with --tile, which starts a new scenario from the checkpoint's state)");
      spec.resumeThreads = threads;
      if (dt && app.count("--tile") == 0) {
        spec.resumeDt = *dt;
        spec.resumeAllowUnstableDt = allowUnstable;
      }
    } else {
      if (scenarioPath.empty() && presetName.empty()) presetName = "demo";
      gran::SimParams p = scenarioPath.empty() ? gran::preset(presetName) : gran::loadScenario(scenarioPath);
      spec.scenarioName = scenarioPath.empty() ? presetName : scenarioPath;
      if (!importLammps.empty()) {
        gran::LammpsMass mass;
        if (massOpt) {
          mass.rule = *massOpt == "file" ? gran::LammpsMass::Rule::File : gran::LammpsMass::Rule::Value;
          if (*massOpt != "file") mass.value = std::strtod(massOpt->c_str(), nullptr);
        }
        const auto imported = gran::importLammpsData(importLammps, p, 1, mass);
        p = imported.params;
        spec.scenarioName += " + " + importLammps;
        // Warnings are shown even with --quiet: they say the run may not be what the file meant.
        for (const auto& w : imported.warnings) std::cerr << "warning: " << w << "\n";
        if (!quiet)
          for (const auto& note : imported.notes) std::cerr << "import: " << note << "\n";
      }
      if (angle) p.angle = *angle * M_PI / 180.0;
      if (bed) p.bed.roughness = *bed == "rough" ? 1.0 : 0.0;
      if (roughness) p.bed.roughness = *roughness;
      if (n) {
        if (!p.particles.empty()) throw gran::ValidationError("--n: the scenario lists its particles explicitly");
        p.n = *n;
      }
      if (radius) p.radius = *radius;
      if (seed) p.seed = std::stoull(*seed);  // checked above
      if (massOpt && *massOpt != "file" && importLammps.empty()) p.mass = std::strtod(massOpt->c_str(), nullptr);
      if (dt) p.dt = *dt;
      if (scheme)
        p.scheme = *scheme == "gear6"    ? gran::Scheme::Gear6
                   : *scheme == "verlet" ? gran::Scheme::VelocityVerlet
                                         : gran::Scheme::Gear6PEC2;
      if (allowUnstable) p.allowUnstableDt = true;
      if (threads) p.threads = *threads;
      if (binWidth) p.profile.binWidth = *binWidth;
      if (window) p.profile.window = *window;
      p.validate();
      if (printScenario) {
        std::cout << gran::scenarioFileJson(p) << "\n";
        return 0;
      }
      spec.params = p;
      if (time < 0 && steps < 0) {
        for (const auto& info : gran::presets())
          if (info.name == presetName) time = info.suggestedTime;
        if (time < 0) throw gran::ValidationError("--time or --steps: give the length of the run");
      }
    }
    const bool tiled = app.count("--tile") > 0;
    if (tiled || !exportLammps.empty()) {
      // Materialise the starting state: from the checkpoint, or a fresh scenario.
      gran::Simulation base =
          spec.resumeFrom.empty() ? gran::Simulation(spec.params) : gran::loadCheckpoint(spec.resumeFrom);
      if (tiled) {
        // The tiled state is an explicit scenario, so numerics may be chosen afresh (used by the benchmarks).
        spec.params = gran::tiledScenario(base, tile);
        if (scheme)
          spec.params.scheme = *scheme == "gear6"    ? gran::Scheme::Gear6
                               : *scheme == "verlet" ? gran::Scheme::VelocityVerlet
                                                     : gran::Scheme::Gear6PEC2;
        if (threads) spec.params.threads = *threads;
        if (dt) spec.params.dt = *dt;
        if (binWidth) spec.params.profile.binWidth = *binWidth;
        if (window) spec.params.profile.window = *window;
        spec.params.validate();
        spec.resumeFrom.clear();
        spec.scenarioName += " tiled x" + std::to_string(tile);
        if (!exportLammps.empty()) base = gran::Simulation(spec.params);
      }
      if (!exportLammps.empty()) {
        gran::LammpsOptions lo;
        const double dtRun = base.params().dt;
        if (steps >= 0) {
          lo.steps = steps;
        } else if (time >= 0) {
          const auto runSteps = gran::roundedInRange(time / dtRun, 0, 2147483647);
          if (!runSteps)
            throw gran::ValidationError("--time " + std::to_string(time) + " s at dt = " + std::to_string(dtRun) +
                                        " s is more steps than a LAMMPS run takes (2147483647)");
          lo.steps = *runSteps;
        } else {
          lo.steps = 1000;
        }
        lo.thermoInterval = energyInterval;
        gran::writeLammpsDeck(base, lo, exportLammps);
        if (!quiet)
          std::cerr << "wrote LAMMPS deck to " << exportLammps << " (" << lo.steps << " steps; run it with "
                    << exportLammps << "/run.sh [ranks])\n";
        return 0;
      }
    }
    if (time >= 0 && steps >= 0) throw gran::ValidationError("--time and --steps: give only one");
    if (!(time >= 0) && steps < 0) throw gran::ValidationError("--time or --steps: give the length of the run");
    spec.duration = time;
    spec.steps = steps;
    spec.outDir = outDir.empty() ? "out/" + (presetName.empty() ? std::string("run") : presetName) : outDir;
    spec.energyInterval = energyInterval;
    spec.profileTimes = profileAt;
    spec.writeCheckpoint = !noCheckpoint;
    spec.checkpointEvery = checkpointEvery;
    spec.dumpEvery = dumpEvery;
    spec.dumpFormats = dumpFormats;
    spec.profile = profile;
    const bool tty = ::isatty(STDERR_FILENO);
    auto outcome = gran::runBatch(
        spec, quiet ? std::function<void(const gran::RunProgress&)>{}
                    : [tty](const gran::RunProgress& p) { progressBar(p, tty); });
    for (const auto& w : outcome.warnings) std::cerr << "warning: " << w << "\n";
    if (!quiet) {
      std::cerr << "ran " << outcome.stepsDone << " steps in " << outcome.wallSeconds << " s";
      if (outcome.wallSeconds > 0) std::cerr << " (" << outcome.stepsDone / outcome.wallSeconds << " steps/s)";
      std::cerr << "\n";
      for (const auto& f : outcome.files) std::cerr << "wrote " << f << "\n";
    }
    if (profile) printStepProfile(outcome.profile);
    if (!outcome.ok) {
      std::cerr << "error: " << outcome.message << "\n";
      return 3;
    }
    return 0;
  } catch (...) {
    return reportCurrentException();
  }
}
