// SPDX-License-Identifier: MIT
// Number formatting shared by every text export: full precision (round-trips a double), C locale, "nan".
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace gran::detail {

inline std::string g17(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace gran::detail
