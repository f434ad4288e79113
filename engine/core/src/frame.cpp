// SPDX-License-Identifier: MIT
#include "gran/core/frame.hpp"

#include <algorithm>

#include "state.hpp"

namespace gran {

void fillFrame(const Simulation& sim, Frame& f, const Frame* reuse) {
  // Straight from the state into the frame's floats, in user order (disk at engine index i -> entry ids[i],
  // reorder.cpp): the same values as particles() rounded to float, without its nine double arrays. At
  // N = 1,000,000 the detour through particles() moved ~250 MB per frame on the simulation thread; this moves
  // ~90 MB (docs/GUI.md, "Performance").
  const auto& m = sim.impl();
  const auto& s = m.s;
  const auto n = static_cast<std::size_t>(s.n);
  f.step = sim.stepCount();
  f.time = sim.time();
  f.length = sim.length();
  f.radius = sim.params().radius;
  f.angle = sim.params().angle;
  f.dt = sim.params().dt;
  for (auto* v : {&f.x, &f.z, &f.vx, &f.vz, &f.omega, &f.phi, &f.r}) v->resize(n);
  const double invDt = 1.0 / s.dt;
  const double *x = s.X[0].data(), *z = s.Z[0].data(), *vx = s.X[1].data(), *vz = s.Z[1].data();
  const double *w = s.W[1].data(), *phi = s.W[0].data(), *rad = m.c.radius.data();
  const std::uint32_t* ids = s.ids.data();
  float *fx = f.x.data(), *fz = f.z.data(), *fvx = f.vx.data(), *fvz = f.vz.data(), *fw = f.omega.data();
  float *fphi = f.phi.data(), *fr = f.r.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t u = ids[i];
    fx[u] = static_cast<float>(x[i]);
    fz[u] = static_cast<float>(z[i]);
    fvx[u] = static_cast<float>(vx[i] * invDt);
    fvz[u] = static_cast<float>(vz[i] * invDt);
    fw[u] = static_cast<float>(w[i] * invDt);
    fphi[u] = static_cast<float>(phi[i]);
    fr[u] = static_cast<float>(rad[i]);
  }
  const auto& cl = sim.clusters();  // clusterId is in user order already
  f.clusterId.resize(n);
  const std::size_t nc = std::min(n, cl.clusterId.size());
  std::copy(cl.clusterId.begin(), cl.clusterId.begin() + static_cast<std::ptrdiff_t>(nc), f.clusterId.begin());
  std::fill(f.clusterId.begin() + static_cast<std::ptrdiff_t>(nc), f.clusterId.end(), -1);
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
