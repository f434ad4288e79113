// SPDX-License-Identifier: MIT
#include "timeline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ui {
namespace {

constexpr std::uint64_t kSerialBase = std::uint64_t(1) << 62;  // never equal to a live frame's serial

std::int64_t stepsFor(double seconds, double dt) { return std::max<std::int64_t>(1, std::llround(seconds / dt)); }

template <class T>
std::size_t vecBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

}  // namespace

Timeline::Timeline(Limits limits) : m_limits(limits) {}

std::size_t Timeline::bytesOf(const gran::Frame& f) {
  std::size_t b = sizeof(gran::Frame);
  for (const auto* v : {&f.x, &f.z, &f.vx, &f.vz, &f.omega, &f.phi, &f.r, &f.bedX, &f.bedZ, &f.bedR}) b += vecBytes(*v);
  b += vecBytes(f.clusterId) + vecBytes(f.walls) + f.status.capacity();
  for (const auto* v :
       {&f.profile.h, &f.profile.density, &f.profile.vx, &f.profile.cluster, &f.profile.temperature, &f.profile.count})
    b += vecBytes(*v);
  return b;
}

Timeline::Knobs Timeline::knobsOf(const gran::Simulation& sim) {
  const gran::SimParams& p = sim.params();
  return {p.angle,      p.bed.roughness,  p.dt,
          p.contact.kN, p.contact.gammaN, p.contact.gammaS,
          p.contact.mu, p.cluster.lambda, p.cluster.persistence,
          p.scheme,     sim.bedVersion()};
}

std::string Timeline::describeChange(const Knobs& a, const Knobs& b) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  auto diff = [&](double x, double y, const char* name, double scale = 1, const char* unit = "") {
    if (x != y) add(std::string(name) + " " + num(x * scale) + " \xe2\x86\x92 " + num(y * scale) + unit);
  };
  diff(a.angle, b.angle, "angle", 180 / M_PI, "\xc2\xb0");
  diff(a.roughness, b.roughness, "roughness");
  diff(a.dt, b.dt, "dt", 1, " s");
  if (a.scheme != b.scheme) add(std::string("scheme ") + gran::toString(b.scheme));
  diff(a.kN, b.kN, "k_N");
  diff(a.gammaN, b.gammaN, "\xce\xb3_N");
  diff(a.gammaS, b.gammaS, "\xce\xb3_S");
  diff(a.mu, b.mu, "\xce\xbc");
  diff(a.lambda, b.lambda, "\xce\xbb");
  diff(a.persistence, b.persistence, "T_c", 1, " s");
  if (out.empty() && a.bedVersion != b.bedVersion) add("fixed disks changed");
  return out;
}

std::int64_t Timeline::frameEvery(const gran::Simulation& sim) const {
  return stepsFor(m_limits.frameInterval, sim.params().dt);
}

std::int64_t Timeline::stateEvery(const gran::Simulation& sim) const {
  return stepsFor(m_limits.stateInterval, sim.params().dt);
}

void Timeline::reset(const gran::Simulation& sim) {
  {
    std::lock_guard lock(m_mutex);
    m_frames.clear();
    m_states.clear();
    m_events.clear();
    clearSpilledLocked();
    m_spilling.clear();
    m_frameBytes = m_stateBytes = 0;
    m_evicted = 0;
    ++m_version;
  }
  m_lastKnobs = knobsOf(sim);
  m_lastFrameStep = m_lastStateStep = -1;
  recordFrame(sim);
  recordState(sim);
}

void Timeline::rewound(const gran::Simulation& sim) {
  truncateAfter(sim.stepCount());
  m_lastKnobs = knobsOf(sim);
  observe(sim);
}

std::int64_t Timeline::stepsToNext(const gran::Simulation& sim) const {
  if (m_lastFrameStep < 0) return 1;
  return std::max<std::int64_t>(1, m_lastFrameStep + frameEvery(sim) - sim.stepCount());
}

void Timeline::observe(const gran::Simulation& sim) {
  const std::int64_t step = sim.stepCount();
  const bool branched = m_lastFrameStep >= 0 && step < m_lastFrameStep;
  if (branched) truncateAfter(step);  // the run went back (a rollback): the history branches here
  bool stateDue = m_lastStateStep < 0 || step >= m_lastStateStep + stateEvery(sim);
  const Knobs now = knobsOf(sim);
  if (m_lastKnobs) {
    const std::string change = describeChange(*m_lastKnobs, now);
    if (!change.empty()) {
      dropKeptAt(step);  // a frame or state kept at this very step shows the moment before the change
      std::lock_guard lock(m_mutex);
      m_events.push_back({step, sim.time(), change});
      ++m_version;
      stateDue = true;  // a change: the next replay must start from here (see the header)
    }
  }
  m_lastKnobs = now;
  const bool frameDue = m_lastFrameStep < 0 || step >= m_lastFrameStep + frameEvery(sim) || stateDue || branched;
  if (frameDue && step != m_lastFrameStep) recordFrame(sim);
  if (stateDue && step != m_lastStateStep) recordState(sim);
}

void Timeline::recordFrame(const gran::Simulation& sim) {
  auto f = std::make_shared<gran::Frame>();
  gran::fillFrame(sim, *f);
  f->serial = kSerialBase + ++m_serial;
  const std::size_t b = bytesOf(*f);
  m_lastFrameStep = sim.stepCount();
  {
    std::lock_guard lock(m_mutex);
    m_frames.push_back(std::move(f));
    m_frameBytes += b;
    enforceBudget();
    ++m_version;
  }
  flushSpill();
}

void Timeline::recordState(const gran::Simulation& sim) {
  auto bytes = std::make_shared<const std::vector<unsigned char>>(sim.serialize());
  m_lastStateStep = sim.stepCount();
  std::lock_guard lock(m_mutex);
  m_stateBytes += bytes->capacity();
  m_states.push_back({sim.stepCount(), sim.time(), std::move(bytes)});
  enforceBudget();
  ++m_version;
}

void Timeline::truncateAfter(std::int64_t step) {
  std::lock_guard lock(m_mutex);
  while (!m_frames.empty() && m_frames.back()->step > step) {
    m_frameBytes -= bytesOf(*m_frames.back());
    m_frames.pop_back();
  }
  while (!m_states.empty() && m_states.back().step > step) {
    m_stateBytes -= m_states.back().bytes->capacity();
    m_states.pop_back();
  }
  if (m_frames.empty()) {  // the branch point lies among the frames on disk
    while (!m_spilled.empty() && m_spilled.back().step > step) {
      if (m_spill) m_spill->remove(m_spilled.back().key);
      m_spillBytes -= m_spilled.back().bytes;
      m_spilled.pop_back();
    }
  }
  std::erase_if(m_events, [step](const TimelineEvent& e) { return e.step > step; });
  m_lastFrameStep = m_frames.empty() ? (m_spilled.empty() ? -1 : m_spilled.back().step) : m_frames.back()->step;
  m_lastStateStep = m_states.empty() ? -1 : m_states.back().step;
  ++m_version;
}

void Timeline::dropKeptAt(std::int64_t step) {
  std::lock_guard lock(m_mutex);
  if (!m_frames.empty() && m_frames.back()->step == step) {
    m_frameBytes -= bytesOf(*m_frames.back());
    m_frames.pop_back();
  }
  if (!m_states.empty() && m_states.back().step == step) {
    m_stateBytes -= m_states.back().bytes->capacity();
    m_states.pop_back();
  }
  m_lastFrameStep = m_frames.empty() ? (m_spilled.empty() ? -1 : m_spilled.back().step) : m_frames.back()->step;
  m_lastStateStep = m_states.empty() ? -1 : m_states.back().step;
}

void Timeline::enforceBudget() {
  // Caller holds the lock. Keep at least the newest frame and state, whatever the budget.
  while (m_frames.size() > 1 && m_frameBytes > m_limits.frameBytes) {
    m_frameBytes -= bytesOf(*m_frames.front());
    if (m_spillCap > 0)
      m_spilling.push_back(std::move(m_frames.front()));  // written by flushSpill, outside the lock
    else
      ++m_evicted;
    m_frames.pop_front();
  }
  while (m_states.size() > 1 && m_stateBytes > m_limits.stateBytes) {
    m_stateBytes -= m_states.front().bytes->capacity();
    m_states.pop_front();
  }
  // Frames older than the oldest state cannot be continued from, but they can still be watched: keep them.
  const double oldest = !m_spilled.empty()    ? m_spilled.front().time
                        : !m_spilling.empty() ? m_spilling.front()->time
                        : m_frames.empty()    ? 0
                                              : m_frames.front()->time;
  std::erase_if(m_events, [oldest](const TimelineEvent& e) { return e.time < oldest; });
}

std::size_t Timeline::frameCount() const {
  std::lock_guard lock(m_mutex);
  return m_spilled.size() + m_spilling.size() + m_frames.size();
}

std::shared_ptr<const gran::Frame> Timeline::frame(std::size_t i) const {
  std::shared_ptr<FrameSpill> spill;
  std::uint64_t key = 0;
  {
    std::lock_guard lock(m_mutex);
    if (i >= m_spilled.size()) {
      i -= m_spilled.size();
      if (i < m_spilling.size()) return m_spilling[i];
      i -= m_spilling.size();
      return i < m_frames.size() ? m_frames[i] : nullptr;
    }
    key = m_spilled[i].key;
    if (m_lastRead.second && m_lastRead.first == key) return m_lastRead.second;
    spill = m_spill;
  }
  // Read outside the lock (a large frame takes a while): the simulation thread goes on recording meanwhile. If
  // the frame was dropped from the disk in between, the read finds no file and says so (nullptr).
  auto f = spill ? spill->read(key) : nullptr;
  std::lock_guard lock(m_mutex);
  if (f) m_lastRead = {key, f};
  return f;
}

std::optional<std::size_t> Timeline::indexAtTime(double time) const {
  std::lock_guard lock(m_mutex);
  const std::size_t n = m_spilled.size() + m_spilling.size() + m_frames.size();
  if (n == 0) return std::nullopt;
  // The newest frame at or before `time`: search the part it lies in (each part is in time order).
  if (!m_frames.empty() && m_frames.front()->time <= time) {
    auto it = std::upper_bound(m_frames.begin(), m_frames.end(), time,
                               [](double t, const std::shared_ptr<const gran::Frame>& f) { return t < f->time; });
    return m_spilled.size() + m_spilling.size() + std::size_t(it - m_frames.begin()) - 1;
  }
  if (!m_spilling.empty() && m_spilling.front()->time <= time) {
    auto it = std::upper_bound(m_spilling.begin(), m_spilling.end(), time,
                               [](double t, const std::shared_ptr<const gran::Frame>& f) { return t < f->time; });
    return m_spilled.size() + std::size_t(it - m_spilling.begin()) - 1;
  }
  auto it =
      std::upper_bound(m_spilled.begin(), m_spilled.end(), time, [](double t, const Spilled& f) { return t < f.time; });
  return it == m_spilled.begin() ? 0 : std::size_t(it - m_spilled.begin()) - 1;
}

std::vector<double> Timeline::frameTimes() const {
  std::lock_guard lock(m_mutex);
  std::vector<double> t;
  t.reserve(m_spilled.size() + m_spilling.size() + m_frames.size());
  for (const auto& f : m_spilled) t.push_back(f.time);
  for (const auto& f : m_spilling) t.push_back(f->time);
  for (const auto& f : m_frames) t.push_back(f->time);
  return t;
}

// --- frames on disk ---

void Timeline::setSpill(std::size_t capBytes, const QString& root) {
  std::lock_guard lock(m_mutex);
  m_spillCap = capBytes;
  m_spillError.clear();
  if (capBytes == 0) {
    clearSpilledLocked();
  } else if (!m_spill) {
    auto spill = std::make_shared<FrameSpill>(root);
    if (spill->ok()) {
      m_spill = std::move(spill);
    } else {
      m_spillError = spill->error();
      m_spillCap = 0;
    }
  }
  ++m_version;
}

void Timeline::clearSpilledLocked() {
  for (const Spilled& f : m_spilled)
    if (m_spill) m_spill->remove(f.key);
  m_spilled.clear();
  m_spillBytes = 0;
  m_lastRead = {};
}

void Timeline::flushSpill() {
  // Simulation thread only (as everything that changes the history). The frames in m_spilling stay visible to
  // readers while they are written.
  for (;;) {
    std::shared_ptr<const gran::Frame> f;
    std::shared_ptr<FrameSpill> spill;
    std::uint64_t key = 0;
    {
      std::lock_guard lock(m_mutex);
      if (m_spilling.empty()) return;
      f = m_spilling.front();
      spill = m_spill;
      key = ++m_spillKey;
    }
    const std::size_t bytes = spill ? spill->write(*f, key) : 0;
    std::lock_guard lock(m_mutex);
    m_spilling.pop_front();
    if (bytes == 0 || m_spillCap == 0) {  // could not be written, or spilling was turned off meanwhile
      if (bytes > 0) spill->remove(key);
      if (bytes == 0 && m_spillCap > 0) {
        m_spillError = spill ? spill->error() : "no folder for the timeline's frames";
        m_spillCap = 0;  // a full disk: drop frames again rather than fail at every one
      }
      ++m_evicted;
    } else {
      m_spilled.push_back({f->step, f->time, key, bytes});
      m_spillBytes += bytes;
      while (m_spilled.size() > 1 && m_spillBytes > m_spillCap) {
        spill->remove(m_spilled.front().key);
        m_spillBytes -= m_spilled.front().bytes;
        m_spilled.pop_front();
        ++m_evicted;
      }
    }
    ++m_version;
  }
}

std::size_t Timeline::spillCap() const {
  std::lock_guard lock(m_mutex);
  return m_spillCap;
}

std::size_t Timeline::spilledCount() const {
  std::lock_guard lock(m_mutex);
  return m_spilled.size();
}

std::size_t Timeline::spilledBytes() const {
  std::lock_guard lock(m_mutex);
  return m_spillBytes;
}

QString Timeline::spillPath() const {
  std::lock_guard lock(m_mutex);
  return m_spill ? m_spill->path() : QString();
}

std::string Timeline::spillError() const {
  std::lock_guard lock(m_mutex);
  return m_spillError;
}

std::optional<TimelineState> Timeline::stateAtOrBefore(std::int64_t step) const {
  std::lock_guard lock(m_mutex);
  for (auto it = m_states.rbegin(); it != m_states.rend(); ++it)
    if (it->step <= step) return *it;
  return std::nullopt;
}

std::size_t Timeline::stateCount() const {
  std::lock_guard lock(m_mutex);
  return m_states.size();
}

std::vector<TimelineEvent> Timeline::events() const {
  std::lock_guard lock(m_mutex);
  return m_events;
}

std::size_t Timeline::frameBytes() const {
  std::lock_guard lock(m_mutex);
  return m_frameBytes;
}

std::size_t Timeline::stateBytes() const {
  std::lock_guard lock(m_mutex);
  return m_stateBytes;
}

std::int64_t Timeline::framesEvicted() const {
  std::lock_guard lock(m_mutex);
  return m_evicted;
}

std::uint64_t Timeline::version() const {
  std::lock_guard lock(m_mutex);
  return m_version;
}

}  // namespace ui
