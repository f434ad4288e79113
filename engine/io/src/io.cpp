// SPDX-License-Identifier: MIT
// Atomic file writes, CSV exports with '# key: value' provenance, and the checkpoint container.
#include "gran/io/io.hpp"
#include "gran/io/build_info.hpp"

#include "gran/core/restitution.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gran/core/scenario.hpp"
#include "gran/io/text_format.hpp"

namespace gran {
namespace {

using detail::g17;

std::string sysError(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

std::uint64_t fnv1a(const unsigned char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

void metaLines(std::ostringstream& os, const Metadata& meta, std::size_t extraLines) {
  // The first line says how many lines precede the data rows' header, for numpy's skip_header.
  os << "# metadata_lines: " << meta.size() + 1 + extraLines << "\n";
  for (const auto& [k, v] : meta) os << "# " << k << ": " << v << "\n";
}

constexpr char kMagic[8] = {'C', 'H', 'U', 'T', 'E', 'C', 'K', 'P'};
// Container version 2 (issue 12 item 4): the payload starts with the provenance of the build that wrote the
// file (u32 length, then JSON text: program, git_commit with -dirty, build_type), then the state
// (Simulation::serialize). Version 1 (the state only) is still read. Size and checksum cover the whole payload.
constexpr std::uint32_t kCheckpointVersion = 2;
constexpr std::size_t kHeader = 8 + 4 + 8 + 8;
constexpr std::uint32_t kMaxProvenance = 1 << 16;

struct Container {
  std::uint32_t version;
  std::string provenance;  // "" in version 1
  std::size_t stateBegin;  // offset of the state bytes in the file
};

// Checks magic, version, size and checksum; splits a version-2 payload into provenance and state.
Container openContainer(const std::vector<unsigned char>& b, const std::string& what) {
  if (b.size() < kHeader) throw std::runtime_error("checkpoint " + what + ": truncated (no complete header)");
  if (std::memcmp(b.data(), kMagic, 8) != 0)
    throw std::runtime_error("checkpoint " + what + ": not a chute checkpoint (bad magic)");
  std::uint32_t version;
  std::uint64_t size, sum;
  std::memcpy(&version, b.data() + 8, 4);
  std::memcpy(&size, b.data() + 12, 8);
  std::memcpy(&sum, b.data() + 20, 8);
  if (version < 1 || version > kCheckpointVersion)
    throw std::runtime_error("checkpoint " + what + ": format version " + std::to_string(version) +
                             " is not supported (this build reads versions 1 to " + std::to_string(kCheckpointVersion) +
                             ")");
  if (b.size() - kHeader < size)
    throw std::runtime_error("checkpoint " + what + ": truncated (" + std::to_string(b.size() - kHeader) + " of " +
                             std::to_string(size) + " payload bytes)");
  if (b.size() - kHeader > size) throw std::runtime_error("checkpoint " + what + ": trailing bytes after the payload");
  if (fnv1a(b.data() + kHeader, size) != sum)
    throw std::runtime_error("checkpoint " + what + ": checksum mismatch (the file is corrupt)");
  Container c{version, "", kHeader};
  if (version >= 2) {
    std::uint32_t len;
    if (size < 4) throw std::runtime_error("checkpoint " + what + ": truncated (no provenance length)");
    std::memcpy(&len, b.data() + kHeader, 4);
    if (len > kMaxProvenance || len > size - 4)
      throw std::runtime_error("checkpoint " + what + ": the provenance block (" + std::to_string(len) +
                               " bytes) does not fit the payload");
    c.provenance.assign(reinterpret_cast<const char*>(b.data() + kHeader + 4), len);
    c.stateBegin = kHeader + 4 + len;
  }
  return c;
}

}  // namespace

std::string xmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void writeFileAtomic(const std::string& path, const std::string& data) {
  writeFileAtomic(path, std::vector<unsigned char>(data.begin(), data.end()));
}

void writeFileAtomic(const std::string& path, const std::vector<unsigned char>& data) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(sysError("cannot write", path));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string msg = sysError("cannot write", path);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(msg);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string msg = sysError("cannot flush", path);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string msg = sysError("cannot replace", path);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  }
}

AppendFile::AppendFile(std::string path, std::string name) : m_path(std::move(path)), m_name(std::move(name)) {
  m_fd = ::open(m_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (m_fd < 0) throw std::runtime_error(sysError("cannot write", m_name));
}

AppendFile::AppendFile(AppendFile&& o) noexcept
    : m_path(std::move(o.m_path)), m_name(std::move(o.m_name)), m_fd(o.m_fd) {
  o.m_fd = -1;
}

AppendFile::~AppendFile() {
  if (m_fd >= 0) ::close(m_fd);
}

void AppendFile::append(const std::string& data) {
  if (m_fd < 0) throw std::runtime_error("cannot write '" + m_name + "': the file is closed");
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(m_fd, data.data() + done, data.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(sysError("cannot write", m_name));
    }
    done += static_cast<std::size_t>(w);
  }
}

void AppendFile::finish() {
  if (m_fd < 0) return;
  const int fd = m_fd;
  m_fd = -1;
  if (::fsync(fd) != 0) {
    const std::string msg = sysError("cannot flush", m_name);
    ::close(fd);
    throw std::runtime_error(msg);
  }
  if (::close(fd) != 0) throw std::runtime_error(sysError("cannot close", m_name));
}

std::vector<unsigned char> readFileBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ValidationError("'" + path + "' is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(sysError("cannot open", path));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(sysError("cannot read", path));
  return bytes;
}

Metadata provenance(const Simulation& sim, const std::string& scenarioName) {
  const SimParams& p = sim.params();
  const Stability st = sim.stability();
  Metadata m = {
      {"program", std::string("chute ") + GRAN_VERSION},
      {"git_commit", gitDescription()},  // "-dirty": tracked files differed from the commit (build_info.hpp)
      {"build_type", buildInfo().buildType},
      {"scenario", scenarioName},
      {"seed", std::to_string(p.seed)},
      {"step", std::to_string(sim.stepCount())},
      {"time_s", g17(sim.time())},
      {"n", std::to_string(sim.mobileCount())},
      {"radius_m", g17(p.radius)},
      {"chute_length_m", g17(sim.length())},
      {"angle_deg", g17(p.angle * 180.0 / M_PI)},
      {"bed", sim.bedNote()},
      {"contact", "k_n=" + g17(p.contact.kN) + " N/m^1.5, gamma_n=" + g17(p.contact.gammaN) +
                      " 1/s, gamma_s=" + g17(p.contact.gammaS) + " 1/s, mu=" + g17(p.contact.mu) +
                      ", rotation=" + toString(p.contact.rotation) + ", bed_mass=" + toString(p.contact.bedMass) +
                      ", clamp_normal=" + (p.contact.clampNormal ? "true" : "false")},
      {"restitution",
       g17(restitutionOf(p)) + " (head-on flow-flow impact at " + g17(restitutionSpeed(p)) + " m/s; " +
           (std::isfinite(p.contact.restitution) ? "the input, gamma_n derived" : "derived from gamma_n") + ")"},
      {"inertia", toString(p.inertia)},
      {"scheme", toString(p.scheme)},
      {"dt_s", g17(p.dt)},
      {"dt_over_dt_max", g17(st.ratio)},
      {"cluster_rule", "lambda=" + g17(p.cluster.lambda) + " R, persistence=" + g17(p.cluster.persistence) +
                           " s, checked every " + g17(p.cluster.checkInterval) +
                           " s, min_size=" + std::to_string(p.cluster.minClusterSize)},
      {"units", "SI: m, s, kg, J; h measured normal to the bed from the bed-centre line (z = 0)"},
      {"axes", "x along the bed, flow toward -x (negative velocities are down-slope, as in the paper); z normal"},
  };
  return m;
}

std::string energyCsv(const std::vector<EnergySample>& rows, const Metadata& meta) {
  std::ostringstream os;
  metaLines(os, meta, 0);
  os << "step,t[s],E_tr[J],E_rot[J],E_pot[J],E_el[J],W_diss[J],clusters[-],largest_cluster[-],"
        "cluster_fraction[-],vx_mean[m/s],p_x[kg*m/s],p_z[kg*m/s]\n";
  for (const auto& r : rows)
    os << r.step << ',' << g17(r.time) << ',' << g17(r.translational) << ',' << g17(r.rotational) << ','
       << g17(r.potential) << ',' << g17(r.elastic) << ',' << g17(r.dissipated) << ',' << r.clusters << ','
       << r.largestCluster << ',' << g17(r.clusterFraction) << ',' << g17(r.meanVx) << ',' << g17(r.px) << ','
       << g17(r.pz) << '\n';
  return os.str();
}

std::string profileCsv(const HeightProfile& p, const Metadata& meta, double radius) {
  Metadata m = meta;
  m.emplace_back("profile_window_s",
                 g17(p.tStart) + " to " + g17(p.tEnd) + " (" + std::to_string(p.samples) + " snapshots)");
  m.emplace_back("bin_width_m", g17(p.binWidth));
  m.emplace_back("density", "area fraction: exact overlap area of each disk with the bin, over L * bin width");
  m.emplace_back("vx", "mass-weighted mean over the window; negative = down-slope; nan = empty bin");
  m.emplace_back("cluster", "cluster members / particles with centre in the bin");
  std::ostringstream os;
  metaLines(os, m, 0);
  os << "h[m],h[R],density[-],vx[m/s],cluster[-],temperature[m2/s2],count[-]\n";
  for (std::size_t b = 0; b < p.h.size(); ++b)
    os << g17(p.h[b]) << ',' << g17(p.h[b] / radius) << ',' << g17(p.density[b]) << ',' << g17(p.vx[b]) << ','
       << g17(p.cluster[b]) << ',' << g17(p.temperature[b]) << ',' << g17(p.count[b]) << '\n';
  return os.str();
}

std::string checkpointProvenanceText() {
  const BuildInfo& b = buildInfo();
  return nlohmann::json{{"program", programId()}, {"git_commit", gitDescription()}, {"build_type", b.buildType}}.dump();
}

std::vector<unsigned char> checkpointBytes(const Simulation& sim) {
  const std::string prov = checkpointProvenanceText();
  const std::vector<unsigned char> state = sim.serialize();
  std::vector<unsigned char> payload;
  payload.reserve(4 + prov.size() + state.size());
  const auto len = static_cast<std::uint32_t>(prov.size());
  const auto* lp = reinterpret_cast<const unsigned char*>(&len);
  payload.insert(payload.end(), lp, lp + 4);
  payload.insert(payload.end(), prov.begin(), prov.end());
  payload.insert(payload.end(), state.begin(), state.end());
  std::vector<unsigned char> out(kMagic, kMagic + 8);
  auto put = [&](auto v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    out.insert(out.end(), p, p + sizeof v);
  };
  put(kCheckpointVersion);
  put(static_cast<std::uint64_t>(payload.size()));
  put(fnv1a(payload.data(), payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void saveCheckpoint(const Simulation& sim, const std::string& path) { writeFileAtomic(path, checkpointBytes(sim)); }

std::string checkpointProvenance(const std::vector<unsigned char>& bytes, const std::string& what) {
  return openContainer(bytes, what).provenance;
}

Simulation checkpointFromBytes(const std::vector<unsigned char>& b, const std::string& what) {
  const Container c = openContainer(b, what);
  std::vector<unsigned char> payload(b.begin() + static_cast<std::ptrdiff_t>(c.stateBegin), b.end());
  try {
    return Simulation::deserialize(payload);
  } catch (const ValidationError& e) {
    // A well-formed file whose state is not a valid state: bad input (exit 2), naming the field.
    throw ValidationError("checkpoint " + what + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint " + what + ": " + e.what());
  }
}

Simulation loadCheckpoint(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ValidationError("checkpoint '" + path + "' is a folder, not a checkpoint file");
  return checkpointFromBytes(readFileBytes(path), "'" + path + "'");
}

}  // namespace gran
