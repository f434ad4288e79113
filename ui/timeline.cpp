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
  std::lock_guard lock(m_mutex);
  m_frames.push_back(std::move(f));
  m_frameBytes += b;
  enforceBudget();
  ++m_version;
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
  std::erase_if(m_events, [step](const TimelineEvent& e) { return e.step > step; });
  m_lastFrameStep = m_frames.empty() ? -1 : m_frames.back()->step;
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
  m_lastFrameStep = m_frames.empty() ? -1 : m_frames.back()->step;
  m_lastStateStep = m_states.empty() ? -1 : m_states.back().step;
}

void Timeline::enforceBudget() {
  // Caller holds the lock. Keep at least the newest frame and state, whatever the budget.
  while (m_frames.size() > 1 && m_frameBytes > m_limits.frameBytes) {
    m_frameBytes -= bytesOf(*m_frames.front());
    m_frames.pop_front();
    ++m_evicted;
  }
  while (m_states.size() > 1 && m_stateBytes > m_limits.stateBytes) {
    m_stateBytes -= m_states.front().bytes->capacity();
    m_states.pop_front();
  }
  // Frames older than the oldest state cannot be continued from, but they can still be watched: keep them.
  const double oldest = m_frames.empty() ? 0 : m_frames.front()->time;
  std::erase_if(m_events, [oldest](const TimelineEvent& e) { return e.time < oldest; });
}

std::size_t Timeline::frameCount() const {
  std::lock_guard lock(m_mutex);
  return m_frames.size();
}

std::shared_ptr<const gran::Frame> Timeline::frame(std::size_t i) const {
  std::lock_guard lock(m_mutex);
  return i < m_frames.size() ? m_frames[i] : nullptr;
}

std::optional<std::size_t> Timeline::indexAtTime(double time) const {
  std::lock_guard lock(m_mutex);
  if (m_frames.empty()) return std::nullopt;
  auto it = std::upper_bound(m_frames.begin(), m_frames.end(), time,
                             [](double t, const std::shared_ptr<const gran::Frame>& f) { return t < f->time; });
  return it == m_frames.begin() ? 0 : std::size_t(it - m_frames.begin()) - 1;
}

std::vector<double> Timeline::frameTimes() const {
  std::lock_guard lock(m_mutex);
  std::vector<double> t;
  t.reserve(m_frames.size());
  for (const auto& f : m_frames) t.push_back(f->time);
  return t;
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
