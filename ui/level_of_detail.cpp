// SPDX-License-Identifier: MIT
#include "ui/level_of_detail.hpp"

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

std::size_t cullToView(const std::vector<DiskInstance>& all, double v0x, double v1x, double v0z, double v1z,
                       double length, bool ghosts, std::vector<DiskInstance>& main, std::vector<DiskInstance>& ghost) {
  main.clear();
  ghost.clear();
  const bool wrap = ghosts && length > 0;
  const float L = float(length);
  for (const DiskInstance& d : all) {
    if (d.z + d.r < v0z || d.z - d.r > v1z) continue;
    if (d.x + d.r >= v0x && d.x - d.r <= v1x) main.push_back(d);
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
  return main.size() + ghost.size();
}

std::vector<std::pair<int, int>> opaqueRowBands(const QImage& img, int gap) {
  std::vector<std::pair<int, int>> bands;
  const int w = img.width(), h = img.height();
  const bool alphaLast = img.format() == QImage::Format_RGBA8888_Premultiplied || img.format() == QImage::Format_RGBA8888;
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
    if (!bands.empty() && y - bands.back().second < gap) bands.back().second = y + 1;
    else bands.push_back({y, y + 1});
  }
  return bands;
}

}  // namespace ui
