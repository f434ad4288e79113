// SPDX-License-Identifier: MIT
// Level of detail for the live view (pure, unit-tested). At N = 100,000 with the whole chute in view a
// disk is a fraction of a pixel: its ring and stick cannot be seen, and in a software GL (Mesa llvmpipe)
// two triangles and a fragment shader per sub-pixel disk cost more than the picture is worth. Automatic
// detail hides the velocity sticks once a disk is too small for one to be read, and draws each disk as a
// single point of its fill colour once it is smaller than a couple of pixels. Full detail always draws
// everything. Exports (PNG, SVG) always draw full detail.
#pragma once

#include <QColor>
#include <QImage>

#include <utility>
#include <vector>

#include "frame_to_instances.hpp"
#include "view_transform.hpp"

namespace ui {

enum class DetailMode { Automatic, Full };

/// What the view draws for the disks of a frame.
enum class DiskDetail {
  Full,      ///< disk, ring and velocity stick
  NoSticks,  ///< disk and ring
  Dots,      ///< one point per disk, fill colour only
};

constexpr double kSticksFromPixels = 3.0;  ///< radius [device px] from which sticks are drawn (automatic)
constexpr double kDiskFromPixels = 1.5;    ///< radius [device px] from which disks are drawn as disks

/// radiusPixels: the nominal disk radius on screen [device pixels].
DiskDetail diskDetail(DetailMode mode, double radiusPixels);

/// The period copies (offsets in multiples of L: -L, 0, +L) that can be seen: the copy of the scene's x
/// range [x0, x1] (world, [m]) shifted by the offset overlaps the visible x range [v0, v1]. Ghosts off:
/// only 0 (always drawn, so an empty view still shows the period itself).
std::vector<float> visiblePeriodOffsets(double v0, double v1, double x0, double x1, double length, bool ghosts);

/// The disks the view can see, for the GPU: those of `all` whose circle overlaps the world rectangle
/// [v0x, v1x] x [v0z, v1z] go to `main`; with ghosts, the copies shifted by -L and +L that overlap it go to
/// `ghost` (x already shifted). A software GL spends its time per vertex even on disks it then clips away,
/// so at N = 100,000 drawing only what is in view (plus a seam's width of ghosts, instead of two whole
/// extra periods) is what keeps the frame rate. Returns the number of disks kept in both lists.
std::size_t cullToView(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z,
                       double length, bool ghosts, std::vector<DiskInstance>& main, std::vector<DiskInstance>& ghost);
/// The `ghost` list of cullToView only. The dots level draws the frame's own list (rasterizeDots skips what
/// falls off the image): at N = 1,000,000 copying the disks in view is 32 MB a frame.
std::size_t cullGhostsToView(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z,
                             double length, bool ghosts, std::vector<DiskInstance>& ghost);

/// The "dots" level on the CPU: each disk becomes a small square of its fill colour in `img` (device pixels,
/// Format_RGBA8888_Premultiplied, dpr = device pixels per logical pixel), blended over what is there with
/// its coverage (disk area over square area, at most 1) times `opacity`, so a packed pile looks as dense as
/// it is. Disks smaller than one pixel are summed per pixel first (their areas add up, as packed disks do
/// not overlap: covered fraction min(1, sum), colour the coverage-weighted mean) and blended once at the end
/// of the call, over the squares of larger disks: with the whole chute in view at N = 1,000,000 a pixel holds
/// hundreds of disks of 1/10,000 px^2 each, which one 8-bit blend per disk would round away. Disks shifted by
/// offsetX [m]. One pixel update per sub-pixel disk: at N = 100,000 this takes about a millisecond, where a
/// software GL spends tens of milliseconds pushing 100,000 points through its vertex pipeline. Returns the
/// number of disks that landed in the image.
/// colour: the fill, or the outline colour (plain mode: a sub-pixel disk in the full drawing is all outline,
/// since the ring is never thinner than a pixel, so dots match what full detail shows).
enum class DotColour { Fill, Line };
std::size_t rasterizeDots(QImage& img, const std::vector<DiskInstance>& disks, const ViewTransform& t, double dpr,
                          float opacity, float offsetX = 0.f, DotColour colour = DotColour::Fill);

/// A ghost copy at the dots level: mobile disk `index` of the frame, seen at x [m] (its x shifted by -L or +L).
struct GhostDot {
  std::uint32_t index;
  float x;
};
/// Storage drawFrameDots reuses from frame to frame (the live view keeps one).
struct FrameDotsScratch {
  std::vector<GhostDot> ghosts;        ///< the ghost copies in view (cullGhostsToView's list, by index)
  std::vector<std::uint32_t> squares;  ///< the disks larger than a pixel that reach into the image
};

/// What the live view draws at the dots level, in its order: the background, the bed's ghost copies and the
/// mobile disks' ghosts (faded), the bed, the mobile disks.
struct DotsScene {
  double v0x = 0, v1x = 0, v0z = 0, v1z = 0;  ///< the world rectangle in view [m]
  bool ghosts = true;                         ///< the period's copies at the seams
  std::vector<float> bedOffsets;              ///< visiblePeriodOffsets() of the bed
  float ghostAlpha = 0;                       ///< opacity of the copies (the view: kGhostAlpha)
  QColor background;
};
/// Draws a frame's dots into `img` (Format_RGBA8888_Premultiplied, device pixels) in one pass over the frame's
/// float arrays: no instances of its mobile disks are built, colours (DiskColours) are worked out only for the
/// disks that land in the image, and the ghosts of the seam strips are found in the same pass. The same pixels
/// as the layers drawn one by one: img filled with the background, then rasterizeDots of the bed at each
/// offset != 0 and of cullGhostsToView(instances) at ghostAlpha, of the bed, and of the instances at 1, with
/// instances = frameToInstances(f, s).disks (the dots' colour: the outline in the plain mode, else the fill).
/// Returns the number of disks that landed in the image (copies counted).
std::size_t drawFrameDots(QImage& img, const gran::Frame& f, const std::vector<DiskInstance>& bed, const ViewStyle& s,
                          const ColourScales& scales, const ViewTransform& t, double dpr, const DotsScene& scene,
                          FrameDotsScratch& scratch);

/// Rows [first, last) of an ARGB32/RGBA8888 premultiplied image that contain a pixel with alpha > 0,
/// merged into bands (gaps of fewer than `gap` rows are closed). The overlays (labels, scale bar, colour
/// bar) cover a few strips of the view: drawing only those strips instead of the whole transparent image
/// saves a full-view blend per frame in a software GL.
std::vector<std::pair<int, int>> opaqueRowBands(const QImage& img, int gap = 8);

}  // namespace ui
