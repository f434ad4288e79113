// SPDX-License-Identifier: MIT
// Sweeps end to end on tiny specs: rows in the database, determinism across job counts, resume after
// kill -9 (no lost or duplicated rows, same metrics as an uninterrupted sweep), SLURM shards merged ==
// the one-machine sweep.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <tuple>

#include "gran/study/sweep_run.hpp"

namespace gran::sweep {
namespace {

namespace fs = std::filesystem;

std::string dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("chute_sweep_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// 60 disks; long enough per run (tens of ms) for a kill to land mid-sweep, short enough for CI.
const char* kSpec = R"({"format": "chute-sweep", "version": 1, "name": "tiny",
  "base": {"preset": "smoke"}, "set": {"cluster.persistence": 0.05},
  "duration": {"steps": 6000},
  "axes": {"angle_deg": [18, 26], "contact.restitution": [0.5, 0.8]},
  "seeds": [1, 2]})";

using MetricKey = std::tuple<std::int64_t, std::string, double, bool>;

/// All metrics (run, name, value, is-null) and the runs' deterministic columns, sorted.
struct Dump {
  std::vector<MetricKey> metrics;
  std::vector<std::tuple<std::int64_t, std::string, std::string, std::string>> runs;  // id, regime, status, scenario
  std::vector<std::tuple<std::int64_t, std::string, std::string>> verdicts;
  std::int64_t rawRunRows = 0;
};

Dump dump(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  Dump d;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT run, name, value FROM metrics ORDER BY run, name", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW)
    d.metrics.emplace_back(sqlite3_column_int64(s, 0), reinterpret_cast<const char*>(sqlite3_column_text(s, 1)),
                           sqlite3_column_double(s, 2), sqlite3_column_type(s, 2) == SQLITE_NULL);
  sqlite3_finalize(s);
  sqlite3_prepare_v2(db, "SELECT id, regime, status, scenario FROM runs ORDER BY id", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW)
    d.runs.emplace_back(sqlite3_column_int64(s, 0), reinterpret_cast<const char*>(sqlite3_column_text(s, 1)),
                        reinterpret_cast<const char*>(sqlite3_column_text(s, 2)),
                        reinterpret_cast<const char*>(sqlite3_column_text(s, 3)));
  sqlite3_finalize(s);
  sqlite3_prepare_v2(db, "SELECT run, criterion, verdict FROM verdicts ORDER BY run, criterion", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW)
    d.verdicts.emplace_back(sqlite3_column_int64(s, 0), reinterpret_cast<const char*>(sqlite3_column_text(s, 1)),
                            reinterpret_cast<const char*>(sqlite3_column_text(s, 2)));
  sqlite3_finalize(s);
  sqlite3_prepare_v2(db, "SELECT count(*) FROM runs", -1, &s, nullptr);
  if (sqlite3_step(s) == SQLITE_ROW) d.rawRunRows = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return d;
}

void expectSame(const Dump& a, const Dump& b) {
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.verdicts, b.verdicts);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (std::size_t i = 0; i < a.metrics.size(); ++i) EXPECT_EQ(a.metrics[i], b.metrics[i]) << std::get<1>(a.metrics[i]);
}

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

TEST(SweepRun, WritesOneRowPerRunWithMetricsAndVerdicts) {
  const std::string d = dir("rows");
  const Spec spec = parseSpec(kSpec);
  SweepOptions opt;
  opt.jobs = 2;
  const SweepSummary sum = runSweep(spec, d + "/a.sqlite", opt);
  EXPECT_EQ(sum.total, 8);
  EXPECT_EQ(sum.ran, 8);
  EXPECT_EQ(sum.errors, 0);
  const Dump a = dump(d + "/a.sqlite");
  ASSERT_EQ(a.runs.size(), 8u);
  for (const auto& [id, regime, status, scenario] : a.runs) {
    EXPECT_EQ(status, "ok") << id;
    EXPECT_FALSE(regime.empty());
    EXPECT_NE(scenario.find("\"restitution\""), std::string::npos);
  }
  bool sawRestitution = false, sawPhen = false;
  for (const auto& m : a.metrics) {
    // Axes sorted by key (angle_deg, contact.restitution), seeds innermost: run 2 has e = 0.8.
    if (std::get<1>(m) == "restitution" && std::get<0>(m) == 2) {
      EXPECT_NEAR(std::get<2>(m), 0.8, 1e-6);
      sawRestitution = true;
    }
    sawPhen |= std::get<1>(m) == "phen_count";
  }
  EXPECT_TRUE(sawRestitution);
  EXPECT_TRUE(sawPhen);
  // A finished sweep started again runs nothing; the same rows remain.
  const SweepSummary again = runSweep(spec, d + "/a.sqlite", opt);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 8);
  expectSame(a, dump(d + "/a.sqlite"));
  // One job gives the same metrics as two (one single-threaded, deterministic run per job).
  opt.jobs = 1;
  runSweep(spec, d + "/b.sqlite", opt);
  expectSame(a, dump(d + "/b.sqlite"));
  // A database of another sweep is refused.
  std::string other = kSpec;
  other.replace(other.find("[1, 2]"), 6, "[3]");
  EXPECT_THROW(runSweep(parseSpec(other), d + "/a.sqlite", opt), ValidationError);
}

TEST(SweepRun, ResumesAfterKillWithoutLostOrDuplicatedRows) {
  const std::string d = dir("kill");
  writeFile(d + "/spec.json", kSpec);
  {
    SweepOptions opt;
    opt.jobs = 1;
    runSweep(parseSpec(kSpec), d + "/reference.sqlite", opt);
  }
  const std::string cmd =
      std::string("'") + CHUTE_CLI + "' sweep '" + d + "/spec.json' --db '" + d + "/killed.sqlite' --jobs 2 --quiet";
  // Kill -9 at several moments: as soon as the first run is recorded, then again after more runs.
  for (int round = 0; round < 3; ++round) {
    ASSERT_EQ(sh(cmd + " & echo $! > '" + d + "/pid'"), 0);
    std::int64_t pid = 0;
    for (int i = 0; i < 100 && pid == 0; ++i) {
      std::ifstream(d + "/pid") >> pid;
      if (pid == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(pid, 0);
    const std::int64_t before = fs::exists(d + "/killed.sqlite") ? dump(d + "/killed.sqlite").rawRunRows : 0;
    for (int i = 0; i < 3000; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (fs::exists(d + "/killed.sqlite") && dump(d + "/killed.sqlite").rawRunRows > before) break;
    }
    ::kill(static_cast<pid_t>(pid), SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    fs::remove(d + "/pid");
  }
  const Dump partial = dump(d + "/killed.sqlite");
  EXPECT_GT(partial.rawRunRows, 0);
  EXPECT_LT(partial.rawRunRows, 8) << "the kills landed after the sweep had finished: the test proved nothing";
  ASSERT_EQ(sh(cmd), 0);
  const Dump resumed = dump(d + "/killed.sqlite");
  EXPECT_EQ(resumed.rawRunRows, 8);
  expectSame(dump(d + "/reference.sqlite"), resumed);
}

// Ctrl+C on `chute-cli sweep` (and SIGTERM, a batch system's time limit) stops it cleanly: exit 128+signal
// with a message, only finished runs in the database, and the same command completes it to the rows of an
// uninterrupted sweep.
TEST(SweepRun, CliStopsCleanlyOnSigintAndSigterm) {
  const std::string d = dir("sigint");
  // Longer runs than kSpec's, so a signal finds runs still to start (kSpec's 8 runs end within ms of the first;
  // with 20,000 steps a loaded machine once let all 12 finish between two polls: 0.8 s for the whole test).
  std::string spec = kSpec;
  spec.replace(spec.find("6000"), 4, "80000");
  spec.replace(spec.find("[1, 2]"), 6, "[1, 2, 3]");
  constexpr std::int64_t kRuns = 12;
  writeFile(d + "/spec.json", spec);
  {
    SweepOptions opt;
    opt.jobs = 1;
    runSweep(parseSpec(spec), d + "/reference.sqlite", opt);
  }
  const std::string db = d + "/stopped.sqlite";
  int stopped = 0;
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::int64_t before = fs::exists(db) ? dump(db).rawRunRows : 0;
    if (before >= kRuns - 2) break;  // leave runs for the next round to stop
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string specFile = d + "/spec.json", log = d + "/log.txt";
      std::freopen(log.c_str(), "w", stderr);
      ::execl(CHUTE_CLI, CHUTE_CLI, "sweep", specFile.c_str(), "--db", db.c_str(), "--jobs", "2", "--quiet", nullptr);
      ::_exit(127);
    }
    for (int i = 0; i < 6000; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (fs::exists(db) && dump(db).rawRunRows > before) break;
    }
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    std::ifstream in(d + "/log.txt");
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping: " << log;
    // The runs in flight may still finish before they next ask to go on, so a stopped sweep can hold them all.
    if (WEXITSTATUS(status) == 0) {
      EXPECT_EQ(dump(db).rawRunRows, kRuns) << log;  // it had finished before the signal arrived
      break;
    }
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << log;
    EXPECT_NE(log.find(sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"), std::string::npos) << log;
    EXPECT_NE(log.find("the same command finishes the sweep"), std::string::npos) << log;
    ++stopped;
  }
  EXPECT_GT(stopped, 0) << "every signal landed after the sweep had finished: the test proved nothing";
  ASSERT_EQ(sh(std::string("'") + CHUTE_CLI + "' sweep '" + d + "/spec.json' --db '" + db + "' --quiet"), 0);
  expectSame(dump(d + "/reference.sqlite"), dump(db));
}

TEST(SweepRun, KeepGoingStopsARunBetweenStretchesAsCancelled) {
  const Spec spec = parseSpec(kSpec);
  const RunPoint pt = runPoint(spec, 3);
  int asked = 0;
  const RunRecord r = runOne(spec, pt, {}, [&] { return ++asked < 5; });
  EXPECT_EQ(r.status, "cancelled");
  EXPECT_EQ(asked, 5);
  EXPECT_GT(r.steps, 0);
  EXPECT_LT(r.steps, pt.steps);
  EXPECT_TRUE(r.metrics.empty());
  EXPECT_TRUE(r.verdicts.empty());
  // Asked and always answered yes: the same record as without the callback.
  const RunRecord full = runOne(spec, pt, {}, [] { return true; });
  const RunRecord plain = runOne(spec, pt);
  EXPECT_EQ(full.status, "ok");
  ASSERT_EQ(full.metrics.size(), plain.metrics.size());
  for (std::size_t i = 0; i < full.metrics.size(); ++i) {
    EXPECT_EQ(full.metrics[i].name, plain.metrics[i].name);
    EXPECT_TRUE(full.metrics[i].value == plain.metrics[i].value ||
                (std::isnan(full.metrics[i].value) && std::isnan(plain.metrics[i].value)))
        << full.metrics[i].name;
  }
}

TEST(SweepRun, KeepGoingFalseStopsTheSweepAndASecondCallCompletesIt) {
  const std::string d = dir("stop");
  // Runs long enough (~0.1 s each) that keepGoing, asked ~10 times a second, stops the sweep before it ends;
  // kSpec's 8 runs can all finish within one such interval on a quiet machine.
  std::string text = kSpec;
  text.replace(text.find("6000"), 4, "100000");
  text.replace(text.find("[1, 2]"), 6, "[1, 2, 3]");
  constexpr std::int64_t kRuns = 12;
  const Spec spec = parseSpec(text);
  SweepOptions opt;
  opt.jobs = 2;
  runSweep(spec, d + "/reference.sqlite", opt);
  // Stop once the first run is in the database: the runs in flight are abandoned, not recorded.
  const std::string db = d + "/stopped.sqlite";
  opt.keepGoing = [&] { return !fs::exists(db) || dump(db).rawRunRows == 0; };
  const SweepSummary sum = runSweep(spec, db, opt);
  EXPECT_TRUE(sum.stopped);
  const Dump partial = dump(db);
  EXPECT_GT(partial.rawRunRows, 0);
  EXPECT_LT(partial.rawRunRows, kRuns) << "the sweep finished before it was stopped: the test proved nothing";
  EXPECT_EQ(partial.rawRunRows, sum.ran);
  for (const auto& r : partial.runs) EXPECT_EQ(std::get<2>(r), "ok");
  // Every run's rows are complete (one transaction per run): as many metric rows per run as the reference's.
  const Dump reference = dump(d + "/reference.sqlite");
  for (const auto& r : partial.runs) {
    auto count = [&](const Dump& x) {
      return std::count_if(x.metrics.begin(), x.metrics.end(),
                           [&](const MetricKey& m) { return std::get<0>(m) == std::get<0>(r); });
    };
    EXPECT_EQ(count(partial), count(reference)) << std::get<0>(r);
  }
  opt.keepGoing = {};
  const SweepSummary rest = runSweep(spec, db, opt);
  EXPECT_FALSE(rest.stopped);
  EXPECT_EQ(rest.skipped, partial.rawRunRows);
  EXPECT_EQ(rest.ran, kRuns - partial.rawRunRows);
  expectSame(reference, dump(db));
}

TEST(SweepRun, KeepGoingFalseStopsRunsInFlight) {
  // Runs far longer (about 10 s each here) than it takes to stop them: keepGoing says stop once progress
  // has reported both jobs running (progress and keepGoing are called from the same thread), so the two
  // runs in flight are stopped part-way, and nothing is recorded.
  std::string longSpec = kSpec;
  longSpec.replace(longSpec.find("6000"), 4, "2000000");
  const std::string d = dir("stop_in_flight");
  SweepOptions opt;
  opt.jobs = 2;
  std::int64_t running = 0;
  opt.progress = [&](const SweepProgress& p) { running = p.running; };
  opt.keepGoing = [&] { return running < 2; };
  const SweepSummary sum = runSweep(parseSpec(longSpec), d + "/s.sqlite", opt);
  EXPECT_TRUE(sum.stopped);
  EXPECT_EQ(sum.ran, 0);
  EXPECT_EQ(sum.interrupted, 2);
  EXPECT_EQ(dump(d + "/s.sqlite").rawRunRows, 0);
}

TEST(SweepRun, SlurmShardsMergedEqualOneMachine) {
  const std::string d = dir("slurm");
  writeFile(d + "/spec.json", kSpec);
  {
    SweepOptions opt;
    opt.jobs = 2;
    runSweep(parseSpec(kSpec), d + "/one.sqlite", opt);
  }
  const std::string cli = std::string("'") + CHUTE_CLI + "'";
  ASSERT_EQ(sh(cli + " sweep '" + d + "/spec.json' --emit-slurm '" + d + "/cluster' --tasks 3 --quiet"), 0);
  std::ifstream script(d + "/cluster/sweep.slurm");
  std::string text((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("#SBATCH --array=0-2"), std::string::npos);
  // Run the array's tasks here, as SLURM would on three nodes.
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(sh("SLURM_ARRAY_TASK_ID=" + std::to_string(i) + " bash '" + d + "/cluster/sweep.slurm'"), 0) << i;
  for (int i = 0; i < 3; ++i) {
    const Dump shard = dump(d + "/cluster/shard_" + std::to_string(i) + ".sqlite");
    for (const auto& r : shard.runs) EXPECT_EQ(std::get<0>(r) % 3, i);
  }
  ASSERT_EQ(sh(cli + " sweep --merge '" + d + "/cluster/shard_0.sqlite' '" + d + "/cluster/shard_1.sqlite' '" + d +
               "/cluster/shard_2.sqlite' --db '" + d + "/all.sqlite' --quiet"),
            0);
  expectSame(dump(d + "/one.sqlite"), dump(d + "/all.sqlite"));
  // Merging a shard twice adds nothing and duplicates nothing.
  ASSERT_EQ(sh(cli + " sweep --merge '" + d + "/cluster/shard_1.sqlite' --db '" + d + "/all.sqlite' --quiet"), 0);
  EXPECT_EQ(dump(d + "/all.sqlite").rawRunRows, 8);
}

TEST(SweepRun, CliRefusesBadInputWithExitCode2) {
  const std::string d = dir("cli");
  writeFile(d + "/bad.json",
            R"({"base": {"preset": "smoke"}, "duration": {"steps": 10}, "axes": {"angel_deg": [1]}, "seeds": [1]})");
  const std::string cli = std::string("'") + CHUTE_CLI + "' sweep ";
  auto code = [&](const std::string& args) {
    const int rc = sh(cli + args + " 2>'" + d + "/err' >/dev/null");
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  EXPECT_EQ(code("'" + d + "/bad.json' --db '" + d + "/x.sqlite'"), 2);
  std::ifstream err(d + "/err");
  std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(msg.find("angel_deg"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d + "/x.sqlite")) << "a bad spec must be refused before the database is made";
  EXPECT_EQ(code("'" + d + "/missing.json' --db '" + d + "/x.sqlite'"), 1);
  EXPECT_EQ(code("--merge --db '" + d + "/x.sqlite'"), 2);
  EXPECT_EQ(code("'" + d + "/bad.json' --jobs 0 --db x"), 2);
}

}  // namespace
}  // namespace gran::sweep
