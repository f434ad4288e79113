// SPDX-License-Identifier: MIT
// Our model in LAMMPS terms (physics.md §6): pair granular with hertz (k = k_N / sqrt(R_eff) per type pair),
// damping velocity (eta = gamma_N M_eff) or mass_velocity (physical bed mass, per-disk masses), tangential
// linear_nohistory with x_gammat = gamma_S / gamma_N and mu; frozen bed; flat walls as fix wall/gran with the same
// law; 2D disks with nve/sphere disc (nve/sphere for I = 2/5 m r^2, nve for fixed_rotation).
#include "gran/io/lammps.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gran/core/numeric.hpp"
#include "gran/core/scenario.hpp"
#include "gran/io/build_info.hpp"
#include "gran/io/io.hpp"
#include "gran/io/text_format.hpp"

namespace gran {
namespace {

using detail::g17;

// How LAMMPS integrates a disk's spin. atom_style sphere derives the moment of inertia from the atom's mass and
// radius, so a disk's own inertia (scenario version 2) is expressible only as one of the two built-in factors,
// or as no rotation at all (fixed_rotation). The order is that of kSpinGroup and kSpinFix.
enum class SpinKind { Disc, Sphere, Fixed };
constexpr const char* kSpinGroup[3] = {"spin_disc", "spin_sphere", "norot"};
constexpr const char* kSpinFix[3] = {"nve/sphere disc", "nve/sphere", "nve"};

SpinKind spinKind(double m, double r, double inertia, std::size_t u) {
  if (std::isinf(inertia)) return SpinKind::Fixed;  // ParticleData: +inf for fixed_rotation
  // 1e-12: the inertia comes back as 1/(1/I) from the engine, a few ulps from the rule's product.
  auto is = [&](double factor) { return std::abs(inertia - factor * m * r * r) <= 1e-12 * inertia; };
  if (is(0.5)) return SpinKind::Disc;
  if (is(0.4)) return SpinKind::Sphere;
  throw ValidationError("lammps export: mobile disk " + std::to_string(u) + " has the moment of inertia " +
                        g17(inertia) + " kg m^2, which LAMMPS cannot hold: atom_style sphere derives I from mass " +
                        "and radius, as m r^2/2 (" + g17(0.5 * m * r * r) + ", fix nve/sphere disc) or 2/5 m r^2 (" +
                        g17(0.4 * m * r * r) + ", fix nve/sphere); allowed: one of those, or fixed_rotation");
}

// "group NAME id a:b c ..." for LAMMPS ids in increasing order, runs written as ranges, 32 entries per line (a
// repeated group command adds to the group).
std::string idGroup(const char* name, const std::vector<std::int64_t>& ids) {
  std::string out;
  std::size_t k = 0;
  while (k < ids.size()) {
    out += std::string("group ") + name + " id";
    for (int entries = 0; entries < 32 && k < ids.size(); ++entries) {
      std::size_t e = k;
      while (e + 1 < ids.size() && ids[e + 1] == ids[e] + 1) ++e;
      out += " " + std::to_string(ids[k]) + (e > k ? ":" + std::to_string(ids[e]) : std::string());
      k = e + 1;
    }
    out += "\n";
  }
  return out;
}

}  // namespace

LammpsDeck lammpsDeck(const Simulation& sim, const LammpsOptions& opt) {
  const SimParams& p = sim.params();
  const ParticleData d = sim.particles();
  const auto& fixed = sim.fixedDisks();
  const std::size_t n = d.x.size();
  if (n == 0) throw ValidationError("lammps export: there are no mobile disks");
  const double r = d.radius[0];
  for (const double ri : d.radius)
    if (ri != r)
      throw ValidationError(
          "lammps export: mobile disks of different radii are not supported (per-type "
          "coefficients assume one mobile radius)");
  // LAMMPS's run command takes at most 2^31 - 1 steps (and its intervals are 32-bit as well).
  constexpr std::int64_t kMaxRun = 2147483647;
  if (opt.steps < 0 || opt.steps > kMaxRun)
    throw ValidationError("lammps export: steps = " + std::to_string(opt.steps) + " is out of range: allowed [0, " +
                          std::to_string(kMaxRun) + "] (LAMMPS's run command)");
  // Each disk's own body (scenario version 2): the mass goes into its per-atom density, the spin into the
  // integrator of its group (spinKind refuses an inertia LAMMPS cannot hold).
  std::vector<SpinKind> spin(n);
  std::vector<std::int64_t> byKind[3];
  bool uniformMass = true;
  for (std::size_t i = 0; i < n; ++i) {
    spin[i] = spinKind(d.mass[i], r, d.inertia[i], i);
    byKind[static_cast<int>(spin[i])].push_back(static_cast<std::int64_t>(i) + 1);  // LAMMPS ids start at 1
    uniformMass = uniformMass && d.mass[i] == d.mass[0];
  }
  int kinds = 0;
  for (const auto& ids : byKind) kinds += ids.empty() ? 0 : 1;
  const double mass = d.mass[0];
  // Fixed disks: one LAMMPS type per distinct radius (types 2, 3, ...).
  std::map<double, int> fixedType;
  for (const auto& f : fixed)
    if (!fixedType.count(f.radius)) fixedType.emplace(f.radius, 2 + static_cast<int>(fixedType.size()));
  const int types = 1 + static_cast<int>(fixedType.size());
  const double L = sim.length();
  double zmin = 0, zmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    zmin = std::min(zmin, d.z[i] - 2 * r);
    zmax = std::max(zmax, d.z[i] + 2 * r);
  }
  for (const auto& f : fixed) {
    zmin = std::min(zmin, f.z - 2 * f.radius);
    zmax = std::max(zmax, f.z + 2 * f.radius);
  }
  // read_data converts an atom_style sphere density to a mass with the sphere volume 4/3 pi r^3, also in 2D
  // (checked: with m/(pi r^2) LAMMPS's kinetic energy came out 4r/3 times ours).
  const double sphereVolume = 4.0 / 3.0 * M_PI * r * r * r;
  const double rhoMobile = mass / sphereVolume;

  LammpsDeck deck;
  std::ostringstream data;
  // The first line is the data file's title (free text to LAMMPS): it names the build (issue 12).
  data << "LAMMPS data file: " << programId() << ", step " << sim.stepCount() << ", t = " << g17(sim.time())
       << " s (x along the bed, y = our z normal to it; type 1 mobile, types >= 2 frozen)\n\n";
  data << n + fixed.size() << " atoms\n" << types << " atom types\n\n";
  data << "0 " << g17(L) << " xlo xhi\n"
       << g17(zmin) << " " << g17(zmax) << " ylo yhi\n"
       << g17(-0.5 * r) << " " << g17(0.5 * r) << " zlo zhi\n\n";
  data << "Atoms # sphere\n\n";
  std::int64_t id = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = uniformMass ? rhoMobile : d.mass[i] / sphereVolume;
    data << id++ << " 1 " << g17(2 * r) << " " << g17(rho) << " " << g17(d.x[i]) << " " << g17(d.z[i]) << " 0\n";
  }
  for (const auto& f : fixed)
    data << id++ << " " << fixedType[f.radius] << " " << g17(2 * f.radius) << " " << g17(rhoMobile) << " " << g17(f.x)
         << " " << g17(f.z) << " 0\n";
  data << "\nVelocities\n\n";
  id = 1;
  // Our spin is counter-clockwise in the (x, z) picture, which is LAMMPS's omega_z in the (x, y) plane.
  for (std::size_t i = 0; i < n; ++i)
    data << id++ << " " << g17(d.vx[i]) << " " << g17(d.vz[i]) << " 0 0 0 " << g17(d.omega[i]) << "\n";
  for (std::size_t k = 0; k < fixed.size(); ++k) data << id++ << " 0 0 0 0 0 0\n";
  deck.data = data.str();

  const auto& cp = p.contact;
  const bool physical = cp.bedMass == BedMassRule::Physical;
  const double meffFF = 0.5 * mass;
  const double xgt = cp.gammaN > 0 ? cp.gammaS / cp.gammaN : 0.0;
  // Against a frozen atom (fix freeze) or a wall, LAMMPS's mass_velocity takes m_eff = m_i, so eta_n0 =
  // gamma_N / 2 gives the paper's M_eff = m_i / 2 and gamma_N the physical m_i (physics.md §1.3), disk by disk.
  const double etaFixedPerMass = physical ? cp.gammaN : 0.5 * cp.gammaN;
  std::ostringstream in;
  in << "# LAMMPS input generated by " << programId() << " from step " << sim.stepCount() << "\n"
     << "# Model: Poeschel 1992 as in docs/MODEL.md; LAMMPS differences are listed in NOTES.txt.\n"
     << "units si\ndimension 2\natom_style sphere\nboundary p m p\ncomm_modify vel yes\n"
     << "newton off\n"
     << "read_data " << opt.dataName << "\n"
     << "group flow type 1\n";
  if (!fixed.empty()) {
    in << "group bed type";
    for (const auto& [rad, t] : fixedType) in << " " << t;
    in << "\n";
  }
  if (kinds > 1)
    for (int k = 0; k < 3; ++k) in << idGroup(kSpinGroup[k], byKind[k]);
  in << "pair_style granular\n";
  auto coeff = [&](int ta, int tb, double ra, double rb) {
    const double reff = ra * rb / (ra + rb);
    // LAMMPS hertz: F = k sqrt(R_eff) delta^1.5, so k = k_N / sqrt(R_eff) gives k_N xi^1.5.
    const double k = cp.kN / std::sqrt(reff);
    const bool bed = tb >= 2;
    in << "pair_coeff " << ta << " " << tb << " hertz " << g17(k) << " ";
    if (bed && (physical || !uniformMass))  // mass_velocity with a frozen partner: m_eff = m_i
      in << g17(etaFixedPerMass) << " tangential linear_nohistory " << g17(xgt) << " " << g17(cp.mu)
         << " damping mass_velocity";
    else if (!uniformMass)  // m_eff = m_i m_j / (m_i + m_j), chute's reduced mass
      in << g17(cp.gammaN) << " tangential linear_nohistory " << g17(xgt) << " " << g17(cp.mu)
         << " damping mass_velocity";
    else
      in << g17(cp.gammaN * meffFF) << " tangential linear_nohistory " << g17(xgt) << " " << g17(cp.mu)
         << " damping velocity";
    if (cp.clampNormal) in << " limit_damping";
    in << "\n";
  };
  coeff(1, 1, r, r);
  for (const auto& [rad, t] : fixedType) coeff(1, t, r, rad);
  for (const auto& [ra, ta] : fixedType)
    for (const auto& [rb, tb] : fixedType)
      if (ta <= tb) in << "pair_coeff " << ta << " " << tb << " hertz 0 0 tangential linear_nohistory 0 0\n";
  in << "neighbor " << g17(p.skin * p.radius) << " bin\nneigh_modify delay 0 every 1 check yes";
  if (!fixed.empty()) {
    for (const auto& [ra, ta] : fixedType)
      for (const auto& [rb, tb] : fixedType)
        if (ta <= tb) in << " exclude type " << ta << " " << tb;
  }
  in << "\n";
  const double a = p.angle;
  in << "fix grav flow gravity " << g17(p.gravity) << " vector " << g17(-std::sin(a)) << " " << g17(-std::cos(a))
     << " 0\n";
  if (!fixed.empty()) in << "fix frz bed freeze\n";
  // Walls (scenario version 2): a line z = z_w of our frame is the plane y = z_w of the deck. fix wall/gran
  // with the pair's law: R_eff = r against a plane, so k = k_N / sqrt(r); m_eff = m_i as against the bed.
  for (std::size_t k = 0; k < p.walls.size(); ++k) {
    const WallParams& w = p.walls[k];
    in << "fix wall" << k + 1 << " flow wall/gran granular hertz " << g17(cp.kN / std::sqrt(r)) << " "
       << g17(etaFixedPerMass) << " tangential linear_nohistory " << g17(xgt) << " " << g17(cp.mu)
       << " damping mass_velocity" << (cp.clampNormal ? " limit_damping" : "") << " yplane "
       << (w.normal > 0 ? g17(w.z) + " NULL" : "NULL " + g17(w.z)) << "\n";
  }
  if (kinds == 1) {
    in << "fix integ flow " << kSpinFix[static_cast<int>(spin[0])] << "\n";
  } else {
    for (int k = 0; k < 3; ++k)
      if (!byKind[k].empty()) in << "fix integ_" << kSpinGroup[k] << " " << kSpinGroup[k] << " " << kSpinFix[k] << "\n";
  }
  in << "fix twod all enforce2d\n";
  in << "timestep " << g17(p.dt) << "\n";
  // compute erotate/sphere assumes I = 2/5 m r^2; nve/sphere disc integrates I = 1/2 m r^2: rescaled by 5/4.
  // Disks of fixed rotation never spin (E_rot = 0).
  in << "compute etr flow ke\n";
  const bool disc = !byKind[0].empty(), sphere = !byKind[1].empty();
  if (kinds == 1 && disc)
    in << "compute erot flow erotate/sphere\nvariable erot equal c_erot*1.25\n";
  else if (kinds == 1 && sphere)
    in << "compute erot flow erotate/sphere\nvariable erot equal c_erot\n";
  else if (!disc && !sphere)
    in << "variable erot equal 0\n";
  else {
    if (disc) in << "compute erot_disc spin_disc erotate/sphere\n";
    if (sphere) in << "compute erot_sphere spin_sphere erotate/sphere\n";
    in << "variable erot equal " << (disc ? "c_erot_disc*1.25" : "") << (disc && sphere ? "+" : "")
       << (sphere ? "c_erot_sphere" : "") << "\n";
  }
  // At most one thermo line per run length (LAMMPS takes a 32-bit interval).
  const double wanted = std::min(opt.thermoInterval / p.dt, static_cast<double>(std::max<std::int64_t>(1, opt.steps)));
  const auto thermoEvery = clampedRound(wanted, 1, kMaxRun);
  in << "thermo_style custom step time c_etr v_erot\nthermo_modify norm no\nthermo " << thermoEvery << "\n";
  if (opt.profiles) {
    // Clamped in double before any conversion (issue 11): nevery x nrepeat must fit LAMMPS's 32-bit interval.
    const auto nevery = clampedRound(p.profile.sampleInterval / p.dt, 1, kMaxRun);
    const auto nrepeat = clampedRound(p.profile.window / p.profile.sampleInterval, 1, kMaxRun / nevery);
    in << "# Height profiles in our bins (width " << g17(p.profile.binWidth) << " R from h = 0), by centre\n"
       << "compute bins flow chunk/atom bin/1d y 0.0 " << g17(p.profile.binWidth * p.radius) << " units box\n"
       << "fix prof flow ave/chunk " << nevery << " " << nrepeat << " " << nevery * nrepeat
       << " bins density/number vx file profile.chunk\n";
  }
  in << "run " << opt.steps << "\n";
  in << "# The final state, readable by chute-cli --import-lammps (docs/SCALING.md)\nwrite_data final.data\n";
  deck.input = in.str();

  deck.runSh =
      "#!/bin/sh\n# Written by " + programId() +
      "\n"
      "# Runs this deck with LAMMPS: ./run.sh [ranks]   (MPIRUN_FLAGS adds mpirun options, e.g. --oversubscribe)\n"
      "set -e\ncd \"$(dirname \"$0\")\"\nP=${1:-1}\n"
      "if [ \"$P\" -gt 1 ]; then\n  exec mpirun ${MPIRUN_FLAGS:-} -np \"$P\" lmp -in in.chute -log log.lammps\n"
      "else\n  exec lmp -in in.chute -log log.lammps\nfi\n";
  deck.notes = {
      std::string("Integrator: LAMMPS uses velocity Verlet (fix nve/sphere); this state came from the ") +
          toString(p.scheme) + " scheme. Gear predictor-corrector cannot be expressed in LAMMPS.",
      "Torque lever arm: between disks LAMMPS applies the tangential force at r - delta/2 but computes the "
      "tangential contact velocity with the full radii; chute uses one lever arm in both (lever_arm = " +
          std::string(toString(cp.leverArm)) + "), an O(delta/R) difference in torques.",
      "Moment of inertia: atom_style sphere derives it from each atom's mass and radius: fix nve/sphere disc "
      "integrates I = m r^2/2, fix nve/sphere I = 2/5 m r^2 (also in 2D), and disks with fixed_rotation are "
      "integrated by fix nve (translation only, the spin stays 0). Each disk here has chute's own inertia (chute "
      "inertia rule = " +
          std::string(toString(p.inertia)) + (sim.bodiesByRule() ? ")." : ", with per-disk bodies)."),
      "Effective mass against the bed: " +
          std::string(physical      ? "damping mass_velocity with the frozen bed gives m_eff = m (physical)."
                      : uniformMass ? "damping velocity with eta = gamma_N M/2 reproduces the paper's M_eff = M/2."
                                    : "damping mass_velocity with eta_n0 = gamma_N/2 and the frozen bed (m_eff = m_i) "
                                      "reproduces the paper's M_eff = m_i/2 disk by disk."),
      "Profiles: fix ave/chunk bins disks by their centre; chute's density is the exact area fraction.",
      "Rotational energy: compute erotate/sphere assumes I = 2/5 m r^2; the thermo column v_erot rescales the disks "
      "integrated with the disc inertia by 5/4.",
      std::string("Mass: read_data turns the density into a mass with the sphere volume 4/3 pi r^3 even in 2D; the "
                  "data file's densities are chosen so that each disk has chute's mass") +
          (uniformMass ? "." : " (per atom: the disks' masses differ)."),
      "Cluster detection (the paper's block rule) has no LAMMPS equivalent; analyse dumps with chute instead.",
  };
  if (!uniformMass)
    deck.notes.push_back(
        "Disks of different masses: damping mass_velocity (eta_n0 = gamma_N) gives m_eff = m_i m_j/(m_i + m_j) "
        "between disks, chute's reduced mass.");
  if (!p.walls.empty())
    deck.notes.push_back(
        "Walls: fix wall/gran granular with the same law (k = k_N/sqrt(r), damping mass_velocity with m_eff = m_i, "
        "linear_nohistory). LAMMPS 29 Sep 2021 uses the full radius in both the tangential velocity and the torque "
        "at a wall, which is chute's lever_arm = radius" +
        std::string(cp.leverArm == LeverArm::Radius ? "." : "; chute's contact_point lever differs by O(xi/R)."));
  if (cp.rotation == RotationConvention::PaperLiteral)
    deck.notes.push_back("rotation = paper_literal has no LAMMPS equivalent: the deck uses the sum convention.");
  return deck;
}

void writeLammpsDeck(const Simulation& sim, const LammpsOptions& opt, const std::string& dir) {
  const LammpsDeck deck = lammpsDeck(sim, opt);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir + "': " + ec.message());
  writeFileAtomic(dir + "/" + opt.dataName, deck.data);
  writeFileAtomic(dir + "/in.chute", deck.input);
  writeFileAtomic(dir + "/run.sh", deck.runSh);
  ::chmod((dir + "/run.sh").c_str(), 0755);
  std::string notes = "Written by " + programId() + " from step " + std::to_string(sim.stepCount()) + ".\n\n";
  notes += "Where LAMMPS cannot express chute's model exactly, and what that changes:\n";
  for (const auto& nt : deck.notes) notes += "- " + nt + "\n";
  notes += "\nScenario (chute JSON, for provenance):\n" + scenarioToJson(sim.params()) + "\n";
  writeFileAtomic(dir + "/NOTES.txt", notes);
}

}  // namespace gran
