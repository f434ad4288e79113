// SPDX-License-Identifier: MIT
// The sim thread's work: how each command changes the state, one step batch, and what is published.
#include "sim_worker.hpp"

#include <QMetaObject>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "frame_pacing.hpp"

namespace ui {
namespace {

using Clock = std::chrono::steady_clock;
constexpr FramePacing kPacing;  // frames: when the display took the last one, <= ~60/s (frame_pacing.hpp)
constexpr auto kSidePeriod = std::chrono::milliseconds(100);  // ~10 Hz for charts and provenance
constexpr double kBatchSeconds = 0.004;                       // wall time per batch: keeps commands snappy
constexpr auto kBatch = std::chrono::milliseconds(4);
constexpr double kEnergyInterval = 0.01;  // [s] the CLI's default --energy-interval

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
std::int64_t stepsFor(double seconds, double dt) { return std::max<std::int64_t>(1, std::llround(seconds / dt)); }
QStringList toQt(const std::vector<std::string>& v) {
  QStringList l;
  for (const auto& s : v) l << QString::fromStdString(s);
  return l;
}

}  // namespace

// --- signals to the GUI thread (queued: the GUI thread emits them) ---

void SimController::Worker::setRunning(bool r) {
  if (running == r && owner.m_running.load() == r) return;
  running = r;
  owner.m_running.store(r);
  sideDirty = true;
  QMetaObject::invokeMethod(
      &owner, [o = &owner, r] { emit o->runningChanged(r); }, Qt::QueuedConnection);
}

void SimController::Worker::fail(const std::string& message) {
  QMetaObject::invokeMethod(
      &owner, [o = &owner, m = QString::fromStdString(message)] { emit o->commandFailed(m); }, Qt::QueuedConnection);
}

void SimController::Worker::liveChanged(const char* what) {
  QMetaObject::invokeMethod(
      &owner, [o = &owner, p = sim->params(), w = QString(what)] { emit o->liveApplied(p, w); }, Qt::QueuedConnection);
}

void SimController::Worker::replaced() {
  drag.release();         // the dragged disk belonged to the previous run
  lastPublished.reset();  // a new run: its bed version and diagnostics start afresh
  spareFrames = {};       // sized for the previous run
  observer.fn = nullptr;  // it belonged to the previous run
  status.clear();
  pendingSteps = 0;
  stepsAtLastFrame = sim->stepCount();
  // The batch size's first guess for this run, from an optimistic 1e8 atom-steps/s (BENCHMARKS.md: 3-8e7 on
  // one thread): a batch ends only at a sampler's step, so a guess made for a small run would make the first
  // batch of a 1,000,000-disk run hundreds of steps, and the window deaf for tens of seconds.
  secondsPerStep = std::max(1e-5, 1e-8 * double(sim->mobileCount()));
  configureSampling();
  owner.m_timeline->reset(*sim);  // a new run: a new history
  anchor();
  dirty = sideDirty = true;
  lastFrame = lastSide = frameDue = {};  // publish the new run's frame and parameters in this very iteration
  sim->setStepProfiling(stepProfiling);
  QMetaObject::invokeMethod(
      &owner, [o = &owner, p = sim->params(), w = toQt(sim->warnings())] { emit o->simulationReplaced(p, w); },
      Qt::QueuedConnection);
}

// --- sampling ---

void SimController::Worker::anchor() {
  wallAnchor = Clock::now();
  simAnchor = sim ? sim->time() : 0.0;
}

void SimController::Worker::configureProfile() {
  const auto& p = sim->params();
  profile.configure(stepsFor(p.profile.window, p.dt), stepsFor(p.profile.sampleInterval, p.dt),
                    p.profile.binWidth * p.radius);
}

void SimController::Worker::configureSampling() {
  energy.reset(stepsFor(kEnergyInterval, sim->params().dt));
  configureProfile();
  energy.observe(*sim);  // the state the run starts from
  profile.observe(*sim);
}

void SimController::Worker::ObserverSampler::observe(const gran::Simulation& sim) {
  try {
    due = sim.stepCount() + std::max<std::int64_t>(1, fn(sim));
  } catch (const std::exception& e) {
    error = e.what();
    fn = nullptr;
  }
}

std::int64_t SimController::Worker::TimelineSampler::nextStep(std::int64_t step) const {
  // The loop asks at the step the simulation is at; Timeline counts from its last kept frame.
  return sim && *sim ? step + timeline->stepsToNext(**sim) : kNever;
}

void SimController::Worker::DragSampler::update() {
  if (id < 0 || !sim || !*sim) return;
  gran::Simulation& s = **sim;
  const gran::SimParams& p = s.params();
  const gran::DiskState d = s.disk(id);
  spring = DragSpring::make(d.mass, p.radius, p.gravity, p.dt);  // follows live changes of dt
  const double L = s.length();
  double dx = targetX - d.x;
  dx -= L * std::round(dx / L);  // the periodic chute: pull along the shorter way
  double fx = 0, fz = 0;
  spring.force(dx, targetZ - d.z, d.vx, d.vz, fx, fz);
  s.setExternalForce(id, fx, fz);
  std::lock_guard lock(owner->m_dragMutex);
  owner->m_dragLine = {true, d.x, d.z, d.x + dx, targetZ, id};
}

void SimController::Worker::DragSampler::release() {
  if (id >= 0 && sim && *sim) {
    try {
      (*sim)->setExternalForce(id, 0, 0);
    } catch (const std::exception&) {  // a new run without that disk: nothing to remove
    }
  }
  id = -1;
  std::lock_guard lock(owner->m_dragMutex);
  owner->m_dragLine = {};
}

// --- commands ---

void SimController::Worker::apply(Command& c) {
  try {
    std::visit([this](auto& x) { apply(x); }, c);
    dirty = sideDirty = true;
    commandSinceFrame = true;
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void SimController::Worker::apply(cmd::Reset& c) {
  if (!c.params && !sim) return;
  const gran::SimParams p = c.params ? *c.params : baseParams;
  gran::Simulation fresh(p);  // may throw ValidationError: the old run continues untouched
  sim.emplace(std::move(fresh));
  baseParams = p;
  if (!c.name.empty()) name = c.name;
  const bool run = c.run.value_or(running);
  replaced();
  setRunning(run);
}

void SimController::Worker::apply(cmd::Replace& c) {
  sim.emplace(std::move(*c.sim));
  baseParams = sim->params();
  name = c.name;
  replaced();
  setRunning(false);
}

void SimController::Worker::apply(cmd::Call& c) { c.fn(sim ? &*sim : nullptr); }

void SimController::Worker::apply(cmd::SetSpeed& c) {
  mode = c.mode;
  factor = std::clamp(c.factor, 1e-4, 1e6);
  anchor();
}

void SimController::Worker::apply(cmd::SetAngle& c) {
  if (!sim) return;
  sim->setAngle(c.rad);
  liveChanged("angle");
}

void SimController::Worker::apply(cmd::SetRoughness& c) {
  if (!sim) return;
  sim->setRoughness(std::clamp(c.r, 0.0, 1.0));
  liveChanged("bed roughness");
}

void SimController::Worker::apply(cmd::Pause&) {
  if (!sim) return;
  pendingSteps = 0;
  setRunning(false);
}

void SimController::Worker::apply(cmd::Resume&) {
  if (!sim) return;
  status.clear();
  pendingSteps = 0;
  anchor();
  setRunning(true);
}

void SimController::Worker::apply(cmd::StepN& c) {
  if (!sim) return;
  status.clear();
  pendingSteps += std::max<std::int64_t>(0, c.n);
  if (pendingSteps > 0) setRunning(true);
}

void SimController::Worker::apply(cmd::SetDt& c) {
  if (!sim) return;
  sim->setTimeStep(c.dt, c.allowUnstable);
  // Sampling intervals are in steps: the same simulated intervals, the energy history kept.
  energy.setInterval(stepsFor(kEnergyInterval, sim->params().dt));
  configureProfile();
  profile.observe(*sim);
  anchor();
  liveChanged("dt");
}

void SimController::Worker::apply(cmd::SetLive& c) {
  if (!sim) return;
  const auto& p = sim->params();
  sim->setLiveParams(c.contact, c.cluster, p.guard, p.profile);
  liveChanged("contact law and cluster rule");
}

void SimController::Worker::apply(cmd::SetProfileWindow& c) {
  if (!sim) return;
  gran::SimParams check = sim->params();  // validate the field with the engine's own message
  check.profile.window = c.seconds;
  check.validate();
  sim->setLiveParams(check.contact, check.cluster, check.guard, check.profile);
  configureProfile();
  liveChanged("profile window");
}

void SimController::Worker::apply(cmd::SetScheme& c) {
  if (!sim) return;
  sim->setScheme(c.scheme);
  liveChanged("integrator");
}

void SimController::Worker::apply(cmd::SetStepProfiling& c) {
  stepProfiling = c.on;
  if (!sim) return;
  sim->setStepProfiling(c.on);
  sim->resetStepProfile();
}

void SimController::Worker::apply(cmd::SetObserver& c) {
  if (!sim) return;
  observer.fn = std::move(c.fn);
  observer.error.clear();
  if (observer.fn) observer.observe(*sim);  // it sees the state it is installed on
  if (!observer.error.empty()) fail(observer.error);
}

void SimController::Worker::apply(cmd::Restore& c) {
  // Timeline "continue from here": the run keeps its name and scenario; the energy series and the timeline keep
  // what lies before the restored step (timeline.hpp).
  if (!sim) return;
  if (observer.fn)
    throw std::runtime_error(
        "A figure run is recording this run: continue from here is available once it has finished.");
  const auto kept = owner.m_timeline->stateAtOrBefore(c.step);
  if (!kept) throw std::runtime_error("That moment is older than the oldest state the timeline kept; nothing changed.");
  gran::Simulation restored = gran::Simulation::deserialize(*kept->bytes);
  if (c.step > kept->step) {
    const gran::StepResult r = restored.step(c.step - kept->step);
    if (!r.ok) throw std::runtime_error("Replaying to the chosen moment failed: " + r.message);
  }
  drag.release();
  sim.emplace(std::move(restored));
  lastPublished.reset();
  status.clear();
  pendingSteps = 0;
  stepsAtLastFrame = sim->stepCount();
  energy.rollBackTo(sim->stepCount());
  energy.setInterval(stepsFor(kEnergyInterval, sim->params().dt));
  configureProfile();
  profile.observe(*sim);
  owner.m_timeline->rewound(*sim);  // drops the history after this step: it branches here
  // Reset builds the scenario with this moment's obstacles.
  baseParams.obstacles = sim->params().obstacles;
  anchor();
  lastFrame = lastSide = frameDue = {};
  setRunning(c.run);
  QMetaObject::invokeMethod(
      &owner, [o = &owner, p = sim->params(), s = qint64(sim->stepCount())] { emit o->restored(p, s); },
      Qt::QueuedConnection);
}

void SimController::Worker::apply(cmd::DragStart& c) {
  if (!sim) return;
  drag.release();
  // The disk whose body contains the point, by its stable id (the arrays' order may change).
  const gran::ParticleData d = sim->particles();
  const double L = sim->length();
  double best = INFINITY;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    double dx = c.x - d.x[i];
    dx -= L * std::round(dx / L);
    const double dz = c.z - d.z[i], d2 = dx * dx + dz * dz;
    if (d2 <= d.radius[i] * d.radius[i] && d2 < best) {
      best = d2;
      drag.id = d.id[i];
    }
  }
  drag.targetX = c.x;
  drag.targetZ = c.z;
  drag.update();
}

void SimController::Worker::apply(cmd::DragMove& c) {
  if (!sim || drag.id < 0) return;
  drag.targetX = c.x;
  drag.targetZ = c.z;
  drag.update();
}

void SimController::Worker::apply(cmd::DragEnd&) { drag.release(); }

void SimController::Worker::apply(cmd::ToggleObstacle& c) {
  if (!sim) return;
  if (sim->removeFixedDiskAt(c.x, c.z)) {
    liveChanged("obstacle removed");
  } else {
    sim->addFixedDisk(c.x, c.z, c.r);
    liveChanged("obstacle placed");
  }
  // Obstacles are scenario (params().obstacles): Reset rebuilds the scenario with the ones the run has now.
  baseParams.obstacles = sim->params().obstacles;
}

// --- stepping ---

std::int64_t SimController::Worker::batchSize(Clock::time_point now) const {
  // About kBatchSeconds of work at the measured speed; real time: no further than the clock; StepN: its budget.
  std::int64_t n = std::clamp<std::int64_t>(std::llround(kBatchSeconds / secondsPerStep), 1, 100000);
  if (mode == SpeedMode::RealTime && pendingSteps == 0) {
    const double target = simAnchor + factor * seconds(now - wallAnchor);
    n = std::min(n, static_cast<std::int64_t>(std::floor((target - sim->time()) / sim->params().dt)));
  }
  if (pendingSteps > 0) n = std::min(n, pendingSteps);
  return n;
}

void SimController::Worker::stepBatch() {
  const auto now = Clock::now();
  if (mode == SpeedMode::RealTime && pendingSteps == 0) {
    const double behind = (simAnchor + factor * seconds(now - wallAnchor) - sim->time()) / sim->params().dt;
    const std::int64_t cap = std::clamp<std::int64_t>(std::llround(kBatchSeconds / secondsPerStep), 1, 100000);
    if (behind > 50.0 * double(cap)) anchor();  // cannot keep up: run flat out, do not accumulate a debt
  }
  const std::int64_t n = batchSize(now);
  if (n <= 0) {
    // Real time and ahead of the clock: sleep until the next step is due, but wake for commands.
    std::unique_lock lock(owner.m_queueMutex);
    owner.m_wake.wait_for(lock, std::chrono::milliseconds(2),
                          [this] { return owner.m_stop || !owner.m_queue.empty(); });
    return;
  }
  // The one observation loop (gran::stepObserved): stretches end at the samplers' steps; the batch ends at n
  // steps or when it has used its wall-time budget, so commands and frames are never far away.
  gran::Sampler* samplers[] = {&energy, &profile, &observer, &timeline, &drag};
  const std::size_t rows = energy.full().size();
  const auto t0 = Clock::now();
  const std::int64_t cpu0 = threadCpuNanoseconds();
  const gran::StepResult r =
      gran::stepObserved(*sim, sim->stepCount() + n, samplers, [t0] { return Clock::now() - t0 < 2 * kBatch; });
  owner.m_stepCpuNs.fetch_add(threadCpuNanoseconds() - cpu0, std::memory_order_relaxed);
  const auto el = Clock::now() - t0;
  owner.m_stepNs.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(el).count(), std::memory_order_relaxed);
  owner.m_stepsDone.fetch_add(r.stepsDone, std::memory_order_relaxed);
  if (r.stepsDone > 0) secondsPerStep = 0.7 * secondsPerStep + 0.3 * seconds(el) / double(r.stepsDone);
  if (pendingSteps > 0) {
    pendingSteps = std::max<std::int64_t>(0, pendingSteps - r.stepsDone);
    if (pendingSteps == 0) setRunning(false);
  }
  if (!observer.error.empty()) {
    fail(observer.error);
    observer.error.clear();
  }
  // After the batch too: a rollback drops the timeline's undone frames; a live change found at the end of a
  // batch is recorded (observe() records nothing twice at one step).
  owner.m_timeline->observe(*sim);
  if (!r.ok) {
    // Rolled back to the last good state: the samples of the undone steps go, the history stays.
    energy.rollBackTo(sim->stepCount());
    profile.clear();
    status = r.message;
    pendingSteps = 0;
    setRunning(false);
    QMetaObject::invokeMethod(
        &owner, [o = &owner, m = QString::fromStdString(r.message)] { emit o->blowUp(m); }, Qt::QueuedConnection);
  }
  if (energy.full().size() != rows || !r.ok) sideDirty = true;
  dirty = true;
}

// --- publication ---

std::shared_ptr<gran::Frame> SimController::Worker::makeFrame(bool reuseDiagnostics) {
  // A published frame is immutable; one that only spareFrames still holds (the display, the mailbox, the
  // exports and every copy let go of it) is nobody's any more and is refilled in place. The acquire fence
  // pairs with the releasing decrement of the last other holder, so its reads are over before we write.
  std::shared_ptr<gran::Frame> f;
  for (auto& spare : spareFrames) {
    if (spare && spare.use_count() == 1) {
      std::atomic_thread_fence(std::memory_order_acquire);
      f = spare;
      break;
    }
  }
  if (!f) {
    f = std::make_shared<gran::Frame>();
    for (auto& spare : spareFrames) {
      if (!spare) {
        spare = f;
        break;
      }
    }
  }
  gran::fillFrame(*sim, *f, reuseDiagnostics && lastPublished ? lastPublished.get() : nullptr);
  f->serial = ++serial;
  f->profile = profile.current();
  f->stepsPerSecond = stepsPerSecond;
  f->status = status;
  return f;
}

std::shared_ptr<SideData> SimController::Worker::makeSide() {
  auto s = std::make_shared<SideData>();
  s->version = ++sideVersion;
  s->frameSerial = serial;
  s->energy = energy.chart();
  s->provenance = gran::provenance(*sim, name);
  s->params = sim->params();
  s->scenarioName = name;
  s->warnings = sim->warnings();
  if (stepProfiling) s->stepProfile = sim->stepProfile();
  s->running = running;
  return s;
}

Capture SimController::Worker::capture() {
  Capture c;
  c.frame = makeFrame();
  c.side = makeSide();
  c.energy = energy.full();
  c.energyThinning = energy.thinning();
  c.energyInterval = kEnergyInterval;
  return c;
}

void SimController::Worker::publish() {
  const auto t = Clock::now();
  const bool idle = !running && pendingSteps == 0;
  // While idle every change is published at once; while running when the display took the last frame.
  const auto n = static_cast<std::size_t>(sim->mobileCount());
  if (kPacing.shouldPublish(dirty, idle, owner.m_mailbox.consumed(), t - frameDue, n)) {
    const double span = seconds(t - lastFrame);
    const std::int64_t steps = sim->stepCount() - stepsAtLastFrame;
    if (span > 0 && span < 1.0 && steps >= 0) stepsPerSecond = 0.8 * stepsPerSecond + 0.2 * steps / span;
    if (idle) stepsPerSecond = 0;
    stepsAtLastFrame = sim->stepCount();
    lastFrame = t;
    frameDue = kPacing.nextDue(frameDue, t, n);
    const bool reuse = kPacing.reuseDiagnostics(idle, commandSinceFrame, t - lastDiagnostics, n);
    if (!reuse) lastDiagnostics = t;
    std::shared_ptr<const gran::Frame> f = makeFrame(reuse);
    lastPublished = f;
    owner.m_mailbox.publish(std::move(f));
    owner.m_framesPublished.fetch_add(1, std::memory_order_relaxed);
    owner.m_frameBuildNs.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t).count(),
                                   std::memory_order_relaxed);
    dirty = false;
    commandSinceFrame = false;
  }
  if (sideDirty && (idle || t - lastSide >= kSidePeriod)) {
    std::shared_ptr<const SideData> s = makeSide();
    {
      std::lock_guard lock(owner.m_sideMutex);
      owner.m_side = std::move(s);
    }
    lastSide = t;
    sideDirty = false;
  }
}

}  // namespace ui
