// SPDX-License-Identifier: MIT
#include "gran/io/trajectory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "gran/io/build_info.hpp"
#include "gran/io/io.hpp"
#include "gran/io/text_format.hpp"

namespace gran {
namespace {

using detail::g17;

struct Rows {
  ParticleData d;
  std::vector<FixedDisk> fixed;
  std::vector<int> cluster;
  std::size_t total() const { return d.x.size() + fixed.size(); }
};

Rows rows(const Simulation& sim) {
  Rows r;
  sim.particles(r.d);
  r.fixed = sim.fixedDisks();
  r.cluster = sim.clusters().clusterId;
  r.cluster.resize(r.d.x.size(), -1);
  return r;
}

// A box height that contains everything (the z extent OVITO/ParaView show), from the bed to the top disk.
void zRange(const Rows& r, double& lo, double& hi) {
  lo = 0;
  hi = 0;
  for (std::size_t i = 0; i < r.d.x.size(); ++i) {
    lo = std::min(lo, r.d.z[i] - r.d.radius[i]);
    hi = std::max(hi, r.d.z[i] + r.d.radius[i]);
  }
  for (const auto& f : r.fixed) {
    lo = std::min(lo, f.z - f.radius);
    hi = std::max(hi, f.z + f.radius);
  }
}

}  // namespace

TrajectoryFormat parseTrajectoryFormat(const std::string& name) {
  if (name == "xyz") return TrajectoryFormat::Xyz;
  if (name == "lammps" || name == "dump") return TrajectoryFormat::LammpsDump;
  if (name == "vtp" || name == "vtk") return TrajectoryFormat::Vtp;
  throw ValidationError("dump format '" + name + "' is unknown: allowed xyz, lammps, vtp");
}

std::string xyzFrame(const Simulation& sim) {
  const Rows r = rows(sim);
  double lo, hi;
  zRange(r, lo, hi);
  const double L = sim.length(), R = sim.params().radius;
  std::ostringstream os;
  os << r.total() << "\n";
  // Extended XYZ comment line (OVITO): cell vectors, column layout, periodicity (x only), time.
  os << "Lattice=\"" << g17(L) << " 0 0 0 " << g17(hi - lo) << " 0 0 0 " << g17(R) << "\" Origin=\"0 " << g17(lo) << " "
     << g17(-0.5 * R) << "\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:omega:R:1:cluster:I:1 "
     << "pbc=\"T F F\" Time=" << g17(sim.time()) << " Step=" << sim.stepCount() << " Program=\"" << programId()
     << "\"\n";  // the build that wrote the frame (issue 12); extended XYZ keeps unknown keys as attributes
  for (std::size_t i = 0; i < r.d.x.size(); ++i)
    os << "F " << g17(r.d.x[i]) << " " << g17(r.d.z[i]) << " 0 " << g17(r.d.vx[i]) << " " << g17(r.d.vz[i]) << " 0 "
       << g17(r.d.radius[i]) << " " << g17(r.d.omega[i]) << " " << r.cluster[i] << "\n";
  for (const auto& f : r.fixed) os << "B " << g17(f.x) << " " << g17(f.z) << " 0 0 0 0 " << g17(f.radius) << " 0 -1\n";
  return os.str();
}

std::string lammpsDumpFrame(const Simulation& sim) {
  const Rows r = rows(sim);
  double lo, hi;
  zRange(r, lo, hi);
  const double L = sim.length(), R = sim.params().radius;
  std::ostringstream os;
  // ITEM: UNITS and ITEM: TIME are the two items LAMMPS's own dump writes before ITEM: TIMESTEP (dump_modify
  // units/time yes), the only ones its read_dump accepts there (it skips their value lines unparsed; checked
  // with LAMMPS 29 Sep 2021, tests/interop); OVITO skips ITEM sections it does not use. The units line names
  // the build that wrote the frame after the unit style (issue 12): the dump has no comment lines.
  os << "ITEM: UNITS\nsi " << programId() << "\nITEM: TIME\n" << g17(sim.time()) << "\n";
  os << "ITEM: TIMESTEP\n" << sim.stepCount() << "\nITEM: NUMBER OF ATOMS\n" << r.total() << "\n";
  os << "ITEM: BOX BOUNDS pp ff pp\n0 " << g17(L) << "\n"
     << g17(lo) << " " << g17(hi) << "\n"
     << g17(-0.5 * R) << " " << g17(0.5 * R) << "\n";
  os << "ITEM: ATOMS id type x y z vx vy vz radius omegaz cluster\n";
  std::int64_t id = 1;
  for (std::size_t i = 0; i < r.d.x.size(); ++i)
    os << id++ << " 1 " << g17(r.d.x[i]) << " " << g17(r.d.z[i]) << " 0 " << g17(r.d.vx[i]) << " " << g17(r.d.vz[i])
       << " 0 " << g17(r.d.radius[i]) << " " << g17(r.d.omega[i]) << " " << r.cluster[i] << "\n";
  for (const auto& f : r.fixed)
    os << id++ << " 2 " << g17(f.x) << " " << g17(f.z) << " 0 0 0 0 " << g17(f.radius) << " 0 -1\n";
  return os.str();
}

std::string vtpFrame(const Simulation& sim) {
  const Rows r = rows(sim);
  const std::size_t n = r.d.x.size(), total = r.total();
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
     << "<!-- " << programId() << ": step " << sim.stepCount() << ", t = " << g17(sim.time())
     << " s; type 1 mobile, 2 fixed; (x, y) = (along the bed, normal to it) -->\n"
     << "<PolyData>\n<Piece NumberOfPoints=\"" << total << "\" NumberOfVerts=\"" << total
     << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << g17(r.d.x[i]) << " " << g17(r.d.z[i]) << " 0\n";
  for (const auto& f : r.fixed) os << g17(f.x) << " " << g17(f.z) << " 0\n";
  os << "</DataArray>\n</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  os << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << g17(r.d.radius[i]) << "\n";
  for (const auto& f : r.fixed) os << g17(f.radius) << "\n";
  os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << g17(r.d.vx[i]) << " " << g17(r.d.vz[i]) << " 0\n";
  for (std::size_t k = 0; k < r.fixed.size(); ++k) os << "0 0 0\n";
  os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"omega\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << g17(r.d.omega[i]) << "\n";
  for (std::size_t k = 0; k < r.fixed.size(); ++k) os << "0\n";
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"cluster\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << r.cluster[i] << "\n";
  for (std::size_t k = 0; k < r.fixed.size(); ++k) os << "-1\n";
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << "1\n";
  for (std::size_t k = 0; k < r.fixed.size(); ++k) os << "2\n";
  os << "</DataArray>\n</PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < total; ++i) os << i << "\n";
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < total; ++i) os << i + 1 << "\n";
  os << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return os.str();
}

TrajectoryWriter::TrajectoryWriter(std::string dir, std::vector<TrajectoryFormat> formats)
    : m_dir(std::move(dir)), m_formats(std::move(formats)) {
  for (const auto f : m_formats) {
    if (f == TrajectoryFormat::Vtp) continue;
    const std::string final = m_dir + (f == TrajectoryFormat::Xyz ? "/traj.xyz" : "/traj.dump");
    m_partials.emplace_back(final + ".partial", final);
  }
}

TrajectoryWriter::~TrajectoryWriter() {
  if (m_closed) return;
  // Not closed: the run failed or was abandoned; the trajectory is incomplete and keeps no final name.
  for (auto& f : m_partials) ::unlink(f.path().c_str());
}

void TrajectoryWriter::write(const Simulation& sim) {
  std::size_t partial = 0;
  for (const auto f : m_formats) {
    if (f == TrajectoryFormat::Vtp) {
      char name[64];
      std::snprintf(name, sizeof name, "traj_%06d.vtp", m_frames);
      writeFileAtomic(m_dir + "/" + name, vtpFrame(sim));
      m_vtpFrames.emplace_back(sim.time(), name);
      std::ostringstream pvd;
      pvd << "<?xml version=\"1.0\"?>\n<!-- " << programId() << " -->\n"
          << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "<Collection>\n";
      for (const auto& [t, file] : m_vtpFrames)
        pvd << "<DataSet timestep=\"" << g17(t) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
      pvd << "</Collection>\n</VTKFile>\n";
      writeFileAtomic(m_dir + "/traj.pvd", pvd.str());
      continue;
    }
    m_partials[partial++].append(f == TrajectoryFormat::Xyz ? xyzFrame(sim) : lammpsDumpFrame(sim));
  }
  ++m_frames;
}

std::vector<std::string> TrajectoryWriter::close() {
  std::vector<std::string> done;
  for (auto& f : m_partials) f.finish();  // every file flushed and closed before any gets its final name
  for (auto& f : m_partials) {
    const std::string& p = f.path();
    const std::string final = p.substr(0, p.size() - std::string(".partial").size());
    if (std::rename(p.c_str(), final.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + p + "' to '" + final + "': " + std::strerror(errno));
    done.push_back(final);
  }
  m_closed = true;
  if (!m_vtpFrames.empty()) done.push_back(m_dir + "/traj.pvd");
  return done;
}

LammpsImport importLammpsData(const std::string& path, const SimParams& base, int mobileType, LammpsMass massRule) {
  std::error_code fsErr;
  if (std::filesystem::is_directory(path, fsErr))
    throw ValidationError("LAMMPS data file '" + path + "' is a folder, not a data file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open LAMMPS data file '" + path + "'");
  int lineNo = 0;
  auto fail = [&](int line, const std::string& what) -> void {
    throw ValidationError(path + ":" + std::to_string(line) + ": " + what);
  };
  // Strict numbers (issue 11, class 5): the whole token, no trailing text ("26.89xyz"), finite.
  auto real = [&](std::string t, const std::string& what) {
    if (!t.empty() && t[0] == '+') t.erase(0, 1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
      fail(lineNo, what + " '" + t + "' is not a number");
    if (!std::isfinite(v)) fail(lineNo, what + " '" + t + "' is not a finite number");
    return v;
  };
  auto whole = [&](const std::string& t, const std::string& what, long long lo, long long hi) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range && ptr == t.data() + t.size())
      fail(lineNo,
           what + " " + t + " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    if (ec != std::errc() || ptr != t.data() + t.size() || t.empty())
      fail(lineNo, what + " '" + t + "' is not an integer");
    if (v < lo || v > hi)
      fail(lineNo,
           what + " " + t + " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  // The data file format's section and header keywords (LAMMPS read_data); any other line is refused.
  // Keyword lists packed by hand (clang-format would give each keyword a line of its own).
  // clang-format off
  static const std::vector<std::string> kSections = {
      "Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies", "Bonds", "Angles", "Dihedrals",
      "Impropers", "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs", "Angle Coeffs", "Dihedral Coeffs",
      "Improper Coeffs", "BondBond Coeffs", "BondAngle Coeffs", "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs",
      "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs", "BondBond13 Coeffs", "AngleAngle Coeffs"};
  static const std::vector<std::string> kHeader = {
      "atoms", "bonds", "angles", "dihedrals", "impropers", "atom types", "bond types", "angle types",
      "dihedral types", "improper types", "extra bond per atom", "extra angle per atom", "extra dihedral per atom",
      "extra improper per atom", "extra special per atom", "ellipsoids", "lines", "triangles", "bodies",
      "xlo xhi", "ylo yhi", "zlo zhi", "xy xz yz"};
  // clang-format on
  std::string line;
  long long atoms = -1;
  double xlo = 0, xhi = 0;
  bool haveX = false;
  struct Atom {
    long long type;
    double d, rho, x, y;
    double vx = 0, vy = 0, w = 0;
    int line = 0;
  };
  std::map<long long, Atom> byId;
  std::string section;
  std::getline(in, line);
  ++lineNo;  // first line is a title
  while (std::getline(in, line)) {
    ++lineNo;
    std::string body = line;
    std::string style;
    const auto hash = body.find('#');
    if (hash != std::string::npos) {
      style = body.substr(hash + 1);
      body = body.substr(0, hash);
    }
    std::istringstream ls(body);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    std::string joined;
    for (const auto& t : tok) joined += (joined.empty() ? "" : " ") + t;
    if (std::find(kSections.begin(), kSections.end(), joined) != kSections.end()) {
      section = joined;
      if (section == "Atoms") {
        std::istringstream ss(style);
        std::string st;
        ss >> st;
        if (!st.empty() && st != "sphere")
          fail(lineNo, "atom style '" + st + "' is not supported (use atom_style sphere)");
      }
      continue;
    }
    if (section.empty()) {
      bool known = false;
      for (const auto& k : kHeader) {
        std::istringstream ks(k);
        std::vector<std::string> kw;
        for (std::string t; ks >> t;) kw.push_back(t);
        if (tok.size() > kw.size() &&
            std::equal(kw.begin(), kw.end(), tok.end() - static_cast<std::ptrdiff_t>(kw.size()))) {
          known = true;
          if (k == "atoms") atoms = whole(tok[0], "the atom count", 0, 1LL << 40);
          if (k == "xlo xhi") {
            xlo = real(tok[0], "xlo");
            xhi = real(tok[1], "xhi");
            if (!(xhi > xlo)) fail(lineNo, "xhi must be larger than xlo (the chute length is xhi - xlo)");
            haveX = true;
          }
          if (k == "xy xz yz") fail(lineNo, "triclinic boxes are not supported");
          break;
        }
      }
      if (!known) fail(lineNo, "not a LAMMPS data file header line: '" + joined + "'");
      continue;
    }
    if (section == "Atoms") {
      if (tok.size() != 7 && tok.size() != 10)
        fail(lineNo,
             "an atom_style sphere line has 7 values (id type diameter density x y z) or 10 (with image "
             "flags), this one has " +
                 std::to_string(tok.size()));
      const long long id = whole(tok[0], "atom id", 1, 1LL << 62);
      Atom a{whole(tok[1], "atom type", 1, 1 << 30), real(tok[2], "diameter"), real(tok[3], "density"),
             real(tok[4], "x"), real(tok[5], "y")};
      a.line = lineNo;
      const double z = real(tok[6], "z");
      if (std::abs(z) > 1e-9 * std::max(1.0, a.d)) fail(lineNo, "z must be 0 in a 2D data file");
      if (!(a.d > 0)) fail(lineNo, "diameter must be > 0");
      if (tok.size() == 10)
        for (int k = 7; k < 10; ++k) whole(tok[static_cast<std::size_t>(k)], "image flag", -(1LL << 40), 1LL << 40);
      if (!byId.emplace(id, a).second) fail(lineNo, "atom id " + tok[0] + " appears twice");
    } else if (section == "Velocities") {
      if (tok.size() != 7) fail(lineNo, "a sphere Velocities line has 7 values: id vx vy vz wx wy wz");
      const long long id = whole(tok[0], "atom id", 1, 1LL << 62);
      auto it = byId.find(id);
      if (it == byId.end()) fail(lineNo, "velocity for unknown atom id " + tok[0]);
      it->second.vx = real(tok[1], "vx");
      it->second.vy = real(tok[2], "vy");
      // A 2D state has no velocity out of the plane and spins only about z (LAMMPS: fix enforce2d); a file
      // with them is not a 2D state, and dropping them would change its energy without a word.
      const double vz = real(tok[3], "vz"), wx = real(tok[4], "wx"), wy = real(tok[5], "wy");
      if (vz != 0 || wx != 0 || wy != 0)
        fail(lineNo, "atom " + tok[0] + " has vz, wx or wy != 0: not a 2D state (run LAMMPS with fix enforce2d)");
      it->second.w = real(tok[6], "wz");
    }
    // Other sections (Masses, coefficients, topology) carry nothing chute reads: atom_style sphere has per-atom
    // masses from the density, and the physics comes from the scenario.
  }
  if (atoms < 0) fail(lineNo, "missing the 'N atoms' header line");
  if (!haveX) fail(lineNo, "missing the 'xlo xhi' header line");
  if (static_cast<long long>(byId.size()) != atoms)
    fail(lineNo, "the header says " + std::to_string(atoms) + " atoms but the Atoms section has " +
                     std::to_string(byId.size()));
  LammpsImport out;
  SimParams p = base;
  p.particles.clear();
  double r = -1, rho = -1;
  bool uniformRho = true;
  int movingFixed = 0;
  for (const auto& [id, a] : byId) {
    if (a.type != mobileType) {
      movingFixed += (a.vx != 0 || a.vy != 0 || a.w != 0) ? 1 : 0;
      continue;
    }
    if (r < 0) {
      r = 0.5 * a.d;
      rho = a.rho;
    } else if (0.5 * a.d != r) {
      throw ValidationError(path + ":" + std::to_string(a.line) + ": atom " + std::to_string(id) +
                            ": mobile disks of different diameters are not supported");
    } else if (a.rho != rho) {
      uniformRho = false;
    }
  }
  if (r < 0) throw ValidationError(path + ": no atoms of the mobile type " + std::to_string(mobileType));
  p.radius = r;
  // The mass rule is explicit (issue 11, class 5): LAMMPS read_data makes density x 4/3 pi r^3 even in 2D, and
  // a file written for `set type 1 mass 1.0` carries a meaningless density.
  const double fileMass = rho * 4.0 / 3.0 * M_PI * r * r * r;
  switch (massRule.rule) {
    case LammpsMass::Rule::Scenario: p.mass = base.mass; break;
    case LammpsMass::Rule::Value: p.mass = massRule.value; break;
    case LammpsMass::Rule::File: p.mass = fileMass; break;
  }
  p.length = xhi - xlo;
  p.bed.enabled = false;  // the file's fixed atoms are the bed
  int ownMass = 0;
  for (const auto& [id, a] : byId) {
    const bool mobile = a.type == mobileType;
    ParticleInit q;
    q.x = a.x - xlo;
    q.z = a.y;
    q.vx = mobile ? a.vx : 0.0;
    q.vz = mobile ? a.vy : 0.0;
    q.omega = mobile ? a.w : 0.0;
    q.radius = 0.5 * a.d;
    q.fixed = !mobile;
    // --mass file with mixed densities (e.g. a deck exported with per-disk masses): each such disk keeps its
    // own mass (scenario version 2); its inertia follows the scenario's rule with that mass, as in LAMMPS.
    if (massRule.rule == LammpsMass::Rule::File && mobile && a.rho != rho) {
      q.mass = a.rho * 4.0 / 3.0 * M_PI * r * r * r;
      ++ownMass;
    }
    p.particles.push_back(q);
  }
  try {
    p.validate();
  } catch (const ValidationError& e) {
    throw ValidationError(path + ": " + e.what());
  }
  out.params = p;
  const char* source = massRule.rule == LammpsMass::Rule::Scenario ? "the scenario's mass"
                       : massRule.rule == LammpsMass::Rule::Value  ? "--mass"
                                                                   : "the file's density x 4/3 pi r^3 (as LAMMPS)";
  out.notes.push_back(
      "mass " + g17(p.mass) + " kg per mobile disk from " + std::string(source) +
      (ownMass > 0 ? " (" + std::to_string(ownMass) + " disks of other densities: their own masses)" : std::string()));
  if (massRule.rule != LammpsMass::Rule::File && (!uniformRho || std::abs(fileMass - p.mass) > 1e-9 * p.mass))
    out.warnings.push_back(path + ": the file's densities give " +
                           (uniformRho ? g17(fileMass) + " kg per mobile disk" : std::string("different masses")) +
                           " (LAMMPS read_data: density x 4/3 pi r^3), but " + g17(p.mass) + " kg from " + source +
                           " is used; --mass file takes the file's, --mass KG sets it");
  if (movingFixed > 0)
    out.warnings.push_back(path + ": " + std::to_string(movingFixed) +
                           " atoms of fixed types have non-zero velocities; "
                           "they are fixed here (only type " +
                           std::to_string(mobileType) + " moves)");
  out.notes.push_back("atoms of type " + std::to_string(mobileType) + " are mobile, all others fixed");
  out.notes.push_back("chute length " + g17(p.length) + " m from xlo xhi; (x, y) taken as (x, z)");
  return out;
}

}  // namespace gran
