// SPDX-License-Identifier: MIT
// The simulation's internal state, structure of arrays (docs/ARCHITECTURE.md, "Data layout").
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cell_grid.hpp"
#include "thread_pool.hpp"
#include "gran/core/simulation.hpp"

namespace gran::detail {

/// Entry time of a pair that is within lambda R, for the cluster rule (physics.md §1.8).
struct PairTimer {
  std::uint64_t key;  ///< (i << 32) | j with i < j (mobile indices)
  double since;       ///< time the pair last came within lambda R [s]
};

/// Everything that evolves in time. A checkpoint stores exactly this (plus the parameters); the blow-up
/// guard keeps a copy of it from the last good check.
struct DynamicState {
  int n = 0;                                // mobile disks
  std::array<std::vector<double>, 6> X, Z;  // Nordsieck values y_k = dt^k/k! x^(k) (physics.md §3.1)
  std::array<std::vector<double>, 4> W;     // rotation: phi, w dt, w' dt^2/2, w'' dt^3/6
  std::vector<std::int64_t> wraps;          // periodic wraps of x, for unwrapped positions (checkpoint v2; v1: int32)
  std::vector<double> refX, refZ;           // positions when the neighbour list was built
  std::vector<PairTimer> timers;            // sorted by key
  std::vector<std::uint32_t> ids;           // user id (scenario or lattice index) of each disk (reorder.cpp)
  std::int64_t rebuilds = 0;                // neighbour rebuilds by step(), for the reordering schedule
  std::vector<double> fixX, fixZ, fixR;     // fixed disks (bed first, then the user's)
  int bedCount = 0;                         // leading fixed disks that form the generated bed
  double length = 0;                        // L [m]
  std::string bedNote;
  double roughness = 0;
  std::int64_t bedVersion = 0;
  std::int64_t step = 0, stepBase = 0;  // time = timeBase + (step - stepBase) dt
  double timeBase = 0;
  double dt = 0;
  double dissipated = 0;  // [J]
  std::int64_t lastClusterCheck = -1;
  double guardTime = 0, guardEnergy = 0;  // E_tr at the start of the current guard window
  // The energy balance's reference (physics.md §4 case 8): E_mech + W, E_pot, kinetic + elastic, W at the
  // start of the run or the last live change (which redefines E_mech); balanceSet = 0 until taken.
  double balanceRef = 0, balancePot = 0, balanceKin = 0, balanceW = 0;
  std::int64_t balanceSet = 0;
  std::mt19937_64 rng;  // bed rebuilds
  double time() const { return timeAt(step); }
  double timeAt(std::int64_t k) const { return timeBase + static_cast<double>(k - stepBase) * dt; }
};

/// A mobile disk's mass [kg] and inverse moment of inertia [1/(kg m^2)] (0: fixed_rotation).
struct Body {
  double mass, invInertia;
};

/// Per-particle constants (not evolving). radius, mass and invInertia are the disk's own (a checkpoint stores
/// them; scenario version 2 may give mass and inertia per disk); the rest is derived from them by
/// initConstants(). Arrays are in the state's disk order: whatever reorders the disks reorders these too.
struct Constants {
  std::vector<double> radius, mass, invMass, invInertia, meffBed;
  double gx = 0, gz = 0;   // gravity [m/s^2]
  double rMax = 0;         // largest mobile radius
  double Rs = 0;           // bed disk radius
  double uniformMeff = 0;  // m/2 when all mobile masses are equal, else 0
};

}  // namespace gran::detail

namespace gran {

struct Simulation::Impl {
  SimParams p;
  detail::DynamicState s;
  detail::DynamicState good;  // last state that passed the guard (the rollback point)
  detail::Constants c;
  std::vector<std::string> warnings;

  // derived, rebuilt on demand
  std::vector<std::uint32_t> bigFixed;     // fixed disks too large for the grid (checked against all)
  detail::PairRows nbMobile, nbFixed;      // neighbour rows: mobile-mobile (j > i), mobile-fixed
  detail::PairRows nbCluster;              // mobile pairs (j > i) within the cluster distance but not nbMobile
  detail::PairRows nbIncoming;             // per disk j: slots k of pairs (i < j, j), ascending i
  std::vector<std::uint32_t> mobileOwner;  // per slot of nbMobile: its row i
  std::vector<std::uint32_t> fixedOwner;   // per slot of nbFixed: its row i
  std::vector<std::uint32_t> incomingRow;  // per entry of nbIncoming: its row (the partner j)
  std::vector<int> chunkReach;             // per force-pass chunk: the last chunk holding a partner of its disks
  std::vector<char> chunkEarly;            // scratch of the threaded force pass (forces.cpp)
  // Per-block scratch of the force pass (forces.cpp): the slot values only a chunk's own phase 2 reads. Owned
  // here, one per block, rather than thread_local: freed with the simulation, never shared between two.
  struct SlotScratch {
    std::vector<double> mti, mdiss, bfx, bfz, bti, bdiss;
  };
  std::vector<SlotScratch> slotScratch;
  struct SlotArrays {  // per slot: phase 1 of the force pass (contact_slots.hpp); what only
                       // the owner's chunk reads is kept here only for threaded passes
    std::vector<double> fx, fz, ti, tj, diss;
  };
  SlotArrays slotM, slotF;  // mobile-mobile and mobile-fixed slots
  struct ForceSums {
    double maxXi = 0, diss = 0;
    int contacts = 0;
  };
  std::vector<ForceSums> chunkSums;  // per chunk of the force pass: sums reduced in chunk order
  bool listValid = false;
  detail::CellGrid grid;
  std::vector<double> allX, allZ;  // scratch for grid builds
  // The candidates of one piece of the grid in a rebuild (rebuildNeighbours), kRebuildPiecesPerThread
  // pieces per thread.
  struct RebuildPiece {
    detail::PairRows::Pairs mobile, fixed, cluster;
  };
  std::vector<RebuildPiece> rebuildPieces;
  static constexpr int kRebuildPiecesPerThread = 4;

  std::vector<double> vx, vz, om;  // velocities where forces are evaluated
  std::vector<double> fx, fz, tq;  // forces [N], torques [N m]
  double maxXi = 0;                // largest overlap of the last force pass [m]
  double dissPower = 0;            // dissipated power of the last force pass [W]
  int contacts = 0;
  ClusterSummary clusters;
  std::vector<std::vector<detail::PairTimer>> chunkTimers;  // per chunk: the new timers (updateClusters)
  std::vector<detail::PairTimer> timerScratch;              // scratch of updateClusters
  std::vector<std::array<double, 2>> energyHistory;         // (t, E_tr) samples for the guard
  detail::PoolHolder pool;                                  // worker threads when params.threads > 1
  // Step profile (StepProfile): `timing` is true only inside step() with profiling on, so a force pass run
  // from set-up or a live change is never counted.
  bool profiling = false, timing = false;
  StepProfile profile;
  std::chrono::steady_clock::time_point lapStart;
  void startLap() {
    if (timing) lapStart = std::chrono::steady_clock::now();
  }
  /// Adds the time since the last lap to `phase` and starts the next lap.
  void lap(double StepProfile::*phase) {
    if (!timing) return;
    const auto now = std::chrono::steady_clock::now();
    profile.*phase += std::chrono::duration<double>(now - lapStart).count();
    lapStart = now;
  }
  // External forces (Simulation::setExternalForce), added after gravity in phase 2 of the force pass. Kept
  // by stable id; `index` is resolved from it (indexOfId) at the start of every force pass.
  struct ExternalForce {
    std::int64_t id = 0;
    int index = 0;
    double fx = 0, fz = 0;
  };
  std::vector<ExternalForce> external;
  /// The array index of mobile disk `id` (its user id, DynamicState::ids), or -1. The inverse permutation is
  /// cached and checked on every use (the entry must map back to `id`), so it is rebuilt only after the
  /// order changed (a reordering, a rollback, a restore).
  int indexOfId(std::int64_t id) const {
    if (id < 0 || id >= s.n) return -1;
    const auto u = static_cast<std::size_t>(id);
    if (indexOfUser.size() != s.ids.size() || s.ids[indexOfUser[u]] != u) {
      indexOfUser.resize(s.ids.size());
      for (std::size_t i = 0; i < s.ids.size(); ++i) indexOfUser[s.ids[i]] = static_cast<std::uint32_t>(i);
    }
    return static_cast<int>(indexOfUser[u]);
  }
  mutable std::vector<std::uint32_t> indexOfUser;  // cache of indexOfId
  /// After a change of the fixed disks: neighbour rows, rollback point and energy balance start again.
  void fixedDisksChanged();
  mutable std::vector<FixedDisk> fixedCache;  // fixedDisks() view, refreshed when bedVersion changes
  mutable std::int64_t fixedCacheVersion = -1;

  // simulation.cpp
  /// The mass and inverse inertia of a disk of radius r by the scenario's rules (M at R scaled with area;
  /// the `inertia` rule).
  detail::Body ruleBody(double r) const;
  /// c.mass and c.invInertia of every disk by the rules (the lattice; checkpoints of version 1 and 2).
  void ruleBodies();
  /// The constants derived from c.radius, c.mass, c.invInertia and the parameters.
  void initConstants();
  void buildFixedFromBed(double roughness);
  void buildLattice();
  void buildExplicit();
  void allocate();
  void setGravity();
  void refreshVelocities();
  // reorder.cpp (issue 15): spatial order of the disks along a Morton curve, in large systems only.
  /// Below this many disks the order is never changed: the state fits the caches there, and small runs
  /// (the paper's 400 disks, the pinned reproduction) keep the bits of the engine before reordering.
  static constexpr int kMinReorderDisks = 16384;
  /// Every this many neighbour rebuilds of step() (the first included) the disks are reordered.
  static constexpr int kReorderEvery = 16;
  int reorderEvery = kReorderEvery;        // 0: never (tests change both)
  int reorderMinDisks = kMinReorderDisks;  // not part of the state: a restored run takes the defaults
  bool reorderDue() const;
  std::vector<std::uint32_t> mortonOrder() const;
  /// Renumbers the disks: new index k holds the disk that was at perm[k]; invalidates the rows.
  void applyPermutation(const std::vector<std::uint32_t>& perm);
  void permuteConstants(const std::vector<std::uint32_t>& perm);
  /// After a rollback: constants ordered as `currentIds` are reordered to match `targetIds`.
  void followOrderOf(const std::vector<std::uint32_t>& targetIds, const std::vector<std::uint32_t>& currentIds);
  void reorder();
  bool identityOrder() const;
  // neighbours.cpp
  void rebuildNeighbours(bool fromReference);
  bool needsRebuild() const;
  /// Disks in [b, e) that moved more than half the skin since the last build (part of needsRebuild).
  std::size_t movedIn(std::size_t b, std::size_t e) const;
  // forces.cpp
  /// Disks per chunk of the force pass; fixed, so every reduction has a fixed order.
  static constexpr int kForceChunk = 512;
  /// Below this many disks the step runs on one thread whatever params.threads says: a step there takes tens
  /// of microseconds, and the pool's hand-offs cost more than they save (BENCHMARKS.md: 0.83 x with 2 threads
  /// at 4,000 disks). Results do not depend on it.
  static constexpr int kMinParallelDisks = 8192;
  detail::ThreadPool* stepPool() { return s.n < kMinParallelDisks ? nullptr : pool.get(p.threads); }
  /// Forces and torques of the current state. `tail`, if given, is called for each chunk's disk range
  /// [b, e) as soon as that chunk's forces are complete, on the thread that computed them: the step fuses
  /// its corrector into the force pass this way (one pass over memory, one synchronisation fewer).
  void computeForces(const std::function<void(std::size_t, std::size_t)>* tail = nullptr);
  // clusters.cpp
  void updateClusters(bool force);
  /// Whether updateClusters(false) at step k would check the pairs (it reads the positions then).
  bool clusterCheckDue(std::int64_t k) const;
  void recomputeClusterSummary();
  // stability.cpp
  Stability stability() const;
  // guard
  bool guardCheck(std::string& why);
  /// Energies of the current state (Simulation::energies).
  Energies energies() const;
  /// Takes the energy balance's reference from the current state (start of a run, after a live change).
  void resetBalance();
  /// Whether guardCheck at time t would test the energy (it reads the velocities then).
  bool guardCheckDue(double t) const { return t - s.guardTime >= p.guard.energyJumpWindow / 8.0; }
  void resolveOverlaps(double allowed);
  // state_checks.cpp
  struct Overlap {
    double ratio = 0;    ///< deepest xi / R_S of the current positions [-]
    int i = -1, j = -1;  ///< the pair: mobile i, and mobile or fixed j
    bool jFixed = false;
    bool coincident = false;  ///< centres (numerically) on top of each other: the contact normal is 0/0
    bool jWall = false;       ///< j is a wall (params().walls[j])
  };
  /// The deepest overlap of the current positions, exact (its own grid, no skin, no neighbour rows).
  Overlap deepestOverlap() const;
  std::string overlapMessage(const Overlap& o, const std::string& mobileName, const std::string& fixedName) const;
  /// Throws ValidationError naming the first field of a restored state that is not finite, out of range or
  /// inconsistent with the header (issue 11, class 2).
  void validateRestored() const;
  /// A new scenario's explicit particles: refuses coincident or too deep overlaps, warns about disks outside.
  void checkExplicitParticles();
  /// Adds the scenario's obstacles (params().obstacles) to the fixed disks and lifts what they overlap.
  void placeObstacles();
};

/// "dt = ... s is above the stability estimate dt_max = ..." (the constructor's and the checkpoint's refusal).
std::string unstableDtMessage(const Stability& st, const SimParams& p, double dt);

}  // namespace gran
