// SPDX-License-Identifier: MIT
#include "app_options.hpp"

#include <QCommandLineParser>
#include <QFileInfo>

#include <cstdio>

#include "gran/core/scenario.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/io.hpp"
#include "gran/io/presets.hpp"
#include "gran/study/figures.hpp"
#include "gran/study/sweep_results.hpp"

namespace ui {

bool isScripted(const AppOptions& o) { return !o.screenshot.isEmpty() || o.measure > 0; }

QString checkStartupFiles(const AppOptions& o) {
  try {
    if (!o.checkpoint.isEmpty()) {
      gran::loadCheckpoint(o.checkpoint.toStdString());
    } else if (!o.scenario.isEmpty()) {
      gran::SimParams p = gran::loadScenario(o.scenario.toStdString());
      if (o.seed) p.seed = *o.seed;
      if (o.n && p.particles.empty()) p.n = *o.n;
      gran::Simulation check(p);  // the constructor's checks: stability, overlaps, memory
    }
    if (!o.regimeMap.isEmpty()) gran::sweep::readResults(o.regimeMap.toStdString());  // names the file
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

std::optional<AppOptions> parseAppOptions(const QStringList& args, int* exitCode) {
  QCommandLineParser p;
  p.setApplicationDescription("Granular disks flowing down an inclined chute (after T. Poeschel 1993).");
  p.addHelpOption();
  p.addVersionOption();
  QString names;
  for (const auto& i : gran::presets()) names += (names.isEmpty() ? "" : ", ") + QString::fromStdString(i.name);
  QCommandLineOption preset(
      "preset",
      "Start from preset NAME (" + names +
          "). Default: the first demo (block-free-particles, paused, 1x real time); demo with --n or --seed.",
      "NAME");
  QCommandLineOption scenario("scenario", "Start from a scenario JSON file.", "FILE");
  QCommandLineOption checkpoint("checkpoint", "Continue from a checkpoint file.", "FILE");
  QCommandLineOption regimeMap("regime-map", "Open Explore > Regime map on a sweep database (chute-cli sweep).",
                               "FILE");
  QCommandLineOption seed("seed", "Override the scenario's seed.", "N");
  QCommandLineOption nOpt("n", "Override the number of disks N.", "N");
  QCommandLineOption measure("measure",
                             "Benchmark: measure the same state headless for SECONDS, then displayed for SECONDS after "
                             "2 s of warm-up; print steps/s, frames/s and the GUI thread's time per frame, exit.",
                             "SECONDS");
  QCommandLineOption glFinish("gl-finish",
                              "With --measure: finish GL work after each draw (attributes rasterising "
                              "to the draw time; slightly slower).");
  QCommandLineOption detail("detail", "Level of detail: auto (sticks and then rings dropped for tiny disks) or full.",
                            "MODE");
  QCommandLineOption steps("steps", "With --screenshot: run N steps first. With --record: steps to record.", "N");
  QCommandLineOption record("record",
                            "Record the view (with its overlays) over --steps N steps to FILE (.mp4: H.264 "
                            "or MPEG-4; .gif) and exit.",
                            "FILE");
  QCommandLineOption recordFps("record-fps", "With --record: frames per second of the video, 1..120 (default 30).",
                               "F");
  QCommandLineOption recordSize("record-size", "With --record: video size WIDTHxHEIGHT (default: the view's).", "WxH");
  QCommandLineOption recordSpeed("record-speed",
                                 "With --record: simulated seconds per second of video (default 1: "
                                 "real time).",
                                 "S");
  QCommandLineOption shot("screenshot", "Save a PNG of the main window (after --steps) and exit.", "FILE");
  QCommandLineOption theme("theme", "Colour theme: light or dark.", "THEME");
  QCommandLineOption color("color", "Colour mode: plain, speed, cluster or spin.", "MODE");
  QCommandLineOption tilted("tilted", "Draw the chute tilted by its angle.");
  QCommandLineOption paused("paused", "Start paused.");
  QCommandLineOption size("size", "Window size WIDTHxHEIGHT (e.g. 1400x900).", "WxH");
  QCommandLineOption reproduce("reproduce",
                               "Run figure N (3..17) of the paper, as Reproduce > Fig. N does (with "
                               "--screenshot: saved when its run is done).",
                               "N");
  QCommandLineOption quick("quick", "With --reproduce: all times x 1/4 (a pipeline check; verdicts not meaningful).");
  p.addOptions({nOpt,  measure, glFinish,  detail,     preset,      scenario, checkpoint, seed,
                steps, shot,    theme,     color,      tilted,      paused,   size,       reproduce,
                quick, record,  recordFps, recordSize, recordSpeed, regimeMap});
  p.addPositionalArgument("scenario.json", "Scenario file to open (same as --scenario).", "[scenario.json]");
  auto fail = [&](const QString& msg) -> std::optional<AppOptions> {
    std::fprintf(stderr, "chute-gui: %s\n", qPrintable(msg));
    *exitCode = 2;
    return std::nullopt;
  };
  if (!p.parse(args)) return fail(p.errorText());
  if (p.isSet("help")) {
    std::printf("%s", qPrintable(p.helpText()));
    *exitCode = 0;
    return std::nullopt;
  }
  if (p.isSet("version")) {
    std::printf("chute-gui %s\n", GRAN_VERSION);
    *exitCode = 0;
    return std::nullopt;
  }
  AppOptions o;
  if (p.isSet(preset)) {
    o.preset = p.value(preset);
    try {
      gran::preset(o.preset.toStdString());
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  if (p.isSet(scenario)) o.scenario = p.value(scenario);
  if (!p.positionalArguments().isEmpty()) o.scenario = p.positionalArguments().first();
  if (p.isSet(checkpoint)) o.checkpoint = p.value(checkpoint);
  o.regimeMap = p.value(regimeMap);
  for (const QString& f : {o.scenario, o.checkpoint, o.regimeMap})
    if (!f.isEmpty() && !QFileInfo(f).isReadable()) return fail("cannot read '" + f + "'");
  bool ok = true;
  if (p.isSet(seed)) {
    o.seed = p.value(seed).toULongLong(&ok);
    if (!ok) return fail("--seed expects a non-negative integer");
  }
  if (p.isSet(nOpt)) {
    const int n = p.value(nOpt).toInt(&ok);
    if (!ok || n < 1) return fail("--n expects a positive integer");
    o.n = n;
  }
  if (p.isSet(measure)) {
    o.measure = p.value(measure).toDouble(&ok);
    if (!ok || !(o.measure > 0)) return fail("--measure expects a positive number of seconds");
  }
  o.measureGlFinish = p.isSet(glFinish);
  if (o.measureGlFinish && !(o.measure > 0)) return fail("--gl-finish is only used with --measure SECONDS");
  o.detail = p.value(detail);
  if (!o.detail.isEmpty() && o.detail != "auto" && o.detail != "full") return fail("--detail must be auto or full");
  if (p.isSet(steps)) {
    o.steps = p.value(steps).toLongLong(&ok);
    if (!ok || o.steps < 0) return fail("--steps expects a non-negative integer");
  }
  o.screenshot = p.value(shot);
  o.record = p.value(record);
  if (p.isSet(steps) && o.screenshot.isEmpty() && o.record.isEmpty())
    return fail("--steps is only used with --screenshot FILE or --record FILE");
  if (!o.record.isEmpty()) {
    if (!o.screenshot.isEmpty()) return fail("--record and --screenshot cannot be combined");
    if (!p.isSet(steps)) return fail("--record needs --steps N (how many steps to record)");
    const QString suffix = QFileInfo(o.record).suffix().toLower();
    if (suffix != "mp4" && suffix != "gif") return fail("--record: the file name must end in .mp4 or .gif");
  }
  for (const QCommandLineOption* opt : {&recordFps, &recordSize, &recordSpeed})
    if (p.isSet(*opt) && o.record.isEmpty())
      return fail("--" + opt->names().first() + " is only used with --record FILE");
  if (p.isSet(recordFps)) {
    o.recordFps = p.value(recordFps).toInt(&ok);
    if (!ok || o.recordFps < 1 || o.recordFps > 120) return fail("--record-fps expects an integer in 1..120");
  }
  if (p.isSet(recordSize)) {
    const QStringList wh = p.value(recordSize).split('x');
    const int w = wh.size() == 2 ? wh[0].toInt() : 0, h = wh.size() == 2 ? wh[1].toInt() : 0;
    if (w < 16 || h < 16 || w > 7680 || h > 4320) return fail("--record-size expects WIDTHxHEIGHT, 16x16 to 7680x4320");
    o.recordSize = QSize(w, h);
  }
  if (p.isSet(recordSpeed)) {
    o.recordSpeed = p.value(recordSpeed).toDouble(&ok);
    if (!ok || !(o.recordSpeed > 0) || o.recordSpeed > 1e4)
      return fail("--record-speed expects a number in (0, 10000]");
  }
  o.theme = p.value(theme);
  if (!o.theme.isEmpty() && o.theme != "light" && o.theme != "dark") return fail("--theme must be light or dark");
  o.color = p.value(color);
  if (!o.color.isEmpty() && !QStringList{"plain", "speed", "cluster", "spin"}.contains(o.color))
    return fail("--color must be plain, speed, cluster or spin");
  o.tilted = p.isSet(tilted);
  o.paused = p.isSet(paused);
  if (p.isSet(size)) {
    const QStringList wh = p.value(size).split('x');
    const int w = wh.size() == 2 ? wh[0].toInt() : 0, h = wh.size() == 2 ? wh[1].toInt() : 0;
    if (w < 200 || h < 150) return fail("--size expects WIDTHxHEIGHT, at least 200x150");
    o.size = QSize(w, h);
  }
  if (p.isSet(reproduce)) {
    o.reproduce = p.value(reproduce).toInt(&ok);
    const auto& figs = gran::repro::figures();
    if (!ok || o.reproduce < figs.front().number || o.reproduce > figs.back().number)
      return fail(QString("--reproduce expects one of the paper's figures with data, %1..%2")
                      .arg(figs.front().number)
                      .arg(figs.back().number));
  }
  o.quick = p.isSet(quick);
  if (o.quick && o.reproduce == 0) return fail("--quick is only used with --reproduce N");
  o.firstDemo = !p.isSet(preset) && o.scenario.isEmpty() && o.checkpoint.isEmpty() && o.screenshot.isEmpty() &&
                o.record.isEmpty() && !(o.measure > 0) && o.reproduce == 0 && !o.n && !o.seed;
  return o;
}

}  // namespace ui
