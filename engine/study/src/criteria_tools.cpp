// SPDX-License-Identifier: MIT
// The numerical tools the criteria K1-K9 (criteria.cpp, physics.md §5) are built from: a moving average,
// least-squares polynomial and two-segment fits, Spearman's rank correlation, the landing time, the largest block
// of a snapshot and the occupied bins of a profile. See criteria.hpp for their definitions.
#include "gran/study/criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include <Eigen/Dense>

namespace gran::criteria {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

std::vector<double> movingAverage(const std::vector<double>& t, const std::vector<double>& y, double window) {
  const std::size_t n = std::min(t.size(), y.size());
  std::vector<double> out(n, kNaN);
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  std::size_t cnt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (hi < n && t[hi] <= t[i] + 0.5 * window) {
      if (std::isfinite(y[hi])) {
        sum += y[hi];
        ++cnt;
      }
      ++hi;
    }
    while (lo < n && t[lo] < t[i] - 0.5 * window) {
      if (std::isfinite(y[lo])) {
        sum -= y[lo];
        --cnt;
      }
      ++lo;
    }
    out[i] = cnt > 0 ? sum / static_cast<double>(cnt) : kNaN;
  }
  return out;
}

PolyFit polyFit(const std::vector<double>& t, const std::vector<double>& y, int degree) {
  PolyFit f;
  const std::size_t n = std::min(t.size(), y.size());
  if (n < static_cast<std::size_t>(degree + 1) || degree < 0) {
    f.rms = kNaN;
    f.r2 = kNaN;
    return f;
  }
  const double t0 = mean(std::vector<double>(t.begin(), t.begin() + static_cast<long>(n)));
  double span = 0;
  for (std::size_t i = 0; i < n; ++i) span = std::max(span, std::abs(t[i] - t0));
  if (span == 0) span = 1;
  Eigen::MatrixXd A(static_cast<long>(n), degree + 1);
  Eigen::VectorXd b(static_cast<long>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (t[i] - t0) / span;
    double p = 1;
    for (int k = 0; k <= degree; ++k, p *= u) A(static_cast<long>(i), k) = p;
    b(static_cast<long>(i)) = y[i];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = A * c - b;
  f.rms = std::sqrt(r.squaredNorm() / static_cast<double>(n));
  const double ym = b.mean();
  const double tot = (b.array() - ym).square().sum();
  f.r2 = tot > 0 ? 1.0 - r.squaredNorm() / tot : 1.0;
  // Back to powers of t: sum_k c_k ((t - t0)/span)^k.
  f.coef.assign(static_cast<std::size_t>(degree + 1), 0.0);
  for (int k = 0; k <= degree; ++k) {
    // ((t - t0)/span)^k = sum_j C(k,j) t^j (-t0)^(k-j) / span^k
    double binom = 1;
    for (int j = 0; j <= k; ++j) {
      if (j > 0) binom = binom * (k - j + 1) / j;
      f.coef[static_cast<std::size_t>(j)] += c(k) * binom * std::pow(-t0, k - j) / std::pow(span, k);
    }
  }
  return f;
}

TwoSegmentFit fitTwoSegments(const std::vector<double>& t, const std::vector<double>& y, double minSegment) {
  TwoSegmentFit best;
  const std::size_t n = std::min(t.size(), y.size());
  if (n < 6) return best;
  double bestSse = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double tb = t[k];
    if (tb - t.front() < minSegment || t.back() - tb < minSegment) continue;
    // Normal equations for [1, t - tb, max(0, t - tb)].
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = t[i] - tb;
      const Eigen::Vector3d a(1.0, u, std::max(0.0, u));
      M += a * a.transpose();
      v += a * y[i];
    }
    const Eigen::Vector3d c = M.ldlt().solve(v);
    double sse = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = t[i] - tb;
      const double r = c(0) + c(1) * u + c(2) * std::max(0.0, u) - y[i];
      sse += r * r;
    }
    if (sse < bestSse) {
      bestSse = sse;
      best.ok = true;
      best.tBreak = tb;
      best.slope1 = c(1);
      best.slope2 = c(1) + c(2);
      best.rms = std::sqrt(sse / static_cast<double>(n));
    }
  }
  return best;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 3) return kNaN;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
      const double rank = 0.5 * static_cast<double>(i + j);
      for (std::size_t k = i; k <= j; ++k) r[idx[k]] = rank;
      i = j + 1;
    }
    return r;
  };
  const auto ra = ranks(a), rb = ranks(b);
  const double ma = mean(ra), mb = mean(rb);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  if (saa == 0 || sbb == 0) return kNaN;
  return sab / std::sqrt(saa * sbb);
}

double landingTime(const EnergySeries& e) {
  if (e.t.empty()) return 0;
  const double limit = e.t.front() + (e.t.back() - e.t.front()) / 3.0;
  double best = -1, tb = e.t.front();
  for (std::size_t i = 0; i < e.t.size() && e.t[i] <= limit; ++i)
    if (e.translational[i] > best) {
      best = e.translational[i];
      tb = e.t[i];
    }
  return tb;
}

BlockInfo largestBlock(const Snapshot& s) {
  BlockInfo b;
  std::map<int, int> sizes;
  for (int id : s.clusterId)
    if (id >= 0) ++sizes[id];
  for (const auto& [id, n] : sizes)
    if (n > b.size) {
      b.size = n;
      b.id = id;
    }
  if (b.id < 0) return b;
  b.hMin = std::numeric_limits<double>::infinity();
  b.hTop = -std::numeric_limits<double>::infinity();
  double sv = 0;
  for (std::size_t i = 0; i < s.clusterId.size(); ++i)
    if (s.clusterId[i] == b.id) {
      b.hMin = std::min(b.hMin, s.z[i]);
      b.hTop = std::max(b.hTop, s.z[i]);
      sv += s.vx[i];
    }
  b.vx = sv / b.size;
  return b;
}

std::vector<std::size_t> occupiedBins(const HeightProfile& p, double minCount) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < p.h.size(); ++i)
    if (i < p.count.size() && p.count[i] >= minCount && std::isfinite(p.vx[i])) out.push_back(i);
  return out;
}

}  // namespace gran::criteria
