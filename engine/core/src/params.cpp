// SPDX-License-Identifier: MIT
#include "gran/core/params.hpp"

#include <cmath>
#include <sstream>

namespace gran {
namespace {

[[noreturn]] void fail(const std::string& field, double value, const std::string& range) {
  std::ostringstream os;
  os << field << " = " << value << " is out of range: allowed " << range;
  throw ValidationError(os.str());
}

void checkRange(const char* field, double v, double lo, double hi, bool loOpen = false, bool hiOpen = false) {
  std::ostringstream range;
  range << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
  if (!std::isfinite(v)) fail(field, v, range.str() + " (a finite number)");
  if ((loOpen ? v <= lo : v < lo) || (hiOpen ? v >= hi : v > hi)) fail(field, v, range.str());
}

}  // namespace

double SimParams::requestedLength() const {
  if (length > 0) return length;
  const int count = particles.empty() ? n : static_cast<int>(particles.size());
  // physics.md §1.1: L0 = 50 R per 400 particles, so the depth of the paper's pile is kept.
  return 50.0 * radius * std::max(count, 1) / 400.0;
}

int SimParams::scenarioVersion() const {
  if (!walls.empty() || !obstacles.empty()) return 2;
  for (const auto& q : particles)
    if (q.hasBody()) return 2;
  return 1;
}

void SimParams::validate() const {
  if (particles.empty()) checkRange("n", n, 1, 5'000'000);
  checkRange("radius", radius, 1e-6, 1e6);
  checkRange("mass", mass, 1e-9, 1e9);
  checkRange("gravity", gravity, 0, 1e4);
  checkRange("angle_deg", angle * 180.0 / M_PI, -90, 90);
  if (length != 0) checkRange("length", length, 4 * radius, 1e9);
  checkRange("contact.k_n", contact.kN, 0, 1e15);
  checkRange("contact.gamma_n", contact.gammaN, 0, 1e9);
  checkRange("contact.gamma_s", contact.gammaS, 0, 1e9);
  checkRange("contact.mu", contact.mu, 0, 10);
  if (!std::isnan(contact.restitution)) checkRange("contact.restitution", contact.restitution, 0, 1, true, true);
  checkRange("contact.restitution_speed", contact.restitutionSpeed, 0, 1e9);
  checkRange("bed.roughness", bed.roughness, 0, 1);
  checkRange("bed.radius_ratio", bed.radiusRatio, 0.05, 2);
  checkRange("init.spacing", init.spacing, 2.0, 10.0, true, false);
  checkRange("init.jitter", init.jitter, 0, 0.5 * (init.spacing - 2.0));
  checkRange("dt", dt, 1e-12, 10, true, false);
  checkRange("skin", skin, 0.0, 2.0);
  checkRange("threads", threads, 1, 256);
  checkRange("cluster.lambda", cluster.lambda, 1.0, 10.0);
  checkRange("cluster.persistence", cluster.persistence, 0, 1e9);
  checkRange("cluster.check_interval", cluster.checkInterval, 0, 1e6);
  checkRange("cluster.min_size", cluster.minClusterSize, 2, 1e9);
  checkRange("guard.max_overlap", guard.maxOverlap, 0.01, 10);
  checkRange("guard.energy_jump_factor", guard.energyJumpFactor, 1.0, 1e12, true, false);
  checkRange("guard.energy_jump_window", guard.energyJumpWindow, 0, 1e6, true, false);
  checkRange("guard.energy_balance", guard.energyBalance, 0, 1e12, true, false);
  checkRange("profile.bin_width", profile.binWidth, 0.01, 100);
  checkRange("profile.window", profile.window, 0, 1e9);
  checkRange("profile.sample_interval", profile.sampleInterval, 0, 1e9, true, false);
  // The fastest a disk may move: guard.max_overlap R_S per step. Faster, two disks can pass through each
  // other between steps without ever overlapping (and the periodic neighbour check assumes less than L/2).
  const double maxStep = guard.maxOverlap * bed.radiusRatio * radius;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto& q = particles[i];
    const std::string f = "particles[" + std::to_string(i) + "]";
    const double big = 1e12;
    checkRange((f + ".x").c_str(), q.x, -big, big);
    checkRange((f + ".z").c_str(), q.z, -big, big);
    checkRange((f + ".vx").c_str(), q.vx, -big, big);
    checkRange((f + ".vz").c_str(), q.vz, -big, big);
    checkRange((f + ".omega").c_str(), q.omega, -big, big);
    // 0 means R. Mobile radii within a factor 100 of R (masses scale with area, so 1e4 apart at most);
    // fixed disks may be as large as a wall.
    if (q.radius != 0) {
      if (q.fixed)
        checkRange((f + ".radius").c_str(), q.radius, 0.01 * radius, big);
      else
        checkRange((f + ".radius").c_str(), q.radius, 0.01 * radius, 100 * radius);
    }
    // Version-2 body keys: a fixed disk never moves, so it has no mass or inertia to give.
    if (q.fixed && q.hasBody())
      throw ValidationError(f + ": mass, inertia and fixed_rotation apply to mobile disks only (this one is fixed)");
    if (q.mass != 0) checkRange((f + ".mass").c_str(), q.mass, 1e-9, 1e9);
    if (q.inertia != 0) checkRange((f + ".inertia").c_str(), q.inertia, 1e-30, 1e30);
    if (q.fixedRotation && q.inertia != 0)
      throw ValidationError(f + ": give inertia or fixed_rotation, not both (fixed_rotation is an infinite inertia)");
    if (q.fixedRotation && q.omega != 0)
      throw ValidationError(f + ".omega = " + std::to_string(q.omega) +
                            ": a disk with fixed_rotation never spins; allowed omega = 0");
    const double speed = std::hypot(q.vx, q.vz);
    if (!q.fixed && speed * dt > maxStep) {
      std::ostringstream os;
      os << f << ": the speed |v| = " << speed << " m/s moves the disk " << speed * dt << " m per step (dt = " << dt
         << " s), more than guard.max_overlap R_S = " << maxStep
         << " m: disks could pass through each other between steps; allowed |v| <= " << maxStep / dt << " m/s";
      throw ValidationError(os.str());
    }
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::string f = "walls[" + std::to_string(k) + "]";
    checkRange((f + ".z").c_str(), walls[k].z, -1e12, 1e12);
    if (walls[k].normal != 1 && walls[k].normal != -1)
      fail(f + ".normal", walls[k].normal, "+1 (flow above the wall) or -1 (flow below it)");
  }
  if (walls.size() > 64) fail("walls (count)", static_cast<double>(walls.size()), "[0, 64]");
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const std::string f = "obstacles[" + std::to_string(k) + "]";
    checkRange((f + ".x").c_str(), obstacles[k].x, -1e12, 1e12);
    checkRange((f + ".z").c_str(), obstacles[k].z, -1e12, 1e12);
    // 0 means R; the range of Simulation::addFixedDisk (the GUI's obstacles).
    if (obstacles[k].radius != 0) checkRange((f + ".radius").c_str(), obstacles[k].radius, 0.01 * radius, 100 * radius);
  }
  if (obstacles.size() > 100000) fail("obstacles (count)", static_cast<double>(obstacles.size()), "[0, 100000]");
  if (!particles.empty()) {
    bool anyMobile = false;
    for (const auto& q : particles) anyMobile |= !q.fixed;
    if (!anyMobile) throw ValidationError("particles: at least one particle must be mobile (\"fixed\": false)");
  }
}

const char* toString(Scheme s) {
  switch (s) {
    case Scheme::Gear6: return "gear6";
    case Scheme::Gear6PEC2: return "gear6-pec2";
    case Scheme::VelocityVerlet: return "verlet";
  }
  return "?";
}
const char* toString(RotationConvention c) { return c == RotationConvention::Sum ? "sum" : "paper_literal"; }
const char* toString(LeverArm l) { return l == LeverArm::Radius ? "radius" : "contact_point"; }
const char* toString(Inertia i) { return i == Inertia::Disk ? "disk" : "sphere"; }
const char* toString(BedMassRule b) { return b == BedMassRule::Literal ? "literal" : "physical"; }

}  // namespace gran
