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

/// Sub-pixel dots of one layer (a rasterizeDots call, the frame's own disks), summed per pixel before they are
/// blended (see the header): per pixel the coverage-weighted alpha and colour sums, all zero outside the rows
/// [y0, y1) touched since the last resolve(). Kept per thread (the GUI thread draws the view) so a frame
/// allocates nothing.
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

/// Adds sub-pixel dots to a DotSums, with the storage and the touched rows in locals for the drawing loop.
/// (Summing runs of disks on the same pixel in registers was tried: slower for a pile whose order is only
/// roughly along x, where the pixel changes from one disk to the next.)
struct SumAdder {
  float* acc;
  std::size_t w;
  int y0, y1;
  explicit SumAdder(DotSums& d) : acc(d.acc.data()), w(std::size_t(d.w)), y0(d.y0), y1(d.y1) {}
  void add(int x, int y, float weight, float r, float g, float b) {
    float* a = acc + 4 * (std::size_t(y) * w + std::size_t(x));
    a[0] += weight;
    a[1] += weight * r;
    a[2] += weight * g;
    a[3] += weight * b;
    y0 = std::min(y0, y);
    y1 = std::max(y1, y + 1);
  }
  /// Hands the touched rows back.
  void finish(DotSums& d) const {
    d.y0 = y0;
    d.y1 = y1;
  }
};

/// Where the dots go: the image and the transform, in device pixels.
struct DotTarget {
  uchar* bits;
  qsizetype stride;
  int w, h;
  float kc, ks, ox, oz, cx, cz, kr, op;
};

bool makeTarget(QImage& img, const ViewTransform& t, double dpr, float opacity, float offsetX, DotTarget& out) {
  if (img.isNull() || img.format() != QImage::Format_RGBA8888_Premultiplied) return false;
  // screen = centre + S Rot(tilt) (p - c), y down (ViewTransform::toScreen), here in device pixels.
  const double k = t.scale * dpr;
  out.w = img.width();
  out.h = img.height();
  out.kc = float(std::cos(t.tilt) * k);
  out.ks = float(std::sin(t.tilt) * k);
  out.ox = 0.5f * float(out.w);
  out.oz = 0.5f * float(out.h);
  out.cx = float(t.cx - offsetX);
  out.cz = float(t.cz);
  out.kr = float(k);
  out.op = opacity;
  out.bits = img.bits();
  out.stride = img.bytesPerLine();
  return true;
}

/// A sub-pixel disk (the square is one pixel: 2 r + 1/2 < 2 px) takes the short path: with the whole chute in
/// view every disk of a polydisperse pile has its own radius, so nothing per radius is worth caching there. Its
/// tests are the squares' for a side of 1 (x0 = floor(px) in [0, w), NaN rejected).
inline bool subPixel(float rp) { return rp < 0.75f; }
inline bool subPixelInImage(float px, float pz, int w, int h) {
  return px >= 0.f && px < float(w) && pz >= 0.f && pz < float(h);
}

/// The sub-pixel dots' colour, worked out again only when it changes (a layer has one or a few colours in the
/// plain mode).
struct SubColour {
  std::uint32_t c = 0;
  bool valid = false;
  float r = 0, g = 0, b = 0, k = 0;  // k: opacity x alpha
  void set(std::uint32_t colour, float op) {
    if (valid && colour == c) return;
    c = colour;
    valid = true;
    k = op * float(alpha(colour)) / 255.f;
    r = float(red(colour));
    g = float(green(colour));
    b = float(blue(colour));
  }
  /// The disk's area over the pixel's, times opacity and alpha.
  float weight(float rp) const { return std::min(float(M_PI) * rp * rp, 1.f) * k; }
};

/// The square of a disk of at least sub-pixel size: side and coverage depend only on the radius, so they are
/// worked out once per radius (usually one or a few), the blend once per colour.
struct Squares {
  float lastR = -1.f;
  int side = 1, ia = 0;
  std::uint32_t lastColour = 0;
  bool colourValid = false;
  int a = 0, keep = 256, sr = 0, sg = 0, sb = 0, sa = 0;  // source premultiplied, 8.8 fixed point
  void setRadius(float r, float kr, float op) {
    if (r == lastR) return;
    lastR = r;
    const float rp = r * kr;
    side = std::max(1, int(2.f * rp + 0.5f));
    const float cover = std::min(1.f, float(M_PI) * rp * rp / float(side * side));
    ia = int(cover * op * 256.f + 0.5f);
    colourValid = false;
  }
  /// Top-left corner of the square (after setRadius), false if it misses the image. Off-image disks are
  /// rejected before any float -> int conversion (also NaN), and floor() of a value above -side is a shifted
  /// truncation (no libm call per disk).
  bool corner(float px, float pz, int w, int h, int& x0, int& y0) const {
    const float fx = px - 0.5f * float(side) + 0.5f, fz = pz - 0.5f * float(side) + 0.5f;
    if (!(fx > -float(side) && fx < float(w) && fz > -float(side) && fz < float(h))) return false;
    x0 = int(fx + float(side + 1)) - (side + 1);
    y0 = int(fz + float(side + 1)) - (side + 1);
    return x0 + side > 0 && y0 + side > 0;
  }
  void blend(uchar* bits, qsizetype stride, int w, int h, int x0, int y0, std::uint32_t c) {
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
};

// The disks rasterize() draws, by index: x, z, r and (only for a disk that lands in the image) its colour.
struct InstanceDots {
  const DiskInstance* d;
  std::size_t n;
  bool line;
  std::size_t size() const { return n; }
  float x(std::size_t i) const { return d[i].x; }
  float z(std::size_t i) const { return d[i].z; }
  float r(std::size_t i) const { return d[i].r; }
  std::uint32_t colour(std::size_t i) const { return line ? d[i].line : d[i].fill; }
};
struct GhostDots {  // copies of the frame's mobile disks at shifted x
  const GhostDot* g;
  std::size_t n;
  const float *pz, *pr;
  DiskColours c;
  bool line;
  std::size_t size() const { return n; }
  float x(std::size_t i) const { return g[i].x; }
  float z(std::size_t i) const { return pz[g[i].index]; }
  float r(std::size_t i) const { return pr[g[i].index]; }
  std::uint32_t colour(std::size_t i) const { return line ? c.line(g[i].index) : c.fill(g[i].index); }
};
struct ListedDots {  // some of the frame's mobile disks, by index
  const std::uint32_t* k;
  std::size_t n;
  const float *px, *pz, *pr;
  DiskColours c;
  bool line;
  std::size_t size() const { return n; }
  float x(std::size_t i) const { return px[k[i]]; }
  float z(std::size_t i) const { return pz[k[i]]; }
  float r(std::size_t i) const { return pr[k[i]]; }
  std::uint32_t colour(std::size_t i) const { return line ? c.line(k[i]) : c.fill(k[i]); }
};

thread_local DotSums tlsSums;      // the layer being drawn by rasterize()
thread_local DotSums tlsMainSums;  // the frame's own sub-pixel disks, held while the layers below are drawn

/// One layer: squares blended in order, sub-pixel disks summed and blended at the end.
template <class Disks>
std::size_t rasterize(const DotTarget& tg, const Disks src) {
  const int w = tg.w, h = tg.h;
  const float kc = tg.kc, ks = tg.ks, ox = tg.ox, oz = tg.oz, cx = tg.cx, cz = tg.cz, kr = tg.kr, op = tg.op;
  DotSums& sums = tlsSums;
  sums.prepare(w, h);
  SumAdder run(sums);
  SubColour sub;
  Squares sq;
  std::size_t drawn = 0;
  const std::size_t n = src.size();
  for (std::size_t i = 0; i < n; ++i) {
    const float dx = src.x(i) - cx, dz = src.z(i) - cz, dr = src.r(i);
    const float px = ox + (kc * dx - ks * dz), pz = oz - (ks * dx + kc * dz);
    if (const float rp = dr * kr; subPixel(rp)) {
      if (!subPixelInImage(px, pz, w, h)) continue;
      sub.set(src.colour(i), op);  // only for what lands in the image (a colour map is a call)
      ++drawn;
      // Summed with the others on that pixel and blended once at the end, so a pixel holding a thousand disks
      // of 1/1000 px^2 each shows them (one 8-bit blend each would round every one of them away).
      run.add(int(px), int(pz), sub.weight(rp), sub.r, sub.g, sub.b);
      continue;
    }
    sq.setRadius(dr, kr, op);
    int x0 = 0, y0 = 0;
    if (!sq.corner(px, pz, w, h, x0, y0)) continue;
    ++drawn;
    sq.blend(tg.bits, tg.stride, w, h, x0, y0, src.colour(i));
  }
  run.finish(sums);
  sums.resolve(tg.bits, tg.stride);
  return drawn;
}

/// The frame's mobile disks in one pass over its arrays: the sub-pixel ones summed into tlsMainSums (blended by
/// the caller once the layers below are drawn), the larger ones that reach into the image listed in `squares`
/// (blended by the caller, in this order, likewise), and the ghost copies the view can see listed in `ghosts`
/// (cullGhostsToView's tests, the same list in the same order). Returns the disks listed or summed.
template <bool kWrap, class ColourOf>
std::size_t framePassT(const DotTarget& tg, const gran::Frame& f, const ColourOf colourOf, const DotsScene& scene,
                       std::vector<std::uint32_t>& squares, std::vector<GhostDot>& ghosts) {
  squares.clear();
  ghosts.clear();
  const int w = tg.w, h = tg.h;
  const float kc = tg.kc, ks = tg.ks, ox = tg.ox, oz = tg.oz, cx = tg.cx, cz = tg.cz, kr = tg.kr, op = tg.op;
  const std::size_t n = mobileCount(f);
  const float* const fx = f.x.data();
  const float* const fz = f.z.data();
  const float* const fr = f.r.data();
  // Ghosts: the copy shifted by +L can reach into the view only if x - r <= v1x - L, the one shifted by -L only
  // if x + r >= v0x + L (cull()'s x tests solved for x). Tested first in float with a margin far above float
  // rounding, then decided by cull()'s own tests in the same arithmetic, so the list is cullGhostsToView's.
  constexpr bool wrap = kWrap;
  const float L = float(f.length);
  const double v0x = scene.v0x, v1x = scene.v1x, v0z = scene.v0z, v1z = scene.v1z;
  const double slack = 1e-4 * (std::abs(v0x) + std::abs(v1x) + double(L)) + 1e-30;
  const float hiLimit = wrap ? float(v1x - double(L) + slack) : -INFINITY;
  const float loLimit = wrap ? float(v0x + double(L) - slack) : INFINITY;
  DotSums& sums = tlsMainSums;
  sums.prepare(w, h);
  SumAdder run(sums);
  SubColour sub;
  Squares sq;
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = fx[i], z = fz[i], r = fr[i];
    if (kWrap && (x - r <= hiLimit || x + r >= loLimit)) {  // near a seam
      if (!(z + r < v0z || z - r > v1z)) {
        for (const float off : {-L, L}) {
          const double xs = double(x) + off;
          if (xs + r >= v0x && xs - r <= v1x) ghosts.push_back({std::uint32_t(i), float(xs)});
        }
      }
    }
    const float dx = x - cx, dz = z - cz;
    const float px = ox + (kc * dx - ks * dz), pz = oz - (ks * dx + kc * dz);
    if (const float rp = r * kr; subPixel(rp)) {
      if (!subPixelInImage(px, pz, w, h)) continue;
      sub.set(colourOf(i), op);
      ++drawn;
      run.add(int(px), int(pz), sub.weight(rp), sub.r, sub.g, sub.b);
      continue;
    }
    sq.setRadius(r, kr, op);
    int x0 = 0, y0 = 0;
    if (!sq.corner(px, pz, w, h, x0, y0)) continue;
    ++drawn;
    squares.push_back(std::uint32_t(i));
  }
  run.finish(sums);
  return drawn;
}

/// framePassT for the style: with or without ghosts, and the plain mode's outline colour (one of two, by
/// cluster membership) without the general colour switch, so the loop keeps its values in registers.
std::size_t framePass(const DotTarget& tg, const gran::Frame& f, const ViewStyle& s, const DiskColours& colours,
                      bool line, const DotsScene& scene, std::vector<std::uint32_t>& squares,
                      std::vector<GhostDot>& ghosts) {
  const bool wrap = scene.ghosts && f.length > 0;
  if (s.mode == ColorMode::Plain && line) {
    const std::uint32_t* const cl = reinterpret_cast<const std::uint32_t*>(f.clusterId.data());
    const std::size_t nc = s.boldClusters ? f.clusterId.size() : 0;  // no member is bold with bold clusters off
    const std::uint32_t boldLine = s.dark ? DiskColours::kLightInk : DiskColours::kDarkInk;
    const std::uint32_t thinLine = s.dark ? DiskColours::kDarkThinLine : DiskColours::kThinLine;
    // A member has clusterId >= 0: its sign bit is clear.
    const auto plain = [cl, nc, boldLine, thinLine](std::size_t i) {
      return i < nc && (cl[i] >> 31) == 0 ? boldLine : thinLine;
    };
    return wrap ? framePassT<true>(tg, f, plain, scene, squares, ghosts)
                : framePassT<false>(tg, f, plain, scene, squares, ghosts);
  }
  const auto general = [colours, line](std::size_t i) { return line ? colours.line(i) : colours.fill(i); };
  return wrap ? framePassT<true>(tg, f, general, scene, squares, ghosts)
              : framePassT<false>(tg, f, general, scene, squares, ghosts);
}

}  // namespace

std::size_t rasterizeDots(QImage& img, const std::vector<DiskInstance>& disks, const ViewTransform& t, double dpr,
                          float opacity, float offsetX, DotColour colour) {
  DotTarget tg{};
  if (!makeTarget(img, t, dpr, opacity, offsetX, tg)) return 0;
  return rasterize(tg, InstanceDots{disks.data(), disks.size(), colour == DotColour::Line});
}

std::size_t drawFrameDots(QImage& img, const gran::Frame& f, const std::vector<DiskInstance>& bed, const ViewStyle& s,
                          const ColourScales& scales, const ViewTransform& t, double dpr, const DotsScene& scene,
                          FrameDotsScratch& scratch) {
  if (img.isNull() || img.format() != QImage::Format_RGBA8888_Premultiplied) return 0;
  const QColor& bg = scene.background;
  img.fill(QColor(bg.red(), bg.green(), bg.blue()));
  DotTarget tg{};
  makeTarget(img, t, dpr, 1.f, 0.f, tg);
  // Plain mode: a sub-pixel disk drawn in full is all outline (the ring is at least a pixel wide).
  const DotColour dc = s.mode == ColorMode::Plain ? DotColour::Line : DotColour::Fill;
  const bool line = dc == DotColour::Line;
  const DiskColours colours(f, s, scales);
  // The one pass over the frame's disks; what it finds is drawn in the multi-layer order below.
  std::size_t drawn = framePass(tg, f, s, colours, line, scene, scratch.squares, scratch.ghosts);
  for (const float off : scene.bedOffsets)
    if (off != 0.f) drawn += rasterizeDots(img, bed, t, dpr, scene.ghostAlpha, off, dc);
  DotTarget ghostTarget = tg;
  ghostTarget.op = scene.ghostAlpha;
  drawn += rasterize(ghostTarget,
                     GhostDots{scratch.ghosts.data(), scratch.ghosts.size(), f.z.data(), f.r.data(), colours, line});
  drawn += rasterizeDots(img, bed, t, dpr, 1.f, 0.f, dc);
  // The frame's own disks on top: their squares in order, then their summed sub-pixel dots (as one layer).
  rasterize(tg, ListedDots{scratch.squares.data(), scratch.squares.size(), f.x.data(), f.z.data(), f.r.data(), colours,
                           line});
  tlsMainSums.resolve(tg.bits, tg.stride);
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
