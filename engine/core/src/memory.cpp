// SPDX-License-Identifier: MIT
#include "gran/core/memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "bed.hpp"

namespace gran {
namespace {

// Bytes per mobile disk: the dynamic state (16 Nordsieck values, wrap counter, reference position) twice
// (the guard's rollback copy), velocities, forces and constants, and about 8 neighbour slots with their
// per-slot force arrays, owners and incoming lists. Measured peak RSS per disk is below this (docs/RELIABILITY.md).
constexpr double kMobileBytes = 1500;
// A fixed disk: position and radius twice, grid entry.
constexpr double kFixedBytes = 160;
// Process overhead that does not scale with N.
constexpr double kBaseBytes = 32e6;

std::atomic<double> g_limit{0};

double physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 8e9;  // unknown: assume a small machine
  return static_cast<double>(pages) * static_cast<double>(size);
}

}  // namespace

double estimateMemoryBytes(double mobile, double fixed) {
  return kBaseBytes + mobile * kMobileBytes + fixed * kFixedBytes;
}

MemoryEstimate estimateMemory(const SimParams& p) {
  MemoryEstimate e;
  double userFixed = 0;
  for (const auto& q : p.particles) (q.fixed ? userFixed : e.mobile) += 1;
  if (p.particles.empty()) e.mobile = p.n;
  e.fixed = userFixed + static_cast<double>(p.obstacles.size());
  if (p.bed.enabled) {
    // The smallest gap of any bed is 2 R_S (physics.md §1.2), so L0 / (2 R_S) + 2 bounds the disk count.
    double lo, hi;
    detail::gapInterval(p.radius, p.bed.radiusRatio * p.radius, p.bed.roughness, lo, hi);
    e.fixed += std::ceil(p.requestedLength() / lo) + 2;
  }
  // The explicit particle list lives in the parameters too (and in the checkpoint header's copy).
  e.bytes = estimateMemoryBytes(e.mobile, e.fixed) + 2.0 * p.particles.size() * sizeof(ParticleInit);
  return e;
}

double memoryLimit() {
  const double l = g_limit.load();
  return l > 0 ? l : 0.5 * physicalMemory();
}

void setMemoryLimit(double bytes) { g_limit.store(bytes > 0 ? bytes : 0); }

std::string formatBytes(double b) {
  char buf[48];
  if (b >= 1e9)
    std::snprintf(buf, sizeof buf, "%.3g GB", b / 1e9);
  else if (b >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3g MB", b / 1e6);
  else
    std::snprintf(buf, sizeof buf, "%.3g kB", b / 1e3);
  return buf;
}

void checkMemory(double bytes, const std::string& what) {
  const double limit = memoryLimit();
  if (!(bytes <= limit))
    throw ValidationError(what + " needs about " + formatBytes(bytes) + " of memory, more than the limit of " +
                          formatBytes(limit) + " (--max-memory; the default is half the physical memory)");
}

}  // namespace gran
