// SPDX-License-Identifier: MIT
// Every export format is read back by an independent reader: a small parser written here (not the engine's
// writer code), and, for the LAMMPS dump, LAMMPS's own read_dump.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "gran/io/build_info.hpp"
#include "gran/io/lammps.hpp"
#include "gran/io/presets.hpp"
#include "gran/io/runner.hpp"
#include "gran/core/simulation.hpp"
#include "gran/io/trajectory.hpp"
#include "interop_util.hpp"

namespace {

// A small flowing state with clusters and spins: the smoke preset after 1 s.
gran::Simulation flowingSmoke() {
  gran::SimParams p = gran::preset("smoke");
  p.cluster.persistence = 0.2;  // so that some disks are bonded after 1 s
  gran::Simulation sim(p);
  EXPECT_TRUE(sim.step(20000).ok);
  return sim;
}

struct Row {
  std::string species;
  double x, y, z, vx, vy, vz, r, w;
  int cluster;
};

TEST(ExtendedXyz, HeaderAndRowsMatchTheState) {
  const gran::Simulation sim = flowingSmoke();
  const std::string text = gran::xyzFrame(sim);
  std::istringstream in(text);
  std::size_t count;
  in >> count;
  std::string comment;
  std::getline(in, comment);
  std::getline(in, comment);
  const auto d = sim.particles();
  ASSERT_EQ(count, d.x.size() + sim.fixedDisks().size());
  // OVITO's extended XYZ keys: Lattice (9 numbers), Properties, pbc.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(comment, m, std::regex("Lattice=\"([^\"]*)\"")));
  std::istringstream lat(m[1].str());
  double cell[9];
  for (double& c : cell) ASSERT_TRUE(static_cast<bool>(lat >> c));
  EXPECT_DOUBLE_EQ(cell[0], sim.length());
  EXPECT_NE(comment.find("Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:omega:R:1:cluster:I:1"),
            std::string::npos);
  EXPECT_NE(comment.find("pbc=\"T F F\""), std::string::npos);
  std::vector<Row> rows;
  for (std::size_t k = 0; k < count; ++k) {
    Row r;
    ASSERT_TRUE(
        static_cast<bool>(in >> r.species >> r.x >> r.y >> r.z >> r.vx >> r.vy >> r.vz >> r.r >> r.w >> r.cluster));
    rows.push_back(r);
  }
  const auto& cl = sim.clusters().clusterId;
  int inClusters = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    EXPECT_EQ(rows[i].species, "F");
    EXPECT_DOUBLE_EQ(rows[i].x, d.x[i]);
    EXPECT_DOUBLE_EQ(rows[i].y, d.z[i]);
    EXPECT_DOUBLE_EQ(rows[i].vx, d.vx[i]);
    EXPECT_DOUBLE_EQ(rows[i].vy, d.vz[i]);
    EXPECT_DOUBLE_EQ(rows[i].w, d.omega[i]);
    EXPECT_EQ(rows[i].cluster, cl[i]);
    inClusters += cl[i] >= 0;
  }
  EXPECT_GT(inClusters, 0) << "the state should have clusters, so the column is exercised";
  for (std::size_t k = d.x.size(); k < count; ++k) EXPECT_EQ(rows[k].species, "B");
}

TEST(LammpsDump, ParsesAndLammpsReadDumpAcceptsIt) {
  const gran::Simulation sim = flowingSmoke();
  const std::string dir = interop::tempDir("dump");
  interop::spit(dir + "/traj.dump", gran::lammpsDumpFrame(sim));
  // Independent parse of the ITEM blocks.
  std::istringstream in(gran::lammpsDumpFrame(sim));
  std::string line;
  std::map<std::string, std::string> items;
  std::getline(in, line);
  ASSERT_EQ(line, "ITEM: UNITS");
  std::getline(in, line);
  EXPECT_EQ(line, "si " + gran::programId());  // the build that wrote it (issue 12)
  EXPECT_NE(line.find(gran::buildInfo().buildType), std::string::npos);
  std::getline(in, line);
  ASSERT_EQ(line, "ITEM: TIME");
  std::getline(in, line);
  EXPECT_DOUBLE_EQ(std::stod(line), sim.time());
  std::getline(in, line);
  ASSERT_EQ(line, "ITEM: TIMESTEP");
  std::getline(in, line);
  EXPECT_EQ(std::stoll(line), sim.stepCount());
  std::getline(in, line);
  ASSERT_EQ(line, "ITEM: NUMBER OF ATOMS");
  std::getline(in, line);
  const auto n = std::stoul(line);
  std::getline(in, line);
  EXPECT_EQ(line, "ITEM: BOX BOUNDS pp ff pp");
  double lo, hi;
  in >> lo >> hi;
  EXPECT_DOUBLE_EQ(hi - lo, sim.length());
  std::getline(in, line);
  std::getline(in, line);
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "ITEM: ATOMS id type x y z vx vy vz radius omegaz cluster");
  const auto d = sim.particles();
  for (std::size_t k = 0; k < n; ++k) {
    long long id;
    int type;
    double x, y, z, vx, vy, vz, r, w;
    int c;
    ASSERT_TRUE(static_cast<bool>(in >> id >> type >> x >> y >> z >> vx >> vy >> vz >> r >> w >> c));
    if (k < d.x.size()) {
      EXPECT_EQ(type, 1);
      EXPECT_DOUBLE_EQ(x, d.x[k]);
      EXPECT_DOUBLE_EQ(vy, d.vz[k]);
    } else {
      EXPECT_EQ(type, 2);
    }
  }
  // LAMMPS reads the dump into a system built from our exported data file.
  gran::LammpsOptions opt;
  opt.steps = 0;
  opt.profiles = false;
  const auto deck = gran::lammpsDeck(sim, opt);
  interop::spit(dir + "/chute.data", deck.data);
  std::string input = deck.input;
  input.replace(input.rfind("run 0"), 5,
                "read_dump traj.dump " + std::to_string(sim.stepCount()) +
                    " x y vx vy box yes\nwrite_dump all custom back.dump id x y vx vy modify format float %.17g\n"
                    "run 0");
  interop::spit(dir + "/in.chute", input);
  ASSERT_EQ(interop::runLammps(dir), 0) << interop::slurp(dir + "/lmp.out");
  const std::string back = interop::slurp(dir + "/back.dump");
  std::istringstream bin(back);
  while (std::getline(bin, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  std::size_t checked = 0;
  long long id;
  double x, y, vx, vy;
  while (bin >> id >> x >> y >> vx >> vy) {
    if (id >= 1 && static_cast<std::size_t>(id) <= d.x.size()) {
      EXPECT_NEAR(x, d.x[id - 1], 1e-9 * sim.length()) << "atom " << id;
      EXPECT_NEAR(vy, d.vz[id - 1], 1e-9 * (1 + std::abs(d.vz[id - 1]))) << "atom " << id;
      ++checked;
    }
  }
  EXPECT_EQ(checked, d.x.size());
}

TEST(Vtp, PointsArraysAndPvdSeries) {
  const gran::Simulation sim = flowingSmoke();
  const std::string text = gran::vtpFrame(sim);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("NumberOfPoints=\"([0-9]+)\"")));
  const auto n = std::stoul(m[1].str());
  const auto d = sim.particles();
  ASSERT_EQ(n, d.x.size() + sim.fixedDisks().size());
  // Each named DataArray holds n tuples.
  for (const auto& [name, comps] : std::vector<std::pair<std::string, int>>{
           {"radius", 1}, {"velocity", 3}, {"omega", 1}, {"cluster", 1}, {"type", 1}}) {
    const std::regex re("Name=\"" + name + "\"[^>]*>\\n([^<]*)</DataArray>");
    ASSERT_TRUE(std::regex_search(text, m, re)) << name;
    std::istringstream vals(m[1].str());
    std::size_t count = 0;
    for (double v; vals >> v;) ++count;
    EXPECT_EQ(count, n * comps) << name;
  }
  ASSERT_TRUE(std::regex_search(text, m, std::regex("<Points>\\n<DataArray[^>]*>\\n([^<]*)</DataArray>")));
  std::istringstream pts(m[1].str());
  double x, y, z;
  pts >> x >> y >> z;
  EXPECT_DOUBLE_EQ(x, d.x[0]);
  EXPECT_DOUBLE_EQ(y, d.z[0]);
  EXPECT_EQ(z, 0.0);

  // A run with vtp dumps: the pvd lists every frame with its time and every file exists.
  gran::RunSpec spec;
  spec.params = gran::preset("smoke");
  spec.steps = 1000;
  spec.outDir = interop::tempDir("vtp");
  spec.dumpEvery = 250;
  spec.dumpFormats = {"vtp", "xyz"};
  spec.writeCheckpoint = false;
  ASSERT_TRUE(gran::runBatch(spec).ok);
  const std::string pvd = interop::slurp(spec.outDir + "/traj.pvd");
  const std::regex ds("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"/>");
  int frames = 0;
  double lastT = -1;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), ds); it != std::sregex_iterator(); ++it, ++frames) {
    const double t = std::stod((*it)[1].str());
    EXPECT_GT(t, lastT);
    lastT = t;
    EXPECT_TRUE(std::filesystem::exists(spec.outDir + "/" + (*it)[2].str()));
  }
  EXPECT_EQ(frames, 5);  // steps 0, 250, 500, 750, 1000
  // The multi-frame XYZ has 5 frames too, and no ".partial" file is left.
  const std::string xyz = interop::slurp(spec.outDir + "/traj.xyz");
  int headers = 0;
  for (std::size_t pos = 0; (pos = xyz.find("Lattice=", pos)) != std::string::npos; ++pos) ++headers;
  EXPECT_EQ(headers, 5);
  EXPECT_FALSE(std::filesystem::exists(spec.outDir + "/traj.xyz.partial"));
}

TEST(LammpsImport, ExportedDataFileRoundTrips) {
  const gran::Simulation sim = flowingSmoke();
  const std::string dir = interop::tempDir("import");
  gran::LammpsOptions opt;
  opt.steps = 0;
  gran::writeLammpsDeck(sim, opt, dir);
  const auto imported = gran::importLammpsData(dir + "/chute.data", gran::preset("smoke"));
  const gran::Simulation back(imported.params);
  const auto a = sim.particles(), b = back.particles();
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_DOUBLE_EQ(back.length(), sim.length());
  EXPECT_EQ(back.fixedDisks().size(), sim.fixedDisks().size());
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.x[i], a.x[i]);
    EXPECT_DOUBLE_EQ(b.z[i], a.z[i]);
    EXPECT_DOUBLE_EQ(b.vx[i], a.vx[i]);
    EXPECT_DOUBLE_EQ(b.omega[i], a.omega[i]);
  }
  EXPECT_NEAR(back.energies().translational, sim.energies().translational, 1e-9 * sim.energies().translational);
}

TEST(LammpsImport, UnsupportedInputIsNamed) {
  const std::string dir = interop::tempDir("import_bad");
  interop::spit(dir + "/a.data",
                "title\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-1 1 zlo zhi\n\n"
                "Atoms # atomic\n\n1 1 1 1 0\n2 1 3 3 0\n");
  try {
    gran::importLammpsData(dir + "/a.data", gran::SimParams{});
    FAIL() << "accepted atom_style atomic";
  } catch (const gran::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("atom style 'atomic'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(":9:"), std::string::npos) << e.what();
  }
  interop::spit(dir + "/b.data",
                "title\n\n3 atoms\n1 atom types\n0 100 xlo xhi\n0 100 ylo yhi\n-1 1 zlo zhi\n\n"
                "Atoms # sphere\n\n1 1 2 1 10 10 0\n2 1 2 1 30 10 0\n");
  EXPECT_THROW(gran::importLammpsData(dir + "/b.data", gran::SimParams{}), gran::ValidationError);  // 3 vs 2
  interop::spit(dir + "/c.data",
                "title\n\n2 atoms\n1 atom types\n0 100 xlo xhi\n0 100 ylo yhi\n-1 1 zlo zhi\n\n"
                "Atoms # sphere\n\n1 1 2 1 10 10 0\n2 1 4 1 30 10 0\n");
  try {
    gran::importLammpsData(dir + "/c.data", gran::SimParams{});
    FAIL() << "accepted mixed radii";
  } catch (const gran::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("different diameters"), std::string::npos) << e.what();
  }
}

}  // namespace
