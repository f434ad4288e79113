// SPDX-License-Identifier: MIT
#include "frame_to_instances.hpp"

#include <algorithm>
#include <cmath>

namespace ui {
namespace {

constexpr std::uint32_t kDarkLine = rgba(0x10, 0x10, 0x10);
constexpr std::uint32_t kLightLine = rgba(0xf8, 0xf8, 0xf8);

}  // namespace

std::uint32_t stickColor(std::uint32_t fill) { return luminance(fill) > 0.45 ? kDarkLine : kLightLine; }

Instances frameToInstances(const gran::Frame& f, const ViewStyle& s) {
  Instances out;
  frameToInstances(f, s, out);
  return out;
}

void frameToInstances(const gran::Frame& f, const ViewStyle& s, Instances& out) {
  out.serial = f.serial;
  out.bar = ColorBar{};
  const std::size_t n = std::min({f.x.size(), f.z.size(), f.r.size(), f.vx.size(), f.vz.size()});
  double vmax2 = 0, wmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vmax2 = std::max(vmax2, double(f.vx[i]) * f.vx[i] + double(f.vz[i]) * f.vz[i]);
    if (i < f.omega.size()) wmax = std::max(wmax, std::abs(double(f.omega[i])));
  }
  out.maxSpeed = s.speedScale > 0 ? s.speedScale : std::sqrt(vmax2);  // a locked scale wins (View > Scales)
  if (s.spinScale > 0) wmax = s.spinScale;
  const double inv = out.maxSpeed > 0 ? 1.0 / out.maxSpeed : 0.0;

  switch (s.mode) {
    case ColorMode::Plain: break;
    case ColorMode::Speed:
      out.bar = {s.speedScale > 0 ? "speed |v| [m/s] (locked scale)" : "speed |v| [m/s]", 0.0, out.maxSpeed, s.map,
                 false};
      break;
    case ColorMode::Spin:
      out.bar = {s.spinScale > 0 ? "spin \xcf\x89 [rad/s] (+ = counter-clockwise; locked)"
                                 : "spin \xcf\x89 [rad/s] (+ = counter-clockwise)",
                 -wmax, wmax, s.map, false};
      break;
    case ColorMode::Cluster: out.bar = {"cluster id (grey: in no cluster)", 0, 6, s.map, true}; break;
  }

  out.disks.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool member = i < f.clusterId.size() && f.clusterId[i] >= 0;
    const bool bold = s.boldClusters && member;
    std::uint32_t fill = kPlainFill;
    switch (s.mode) {
      case ColorMode::Plain:
        fill = s.dark ? (bold ? kDarkClusterFill : kDarkPlainFill) : (bold ? kClusterFill : kPlainFill);
        break;
      case ColorMode::Speed:
        fill = mapColor(s.map, std::sqrt(double(f.vx[i]) * f.vx[i] + double(f.vz[i]) * f.vz[i]) * inv);
        break;
      case ColorMode::Spin: {
        const double w = i < f.omega.size() ? f.omega[i] : 0.0;
        fill = mapColor(s.map, wmax > 0 ? 0.5 + 0.5 * std::clamp(w / wmax, -1.0, 1.0) : 0.5);
        break;
      }
      case ColorMode::Cluster: fill = member ? categoryColor(f.clusterId[i]) : rgba(0xb8, 0xb8, 0xb8); break;
    }
    DiskInstance& d = out.disks[i];
    d.x = f.x[i];
    d.z = f.z[i];
    d.r = f.r[i];
    // Paper's snapshots: the stick's length is |v| / v_max of the frame, in units of the radius.
    // With a locked scale a faster disk's stick is capped at its radius (the colour saturates likewise).
    double sx = f.vx[i] * inv, sz = f.vz[i] * inv;
    if (const double len2 = sx * sx + sz * sz; len2 > 1) {  // no hypot(): a libm call per disk at N = 10^6
      const double len = std::sqrt(len2);
      sx /= len;
      sz /= len;
    }
    d.sx = s.sticks ? static_cast<float>(sx) : 0.f;
    d.sz = s.sticks ? static_cast<float>(sz) : 0.f;
    d.outline = bold ? kBoldOutline : kThinOutline;
    d.fill = fill;
    // Bold members get a thick ring of the theme's ink, dark on the light ground and light on the dark one
    // (in colour modes the colour is kept and boldness is added: never colour alone); free disks a thin grey
    // one. The stick colour follows the fill (stickColor()).
    d.line = bold ? (s.dark ? kLightLine : kDarkLine) : (s.dark ? rgba(0x9a, 0xa2, 0xaa) : rgba(0x50, 0x50, 0x50));
  }
}

std::vector<DiskInstance> bedToInstances(const gran::Frame& f) {
  const std::size_t n = std::min({f.bedX.size(), f.bedZ.size(), f.bedR.size()});
  std::vector<DiskInstance> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {f.bedX[i], f.bedZ[i], f.bedR[i], 0.f, 0.f, 0.12f, kBedFill, kBedLine};
  return out;
}

}  // namespace ui
