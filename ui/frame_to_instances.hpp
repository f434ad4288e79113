// SPDX-License-Identifier: MIT
// The visual layer (OVITO's "vis element"): turns a Frame into renderer-agnostic instance data. Pure, no GL
// and no Qt, so it is unit-tested directly; the GL renderer, the PNG painter and the SVG writer all draw
// from its output, so the screen and the exports always agree.
#pragma once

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
  ColorBar bar;
};

/// Mobile disks of a frame.
Instances frameToInstances(const gran::Frame& f, const ViewStyle& s);
/// Same, reusing out's storage (the live view calls this ~60 times a second: no reallocation churn).
void frameToInstances(const gran::Frame& f, const ViewStyle& s, Instances& out);
/// Bed (fixed) disks of a frame: distinct colour, no stick, never bold.
std::vector<DiskInstance> bedToInstances(const gran::Frame& f);

/// The stick colour that contrasts with a fill (dark on light fills, light on dark ones). The GL shader
/// applies the same rule.
std::uint32_t stickColor(std::uint32_t fill);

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

}  // namespace ui
