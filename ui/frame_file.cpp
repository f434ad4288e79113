// SPDX-License-Identifier: MIT
#include "frame_file.hpp"

#include <cstdint>
#include <cstring>
#include <string>

namespace ui {
namespace {

constexpr char kMagic[8] = {'C', 'H', 'U', 'T', 'E', 'F', 'R', 'M'};
constexpr std::uint32_t kVersion = 1;

class Out {
public:
  std::vector<unsigned char> b;
  template <class T>
  void pod(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    if (!v.empty()) b.insert(b.end(), p, p + v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
};

class In {
public:
  explicit In(const std::vector<unsigned char>& b) : m_b(b) {}
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(&v, m_b.data() + m_pos, sizeof(T));
    m_pos += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > (m_b.size() - m_pos) / sizeof(T)) throw std::runtime_error("timeline frame file: truncated array");
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), m_b.data() + m_pos, n * sizeof(T));
    m_pos += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(reinterpret_cast<const char*>(m_b.data() + m_pos), n);
    m_pos += n;
  }
  bool done() const { return m_pos == m_b.size(); }

private:
  void need(std::uint64_t n) const {
    if (n > m_b.size() - m_pos) throw std::runtime_error("timeline frame file: truncated");
  }
  const std::vector<unsigned char>& m_b;
  std::size_t m_pos = 0;
};

// One list of the fields for both directions, so writing and reading cannot disagree.
template <class IO, class F, class W>
void fields(IO& io, F& f, W& walls) {
  io.pod(f.serial);
  io.pod(f.step);
  io.pod(f.time);
  io.pod(f.length);
  io.pod(f.radius);
  io.pod(f.angle);
  io.pod(f.dt);
  for (auto* v : {&f.x, &f.z, &f.vx, &f.vz, &f.omega, &f.phi, &f.r}) io.vec(*v);
  io.vec(f.clusterId);
  for (auto* v : {&f.bedX, &f.bedZ, &f.bedR}) io.vec(*v);
  io.pod(f.bedVersion);
  io.vec(walls);
  auto& e = f.energies;
  for (auto* d : {&e.translational, &e.rotational, &e.potential, &e.elastic, &e.dissipated, &e.px, &e.pz, &e.meanVx})
    io.pod(*d);
  auto& s = f.stability;
  for (auto* d : {&s.lambdaNow, &s.omegaNow, &s.lambdaPacking, &s.dtMaxNow, &s.dtMaxPacking, &s.dtMax, &s.ratio})
    io.pod(*d);
  io.pod(f.clusterCount);
  io.pod(f.largestCluster);
  io.pod(f.clusterFraction);
  io.pod(f.maxOverlapRatio);
  auto& h = f.profile;
  io.pod(h.binWidth);
  io.pod(h.length);
  io.pod(h.samples);
  io.pod(h.tStart);
  io.pod(h.tEnd);
  for (auto* v : {&h.h, &h.density, &h.vx, &h.cluster, &h.temperature, &h.count}) io.vec(*v);
  io.pod(h.skipped);
  io.pod(h.maxHeight);
  io.pod(f.stepsPerSecond);
  io.str(f.status);
}

/// A wall as two fixed-size fields (the struct's padding is never written).
struct WallRecord {
  double z;
  std::int64_t normal;
};

}  // namespace

std::vector<unsigned char> frameBytes(const gran::Frame& f) {
  Out out;
  out.b.insert(out.b.end(), kMagic, kMagic + sizeof kMagic);
  out.pod(kVersion);
  std::vector<WallRecord> walls;
  for (const auto& w : f.walls) walls.push_back({w.z, w.normal});
  fields(out, f, walls);
  return std::move(out.b);
}

gran::Frame frameFromBytes(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < sizeof kMagic + sizeof kVersion || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("timeline frame file: not a frame of this program");
  In in(bytes);
  char magic[sizeof kMagic];
  for (char& c : magic) in.pod(c);
  std::uint32_t version = 0;
  in.pod(version);
  if (version != kVersion)
    throw std::runtime_error("timeline frame file: format version " + std::to_string(version) + ", expected " +
                             std::to_string(kVersion));
  gran::Frame f;
  std::vector<WallRecord> walls;
  fields(in, f, walls);
  if (!in.done()) throw std::runtime_error("timeline frame file: trailing bytes");
  for (const auto& w : walls) f.walls.push_back({w.z, static_cast<int>(w.normal)});
  return f;
}

}  // namespace ui
