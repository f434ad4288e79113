// SPDX-License-Identifier: MIT
// The timeline (ui/timeline.hpp): frames at the chosen interval within the memory budget, live changes as
// events with a full state at the step they took effect, "continue from here" reproducing the recorded frame
// bit for bit (the engine is deterministic), a history that survives a blow-up rollback, and the older frames
// kept on disk when that is on (timeline_spill.hpp): reachable, within the disk cap, cleaned up.
// Runs without GL (offscreen).
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <cmath>

#include "frame_file.hpp"
#include "gran/io/presets.hpp"
#include "sim_controller.hpp"
#include "timeline.hpp"
#include "timeline_spill.hpp"

using namespace ui;
using namespace std::chrono_literals;

namespace {

Capture captureNow(SimController& c) {
  auto fut = c.capture();
  if (fut.wait_for(20s) != std::future_status::ready) return {};
  return fut.get();
}

std::int64_t stepOf(const SimController& c) {
  auto f = c.latestFrame();
  return f ? f->step : -1;
}

bool samePositions(const gran::Frame& a, const gran::Frame& b) {
  return a.step == b.step && a.x == b.x && a.z == b.z && a.vx == b.vx && a.omega == b.omega;
}

/// Steps a simulation n steps in batches of at most `batch`, observing after each (as the controller does).
void run(gran::Simulation& sim, Timeline& tl, std::int64_t n, std::int64_t batch = 37) {
  const std::int64_t end = sim.stepCount() + n;
  while (sim.stepCount() < end) {
    const std::int64_t k = std::min({batch, tl.stepsToNext(sim), end - sim.stepCount()});
    QVERIFY(sim.step(k).ok);
    tl.observe(sim);
  }
}

}  // namespace

class TimelineTest : public QObject {
  Q_OBJECT
private slots:
  void framesAtTheIntervalWithStatesAndEvents() {
    gran::SimParams p = gran::preset("smoke");
    gran::Simulation sim(p);
    Timeline::Limits lim;
    lim.frameInterval = 100 * p.dt;
    lim.stateInterval = 1000 * p.dt;
    Timeline tl(lim);
    tl.reset(sim);
    run(sim, tl, 2000);
    QCOMPARE(tl.frameCount(), std::size_t(21));  // steps 0, 100, ..., 2000: batches are cut at the frames
    for (std::size_t i = 0; i < tl.frameCount(); ++i) QCOMPARE(tl.frame(i)->step, std::int64_t(100 * i));
    QCOMPARE(tl.stateCount(), std::size_t(3));  // 0, 1000, 2000
    QVERIFY(tl.events().empty());
    sim.setAngle(25 * M_PI / 180);
    tl.observe(sim);  // the controller observes right after applying commands
    run(sim, tl, 50);
    QCOMPARE(tl.events().size(), std::size_t(1));
    QCOMPARE(tl.events()[0].step, std::int64_t(2000));
    QVERIFY2(tl.events()[0].label.find("angle 20") != std::string::npos, tl.events()[0].label.c_str());
    QVERIFY(tl.events()[0].label.find("25") != std::string::npos);
    // The state and frame kept at step 2000 before the change were replaced by ones after it: a replay from
    // there must run at the new angle.
    QCOMPARE(tl.stateAtOrBefore(2049)->step, std::int64_t(2000));
    QCOMPARE(gran::Simulation::deserialize(*tl.stateAtOrBefore(2049)->bytes).params().angle, 25 * M_PI / 180);
    QCOMPARE(tl.frame(20)->step, std::int64_t(2000));
    QCOMPARE(tl.frame(20)->angle, 25 * M_PI / 180);
    QCOMPARE(tl.stateCount(), std::size_t(3));
    QCOMPARE(tl.stateAtOrBefore(999)->step, std::int64_t(0));
    QCOMPARE(*tl.indexAtTime(tl.frame(5)->time + 0.5 * lim.frameInterval), std::size_t(5));
  }

  void theMemoryBudgetDropsTheOldestFrames() {
    gran::SimParams p = gran::preset("smoke");
    gran::Simulation sim(p);
    Timeline::Limits lim;
    lim.frameInterval = 10 * p.dt;
    lim.stateInterval = 100 * p.dt;
    gran::Frame probe;
    gran::fillFrame(sim, probe);
    lim.frameBytes = 12 * Timeline::bytesOf(probe) + Timeline::bytesOf(probe) / 2;  // room for 12 frames
    lim.stateBytes = 3 * sim.serialize().size() + 10;
    Timeline tl(lim);
    tl.reset(sim);
    run(sim, tl, 1000);
    QCOMPARE(tl.frameCount(), std::size_t(12));
    QVERIFY(tl.frameBytes() <= lim.frameBytes);
    QVERIFY(tl.stateBytes() <= lim.stateBytes);
    QCOMPARE(tl.frame(11)->step, std::int64_t(1000));  // the newest are kept
    QCOMPARE(tl.frame(0)->step, std::int64_t(890));
    QCOMPARE(tl.framesEvicted(), std::int64_t(101 - 12));
    QVERIFY(!tl.stateAtOrBefore(500));  // older states are gone too
  }

  void withSpillOnTheOlderFramesGoToDiskAndStayReachable() {
    // The budget of the test above (12 frames in memory), with "keep older frames on disk": nothing is dropped,
    // every frame reads back exactly as recorded (compared with frames of a second, identical run), the index
    // and the times cover the frames on disk, and the folder goes with the timeline.
    QTemporaryDir root;
    gran::SimParams p = gran::preset("smoke");
    gran::Simulation sim(p), twin(p);
    Timeline::Limits lim;
    lim.frameInterval = 10 * p.dt;
    lim.stateInterval = 100 * p.dt;
    gran::Frame probe;
    gran::fillFrame(sim, probe);
    lim.frameBytes = 12 * Timeline::bytesOf(probe) + Timeline::bytesOf(probe) / 2;
    QString folder;
    {
      Timeline tl(lim);
      tl.setSpill(std::size_t(64) << 20, root.path());
      QVERIFY2(tl.spillError().empty(), tl.spillError().c_str());
      tl.reset(sim);
      run(sim, tl, 1000);
      QCOMPARE(tl.frameCount(), std::size_t(101));  // steps 0, 10, ..., 1000: none dropped
      QCOMPARE(tl.framesEvicted(), std::int64_t(0));
      QCOMPARE(tl.spilledCount(), std::size_t(101 - 12));
      QVERIFY(tl.frameBytes() <= lim.frameBytes);  // memory stays within its budget
      folder = tl.spillPath();
      QVERIFY(folder.startsWith(root.path()));
      QCOMPARE(QDir(folder).entryList({"frame-*.bin"}, QDir::Files).size(), 101 - 12);
      for (std::size_t i = 0; i < tl.frameCount(); ++i) {
        const std::int64_t step = std::int64_t(10 * i);
        while (twin.stepCount() < step) QVERIFY(twin.step(step - twin.stepCount()).ok);
        gran::Frame want;
        gran::fillFrame(twin, want);
        const auto got = tl.frame(i);
        QVERIFY2(got, qPrintable(QString("frame %1").arg(i)));
        QVERIFY2(samePositions(*got, want) && got->r == want.r && got->clusterId == want.clusterId &&
                     got->bedX == want.bedX && got->energies.translational == want.energies.translational,
                 qPrintable(QString("frame %1 (step %2)").arg(i).arg(got->step)));
      }
      QCOMPARE(*tl.indexAtTime(tl.frame(3)->time), std::size_t(3));           // on disk
      QCOMPARE(*tl.indexAtTime(tl.frame(95)->time + 1e-9), std::size_t(95));  // in memory
      QCOMPARE(tl.frameTimes().size(), std::size_t(101));
      // A run that goes back to step 300 (a rollback, or "continue from here") drops what lies after it, on
      // disk as well.
      const auto bytes = tl.stateAtOrBefore(0)->bytes;
      gran::Simulation back = gran::Simulation::deserialize(*bytes);
      QVERIFY(back.step(300).ok);
      tl.rewound(back);
      QCOMPARE(tl.frameCount(), std::size_t(31));
      QCOMPARE(QDir(folder).entryList({"frame-*.bin"}, QDir::Files).size(), 31);
      // Turned off: the frames on disk go, and the timeline drops frames again.
      tl.setSpill(0);
      QCOMPARE(tl.spilledCount(), std::size_t(0));
      QCOMPARE(QDir(folder).entryList({"frame-*.bin"}, QDir::Files).size(), 0);
    }
    QVERIFY(!QDir(folder).exists());  // removed with the timeline (the app's exit)
  }

  void theDiskCapDropsTheOldestFramesOnDisk() {
    QTemporaryDir root;
    gran::SimParams p = gran::preset("smoke");
    gran::Simulation sim(p);
    Timeline::Limits lim;
    lim.frameInterval = 10 * p.dt;
    gran::Frame probe;
    gran::fillFrame(sim, probe);
    const std::size_t onDisk = frameBytes(probe).size();  // every smoke frame has the same size on disk
    lim.frameBytes = 12 * Timeline::bytesOf(probe) + Timeline::bytesOf(probe) / 2;
    Timeline tl(lim);
    tl.setSpill(20 * onDisk + onDisk / 2, root.path());  // room for 20 frames on disk
    tl.reset(sim);
    run(sim, tl, 1000);
    QCOMPARE(tl.spilledCount(), std::size_t(20));
    QVERIFY(tl.spilledBytes() <= tl.spillCap());
    QCOMPARE(tl.frameCount(), std::size_t(32));
    QCOMPARE(tl.framesEvicted(), std::int64_t(101 - 32));
    QCOMPARE(tl.frame(0)->step, std::int64_t(690));  // the oldest kept is the oldest on disk
    QCOMPARE(QDir(tl.spillPath()).entryList({"frame-*.bin"}, QDir::Files).size(), 20);
  }

  void aStaleSpillFolderIsRemovedAndALiveOneKept() {
    // A folder whose lock names a process that is gone (a crash) is removed at the next start; the folder of a
    // running app (this one) is not.
    QTemporaryDir root;
    FrameSpill live(root.path());
    QVERIFY(live.ok());
    const QString stale = root.filePath(QString(FrameSpill::kPrefix) + "crashed");
    QVERIFY(QDir().mkpath(stale));
    {
      QFile lock(stale + "/owner.lock");
      QVERIFY(lock.open(QIODevice::WriteOnly));
      // QLockFile's format: pid, application name, host name. No process has this pid (above pid_max).
      lock.write("2147483646\nchute-gui\n" + QSysInfo::machineHostName().toUtf8() + "\n");
    }
    QFile frame(stale + "/frame-000000000001.bin");
    QVERIFY(frame.open(QIODevice::WriteOnly));
    frame.close();
    QCOMPARE(FrameSpill::removeStale(root.path()), 1);
    QVERIFY(!QDir(stale).exists());
    QVERIFY(QDir(live.path()).exists());
  }

  void aFrameRoundTripsThroughItsFileFormat() {
    gran::SimParams p = gran::preset("smoke");
    p.walls = {{-5, 1}};
    gran::Simulation sim(p);
    QVERIFY(sim.step(300).ok);
    gran::Frame f;
    gran::fillFrame(sim, f);
    f.serial = 77;
    f.status = "a status line";
    f.stepsPerSecond = 1234.5;
    f.profile.h = {1, 2};
    f.profile.vx = {-1, NAN};
    f.profile.samples = 3;
    const gran::Frame g = frameFromBytes(frameBytes(f));
    QCOMPARE(frameBytes(g), frameBytes(f));  // every field written is read back (NaN included, bit for bit)
    QVERIFY(samePositions(g, f));
    QCOMPARE(g.walls.size(), std::size_t(1));
    QCOMPARE(g.walls[0].normal, 1);
    QCOMPARE(g.status, f.status);
    QCOMPARE(g.energies.potential, f.energies.potential);
    QCOMPARE(g.stability.dtMax, f.stability.dtMax);
    std::vector<unsigned char> cut = frameBytes(f);
    cut.resize(cut.size() - 3);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, frameFromBytes(cut));
  }

  void aRollbackDropsOnlyWhatLiesAfterIt() {
    gran::SimParams p = gran::preset("smoke");
    gran::Simulation sim(p);
    Timeline::Limits lim;
    lim.frameInterval = 100 * p.dt;
    Timeline tl(lim);
    tl.reset(sim);
    run(sim, tl, 1000);
    const auto bytes = tl.stateAtOrBefore(0)->bytes;
    gran::Simulation back = gran::Simulation::deserialize(*bytes);
    QVERIFY(back.step(450).ok);
    tl.observe(back);  // the run went back to 450 (what a blow-up rollback looks like to the timeline)
    QCOMPARE(tl.frameCount(), std::size_t(6));  // 0..400 kept, then 450 recorded
    QCOMPARE(tl.frame(5)->step, std::int64_t(450));
  }

  void continueFromHereReproducesTheRecordedFrame() {
    SimController c;
    c.start(gran::preset("smoke"), "smoke", false);
    QTRY_VERIFY_WITH_TIMEOUT(stepOf(c) == 0, 20000);
    c.stepN(3000);
    QTRY_VERIFY_WITH_TIMEOUT(stepOf(c) == 3000 && !c.isRunning(), 60000);
    c.setAngle(24 * M_PI / 180);  // a live change between the kept states
    c.stepN(3000);
    QTRY_VERIFY_WITH_TIMEOUT(stepOf(c) == 6000 && !c.isRunning(), 60000);
    const Timeline& tl = c.timeline();
    QCOMPARE(tl.events().size(), std::size_t(1));
    // A frame after the change and not on a periodic state: the restore replays from the change's state.
    const auto i = tl.indexAtTime(4200 * captureNow(c).frame->dt);
    QVERIFY(i);
    const auto target = tl.frame(*i);
    QVERIFY(target->step > 3000 && target->step < 6000);
    QVERIFY(tl.stateAtOrBefore(target->step)->step < target->step);
    const std::size_t energyBefore = captureNow(c).side->energy.size();
    QSignalSpy restored(&c, &SimController::restored);
    c.continueFrom(target->step, false);
    QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 1, 20000);
    const Capture cap = captureNow(c);
    QVERIFY2(samePositions(*cap.frame, *target), "the restored state differs from the recorded frame");
    QCOMPARE(cap.frame->angle, 24 * M_PI / 180);
    QCOMPARE(tl.frame(tl.frameCount() - 1)->step, target->step);  // the history branches here
    QCOMPARE(tl.events().size(), std::size_t(1));                 // no spurious event from the dropped part
    QVERIFY(cap.side->energy.size() < energyBefore);
    QVERIFY(cap.side->energy.back().step <= target->step);
    QVERIFY(cap.side->energy.front().step == 0);  // the earlier energy history is kept
    // Before the change: restoring there gives back the old angle, and the event goes with the dropped part.
    c.continueFrom(tl.frame(2)->step, false);
    QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 2, 20000);
    QCOMPARE(captureNow(c).frame->angle, gran::preset("smoke").angle);
    QVERIFY(tl.events().empty());
  }

  void theHistorySurvivesABlowUp() {
    SimController c;
    QSignalSpy blown(&c, &SimController::blowUp);
    c.start(gran::preset("smoke"), "smoke", false);
    c.stepN(4000);
    QTRY_VERIFY_WITH_TIMEOUT(stepOf(c) == 4000 && !c.isRunning(), 60000);
    const std::size_t before = c.timeline().frameCount();
    QVERIFY(before >= 10);
    const double dt = captureNow(c).frame->dt;
    c.setTimeStep(dt * 40, true);
    c.resume();
    QTRY_VERIFY_WITH_TIMEOUT(blown.count() == 1, 60000);
    QTRY_VERIFY(!c.isRunning());
    const Timeline& tl = c.timeline();
    QVERIFY(tl.frameCount() >= before);
    QCOMPARE(tl.frame(0)->step, std::int64_t(0));
    QVERIFY(!tl.events().empty());  // the dt change is marked
    // Going back to before the blow-up works, at the old dt.
    QSignalSpy restored(&c, &SimController::restored);
    c.continueFrom(tl.frame(before / 2)->step, false);
    QTRY_VERIFY_WITH_TIMEOUT(restored.count() == 1, 20000);
    QCOMPARE(captureNow(c).frame->dt, dt);
  }

  void aMomentOlderThanEveryStateIsRefused() {
    SimController c;
    QSignalSpy failed(&c, &SimController::commandFailed);
    c.start(gran::preset("smoke"), "smoke", false);
    QTRY_VERIFY_WITH_TIMEOUT(stepOf(c) == 0, 20000);
    c.continueFrom(-5, false);
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() == 1, 5000);
    QVERIFY(failed.first().at(0).toString().contains("oldest state"));
  }
};

QTEST_MAIN(TimelineTest)
#include "timeline_test.moc"
