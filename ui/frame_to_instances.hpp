// SPDX-License-Identifier: MIT
// The visual layer (OVITO's "vis element"): turns a Frame into renderer-agnostic instance data. Pure, no GL
// and no Qt, so it is unit-tested directly; the GL renderer, the PNG painter and the SVG writer all draw
// from its output, so the screen and the exports always agree.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gran/core/frame.hpp"
#include "colormap.hpp"

namespace ui {

enum class ColorMode { Plain, Speed, Cluster, Spin };

struct ViewStyle {
  ColorMode mode = ColorMode::Plain;
  ColorMap map = ColorMap::Viridis;
  bool sticks = true;        ///< velocity stick inside each disk
  bool boldClusters = true;  ///< cluster members drawn bold (paper's Figs. 4, 8, 13)
  bool dark = false;         ///< dark theme: plain disks and the bold rings keep their contrast on a dark ground
  /// View ▸ Scales: > 0 fixes the speed scale [m/s] of the colour bar and the sticks (faster disks get the top
  /// colour and a full-radius stick); 0: the frame's fastest disk (auto per frame).
  double speedScale = 0;
  /// Same for the spin colour scale [rad/s]: > 0 fixed, 0 auto.
  double spinScale = 0;
};

/// Fills used for plain free disks, bold cluster members and the bed (exports and tests refer to them).
constexpr std::uint32_t kPlainFill = rgba(0xf2, 0xf2, 0xf2);
constexpr std::uint32_t kClusterFill = rgba(0x26, 0x26, 0x26);
constexpr std::uint32_t kBedFill = rgba(0x9c, 0x86, 0x6e);
constexpr std::uint32_t kBedLine = rgba(0x4a, 0x3c, 0x2e);  ///< the bed's outline; walls are drawn in the same two
/// The dark theme's plain style: slate free disks, bright cluster members (the paper's contrast, inverted).
constexpr std::uint32_t kDarkPlainFill = rgba(0x4a, 0x52, 0x5c);
constexpr std::uint32_t kDarkClusterFill = rgba(0xe8, 0xe8, 0xe8);
constexpr float kThinOutline = 0.08f;
constexpr float kBoldOutline = 0.30f;

/// One disk for the GPU (32 bytes, tightly packed, in world coordinates [m]).
struct DiskInstance {
  float x, z, r;       ///< centre and radius [m]
  float sx, sz;        ///< velocity stick from the centre, in units of r (|s| <= 1; 0 = no stick)
  float outline;       ///< outline width as a fraction of r (bold clusters have a thick one)
  std::uint32_t fill;  ///< RGBA8 fill
  std::uint32_t line;  ///< RGBA8 outline (the stick's colour is stickColor(fill))
};
static_assert(sizeof(DiskInstance) == 32);

/// What the colour bar shows (empty label: no bar).
struct ColorBar {
  std::string label;
  double lo = 0, hi = 1;
  ColorMap map = ColorMap::Viridis;
  bool categorical = false;
};

struct Instances {
  std::uint64_t serial = 0;
  std::vector<DiskInstance> disks;  ///< mobile disks, in the frame's order
  double maxSpeed = 0;              ///< [m/s], the stick scale (fastest particle's stick spans its radius)
  double maxSpin = 0;               ///< [rad/s], the spin colour scale
  ColorBar bar;
};

/// The scales a frame's colours and sticks are drawn against: the locked ones of the style (View > Scales), or
/// the frame's fastest disk and fastest spin.
struct ColourScales {
  double maxSpeed = 0;  ///< [m/s]
  double maxSpin = 0;   ///< [rad/s]
};
/// What frameToInstances uses. forSticks = false: only what the style's colours and colour bar need (no pass
/// over the velocities in the plain and cluster modes; the dots level draws no sticks).
ColourScales colourScales(const gran::Frame& f, const ViewStyle& s, bool forSticks = true);
/// The colour bar of a style (empty label in the plain mode).
ColorBar colourBar(const ViewStyle& s, const ColourScales& c);

/// The fill and outline colours of the frame's mobile disks under a style, one disk at a time: what
/// frameToInstances writes, and what the dots level reads straight from the frame without building the
/// instances (level_of_detail.hpp). i < the number of mobile disks (mobileCount()). Holds copies of what it
/// reads (pointers into the frame's arrays, the style's flags), so a drawing loop keeps them in registers.
class DiskColours {
public:
  DiskColours(const gran::Frame& f, const ViewStyle& s, const ColourScales& c)
      : m_vx(f.vx.data()),
        m_vz(f.vz.data()),
        m_omega(f.omega.data()),
        m_cluster(f.clusterId.data()),
        m_nOmega(f.omega.size()),
        m_nCluster(f.clusterId.size()),
        m_inv(c.maxSpeed > 0 ? 1.0 / c.maxSpeed : 0.0),
        m_wmax(c.maxSpin),
        m_mode(s.mode),
        m_map(s.map),
        m_dark(s.dark),
        m_boldClusters(s.boldClusters) {}
  bool member(std::size_t i) const { return i < m_nCluster && m_cluster[i] >= 0; }
  /// Drawn bold: a cluster member, with bold clusters on.
  bool bold(std::size_t i) const { return m_boldClusters && member(i); }
  std::uint32_t fill(std::size_t i) const {
    switch (m_mode) {
      case ColorMode::Plain:
        return m_dark ? (bold(i) ? kDarkClusterFill : kDarkPlainFill) : (bold(i) ? kClusterFill : kPlainFill);
      case ColorMode::Speed:
        return mapColor(m_map, std::sqrt(double(m_vx[i]) * m_vx[i] + double(m_vz[i]) * m_vz[i]) * m_inv);
      case ColorMode::Spin: {
        const double w = i < m_nOmega ? m_omega[i] : 0.0;
        return mapColor(m_map, m_wmax > 0 ? 0.5 + 0.5 * std::clamp(w / m_wmax, -1.0, 1.0) : 0.5);
      }
      case ColorMode::Cluster: return member(i) ? categoryColor(m_cluster[i]) : kNoClusterFill;
    }
    return kPlainFill;
  }
  /// Bold members get a thick ring of the theme's ink, dark on the light ground and light on the dark one
  /// (in colour modes the colour is kept and boldness is added: never colour alone); free disks a thin grey
  /// one. The stick colour follows the fill (stickColor()).
  std::uint32_t line(std::size_t i) const {
    return bold(i) ? (m_dark ? kLightInk : kDarkInk) : (m_dark ? kDarkThinLine : kThinLine);
  }
  /// 1 / the speed scale (0: no scale), for the sticks.
  double inverseSpeedScale() const { return m_inv; }

  static constexpr std::uint32_t kDarkInk = rgba(0x10, 0x10, 0x10);
  static constexpr std::uint32_t kLightInk = rgba(0xf8, 0xf8, 0xf8);
  static constexpr std::uint32_t kThinLine = rgba(0x50, 0x50, 0x50);
  static constexpr std::uint32_t kDarkThinLine = rgba(0x9a, 0xa2, 0xaa);
  static constexpr std::uint32_t kNoClusterFill = rgba(0xb8, 0xb8, 0xb8);

private:
  const float *m_vx, *m_vz, *m_omega;
  const std::int32_t* m_cluster;
  std::size_t m_nOmega, m_nCluster;
  double m_inv, m_wmax;
  ColorMode m_mode;
  ColorMap m_map;
  bool m_dark, m_boldClusters;
};

/// The number of mobile disks frameToInstances draws (the shortest of the position, radius and velocity arrays).
std::size_t mobileCount(const gran::Frame& f);

/// Mobile disks of a frame.
Instances frameToInstances(const gran::Frame& f, const ViewStyle& s);
/// Same, reusing out's storage (the live view calls this ~60 times a second: no reallocation churn).
void frameToInstances(const gran::Frame& f, const ViewStyle& s, Instances& out);
/// Bed (fixed) disks of a frame: distinct colour, no stick, never bold.
std::vector<DiskInstance> bedToInstances(const gran::Frame& f);

/// The stick colour that contrasts with a fill (dark on light fills, light on dark ones). The GL shader
/// applies the same rule.
std::uint32_t stickColor(std::uint32_t fill);

}  // namespace ui
