// SPDX-License-Identifier: MIT
#include "glossary.hpp"

#include <QtGlobal>

namespace ui {

const std::vector<GlossaryEntry>& glossary() {
  // Units as the form and the charts show them. physics.md and docs/MODEL.md hold the model these come from.
  // clang-format off
  static const std::vector<GlossaryEntry> list = {
      {"N", "N", "Number of mobile disks.", "\xe2\x80\x93"},
      {"R", "R", "Radius of the mobile disks (the paper's 20 m; the bouncy presets use R = 1). A disk's mass M is given at radius R; other radii scale it by area.", "m"},
      {"k_N", "k_N", "Hertz stiffness of a contact: the elastic force is k_N \xce\xbe^1.5 (Pöschel eq. 3).", "N/m^1.5"},
      {"gamma_N", "\xce\xb3_N", "Normal damping rate: the dashpot force \xce\xb3_N M_eff v_n along the line of centres (eq. 3). Large \xce\xb3_N: contacts do not bounce.", "1/s"},
      {"e", "e", "Coefficient of restitution: the ratio of the separation speed to the impact speed of a head-on impact of two disks at sqrt(g R), found by solving the damped Hertz collision. 0: no bounce; 1: elastic.", "\xe2\x80\x93"},
      {"gamma_S", "\xce\xb3_S", "Shear damping rate: the tangential force is min(\xce\xb3_S M_eff v_t, \xce\xbc F_N) in magnitude (eq. 4): viscous up to the Coulomb limit; no memory (no tangential spring).", "1/s"},
      {"mu", "\xce\xbc", "Coulomb friction coefficient: caps the shear force at \xce\xbc F_N.", "\xe2\x80\x93"},
      {"dt", "dt", "Time step of the integrator (Gear 6/4 predictor-corrector by default).", "s"},
      {"dt_max", "dt_max", "The engine's stability estimate: the largest dt its integrator keeps stable for the current contacts and for a dense pile (docs/STABILITY.md). dt/dt_max above 1: expect a blow-up.", "s"},
      {"lambda", "\xce\xbb", "Cluster distance: two disks whose centres stay within \xce\xbb R of each other for the persistence time are bonded (physics.md §1.8).", "R"},
      {"persistence", "T_c", "Persistence time of the cluster rule: how long a pair must stay within \xce\xbb R to bond. A cluster (block) is a connected group of bonded disks.", "s"},
      {"window", "profile window", "The height profiles are averaged over this much simulated time (a snapshot every 0.01 s).", "s"},
      {"seed", "seed", "Seeds the random rough bed and the jitter of the initial lattice: the same seed gives the same run, bit for bit.", "\xe2\x80\x93"},
      {"angle", "\xce\xb1", "Chute inclination: gravity is turned by \xce\xb1 (the chute itself is drawn horizontal unless View \xe2\x96\xb8 Tilted).", "\xc2\xb0"},
      {"roughness", "r", "Bed roughness: 0 = touching bed disks (smooth), 1 = the paper's random rough bed (gaps up to its interval).", "\xe2\x80\x93"},
      {"steps", "N steps", "Steps run by \"N steps\" (Shift+Right).", "\xe2\x80\x93"},
      {"speed", "speed", "Simulated seconds per wall-clock second, or as fast as the machine can.", "\xc3\x97 real time"},
      {"t", "t", "Simulated time since the start of the run.", "s"},
      {"h", "h", "Height above the bed-centre line (the line through the bed disks' centres).", "m"},
      {"E_tr", "E_tr", "Translational kinetic energy of the mobile disks, \xce\xa3 \xc2\xbd m v^2.", "J"},
      {"E_rot", "E_rot", "Rotational kinetic energy, \xce\xa3 \xc2\xbd I \xcf\x89^2 (I = \xc2\xbd m r^2 with the default inertia \"disk\").", "J"},
      {"E_pot", "E_pot", "Potential energy in the tilted gravity, \xce\xa3 m g (z cos \xce\xb1 + x sin \xce\xb1), x unwrapped across the periodic seam.", "J"},
      {"E_el", "E_el", "Elastic energy stored in the contacts, \xce\xa3 2/5 k_N \xce\xbe^2.5.", "J"},
      {"W_diss", "W_diss", "Work dissipated by the normal dashpots and the shear forces since the start (E_tr + E_rot + E_pot + E_el + W_diss stays constant in a stable run).", "J"},
      {"rho", "\xcf\x81(h)", "Density profile: the area fraction covered by disks in the slab at height h (exact disk-strip areas).", "\xe2\x80\x93"},
      {"v_x", "\xe2\x9f\xa8v_x\xe2\x9f\xa9(h)", "Mean horizontal velocity in the slab at height h, mass-weighted over the profile window; negative = down the slope, as in the paper.", "m/s"},
      {"c", "c(h)", "Cluster density: the fraction of the disks in the slab at height h that belong to a cluster.", "\xe2\x80\x93"},
      {"v", "v", "Velocity of a disk (its stick points along it; its length is v / v_max of the frame, in units of the disk's radius).", "m/s"},
      {"omega", "\xcf\x89", "Spin (angular velocity) of a disk; + = counter-clockwise.", "rad/s"},
      {"xi", "\xce\xbe", "Overlap of two disks in contact, r_i + r_j minus the distance of their centres.", "m"},
      {"F_N", "F_N", "Normal contact force: k_N \xce\xbe^1.5 + \xce\xb3_N M_eff v_n.", "N"},
      {"F_t", "F_t", "Shear (tangential) contact force: min(\xce\xb3_S M_eff v_t, \xce\xbc F_N) in magnitude.", "N"},
      {"L", "L", "Chute length: the period of the chute in x (fitted to a whole number of bed disks).", "m"},
  };
  // clang-format on
  return list;
}

const GlossaryEntry* glossaryEntry(const QString& key) {
  for (const GlossaryEntry& e : glossary())
    if (key == QLatin1String(e.key)) return &e;
  return nullptr;
}

namespace {

QString line(const GlossaryEntry& e) {
  return QString("<b>%1</b> [%2]: %3")
      .arg(QString::fromUtf8(e.symbol).toHtmlEscaped(), QString::fromUtf8(e.unit).toHtmlEscaped(),
           QString::fromUtf8(e.meaning).toHtmlEscaped());
}

const GlossaryEntry& entry(const char* key) {
  const GlossaryEntry* e = glossaryEntry(QLatin1String(key));
  if (!e) qFatal("glossary: no entry '%s'", key);
  return *e;
}

}  // namespace

QString glossaryTip(const char* key, const QString& action) { return glossaryTip({key}, action); }

QString glossaryTip(std::initializer_list<const char*> keys, const QString& action) {
  QString t = "<p style='white-space:normal'>";
  bool first = true;
  for (const char* k : keys) {
    t += (first ? "" : "<br>") + line(entry(k));
    first = false;
  }
  if (!action.isEmpty()) t += "<br><i>" + action.toHtmlEscaped() + "</i>";
  return t + "</p>";
}

QString glossaryHtml() {
  QString t =
      "<table cellpadding='3'><tr><th align='left'>Symbol</th><th align='left'>Unit</th>"
      "<th align='left'>Meaning</th></tr>";
  for (const GlossaryEntry& e : glossary())
    t += QString("<tr><td><b>%1</b></td><td>%2</td><td>%3</td></tr>")
             .arg(QString::fromUtf8(e.symbol).toHtmlEscaped(), QString::fromUtf8(e.unit).toHtmlEscaped(),
                  QString::fromUtf8(e.meaning).toHtmlEscaped());
  return t + "</table>";
}

}  // namespace ui
