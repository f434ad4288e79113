// SPDX-License-Identifier: MIT
// The simulation: a periodic chute of disks over a bed of fixed disks (physics.md §1).
// Not thread-safe: one thread owns a Simulation (the CLI's main thread, or the GUI's simulation thread).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gran/core/params.hpp"

namespace gran {

/// Energies of the mobile disks [J] (physics.md §1.7, §4.7).
struct Energies {
  double translational = 0;  ///< sum 1/2 m |v|^2
  double rotational = 0;     ///< sum 1/2 I w^2
  double potential = 0;      ///< sum m g z cos(alpha) + m g x_unwrapped sin(alpha), z from the bed line
  double elastic = 0;        ///< sum over contacts 2/5 k_N xi^2.5
  double dissipated = 0;     ///< work done by the dashpots and shear forces since the start (>= 0)
  double px = 0, pz = 0;     ///< total momentum sum m v of the mobile disks [kg m/s]
  double meanVx = 0;         ///< number mean of v_x over the mobile disks [m/s]
};

/// The time-step stability estimate (physics.md §2.4, §2.5).
struct Stability {
  double lambdaNow = 0;      ///< largest damping rate of the current contacts [1/s]
  double omegaNow = 0;       ///< largest stiffness frequency of the current contacts [rad/s]
  double lambdaPacking = 0;  ///< a-priori rate of a dense hexagonal pile (6 contacts) [1/s]
  double dtMaxNow = 0;       ///< largest stable dt for the current contacts [s] (inf when there are none)
  double dtMaxPacking = 0;   ///< largest stable dt for a dense pile [s]
  double dtMax = 0;          ///< min of the two: the estimate shown to users [s]
  double ratio = 0;          ///< dt / dtMax [-]; above 1 the run is expected to blow up
};

/// Result of Simulation::step().
struct StepResult {
  bool ok = true;  ///< false: a blow-up was detected and the state rolled back
  std::int64_t stepsDone = 0;
  std::string message;  ///< why it stopped, the likely cause and a dt that would work
};

/// Where the step's time goes (Box2D's b2Profile): wall time [s] on the thread that calls step(), summed
/// over the steps since the last resetStepProfile(), while profiling is on. A parallel phase counts its wall
/// time, not the sum over threads. Phases that the step fuses are counted where they run (step.cpp).
struct StepProfile {
  std::int64_t steps = 0;  ///< steps timed
  double predict = 0;      ///< predictor and neighbour-list check (when not fused into the previous corrector)
  double neighbours = 0;   ///< neighbour-row rebuilds
  double pairs = 0;        ///< force pass phase 1, the vectorised slot loop (twice per step for P(EC)^2); on one
                           ///< thread timed chunk by chunk inside the sweep; with threads only the boundary
                           ///< chunks' (the rest of phase 1 runs inside the blocks' sweeps, counted in `correct`)
  double correct = 0;      ///< force pass phase 2: per-disk reduction fused with the corrector, the wrap and
                           ///< finite check, and the next step's predictor when fused
  double guard = 0;        ///< blow-up guard: overlap and energy-jump tests, rollback-point copies, rollbacks
  double clusters = 0;     ///< cluster checks (pair timers, union-find)
  double total() const { return predict + neighbours + pairs + correct + guard + clusters; }
};

/// Cluster ("block") analysis of the paper's rule (physics.md §1.8).
struct ClusterSummary {
  std::vector<int> clusterId;  ///< per mobile particle, in user order (as ParticleData): cluster index, or -1
  int count = 0;               ///< number of clusters (components of >= minClusterSize)
  int largest = 0;             ///< size of the largest cluster [particles]
  double fraction = 0;         ///< fraction of particles in clusters [-]
  std::int64_t bondedPairs = 0;
};

/// A copy of the particle state for drawing and output, in user order: entry u is the disk with user id u
/// (its index in the scenario's particles or the lattice). Large systems keep their disks in another order
/// internally (a space-filling curve, docs/ARCHITECTURE.md "Spatial order"); no caller ever sees that order.
struct ParticleData {
  std::vector<double> x, z, vx, vz, omega, phi, radius;  ///< [m], [m/s], [rad/s], [rad], [m]
  std::vector<double> mass;                              ///< [kg]
  std::vector<double> inertia;                           ///< moment of inertia [kg m^2]; +inf: fixed_rotation
  std::vector<std::int64_t> id;                          ///< the user id: id[u] = u, stable for the whole run
};

/// A fixed disk: the bed, or an obstacle of the user's.
struct FixedDisk {
  double x = 0, z = 0, radius = 0;  ///< [m]
};

/// One mobile disk's current state (Simulation::disk).
struct DiskState {
  double x = 0, z = 0, vx = 0, vz = 0, omega = 0;  ///< [m], [m/s], [rad/s]
  double radius = 0, mass = 0;                     ///< [m], [kg]
};

class Simulation {
public:
  /// Builds the bed and the initial state. Throws ValidationError on bad parameters.
  explicit Simulation(const SimParams& params);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&);
  Simulation& operator=(const Simulation&);

  /// Advances up to n steps. Stops early, rolls back to the last good state and returns ok=false
  /// on a blow-up (non-finite values, overlap beyond guard.maxOverlap R_S, an energy jump).
  StepResult step(std::int64_t n = 1);

  // --- live changes, applied between steps ---
  /// Turns gravity (the chute is not tilted, gravity is). [rad]
  void setAngle(double alphaRad);
  /// Rebuilds the bed with roughness r in [0,1]; mobile disks overlapping the new bed are lifted (no new contact
  /// deeper than the state's deepest, as in addFixedDisk).
  void setRoughness(double r);
  /// Changes dt [s], rescaling the Gear derivatives. Throws ValidationError if above the limit
  /// and allowUnstable is false.
  void setTimeStep(double dt, bool allowUnstable = false);
  /// Replaces contact, cluster, guard and profile parameters (not N, R, seed or bed).
  void setLiveParams(const ContactParams& c, const ClusterParams& cl, const GuardParams& g, const ProfileParams& p);
  void setScheme(Scheme s);
  /// Threads for the step, 1..256. Results are bit-identical for every count (forces.cpp).
  void setThreads(int threads);

  // --- interaction (the GUI's mouse: a spring drag, obstacles placed and removed), between steps ---
  // Mobile disks are named by their stable id (ParticleData::id), never by their place in the arrays, which
  // may change. Obstacles are part of the scenario: addFixedDisk and removeFixedDiskAt update
  // params().obstacles, so a scenario written from params() and a new run built from it have them (and a
  // checkpoint keeps them as fixed disks). External forces are not: the caller's, renewed between step batches,
  // never in a checkpoint.
  /// Adds the constant force (fx, fz) [N] to mobile disk `id` in every step's force pass until it is
  /// replaced; (0, 0) removes it. While any external force acts, the guard's energy balance (physics.md §4
  /// case 8) is not tested: the force does work the balance does not count. Throws ValidationError for an
  /// unknown id or a non-finite force.
  void setExternalForce(std::int64_t id, double fx, double fz);
  void clearExternalForces();
  /// Mobile disk `id`'s current state. Throws ValidationError for an unknown id.
  DiskState disk(std::int64_t id) const;
  /// Adds a fixed disk (an obstacle) at (x, z) of radius r in [0.01 R, 100 R]; x is wrapped into [0, L). Mobile
  /// disks it overlaps are lifted (no new contact deeper than the state's deepest); the neighbour rows are
  /// rebuilt and bedVersion() changes; params().obstacles gains it. Throws ValidationError for bad values.
  void addFixedDisk(double x, double z, double radius);
  /// Removes the obstacle (a fixed disk that is not part of the bed) whose disk contains (x, z); the
  /// contacts with it end (the shear force has no memory, physics.md §1.3: no spring to drop). Returns false,
  /// changing nothing, when no obstacle contains the point. Its entry in params().obstacles goes too.
  bool removeFixedDiskAt(double x, double z);
  int bedDiskCount() const;  ///< fixedDisks()[0, bedDiskCount()) is the bed; the rest are obstacles

  // --- step profile (off by default; when on, a few clock reads per step, never per disk) ---
  void setStepProfiling(bool on);
  bool stepProfiling() const;
  StepProfile stepProfile() const;  ///< sums since the last reset (or since profiling was first turned on)
  void resetStepProfile();

  // --- state ---
  const SimParams& params() const;
  std::int64_t stepCount() const;
  double time() const;    ///< [s]
  double length() const;  ///< fitted chute length L [m]
  int mobileCount() const;
  const std::vector<FixedDisk>& fixedDisks() const;
  /// Whether every mobile disk has the mass and inertia of the scenario's rules (M at R scaled with area, the
  /// `inertia` rule): false when a scenario (version 2) gave a disk its own mass, inertia or fixed_rotation.
  bool bodiesByRule() const;
  std::int64_t bedVersion() const;  ///< bumped whenever the fixed disks change
  Energies energies() const;
  Stability stability() const;
  const ClusterSummary& clusters() const;  ///< as of the last cluster check
  ParticleData particles() const;
  void particles(ParticleData& out) const;  ///< reuse out's storage
  double maxOverlapRatio() const;           ///< largest xi / R_S of the last force evaluation [-]
  std::uint64_t stateHash() const;          ///< FNV-1a over the complete dynamic state
  /// Warnings about the run's set-up (e.g. dt above the stability estimate by explicit override, or a
  /// bed whose length could not be fitted into the paper's window). Empty when there are none.
  const std::vector<std::string>& warnings() const;
  std::string bedNote() const;  ///< how the chute length was fitted (physics.md §1.2)
  int contactCount() const;     ///< contacts (xi > 0) in the last force evaluation

  // --- checkpoints (bit-for-bit continuation) ---
  /// Complete state as bytes: parameters, all Gear values, pair timers, neighbour reference, counters.
  std::vector<unsigned char> serialize() const;
  /// Inverse of serialize(). Throws std::runtime_error with a clear message on a bad buffer.
  static Simulation deserialize(const std::vector<unsigned char>& bytes);

  struct Impl;
  const Impl& impl() const { return *m_impl; }
  Impl& impl() { return *m_impl; }

private:
  explicit Simulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

/// Stable dt for a scheme and a linear mode x'' = -lambda x' - omega^2 x (spectral radius <= 1).
/// Found from the scheme's own amplification matrix (the integrator code applied to a linear force).
double stableTimeStep(Scheme s, double lambda, double omega);
/// Largest lambda*dt for a pure dashpot x'' = -lambda x' (physics.md §2.4: 0.163 for Gear6).
double dampingStabilityLimit(Scheme s);

}  // namespace gran
