// SPDX-License-Identifier: MIT
#include "level_of_detail.hpp"

#include <algorithm>
#include <cmath>

namespace ui {

DiskDetail diskDetail(DetailMode mode, double radiusPixels) {
  if (mode == DetailMode::Full) return DiskDetail::Full;
  if (!(radiusPixels >= kDiskFromPixels)) return DiskDetail::Dots;  // NaN (no view yet) -> cheapest
  if (radiusPixels < kSticksFromPixels) return DiskDetail::NoSticks;
  return DiskDetail::Full;
}

std::vector<float> visiblePeriodOffsets(double v0, double v1, double x0, double x1, double length, bool ghosts) {
  std::vector<float> out;
  if (ghosts && length > 0) {
    for (const double off : {-length, length})
      if (x1 + off >= v0 && x0 + off <= v1) out.push_back(float(off));
  }
  out.push_back(0.f);  // the period itself last: drawn over its faded neighbours
  return out;
}

namespace {

template <bool kMain>
void cull(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z, double length,
          bool ghosts, std::vector<DiskInstance>* main, std::vector<DiskInstance>& ghost) {
  const bool wrap = ghosts && length > 0;
  if (!kMain && !wrap) return;
  const float L = float(length);
  for (const DiskInstance& d : all) {
    if (d.z + d.r < v0z || d.z - d.r > v1z) continue;
    if constexpr (kMain) {
      if (d.x + d.r >= v0x && d.x - d.r <= v1x) main->push_back(d);
    }
    if (!wrap) continue;
    for (const float off : {-L, L}) {
      const double x = double(d.x) + off;
      if (x + d.r >= v0x && x - d.r <= v1x) {
        DiskInstance g = d;
        g.x = float(x);
        ghost.push_back(g);
      }
    }
  }
}

}  // namespace

std::size_t cullToView(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z,
                       double length, bool ghosts, std::vector<DiskInstance>& main, std::vector<DiskInstance>& ghost) {
  main.clear();
  ghost.clear();
  cull<true>(all, v0x, v1x, v0z, v1z, length, ghosts, &main, ghost);
  return main.size() + ghost.size();
}

std::size_t cullGhostsToView(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z,
                             double length, bool ghosts, std::vector<DiskInstance>& ghost) {
  ghost.clear();
  cull<false>(all, v0x, v1x, v0z, v1z, length, ghosts, nullptr, ghost);
  return ghost.size();
}

namespace {

/// Sub-pixel dots of one rasterizeDots call, summed per pixel before they are blended (see the header): per
/// pixel the coverage-weighted alpha and colour sums, all zero outside the rows [y0, y1) touched since the
/// last resolve(). Kept per thread (the GUI thread draws the view) so a frame allocates nothing.
struct DotSums {
  std::vector<float> acc;  // 4 floats per pixel: weight, weight * red, weight * green, weight * blue
  int w = 0, h = 0, y0 = 0, y1 = 0;
  void prepare(int width, int height) {
    if (width != w || height != h) {
      w = width;
      h = height;
      acc.assign(std::size_t(w) * std::size_t(h) * 4, 0.f);
    }
    y0 = h;
    y1 = 0;
  }
  void add(int x, int y, float weight, float r, float g, float b) {
    float* a = acc.data() + 4 * (std::size_t(y) * std::size_t(w) + std::size_t(x));
    a[0] += weight;
    a[1] += weight * r;
    a[2] += weight * g;
    a[3] += weight * b;
    y0 = std::min(y0, y);
    y1 = std::max(y1, y + 1);
  }
  /// Blends the sums over the image (covered fraction min(1, sum of weights): packed disks do not overlap,
  /// so their areas add up) and clears them.
  void resolve(uchar* bits, qsizetype stride) {
    for (int y = y0; y < y1; ++y) {
      float* a = acc.data() + 4 * std::size_t(y) * std::size_t(w);
      uchar* p = bits + y * stride;
      for (int x = 0; x < w; ++x, a += 4, p += 4) {
        if (a[0] <= 0.f) continue;
        const float cover = std::min(1.f, a[0]), k = cover / a[0], keep = 1.f - cover;
        p[0] = uchar(std::min(255.f, a[1] * k + float(p[0]) * keep + 0.5f));
        p[1] = uchar(std::min(255.f, a[2] * k + float(p[1]) * keep + 0.5f));
        p[2] = uchar(std::min(255.f, a[3] * k + float(p[2]) * keep + 0.5f));
        p[3] = uchar(std::min(255.f, 255.f * cover + float(p[3]) * keep + 0.5f));
        a[0] = a[1] = a[2] = a[3] = 0.f;
      }
    }
    y0 = h;
    y1 = 0;
  }
};

}  // namespace

std::size_t rasterizeDots(QImage& img, const std::vector<DiskInstance>& disks, const ViewTransform& t, double dpr,
                          float opacity, float offsetX, DotColour colour) {
  if (img.isNull() || img.format() != QImage::Format_RGBA8888_Premultiplied) return 0;
  const int w = img.width(), h = img.height();
  // screen = centre + S Rot(tilt) (p - c), y down (ViewTransform::toScreen), here in device pixels.
  const double k = t.scale * dpr;
  const float kc = float(std::cos(t.tilt) * k), ks = float(std::sin(t.tilt) * k);
  const float ox = 0.5f * float(w), oz = 0.5f * float(h);
  const float cx = float(t.cx - offsetX), cz = float(t.cz);
  uchar* bits = img.bits();
  const qsizetype stride = img.bytesPerLine();
  thread_local DotSums sums;
  sums.prepare(w, h);
  std::size_t drawn = 0;
  // Square size and coverage depend only on the radius: computed once per radius (usually one or a few).
  float lastR = -1.f;
  int side = 1, ia = 0;
  const float kr = float(k), op = opacity;

  std::uint32_t lastColour = 0;
  bool colourValid = false;
  int a = 0, keep = 256, sr = 0, sg = 0, sb = 0, sa = 0;  // source premultiplied, 8.8 fixed point
  // Sub-pixel disks (the square is one pixel: 2 r + 1/2 < 2 px) take a short path: with the whole chute in view
  // every disk of a polydisperse pile has its own radius, so nothing per radius is worth caching there. Its
  // tests are the general path's for a side of 1 (x0 = floor(px) in [0, w), NaN rejected).
  std::uint32_t subColour = 0;
  bool subValid = false;
  float subR = 0, subG = 0, subB = 0, subK = 0;  // subK: opacity x alpha
  for (const DiskInstance& d : disks) {
    const float dx = d.x - cx, dz = d.z - cz;
    const float px = ox + (kc * dx - ks * dz), pz = oz - (ks * dx + kc * dz);
    if (const float rp = d.r * kr; rp < 0.75f) {
      if (!(px >= 0.f && px < float(w) && pz >= 0.f && pz < float(h))) continue;
      const std::uint32_t c = colour == DotColour::Line ? d.line : d.fill;
      if (!subValid || c != subColour) {
        subColour = c;
        subValid = true;
        subK = op * float(alpha(c)) / 255.f;
        subR = float(red(c));
        subG = float(green(c));
        subB = float(blue(c));
      }
      ++drawn;
      // Summed with the others on that pixel and blended once at the end, so a pixel holding a thousand disks
      // of 1/1000 px^2 each shows them (one 8-bit blend each would round every one of them away).
      const float wgt = std::min(float(M_PI) * rp * rp, 1.f) * subK;  // the disk's area over the pixel's
      sums.add(int(px), int(pz), wgt, subR, subG, subB);
      continue;
    }
    if (d.r != lastR) {
      lastR = d.r;
      const float rp = d.r * kr;
      side = std::max(1, int(2.f * rp + 0.5f));
      const float cover = std::min(1.f, float(M_PI) * rp * rp / float(side * side));
      ia = int(cover * op * 256.f + 0.5f);
      colourValid = false;
    }
    const std::uint32_t c = colour == DotColour::Line ? d.line : d.fill;
    if (!colourValid || c != lastColour) {
      lastColour = c;
      colourValid = true;
      a = ia * int(alpha(c)) / 255;
      keep = 256 - a;
      sr = int(red(c)) * a;
      sg = int(green(c)) * a;
      sb = int(blue(c)) * a;
      sa = 255 * a;
    }
    // Top-left corner of the square; off-image disks are rejected before any float -> int conversion
    // (also NaN), and floor() of a value above -side is a shifted truncation (no libm call per disk).
    const float fx = px - 0.5f * float(side) + 0.5f, fz = pz - 0.5f * float(side) + 0.5f;
    if (!(fx > -float(side) && fx < float(w) && fz > -float(side) && fz < float(h))) continue;
    const int x0 = int(fx + float(side + 1)) - (side + 1), y0 = int(fz + float(side + 1)) - (side + 1);
    if (x0 + side <= 0 || y0 + side <= 0) continue;
    ++drawn;
    const int xa = std::max(0, x0), xb = std::min(w, x0 + side), ya = std::max(0, y0), yb = std::min(h, y0 + side);
    for (int y = ya; y < yb; ++y) {
      uchar* p = bits + y * stride + 4 * xa;
      for (int x = xa; x < xb; ++x, p += 4) {
        p[0] = uchar((sr + p[0] * keep) >> 8);
        p[1] = uchar((sg + p[1] * keep) >> 8);
        p[2] = uchar((sb + p[2] * keep) >> 8);
        p[3] = uchar((sa + p[3] * keep) >> 8);
      }
    }
  }
  sums.resolve(bits, stride);
  return drawn;
}

std::vector<std::pair<int, int>> opaqueRowBands(const QImage& img, int gap) {
  std::vector<std::pair<int, int>> bands;
  const int w = img.width(), h = img.height();
  const bool alphaLast =
      img.format() == QImage::Format_RGBA8888_Premultiplied || img.format() == QImage::Format_RGBA8888;
  for (int y = 0; y < h; ++y) {
    const uchar* row = img.constScanLine(y);
    bool any = false;
    if (alphaLast) {
      for (int x = 0; x < w && !any; ++x) any = row[4 * x + 3] != 0;
    } else {
      const auto* px = reinterpret_cast<const QRgb*>(row);
      for (int x = 0; x < w && !any; ++x) any = qAlpha(px[x]) != 0;
    }
    if (!any) continue;
    if (!bands.empty() && y - bands.back().second < gap)
      bands.back().second = y + 1;
    else
      bands.push_back({y, y + 1});
  }
  return bands;
}

}  // namespace ui
