// SPDX-License-Identifier: MIT
// The reproduction criteria K1-K9 of physics.md §5 (the fits and statistics they use: criteria_tools.cpp). See
// criteria.hpp for the definitions.
#include "gran/study/criteria.hpp"
#include "gran/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace gran::criteria {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, int prec = 3) { return detail::shortNum(v, prec); }

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// The part of a series with t in [a, b].
void slice(const std::vector<double>& t, const std::vector<double>& y, double a, double b, std::vector<double>& ts,
           std::vector<double>& ys) {
  ts.clear();
  ys.clear();
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
    if (t[i] >= a && t[i] <= b && std::isfinite(y[i])) {
      ts.push_back(t[i]);
      ys.push_back(y[i]);
    }
}

/// Keeps at most n points, evenly spaced in index (the fits are O(n^2)).
void thin(std::vector<double>& t, std::vector<double>& y, std::size_t n) {
  if (t.size() <= n) return;
  std::vector<double> t2, y2;
  const double stride = static_cast<double>(t.size() - 1) / static_cast<double>(n - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(std::llround(k * stride));
    t2.push_back(t[i]);
    y2.push_back(y[i]);
  }
  t.swap(t2);
  y.swap(y2);
}

/// Reproduced only if every sub-test passes (physics.md §5 has no partial verdict).
Verdict allPass(bool passed) { return passed ? Verdict::Reproduced : Verdict::NotReproduced; }

std::string passFail(bool b) { return b ? "pass" : "FAIL"; }

struct KinkTest {
  bool kink = false;       // a break by the two-segment test, of any kind
  bool paperKink = false;  // a kink into a faster-rising regime (slope after > 0 and > slope before)
  double tBreak = kNaN, slope1 = kNaN, slope2 = kNaN, ratio = kNaN, rms2 = kNaN, rmsLine = kNaN, rmsQuad = kNaN;
  double tFrom = kNaN, tTo = kNaN;
  double quadR2 = kNaN, quadCurv = kNaN;
  double eStart = kNaN, eEnd = kNaN;
};

KinkTest kinkTest(const EnergySeries& e, double smoothWindow) {
  KinkTest k;
  if (e.t.size() < 10) return k;
  const double tLand = landingTime(e);
  k.tTo = e.t.back();
  const std::vector<double> sm = movingAverage(e.t, e.translational, smoothWindow);
  // Start at t_land + 10 s (physics.md §5), or later at the end of the post-landing decay: the minimum of the
  // smoothed E_tr over the first half of the remaining run (the paper's curves rise after the landing peak).
  double tMin = tLand, eMin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.t.size(); ++i)
    if (e.t[i] >= tLand && e.t[i] <= tLand + 0.5 * (k.tTo - tLand) && sm[i] < eMin) {
      eMin = sm[i];
      tMin = e.t[i];
    }
  k.tFrom = std::max(tLand + 10.0, tMin);
  std::vector<double> ts, ys;
  slice(e.t, sm, k.tFrom, k.tTo, ts, ys);
  if (ts.size() < 12 || k.tTo - k.tFrom < 10.0) return k;
  thin(ts, ys, 500);
  k.eStart = ys.front();
  k.eEnd = ys.back();
  const PolyFit line = polyFit(ts, ys, 1), quad = polyFit(ts, ys, 2);
  k.rmsLine = line.rms;
  k.rmsQuad = quad.rms;
  k.quadR2 = quad.r2;
  k.quadCurv = quad.coef.size() > 2 ? quad.coef[2] : kNaN;
  const TwoSegmentFit two = fitTwoSegments(ts, ys, std::max(5.0, 0.05 * (k.tTo - k.tFrom)));
  if (!two.ok) return k;
  k.tBreak = two.tBreak;
  k.slope1 = two.slope1;
  k.slope2 = two.slope2;
  k.rms2 = two.rms;
  const double a = std::abs(two.slope1), b = std::abs(two.slope2);
  const double scale = 1e-9 * std::max(1.0, std::abs(mean(ys)));
  k.ratio = std::max(a, b) / std::max(std::min(a, b), scale);
  k.kink = k.ratio >= 3.0 && k.rms2 <= 0.5 * std::min(k.rmsLine, k.rmsQuad);
  k.paperKink = k.kink && two.slope2 > 0 && two.slope2 > two.slope1;
  return k;
}

}  // namespace

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::Reproduced: return "reproduced";
    case Verdict::NotReproduced: return "not reproduced";
    case Verdict::NotApplicable: return "n/a";
  }
  return "?";
}

double Result::value(const std::string& name) const {
  for (const auto& m : values)
    if (m.name == name) return m.value;
  return kNaN;
}

// ------------------------------------------------------------------------------------------------

Result k1Kink(const EnergySeries& e, double smoothWindow, double expectFrom, double expectTo) {
  Result r;
  r.id = "K1";
  r.claim = "smooth bed, 20 deg: a sharp kink in E_tr(t) separates a low- and a high-energy regime (expected 90-110 s)";
  const KinkTest k = kinkTest(e, smoothWindow);
  r.values = {{"fit_from", k.tFrom, "s", "max(t_land + 10 s, end of the post-landing decay)"},
              {"fit_to", k.tTo, "s", "end of run"},
              {"t_break", k.tBreak, "s", "best two-segment breakpoint"},
              {"slope_before", k.slope1, "J/s", ""},
              {"slope_after", k.slope2, "J/s", ""},
              {"slope_ratio", k.ratio, "-", ">= 3 for a kink"},
              {"rms_two_segments", k.rms2, "J", ""},
              {"rms_line", k.rmsLine, "J", ""},
              {"rms_quadratic", k.rmsQuad, "J", ""},
              {"rms_ratio", k.rms2 / std::min(k.rmsLine, k.rmsQuad), "-", "<= 0.5 for a kink"},
              {"break_detected", k.kink ? 1.0 : 0.0, "bool", "slope ratio >= 3 and RMS ratio <= 0.5"},
              {"kink", k.paperKink ? 1.0 : 0.0, "bool", "a break into a faster rise (slope after > 0, > before)"}};
  if (std::isnan(k.tBreak)) {
    r.verdict = Verdict::NotApplicable;
    r.reason = "series too short for the two-segment fit";
    return r;
  }
  const bool inWindow = k.tBreak >= expectFrom && k.tBreak <= expectTo;
  if (k.paperKink && inWindow) {
    r.verdict = Verdict::Reproduced;
    r.reason = "kink at t = " + fmt(k.tBreak) + " s (slope ratio " + fmt(k.ratio) + ", RMS ratio " +
               fmt(r.value("rms_ratio")) + ")";
  } else if (k.paperKink) {
    r.verdict = Verdict::NotReproduced;
    r.reason = "a kink is detected but at t = " + fmt(k.tBreak) + " s, outside the expected " + fmt(expectFrom) + "-" +
               fmt(expectTo) + " s (slope ratio " + fmt(k.ratio) + ")";
  } else if (k.kink) {
    r.verdict = Verdict::NotReproduced;
    r.reason = "no kink into a rising high-energy regime: the only break (t = " + fmt(k.tBreak) +
               " s) goes from slope " + fmt(k.slope1) + " J/s to " + fmt(k.slope2) +
               " J/s (e.g. the end of the post-landing decay); E_tr goes from " + fmt(k.eStart) + " J to " +
               fmt(k.eEnd) + " J over the fit range";
  } else {
    r.verdict = Verdict::NotReproduced;
    r.reason = "no kink: the best breakpoint (t = " + fmt(k.tBreak) + " s) has slope ratio " + fmt(k.ratio) +
               " (needs >= 3) and RMS ratio " + fmt(r.value("rms_ratio")) + " (needs <= 0.5); E_tr goes from " +
               fmt(k.eStart) + " J to " + fmt(k.eEnd) + " J over the fit range";
  }
  return r;
}

Result k2Block(const Snapshot& s, const HeightProfile& p) {
  Result r;
  r.id = "K2";
  r.claim = "low-energy regime: one block at the bottom, at uniform velocity; c(h) ~ 1 in the block, ~ 0 above";
  const double R = s.radius;
  const BlockInfo b = largestBlock(s);
  if (b.size == 0) {
    r.verdict = Verdict::NotReproduced;
    r.values = {{"block_size", 0, "particles", ""}};
    r.reason = "no cluster at all in the snapshot";
    return r;
  }
  int below = 0;
  for (double z : s.z)
    if (z <= b.hTop) ++below;
  std::map<int, int> sizes;
  for (int id : s.clusterId)
    if (id >= 0) ++sizes[id];
  int big = 0;
  for (const auto& kv : sizes)
    if (kv.second > 10) ++big;
  const double frac = below > 0 ? static_cast<double>(b.size) / below : 0;
  std::vector<double> vIn, cIn, cAbove, rhoIn;
  for (std::size_t i : occupiedBins(p)) {
    if (p.h[i] >= b.hMin && p.h[i] <= b.hTop) {
      vIn.push_back(p.vx[i]);
      rhoIn.push_back(p.density[i]);
    }
    if (p.h[i] < b.hTop && std::isfinite(p.cluster[i])) cIn.push_back(p.cluster[i]);
    if (p.h[i] > b.hTop + 2 * R && std::isfinite(p.cluster[i])) cAbove.push_back(p.cluster[i]);
  }
  const double cv = std::abs(stddev(vIn) / mean(vIn));
  const double cInMean = mean(cIn), cAboveMean = cAbove.empty() ? kNaN : mean(cAbove);
  const bool touches = b.hMin < 2.5 * R;
  const bool holds = frac >= 0.6;
  const bool only = big == 1;
  const bool uniform = std::isfinite(cv) && cv < 0.05;
  const bool cprof = cInMean >= 0.8 && std::isfinite(cAboveMean) && cAboveMean <= 0.2;
  r.values = {
      {"block_size", static_cast<double>(b.size), "particles", "largest cluster"},
      {"block_h_min", b.hMin / R, "R", "< 2.5 R: touches the bed"},
      {"block_top", b.hTop / R, "R", "h_b, highest member centre"},
      {"block_fraction_below_top", frac, "-", ">= 0.6"},
      {"clusters_over_10", static_cast<double>(big), "-", "== 1"},
      {"block_vx", b.vx, "m/s", "mean v_x of the members"},
      {"vx_cv_in_block", cv, "-", "< 0.05 over the bins of the block"},
      {"c_mean_below_top", cInMean, "-", ">= 0.8"},
      {"c_mean_above_top_plus_2R", cAboveMean, "-", "<= 0.2"},
      {"density_cv_in_block", std::abs(stddev(rhoIn) / mean(rhoIn)), "-",
       "CV of the area fraction over the block's bins (Fig. 5: the density does not vary inside the block)", true}};
  // The claim is a block *at the bottom* with (mostly free) particles above it: a block that fills the whole
  // pile (no occupied bins above h_b + 2 R) fails the c(h) test, and the reason says why.
  const bool layerAbove = std::isfinite(cAboveMean);
  r.verdict = allPass(touches && holds && only && uniform && cprof);
  r.reason = std::string(layerAbove ? "" : "the block fills the whole pile (nothing above h_b + 2 R); ") + "block of " +
             std::to_string(b.size) + " disks, top at " + fmt(b.hTop / R) + " R; touches bed " + passFail(touches) +
             ", holds " + fmt(100 * frac, 3) + "% of the disks below its top " + passFail(holds) +
             ", clusters > 10: " + std::to_string(big) + " " + passFail(only) + ", CV(v_x) in block " +
             fmt(100 * cv, 3) + "% " + passFail(uniform) + ", c below/above " + fmt(cInMean, 2) + "/" +
             fmt(cAboveMean, 2) + " " + passFail(cprof);
  return r;
}

Result k3SpeedRatio(const Snapshot& s, const HeightProfile& p) {
  Result r;
  r.id = "K3";
  r.claim = "free particles above the block are 1.3-1.5x faster than the block; v_x jumps at the block top";
  const double R = s.radius;
  const BlockInfo b = largestBlock(s);
  if (b.size == 0) {
    r.verdict = Verdict::NotReproduced;
    r.reason = "no block";
    return r;
  }
  std::vector<double> vFree;
  for (std::size_t i = 0; i < s.z.size(); ++i)
    if (s.clusterId[i] < 0 && s.z[i] > b.hTop) vFree.push_back(std::abs(s.vx[i]));
  const double ratio = vFree.empty() ? kNaN : mean(vFree) / std::abs(b.vx);
  const auto occ = occupiedBins(p);
  double bestJump = -std::numeric_limits<double>::infinity(), hJump = kNaN;
  for (std::size_t k = 1; k < occ.size(); ++k) {
    const double d = std::abs(p.vx[occ[k]]) - std::abs(p.vx[occ[k - 1]]);
    if (d > bestJump) {
      bestJump = d;
      hJump = 0.5 * (p.h[occ[k]] + p.h[occ[k - 1]]);
    }
  }
  const double jumpOff = (hJump - b.hTop) / R;
  const bool ratioOk = ratio >= 1.3 && ratio <= 1.5;
  const bool jumpOk = std::abs(jumpOff) <= 1.0;
  r.values = {{"free_particles_above_block", static_cast<double>(vFree.size()), "particles", ""},
              {"speed_ratio", ratio, "-", "<|v_x|> free / |v_block|, paper 1.3-1.5"},
              {"block_vx", b.vx, "m/s", ""},
              {"largest_jump", bestJump, "m/s", "largest bin-to-bin increase of |v_x|"},
              {"jump_h", hJump / R, "R", ""},
              {"jump_offset_from_top", jumpOff, "R", "within +-1 R"}};
  r.verdict = allPass(!vFree.empty() && ratioOk && jumpOk);  // no free particles: nothing is faster
  r.reason = std::to_string(vFree.size()) + " free disks above the block top; speed ratio " + fmt(ratio) +
             (ratioOk ? " (in 1.3-1.5)" : " (outside 1.3-1.5)") + "; largest jump of |v_x| at " + fmt(hJump / R) +
             " R, " + fmt(jumpOff, 2) + " R from the block top " + passFail(jumpOk);
  return r;
}

Result k4BreakUp(const EnergySeries& e, double tRef, bool kinkFound) {
  Result r;
  r.id = "K4";
  r.claim = "after the kink the block breaks into smaller clusters; the remnant near the bed later vanishes";
  double l0 = kNaN, c0 = kNaN, lMin = kNaN, cAtMin = kNaN, tMin = kNaN;
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    if (e.t[i] >= tRef - 5 && e.t[i] <= tRef) {
      if (!(e.largest[i] <= l0)) {
        l0 = e.largest[i];
        c0 = e.clusters[i];
      }
    }
    if (e.t[i] > tRef && e.t[i] <= tRef + 20 && !(e.largest[i] >= lMin)) {
      lMin = e.largest[i];
      cAtMin = e.clusters[i];
      tMin = e.t[i];
    }
  }
  const double drop = l0 > 0 ? 1.0 - lMin / l0 : kNaN;
  // Remnant: from the first time the block is below half its size, to the end of the run.
  std::vector<double> ts, ls;
  bool started = false;
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    if (e.t[i] <= tRef) continue;
    if (!started && e.largest[i] <= 0.5 * l0) started = true;
    if (started) {
      ts.push_back(e.t[i]);
      ls.push_back(e.largest[i]);
    }
  }
  const double rho = spearman(ts, ls);
  const bool dropOk = drop >= 0.5;
  const bool rise = cAtMin > c0;
  const bool shrink = rho <= -0.8;  // "decreases monotonically" as a trend (criteria.hpp)
  r.values = {{"t_ref", tRef, "s", kinkFound ? "the kink time (K1)" : "no kink: the paper's 100 s"},
              {"largest_before", l0, "particles", "max over [t_ref - 5 s, t_ref]"},
              {"largest_min_after", lMin, "particles", "min over (t_ref, t_ref + 20 s]"},
              {"t_min", tMin, "s", ""},
              {"drop", drop, "-", ">= 0.5"},
              {"clusters_before", c0, "-", ""},
              {"clusters_at_min", cAtMin, "-", "> clusters_before"},
              {"remnant_spearman", rho, "-", "<= -0.8: decreases monotonically (-1: strictly)"}};
  r.verdict = allPass(dropOk && rise && shrink);
  r.reason = std::string(kinkFound ? "at the kink" : "no kink, so tested around 100 s") + ": largest cluster " +
             fmt(l0) + " -> " + fmt(lMin) + " (drop " + fmt(100 * drop, 3) + "%, needs >= 50%) " + passFail(dropOk) +
             ", clusters " + fmt(c0) + " -> " + fmt(cAtMin) + " " + passFail(rise) + ", remnant Spearman " +
             fmt(rho, 2) + " " + passFail(shrink);
  return r;
}

double densityDistance(const HeightProfile& a, const HeightProfile& b) {
  double l1 = 0, norm = 0;
  const std::size_t nb = std::max(a.density.size(), b.density.size());
  for (std::size_t i = 0; i < nb; ++i) {
    const double x = i < a.density.size() ? a.density[i] : 0.0;
    const double y = i < b.density.size() ? b.density[i] : 0.0;
    l1 += std::abs(x - y);
    norm += y;
  }
  return norm > 0 ? l1 / norm : kNaN;
}

Result densitySimilarity(const HeightProfile& p, const HeightProfile& ref, const std::string& id,
                         const std::string& claim) {
  Result r;
  r.id = id;
  r.claim = claim;
  const double dist = densityDistance(p, ref);
  r.values = {{"density_l1_distance", dist, "-", "sum |rho - rho_ref| / sum rho_ref < 0.15"}};
  r.verdict = dist < 0.15 ? Verdict::Reproduced : Verdict::NotReproduced;
  r.reason = "L1 distance of the density profiles " + fmt(100 * dist, 2) + "% " + passFail(dist < 0.15);
  return r;
}

std::vector<Result> k5HighEnergy(const HeightProfile& p110, const HeightProfile& p90, double radius) {
  const double R = radius;
  const auto occ = occupiedBins(p110);
  std::vector<double> hs, vs, cs;
  for (std::size_t i : occ) {
    hs.push_back(p110.h[i]);
    vs.push_back(std::abs(p110.vx[i]));
    cs.push_back(std::isfinite(p110.cluster[i]) ? p110.cluster[i] : 0.0);
  }
  Result a;
  a.id = "K5a";
  a.claim = "high energy: <v_x> rises continuously from the bed to the top (Spearman(|v_x|, h) >= 0.9)";
  const double rho = spearman(hs, vs);
  a.values = {{"spearman_vx_h", rho, "-", ">= 0.9"}};
  a.verdict = allPass(rho >= 0.9);
  a.reason = "Spearman(|v_x|, h) = " + fmt(rho, 3) + " over " + std::to_string(hs.size()) + " occupied bins " +
             passFail(rho >= 0.9);
  // Longest run of occupied bins with max - min <= 0.2 (all within +-0.1 of the mid value), mean in (0.2, 0.8).
  double bestLen = 0, bestMean = kNaN, bestFrom = kNaN;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    double lo = cs[i], hi = cs[i], sum = 0;
    for (std::size_t j = i; j < cs.size(); ++j) {
      lo = std::min(lo, cs[j]);
      hi = std::max(hi, cs[j]);
      if (hi - lo > 0.2) break;
      sum += cs[j];
      const double m = sum / static_cast<double>(j - i + 1);
      const double len = hs[j] - hs[i] + p110.binWidth;
      if (m > 0.2 && m < 0.8 && len > bestLen) {
        bestLen = len;
        bestMean = m;
        bestFrom = hs[i];
      }
    }
  }
  Result b;
  b.id = "K5b";
  b.claim = "high energy: a region of constant cluster density (0.2 < c < 0.8, +-0.1, >= 4 R) between remnant and top";
  const bool plateau = bestLen >= 4 * R;
  b.values = {{"plateau_length", bestLen / R, "R", ">= 4 R"},
              {"plateau_from", bestFrom / R, "R", ""},
              {"plateau_mean_c", bestMean, "-", "in (0.2, 0.8)"}};
  b.verdict = allPass(plateau);
  b.reason = "longest run with c within +-0.1 and mean in (0.2, 0.8): " + fmt(bestLen / R, 2) + " R (mean " +
             fmt(bestMean, 2) + ") " + passFail(plateau);
  std::vector<Result> out = {a, b};
  out.push_back(densitySimilarity(p110, p90, "K5c", "high energy: the density profile differs little from 90 s"));
  return out;
}

Result k6Parabolic(const EnergySeries& e, double smoothWindow) {
  Result r;
  r.id = "K6";
  r.claim = "rough bed: E_tr(t) roughly parabolic over a wide range, no kink";
  const KinkTest k = kinkTest(e, smoothWindow);
  const bool parabolic = k.quadR2 >= 0.98;
  const bool rising = k.eEnd > 1.5 * k.eStart;
  const bool noKink = !k.paperKink;
  r.values = {{"fit_from", k.tFrom, "s", "max(t_land + 10 s, end of the post-landing decay)"},
              {"fit_to", k.tTo, "s", ""},
              {"quadratic_r2", k.quadR2, "-", ">= 0.98"},
              {"quadratic_t2_coefficient", k.quadCurv, "J/s^2", "> 0: accelerating", true},
              {"E_start", k.eStart, "J", "smoothed E_tr at fit_from", true},
              {"E_end", k.eEnd, "J", "smoothed E_tr at fit_to", true},
              {"kink", k.paperKink ? 1.0 : 0.0, "bool", "K1's test (a break into a faster rise), must be 0"},
              {"break_detected", k.kink ? 1.0 : 0.0, "bool", "any break by the two-segment test", true},
              {"slope_ratio", k.ratio, "-", "", true}};
  r.verdict = allPass(parabolic && noKink);
  r.reason = std::string("no kink ") + passFail(noKink) + "; quadratic R^2 = " + fmt(k.quadR2, 3) + " " +
             passFail(parabolic) + " (information: E_tr " + fmt(k.eStart) + " J -> " + fmt(k.eEnd) + " J, " +
             (rising ? "rising, as the paper's accelerating flow" : "not rising: no accelerating regime") + ")";
  return r;
}

Result k7Zones(const HeightProfile& p, double radius) {
  Result r;
  r.id = "K7";
  r.claim =
      "rough bed: three zones - slow near the bed (v rising with h), block-gliding (high c, uniform v), "
      "collisional top";
  const double R = radius;
  const auto occ = occupiedBins(p);
  if (occ.size() < 8) {
    r.verdict = Verdict::NotApplicable;
    r.reason = "too few occupied bins";
    return r;
  }
  const double hLo = p.h[occ.front()], hHi = p.h[occ.back()];
  std::vector<double> cBot, cTop;
  std::size_t iMax = occ.size();
  double cMax = -1;
  for (std::size_t k = 0; k < occ.size(); ++k) {
    const std::size_t i = occ[k];
    const double c = std::isfinite(p.cluster[i]) ? p.cluster[i] : 0.0;
    if (p.h[i] < hLo + 3 * R)
      cBot.push_back(c);
    else if (p.h[i] > hHi - 3 * R)
      cTop.push_back(c);
    else if (c > cMax) {
      cMax = c;
      iMax = k;
    }
  }
  const double mBot = mean(cBot), mTop = mean(cTop);
  if (iMax == occ.size()) {
    r.verdict = Verdict::NotApplicable;
    r.reason = "the flow is thinner than 6 R: no interior";
    return r;
  }
  const bool peak = cMax >= 2 * mBot && cMax >= 2 * mTop && cMax > 0;
  // The zone: contiguous occupied bins around the maximum with c >= c_max/2.
  std::size_t a = iMax, b = iMax;
  auto cAt = [&](std::size_t k) { return std::isfinite(p.cluster[occ[k]]) ? p.cluster[occ[k]] : 0.0; };
  while (a > 0 && cAt(a - 1) >= 0.5 * cMax) --a;
  while (b + 1 < occ.size() && cAt(b + 1) >= 0.5 * cMax) ++b;
  std::vector<double> vZone, hBelow, vBelow, vAbove;
  for (std::size_t k = a; k <= b; ++k) vZone.push_back(p.vx[occ[k]]);
  for (std::size_t k = 0; k < a; ++k) {
    hBelow.push_back(p.h[occ[k]]);
    vBelow.push_back(std::abs(p.vx[occ[k]]));
  }
  for (std::size_t k = b + 1; k < occ.size(); ++k)
    if (p.h[occ[k]] > hHi - 3 * R) vAbove.push_back(std::abs(p.vx[occ[k]]));
  const double cv = std::abs(stddev(vZone) / mean(vZone));
  const double slopeBelow = hBelow.size() >= 2 ? polyFit(hBelow, vBelow, 1).coef[1] : kNaN;
  const double speedZone = std::abs(mean(vZone));
  const double speedTop = mean(vAbove);
  const double topRatio = speedTop / speedZone;
  const bool uniform = cv<0.15, risingBelow = slopeBelow> 0, fastTop = topRatio >= 1.2;
  r.values = {{"c_max", cMax, "-", "interior maximum of c(h)"},
              {"h_c_max", p.h[occ[iMax]] / R, "R", ""},
              {"c_mean_bottom_3R", mBot, "-", "c_max >= 2x"},
              {"c_mean_top_3R", mTop, "-", "c_max >= 2x"},
              {"zone_from", p.h[occ[a]] / R, "R", "c >= c_max/2"},
              {"zone_to", p.h[occ[b]] / R, "R", ""},
              {"zone_vx_cv", cv, "-", "< 0.15"},
              {"slope_below", slopeBelow * R, "m/s per R", "> 0"},
              {"top_speed_ratio", topRatio, "-", ">= 1.2"}};
  r.verdict = allPass(peak && uniform && risingBelow && fastTop);
  r.reason = "c(h) peak " + fmt(cMax, 2) + " at " + fmt(p.h[occ[iMax]] / R) + " R vs bottom " + fmt(mBot, 2) +
             " / top " + fmt(mTop, 2) + " " + passFail(peak) + "; zone " + fmt(p.h[occ[a]] / R) + "-" +
             fmt(p.h[occ[b]] / R) + " R with CV(v_x) " + fmt(100 * cv, 3) + "% " + passFail(uniform) +
             "; below it d|v_x|/dh = " + fmt(slopeBelow * R, 2) + " m/s per R " + passFail(risingBelow) +
             "; top/zone speed " + fmt(topRatio, 3) + " " + passFail(fastTop);
  return r;
}

Result k8Rotation(const EnergySeries& e) {
  Result r;
  r.id = "K8";
  r.claim = "rotational energy negligible (E_rot/E_tr < 0.02 after landing)";
  const double tLand = landingTime(e);
  double mx = 0, tMx = kNaN, sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    if (e.t[i] < tLand || !(e.translational[i] > 0)) continue;
    const double q = e.rotational[i] / e.translational[i];
    if (q > mx) {
      mx = q;
      tMx = e.t[i];
    }
    sum += q;
    ++n;
  }
  const double m = n ? sum / n : kNaN;
  r.values = {{"t_land", tLand, "s", ""},
              {"max_ratio", mx, "-", "< 0.02"},
              {"t_of_max", tMx, "s", ""},
              {"mean_ratio", m, "-", "mean after landing", true}};
  r.verdict = allPass(mx < 0.02);
  r.reason = "E_rot/E_tr after landing: max " + fmt(mx) + " (at " + fmt(tMx) + " s; needs < 0.02 at all t) " +
             passFail(mx < 0.02) + " (information: mean " + fmt(m) + ")";
  return r;
}

Result k9Saturation(const EnergySeries& e, double smoothWindow) {
  Result r;
  r.id = "K9";
  r.claim = "the kinetic energy saturates (steady state)";
  if (e.t.size() < 10) {
    r.verdict = Verdict::NotApplicable;
    r.reason = "series too short";
    return r;
  }
  const double t0 = e.t.front(), t1 = e.t.back();
  const double a = t0 + 0.7 * (t1 - t0);
  const auto sm = movingAverage(e.t, e.translational, smoothWindow);
  std::vector<double> ts, ys;
  slice(e.t, sm, a, t1, ts, ys);
  const PolyFit line = polyFit(ts, ys, 1);
  const double m = mean(ys);
  const double T = t1 - a;
  const double drift = line.coef.size() > 1 ? std::abs(line.coef[1]) * T / m : kNaN;
  std::vector<double> h1, h2;
  for (std::size_t i = 0; i < ts.size(); ++i) (ts[i] < a + 0.5 * T ? h1 : h2).push_back(ys[i]);
  const double halves = std::abs(mean(h2) - mean(h1)) / m;
  const bool flat = drift < 0.05, same = halves < 0.05;
  r.values = {{"window_from", a, "s", "last 30% of the run"},
              {"window_to", t1, "s", ""},
              {"mean_E_tr", m, "J", ""},
              {"relative_drift", drift, "-", "|dE/dt| T / E < 0.05"},
              {"slope", line.coef.size() > 1 ? line.coef[1] : kNaN, "J/s", ""},
              {"halves_difference", halves, "-", "< 0.05"}};
  r.verdict = allPass(flat && same);
  r.reason = "over " + fmt(a) + "-" + fmt(t1) + " s: E_tr = " + fmt(m) + " J, relative drift " + fmt(drift, 2) + " " +
             passFail(flat) + ", halves differ by " + fmt(100 * halves, 3) + "% " + passFail(same);
  return r;
}

}  // namespace gran::criteria
