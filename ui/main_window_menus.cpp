// SPDX-License-Identifier: MIT
// The window's menus as action tables (ActionTable): one table per menu, in menu order. A new feature adds
// its entries here, or from its own file with actionTable()->add(...).
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "action_table.hpp"
#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "glossary.hpp"
#include "gran/io/presets.hpp"
#include "main_window.hpp"
#include "recent_files.hpp"
#include "reproduce_controller.hpp"
#include "reproduce_menu.hpp"
#include "sim_controller.hpp"
#include "text_dialog.hpp"
#include "user_guide.hpp"
#include "viewport_widget.hpp"

namespace ui {

// The menus are tables of actions, one action per line, aligned by hand: clang-format would put every field of
// an action on a line of its own.
// clang-format off

namespace {
constexpr const char* kEllipsis = "\xe2\x80\xa6";
QString dots(const char* text) { return QString(text) + kEllipsis; }
}  // namespace

void MainWindow::buildFileMenu() {
  const QString file = "&File";
  QMenu* presets = m_actions->menu(file + "/&New from preset");
  presets->setToolTipsVisible(true);
  for (const auto& p : gran::presets())
    m_actions->add({file + "/&New from preset", QString::fromStdString(p.title), {},
                    [this, n = QString::fromStdString(p.name)] { loadPreset(n); }, QString::fromStdString(p.description)});
  auto saveAndRemember = [this](const QString& title, const QString& filter, const QString& suffix, auto write) {
    const QString f = askSave(title, filter, suffix);
    if (f.isEmpty()) return;
    const QString e = (m_exporter.get()->*write)(f);
    report(title, e, title + ": saved to " + f);
    if (e.isEmpty()) m_recent->add(f);
  };
  m_actions->add({
      {file, dots("&Open scenario"), QKeySequence::Open, [this] {
         const QString f = QFileDialog::getOpenFileName(this, "Open scenario", QString(), "Scenario (*.json);;All files (*)");
         if (!f.isEmpty()) reportOpen("Open scenario", openScenario(f));
       }},
      {file, dots("&Save scenario as"), QKeySequence::SaveAs,
       [=] { saveAndRemember("Save scenario", "Scenario (*.json)", "json", &Exporter::saveScenario); }},
      {file, "-"},
      {file, dots("&Load checkpoint"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), [this] {
         const QString f = QFileDialog::getOpenFileName(this, "Load checkpoint", QString(), "Checkpoint (*.chk);;All files (*)");
         if (!f.isEmpty()) reportOpen("Load checkpoint", openCheckpoint(f));
       }},
      {file, dots("Save &checkpoint"), QKeySequence::Save,
       [=] { saveAndRemember("Save checkpoint", "Checkpoint (*.chk)", "chk", &Exporter::saveCheckpoint); }},
      {file, "-"},
  });
  m_recent = new RecentFiles(m_actions->menu(file + "/&Recent files"));
  connect(m_recent, &RecentFiles::openRequested, this, [this](const QString& f) {
    const bool scenario = f.endsWith(".json", Qt::CaseInsensitive);
    reportOpen(scenario ? "Open scenario" : "Load checkpoint", scenario ? openScenario(f) : openCheckpoint(f));
  });
  m_actions->add({{file, "-"}, {file, "&Quit", QKeySequence::Quit, [this] { close(); }}});
}

void MainWindow::buildSimulationMenu() {
  const QString sim = "&Simulation";
  auto speed = [this](int dir) { statusBar()->showMessage(m_controls->changeSpeed(dir), 3000); };
  m_actions->add({
      // "Play": a controller starts not running and reports only changes (runningChanged), so the text
      // starts from that state and follows it.
      {sim, "&Play", Qt::Key_Space, [this] { m_controller->togglePause(); }, "Play or pause the run", {}, false,
       false, {}, "play"},
      {sim, "&Step", Qt::Key_Right, [this] { m_controller->stepN(1); }, "Run one step", {}, false, false, {}, "step"},
      {sim, "&N steps", QKeySequence(Qt::SHIFT | Qt::Key_Right),
       [this] { m_controller->stepN(m_controls->stepsPerClick()); }, "Run N steps (set in Run panel)", {}, false,
       false, {}, "stepN"},
      {sim, "&Reset", QKeySequence(Qt::CTRL | Qt::Key_R), [this] { m_controller->reset(); },
       "Restart from the last applied scenario", {}, false, false, {}, "reset"},
      {sim, "-"},
      {sim, "&Faster", Qt::Key_Plus, [=] { speed(+1); }, "Double the real-time factor; above 1000x: as fast as possible"},
      {sim, "S&lower", Qt::Key_Minus, [=] { speed(-1); },
       "Halve the real-time factor (from \"as fast as possible\": real time)"},
      {sim, "-"},
      // The angle is the panel's (the last one sent and applied), never read back from a drawn frame.
      {sim, "Angle +1\xc2\xb0", QKeySequence(Qt::CTRL | Qt::Key_Up), [this] { m_controls->stepAngle(+1); }},
      {sim, "Angle \xe2\x88\x92" "1\xc2\xb0", QKeySequence(Qt::CTRL | Qt::Key_Down), [this] { m_controls->stepAngle(-1); }},
      {sim, "S&mooth bed", {}, [this] { m_controls->setRoughness(0); }},
      {sim, "R&ough bed", {}, [this] { m_controls->setRoughness(1); }},
      {sim, "-"},
  });
  // The integrator, switched live between steps (cmd::SetScheme); only gear6 is the paper's scheme.
  const QString integ = sim + "/&Integrator";
  const std::pair<gran::Scheme, const char*> schemes[] = {
      {gran::Scheme::Gear6, "Gear 6/4 predictor-corrector (the paper's)"},
      {gran::Scheme::Gear6PEC2, "Gear 6/4 with two corrector passes (not the paper's)"},
      {gran::Scheme::VelocityVerlet, "Velocity Verlet (as LAMMPS)"}};
  for (const auto& [scheme, label] : schemes)
    m_actions->add({integ, label, {}, [this, sc = scheme] { m_controller->setScheme(sc); }, {}, "integrator",
                    false, scheme == gran::Scheme::Gear6, static_cast<int>(scheme)});
  connect(m_controller.get(), &SimController::liveApplied, this, [this](const gran::SimParams& p, const QString&) {
    for (QAction* a : m_actions->group("integrator")->actions()) a->setChecked(a->data().toInt() == int(p.scheme));
  });
  connect(m_controller.get(), &SimController::simulationReplaced, this, [this](const gran::SimParams& p) {
    for (QAction* a : m_actions->group("integrator")->actions()) a->setChecked(a->data().toInt() == int(p.scheme));
  });
}

void MainWindow::buildViewMenu() {
  const QString view = "&View";
  const char* colours[] = {"&Plain (paper style)", "By &speed", "By &cluster", "By sp&in"};
  const char* said[] = {"plain (paper style)", "by speed", "by cluster", "by spin"};
  for (int i = 0; i < 4; ++i)
    m_actions->add({view + "/&Colour", colours[i], QKeySequence(Qt::Key_1 + i),
                    [this, i, name = QString(said[i])] {
                      applyViewStyle();
                      rememberViewStyle();
                      // The keys 1-4 work wherever the focus is (issue 13), also on a button or a radio button
                      // of the form, where a typed number is not an edit: say what changed.
                      statusBar()->showMessage(
                          QString("Colour: %1 (View \xe2\x96\xb8 Colour, key %2)").arg(name).arg(i + 1), 5000);
                    },
                    {}, "colour", false, i == 0, i});
  for (int i = 0; i < 2; ++i)
    m_actions->add({view + "/Colour &map", i == 0 ? "&Viridis" : "&Cividis", {},
                    [this] {
                      applyViewStyle();
                      rememberViewStyle();
                    },
                    {}, "colourmap", false, i == 0, i});
  auto style = [this] { applyViewStyle(); };
  m_actions->add({
      {view, "Velocity &sticks", Qt::Key_V, style, {}, {}, true, true, {}, "sticks"},
      {view, "&Bold clusters", Qt::Key_B, style, {}, {}, true, true, {}, "bold"},
      {view, "&Ghost periods and seams", Qt::Key_G, [this] {
         SceneOptions o = m_viewport->sceneOptions();
         o.ghosts = o.seams = m_actions->action("ghosts")->isChecked();
         m_viewport->setSceneOptions(o);
       }, {}, {}, true, true, {}, "ghosts"},
      {view, "&Tilted by the chute angle", Qt::Key_T,
       [this] { m_viewport->setTilted(m_actions->action("tilted")->isChecked()); },
       "Draw the chute tilted (gravity points down) or aligned with the bed", {}, true, false, {}, "tilted"},
  });
  for (int i = 0; i < 2; ++i)
    m_actions->add({view + "/&Level of detail", i == 0 ? "&Automatic (fewer details for tiny disks)" : "&Full detail", {},
                    [this, i] {
                      m_viewport->setDetailMode(DetailMode(i));
                      if (!m_scripted) QSettings().setValue("view/detail", i);
                    },
                    i == 0 ? "Sticks hidden below 3 px of radius, plain dots below 1.5 px: keeps 100,000 disks fluid" : "",
                    "detail", false, i == 0, i});
  m_actions->add({
      {view, "-"},
      {view, "&Fit to view", Qt::Key_F, [this] { m_viewport->fitToView(); }},
      {view, "Zoom &in", QKeySequence::ZoomIn, [this] { m_viewport->zoomIn(); }},
      {view, "Zoom &out", QKeySequence::ZoomOut, [this] { m_viewport->zoomOut(); }},
      {view, "-"},
  });
  for (int i = 0; i < 2; ++i)
    m_actions->add({view + "/T&heme", i == 0 ? "&Light" : "&Dark", {},
                    [this, i] { setTheme(i == 0 ? Theme::Light : Theme::Dark); }, {}, "theme", false, i == 0, i});
  m_actions->add({view, "&Presentation mode", Qt::Key_F11,
                  [this] { togglePresentation(m_actions->action("presentation")->isChecked()); },
                  "Full screen, larger text, side panels hidden", {}, true, false, {}, "presentation"});
  m_actions->add({view, "-"});
  m_actions->place(view, m_controlDock->toggleViewAction());
  m_actions->place(view, m_plotDock->toggleViewAction());
  QAction* profile = m_profileDock->toggleViewAction();
  profile->setText("Step p&rofile");
  profile->setToolTip("Where the step's time goes: predictor, neighbours, pair loop, corrector, guard, clusters");
  m_actions->place(view, profile);
}

void MainWindow::buildExportMenu() {
  const QString exp = "&Export";
  auto saveTo = [this](const QString& title, const QString& filter, const QString& suffix,
                       std::function<QString(const QString&)> write) {
    return [=, this] {
      const QString f = askSave(title, filter, suffix);
      if (!f.isEmpty()) report(title, write(f), title + ": saved to " + f);
    };
  };
  using SF = Exporter::StateFormat;
  const Exporter* x = m_exporter.get();
  m_actions->add({
      {exp, dots("Snapshot as &PNG"), QKeySequence(Qt::CTRL | Qt::Key_E), [this] {
         const QSize s = m_viewport->size() * 2;
         bool ok = false;
         const QString txt = QInputDialog::getText(this, "Snapshot size", "Width x height in pixels (any size, beyond the screen):",
                                                   QLineEdit::Normal, QString("%1x%2").arg(s.width()).arg(s.height()), &ok);
         if (!ok) return;
         const QStringList wh = txt.toLower().split('x');
         const QSize size = wh.size() == 2 ? QSize(wh[0].trimmed().toInt(), wh[1].trimmed().toInt()) : QSize();
         if (!size.isValid() || size.width() < 16 || size.height() < 16) {
           QMessageBox::warning(this, "Snapshot", "Please give the size as WIDTHxHEIGHT, e.g. 3000x1800.");
           return;
         }
         const QString f = askSave("Snapshot as PNG", "PNG image (*.png)", "png");
         if (!f.isEmpty()) report("Snapshot", m_exporter->snapshotPng(f, size), "Snapshot saved to " + f);
       }},
      {exp, dots("Snapshot as &SVG"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
       saveTo("Snapshot as SVG", "SVG image (*.svg)", "svg", [x](const QString& f) { return x->snapshotSvg(f); })},
      {exp, "-"},
      {exp, dots("&Height profiles as CSV"), {},
       saveTo("Height profiles", "CSV (*.csv)", "csv", [x](const QString& f) { return x->profileCsv(f); })},
      {exp, dots("&Energy series as CSV"), {},
       saveTo("Energy series", "CSV (*.csv)", "csv", [x](const QString& f) { return x->energyCsv(f); })},
      {exp, "-"},
      // Formats for other tools (docs/SCALING.md): written on the sim thread from the exact current state.
      {exp, dots("Snapshot as extended &XYZ (OVITO)"), {},
       saveTo("Extended XYZ", "Extended XYZ (*.xyz)", "xyz", [x](const QString& f) { return x->stateFile(SF::Xyz, f); })},
      {exp, dots("Snapshot as LAMMPS &dump"), {},
       saveTo("LAMMPS dump", "LAMMPS dump (*.dump)", "dump", [x](const QString& f) { return x->stateFile(SF::LammpsDump, f); })},
      {exp, dots("Snapshot as &VTP (ParaView)"), {},
       saveTo("VTK PolyData", "VTK PolyData (*.vtp)", "vtp", [x](const QString& f) { return x->stateFile(SF::Vtp, f); })},
      {exp, dots("&LAMMPS deck (data file, input, run.sh)"), {}, [this] {
         bool ok = false;
         const int steps = QInputDialog::getInt(this, "LAMMPS deck", "Steps for LAMMPS to run from the current state:",
                                                100000, 0, 2000000000, 1000, &ok);
         if (!ok) return;
         QSettings st;
         const QString dir = QFileDialog::getExistingDirectory(this, "Folder for the LAMMPS deck", st.value("lastExportDir").toString());
         if (dir.isEmpty()) return;
         st.setValue("lastExportDir", dir);
         report("LAMMPS deck", m_exporter->lammpsDeck(dir, steps),
                "LAMMPS deck written to " + dir + " (run it with run.sh [ranks])");
       }},
      {exp, "-"},
  });
  const auto& plots = m_charts->plots();
  for (int i = 0; i < int(plots.size()); ++i)
    for (bool svg : {false, true})
      m_actions->add({exp + "/Chart: " + plots[std::size_t(i)].name, svg ? dots("as SVG") : dots("as PNG"), {},
                      saveTo("Chart", svg ? "SVG image (*.svg)" : "PNG image (*.png)", svg ? "svg" : "png",
                             [x, i, svg](const QString& f) { return x->chart(i, f, svg); })});
  m_actions->add({{exp, "-"},
                  {exp, "&Copy image", QKeySequence::Copy, [this] {
                     QApplication::clipboard()->setImage(m_viewport->grabFramebuffer());
                     statusBar()->showMessage("View copied to the clipboard", 3000);
                   }}});
}

void MainWindow::buildHelpMenu() {
  const QString help = "&Help";
  m_actions->add({
      {help, "&User guide", QKeySequence::HelpContents,
       [this] { showTextDialog(this, "Chute user guide", userGuideMarkdown(), TextFormat::Markdown, QSize(760, 640)); }},
      {help, "&Glossary", {}, [this] {
         showTextDialog(this, "Glossary: the symbols of the form, the charts and the inspector",
                        "<p>Every field and chart shows its entry as a tooltip. The model: docs/MODEL.md.</p>" +
                            glossaryHtml(),
                        TextFormat::Html, QSize(760, 640));
       }, "Every symbol of the form, the charts and the inspector: meaning and unit"},
      {help, "&Keyboard shortcuts", {}, [this] {
         QString t = "<table>";
         for (QAction* a : m_actions->withShortcuts())
           t += "<tr><td><b>" + a->shortcut().toString(QKeySequence::NativeText) + "</b>&nbsp;&nbsp;</td><td>" +
                a->text().remove('&') + "</td></tr>";
         t += "<tr><td><b>Drag / wheel / double-click</b>&nbsp;&nbsp;</td><td>pan / zoom / fit the view</td></tr>"
              "<tr><td><b>Drag a disk</b>&nbsp;&nbsp;</td><td>pull it on a spring to the pointer</td></tr>"
              "<tr><td><b>Click a disk</b>&nbsp;&nbsp;</td><td>inspect it</td></tr>"
              "<tr><td><b>Shift+click</b>&nbsp;&nbsp;</td><td>place an obstacle (on an obstacle: remove it)</td></tr></table>";
         QMessageBox::information(this, "Keyboard shortcuts", t);
       }},
      {help, "-"},
      {help, "&About Chute", {}, [this] {
         QMessageBox::about(
             this, "About Chute",
             QString("<h3>Chute %1</h3><p>Granular disks flowing down an inclined chute: an interactive molecular "
                     "dynamics simulator and visualiser of the model of T. P\xc3\xb6schel.</p>"
                     "<p><b>How to cite:</b> T. P\xc3\xb6schel, <i>Granular material flowing down an inclined chute: a "
                     "molecular dynamics simulation</i>, J. Phys. II France <b>3</b> (1993) 27\xe2\x80\x93" "40.</p>"
                     "<p>Please also cite this program with its version (%1); every exported file carries the "
                     "scenario, seed, step and time.</p><p>Licence: MIT. Qt %2.</p>")
                 .arg(GRAN_VERSION, qVersion()));
       }},
      {help, "About &Qt", {}, [] { QApplication::aboutQt(); }},
  });
}

void MainWindow::report(const QString& title, const QString& error, const QString& okMessage) {
  if (!error.isEmpty()) QMessageBox::critical(this, title, error + "\n\nNothing was lost: any existing file is unchanged.");
  else if (!okMessage.isEmpty()) statusBar()->showMessage(okMessage, 6000);
}

void MainWindow::reportOpen(const QString& title, const QString& error) {
  if (!error.isEmpty()) QMessageBox::critical(this, title, error + "\n\nThe current run continues unchanged.");
}

QString MainWindow::askSave(const QString& title, const QString& filter, const QString& suffix) {
  QSettings s;
  QFileDialog d(this, title, s.value("lastExportDir").toString(), filter);
  d.setAcceptMode(QFileDialog::AcceptSave);
  d.setDefaultSuffix(suffix);
  if (d.exec() != QDialog::Accepted || d.selectedFiles().isEmpty()) return {};
  const QString f = d.selectedFiles().first();
  s.setValue("lastExportDir", QFileInfo(f).absolutePath());
  return f;
}

// clang-format on

}  // namespace ui
