// SPDX-License-Identifier: MIT
// Colour-blind-safe colour maps: viridis and cividis (perceptually uniform, readable in grey scale) for
// continuous values, Okabe-Ito for categories (cluster ids). Colours are packed RGBA8, red in the low byte,
// which is the byte order GL reads for a normalized GL_UNSIGNED_BYTE vec4 attribute.
#pragma once

#include <cstdint>

namespace ui {

enum class ColorMap { Viridis, Cividis };

constexpr std::uint32_t rgba(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
  return (r & 255u) | (g & 255u) << 8 | (b & 255u) << 16 | (a & 255u) << 24;
}
constexpr unsigned red(std::uint32_t c) { return c & 255u; }
constexpr unsigned green(std::uint32_t c) { return c >> 8 & 255u; }
constexpr unsigned blue(std::uint32_t c) { return c >> 16 & 255u; }
constexpr unsigned alpha(std::uint32_t c) { return c >> 24 & 255u; }

/// t in [0,1] (clamped; NaN maps to 0).
std::uint32_t mapColor(ColorMap m, double t);
/// A category colour (Okabe-Ito, black omitted); any non-negative index, cycled.
std::uint32_t categoryColor(int index);
/// Relative luminance in [0,1], to pick a stick colour that contrasts with the fill.
double luminance(std::uint32_t c);
const char* toString(ColorMap m);

}  // namespace ui
