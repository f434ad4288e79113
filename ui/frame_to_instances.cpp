// SPDX-License-Identifier: MIT
#include "frame_to_instances.hpp"

#include <algorithm>
#include <cmath>

namespace ui {

std::uint32_t stickColor(std::uint32_t fill) {
  return luminance(fill) > 0.45 ? DiskColours::kDarkInk : DiskColours::kLightInk;
}

std::size_t mobileCount(const gran::Frame& f) {
  return std::min({f.x.size(), f.z.size(), f.r.size(), f.vx.size(), f.vz.size()});
}

ColourScales colourScales(const gran::Frame& f, const ViewStyle& s, bool forSticks) {
  const std::size_t n = mobileCount(f);
  const bool speed = s.speedScale <= 0 && (forSticks || s.mode == ColorMode::Speed);
  const bool spin = s.spinScale <= 0 && (forSticks || s.mode == ColorMode::Spin);
  double vmax2 = 0, wmax = 0;
  const std::size_t nw = spin ? std::min(n, f.omega.size()) : 0;
  if (speed || spin)
    for (std::size_t i = 0; i < n; ++i) {  // one pass for both (the loop-invariant tests are hoisted)
      if (speed) vmax2 = std::max(vmax2, double(f.vx[i]) * f.vx[i] + double(f.vz[i]) * f.vz[i]);
      if (i < nw) wmax = std::max(wmax, std::abs(double(f.omega[i])));
    }
  ColourScales c;
  c.maxSpeed = s.speedScale > 0 ? s.speedScale : std::sqrt(vmax2);  // a locked scale wins (View > Scales)
  c.maxSpin = s.spinScale > 0 ? s.spinScale : wmax;
  return c;
}

ColorBar colourBar(const ViewStyle& s, const ColourScales& c) {
  switch (s.mode) {
    case ColorMode::Plain: break;
    case ColorMode::Speed:
      return {s.speedScale > 0 ? "speed |v| [m/s] (locked scale)" : "speed |v| [m/s]", 0.0, c.maxSpeed, s.map, false};
    case ColorMode::Spin:
      return {s.spinScale > 0 ? "spin \xcf\x89 [rad/s] (+ = counter-clockwise; locked)"
                              : "spin \xcf\x89 [rad/s] (+ = counter-clockwise)",
              -c.maxSpin, c.maxSpin, s.map, false};
    case ColorMode::Cluster: return {"cluster id (grey: in no cluster)", 0, 6, s.map, true};
  }
  return {};
}

Instances frameToInstances(const gran::Frame& f, const ViewStyle& s) {
  Instances out;
  frameToInstances(f, s, out);
  return out;
}

void frameToInstances(const gran::Frame& f, const ViewStyle& s, Instances& out) {
  out.serial = f.serial;
  const std::size_t n = mobileCount(f);
  const ColourScales scales = colourScales(f, s);
  out.maxSpeed = scales.maxSpeed;
  out.maxSpin = scales.maxSpin;
  out.bar = colourBar(s, scales);
  const DiskColours colours(f, s, scales);
  const double inv = colours.inverseSpeedScale();
  out.disks.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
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
    d.outline = colours.bold(i) ? kBoldOutline : kThinOutline;
    d.fill = colours.fill(i);
    d.line = colours.line(i);
  }
}

std::vector<DiskInstance> bedToInstances(const gran::Frame& f) {
  const std::size_t n = std::min({f.bedX.size(), f.bedZ.size(), f.bedR.size()});
  std::vector<DiskInstance> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {f.bedX[i], f.bedZ[i], f.bedR[i], 0.f, 0.f, 0.12f, kBedFill, kBedLine};
  return out;
}

}  // namespace ui
