// SPDX-License-Identifier: MIT
#include "gran/core/frame.hpp"

namespace gran {

void fillFrame(const Simulation& sim, Frame& f, const Frame* reuse) {
  // The state is read through particles(ParticleData&) into a buffer kept per thread (only the simulation
  // thread and exports call this), so the double copy does not allocate 7 N doubles every frame.
  thread_local ParticleData d;
  sim.particles(d);
  const std::size_t n = d.x.size();
  f.step = sim.stepCount();
  f.time = sim.time();
  f.length = sim.length();
  f.radius = sim.params().radius;
  f.angle = sim.params().angle;
  f.dt = sim.params().dt;
  auto toF = [](const std::vector<double>& v, std::vector<float>& out) { out.assign(v.begin(), v.end()); };
  toF(d.x, f.x);
  toF(d.z, f.z);
  toF(d.vx, f.vx);
  toF(d.vz, f.vz);
  toF(d.omega, f.omega);
  toF(d.phi, f.phi);
  toF(d.radius, f.r);
  const auto& cl = sim.clusters();
  f.clusterId.resize(n);
  for (std::size_t i = 0; i < n; ++i) f.clusterId[i] = i < cl.clusterId.size() ? cl.clusterId[i] : -1;
  f.bedVersion = sim.bedVersion();
  const bool bedKnown = reuse && reuse->bedVersion == f.bedVersion;
  if (bedKnown && reuse != &f) {
    f.bedX = reuse->bedX;
    f.bedZ = reuse->bedZ;
    f.bedR = reuse->bedR;
  } else if (!bedKnown) {
    const auto& fixed = sim.fixedDisks();
    f.bedX.resize(fixed.size());
    f.bedZ.resize(fixed.size());
    f.bedR.resize(fixed.size());
    for (std::size_t k = 0; k < fixed.size(); ++k) {
      f.bedX[k] = static_cast<float>(fixed[k].x);
      f.bedZ[k] = static_cast<float>(fixed[k].z);
      f.bedR[k] = static_cast<float>(fixed[k].radius);
    }
  }
  f.walls = sim.params().walls;  // a few values; walls never change during a run
  if (reuse) {
    f.energies = reuse->energies;
    f.stability = reuse->stability;
  } else {
    f.energies = sim.energies();
    f.stability = sim.stability();
  }
  f.clusterCount = cl.count;
  f.largestCluster = cl.largest;
  f.clusterFraction = cl.fraction;
  f.maxOverlapRatio = sim.maxOverlapRatio();
}

}  // namespace gran
