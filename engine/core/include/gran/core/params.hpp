// SPDX-License-Identifier: MIT
// Every parameter of a run, with its unit. The model is physics.md §1; defaults are physics.md §1.5 and §2.5.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace gran {

/// Thrown by validate() and by the scenario reader. what() names the field and the allowed range.
class ValidationError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Integration scheme. Gear6 is the paper's (6 values for translation, 4 for rotation, one corrector pass).
enum class Scheme {
  Gear6,          ///< Gear predictor-corrector P-E-C, c0 = 3/16 (physics.md §3). The paper's scheme.
  Gear6PEC2,      ///< Same with two corrector passes P(EC)^2: stable to lambda*dt ~ 0.95. NOT the paper's scheme.
  VelocityVerlet  ///< Velocity Verlet as in LAMMPS fix nve/sphere (forces from half-step velocities).
};

/// Tangential contact velocity convention (physics.md §1.3).
enum class RotationConvention {
  Sum,          ///< v_t = (v_i - v_j).t - (r_i w_i + r_j w_j): kinematically correct (default).
  PaperLiteral  ///< v_t uses R (w_i - w_j) as printed in [P92]; for study only, does not conserve angular momentum.
};

/// Lever arm used both in v_t and in the torque (physics.md §1.3, "Energy consistency").
enum class LeverArm {
  Radius,       ///< r_i (default)
  ContactPoint  ///< r_i - xi/2 (as LAMMPS applies torque); makes total angular momentum exact
};

/// Moment of inertia rule (physics.md §1.4).
enum class Inertia {
  Disk,   ///< I = m r^2 / 2 (default)
  Sphere  ///< I = 2/5 m r^2
};

/// Effective mass for contacts with a fixed (bed) disk (physics.md §1.3, "M_eff").
enum class BedMassRule {
  Literal,  ///< M_eff = m_i / 2 for every contact, as printed in [P92] (default)
  Physical  ///< M_eff = m_i for contacts with a fixed disk
};

/// Contact law: Hertz + normal dashpot + Coulomb-capped viscous shear (physics.md §1.3).
struct ContactParams {
  double kN = 100.0;         ///< Hertz stiffness k_N [N/m^1.5], F = k_N xi^1.5
  double gammaN = 1000.0;    ///< normal damping rate gamma_N [1/s], F = -gamma_N M_eff v_n
  double gammaS = 300.0;     ///< shear damping rate gamma_S [1/s], F = -gamma_S M_eff v_t (capped)
  double mu = 0.5;           ///< Coulomb coefficient mu [-], |F_t| <= mu |F_N|
  bool clampNormal = false;  ///< if true F_N := max(F_N, 0) (no attraction at the end of a contact)
  /// Input alternative to gammaN: the restitution of a head-on flow-flow impact at restitutionSpeed, in (0, 1).
  /// NaN = not given (gammaN is the input). When given, gammaN is derived from it (gran/core/restitution.hpp).
  double restitution = std::numeric_limits<double>::quiet_NaN();
  double restitutionSpeed = 0;  ///< reference impact speed of `restitution` [m/s]; 0 = sqrt(g R)
  RotationConvention rotation = RotationConvention::Sum;
  LeverArm leverArm = LeverArm::Radius;
  BedMassRule bedMass = BedMassRule::Literal;
};

/// The bed of fixed disks (physics.md §1.2).
struct BedParams {
  bool enabled = true;        ///< false: no bed at all (tests; particles fall forever)
  double roughness = 0.0;     ///< r in [0, 1]: 0 smooth (touching disks), 1 the paper's rough interval
  double radiusRatio = 0.66;  ///< R_S / R [-]
  bool drawLength = false;    ///< false: L = smallest feasible length; true: L drawn uniformly in the feasible set
};

/// Initial state of the generated particles (physics.md §1.6).
struct InitParams {
  double spacing = 2.2;  ///< lattice spacing a [R]
  double jitter = 0.05;  ///< uniform jitter of each coordinate, +- [R]
};

/// The paper's cluster ("block") rule (physics.md §1.8).
struct ClusterParams {
  bool enabled = true;
  double lambda = 2.2;          ///< neighbourhood distance lambda [R]
  double persistence = 5.0;     ///< T_c [s] a pair must stay within lambda R (5000 paper steps of 1 ms)
  double checkInterval = 1e-3;  ///< how often pairs are checked [s] (bond-time error <= this); rounded to steps
  int minClusterSize = 2;       ///< smallest component counted as a cluster [particles]
};

/// Blow-up guard (physics.md §2.5 item 3).
struct GuardParams {
  double maxOverlap = 1.0;         ///< largest allowed overlap [fraction of R_S] (docs/STABILITY.md: 0.5 trips
                                   ///< on the physical overlaps of soft piles at R = 5)
  double energyJumpFactor = 10.0;  ///< E_tr may not grow by more than this factor ...
  double energyJumpWindow = 1.0;   ///< ... within this time [s]
  /// Energy balance (physics.md §4 case 8): E_mech + W_diss may drift from its value at the start of the run by
  /// at most this fraction of the energy turned over since (W_diss gained + |E_pot change| + kinetic) [-].
  /// A stable run stays near 1e-3; an integrator instability creates energy that the dashpots then dissipate.
  double energyBalance = 0.1;
};

/// Height profiles (physics.md §1.7).
struct ProfileParams {
  double binWidth = 0.5;         ///< bin width Delta h [R]
  double window = 1.0;           ///< averaging window [s] (the paper's profiles are snapshots: +-0.5 s default)
  double sampleInterval = 0.01;  ///< sampling interval inside the window [s]
};

/// One explicitly placed particle of a user's experiment.
struct ParticleInit {
  double x = 0, z = 0;    ///< position [m] (x along the bed, z normal to it)
  double vx = 0, vz = 0;  ///< velocity [m/s]
  double omega = 0;       ///< spin [rad/s], counter-clockwise positive
  double radius = 0;      ///< radius [m]; 0 means the scenario's R
  bool fixed = false;     ///< fixed disks never move (an obstacle, or a custom bed)
  // Scenario version 2 (mobile disks only):
  double mass = 0;             ///< mass [kg]; 0 = the scenario's rule (M at radius R, scaled with area)
  double inertia = 0;          ///< moment of inertia [kg m^2]; 0 = the scenario's `inertia` rule (physics.md §1.4)
  bool fixedRotation = false;  ///< the disk never spins: omega stays 0 (an infinite moment of inertia)
  /// Whether this particle uses a version-2 key (mass, inertia or fixed_rotation).
  bool hasBody() const { return mass != 0 || inertia != 0 || fixedRotation; }
};

/// A flat wall (scenario version 2): the line z = `z`, parallel to the periodic chute, solid on one side. A disk
/// touches it as it would a fixed disk of infinite radius (physics.md §1.3): overlap xi = r - (distance of
/// the centre from the line), normal (0, normal), lever arm as contact.lever_arm, M_eff by contact.bed_mass.
struct WallParams {
  double z = 0;    ///< height of the wall's surface [m] (h is measured from the bed-centre line z = 0)
  int normal = 1;  ///< +1: the flow is above the wall (a floor); -1: below it (a lid)
};

/// A fixed obstacle (scenario version 2): a fixed disk placed after the bed, with the lattice or with explicit
/// particles (the GUI's Shift+click obstacles, the pillars lesson). Mobile disks it overlaps when the run is
/// built are lifted clear of it, as Simulation::addFixedDisk does.
struct ObstacleParams {
  double x = 0, z = 0;  ///< centre [m] (x is wrapped into the chute)
  double radius = 0;    ///< [m]; 0 means the scenario's R
};

/// Everything that defines a run. validate() checks every field.
struct SimParams {
  // --- system ---
  int n = 400;                        ///< number of mobile disks [-] (ignored when `particles` is given)
  double radius = 20.0;               ///< particle radius R [m] (not given in [P92]; physics.md §2.1)
  double mass = 1.0;                  ///< particle mass M [kg] for radius R; other radii scale with area
  double gravity = 9.81;              ///< g [m/s^2], pointing toward the bed and down the slope
  double angle = 0.3490658503988659;  ///< chute inclination alpha [rad] (20 deg)
  double length = 0.0;                ///< requested chute length L0 [m]; 0 = 50 R N/400 (physics.md §1.1)
  Inertia inertia = Inertia::Disk;
  ContactParams contact;
  BedParams bed;
  InitParams init;
  // --- numerics ---
  Scheme scheme = Scheme::Gear6;
  double dt = 5e-5;              ///< time step [s]; the paper's 1e-3 is unstable (physics.md §2.4)
  bool allowUnstableDt = false;  ///< explicit override: accept dt above the stability estimate (warns)
  double skin = 0.1;             ///< neighbour-list skin [R]
  int threads = 1;               ///< worker threads for the force loop [-]
  // --- analysis ---
  ClusterParams cluster;
  GuardParams guard;
  ProfileParams profile;
  std::uint64_t seed = 1;                 ///< seeds the bed and the initial lattice
  std::vector<ParticleInit> particles;    ///< optional explicit initial particles (replaces the lattice)
  std::vector<WallParams> walls;          ///< flat walls (scenario version 2), in addition to the bed
  std::vector<ObstacleParams> obstacles;  ///< fixed obstacles (scenario version 2), after the bed

  /// Throws ValidationError naming the first bad field and its allowed range.
  void validate() const;
  /// The requested chute length L0 [m] with the default rule applied.
  double requestedLength() const;
  /// The scenario file version that holds these parameters: 2 with walls, obstacles or a particle's mass,
  /// inertia or fixed_rotation, else 1 (so files of version-1 scenarios stay byte-identical).
  int scenarioVersion() const;
};

const char* toString(Scheme s);
const char* toString(RotationConvention c);
const char* toString(LeverArm l);
const char* toString(Inertia i);
const char* toString(BedMassRule b);

}  // namespace gran
