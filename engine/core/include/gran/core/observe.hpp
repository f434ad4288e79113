// SPDX-License-Identifier: MIT
// Observing a running simulation on a schedule: the one loop that the CLI runner, the study's Recorder and
// the GUI's simulation worker share (docs/ARCHITECTURE.md, "Observing a run"). In the manner of HOOMD-blue's
// Analyzer with its Trigger folded in: each Sampler says at which step it next wants to look, stepObserved()
// steps exactly to the nearest such step (one Simulation::step call per stretch) and calls every sampler
// that asked for it. Samplers only read the simulation; the split into stretches does not change any result
// (the step is bit-identical for any batch size, tests/engine/golden_hash_test.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "gran/core/profiles.hpp"
#include "gran/core/simulation.hpp"

namespace gran {

/// One row of the energy time series (energy.csv, the GUI's energy plot, the study's criteria).
struct EnergySample {
  std::int64_t step;
  double time, translational, rotational, potential, elastic, dissipated;  ///< [s], [J]
  int clusters, largestCluster;
  double clusterFraction;
  double meanVx;  ///< number mean of v_x over the mobile disks [m/s] (negative: down-slope)
  double px, pz;  ///< total momentum sum m v of the mobile disks [kg m/s], along x and z
};

/// The energies and the cluster summary of the current state, as one row.
EnergySample energySample(const Simulation& sim);

/// Something that looks at the simulation at steps of its own choosing.
class Sampler {
public:
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  virtual ~Sampler() = default;
  /// The first step after `step` (strictly greater) at which this sampler wants to observe, or kNever.
  /// A function of `step` and the sampler's own settings only: the loop asks once per stretch and then
  /// calls observe() on the samplers whose answer was the step reached.
  virtual std::int64_t nextStep(std::int64_t step) const = 0;
  /// Reads the simulation at a step that nextStep() asked for (or whenever the owner calls it directly,
  /// e.g. for the state before the first step).
  virtual void observe(const Simulation& sim) = 0;
  /// Whether `step` is one of the steps this sampler asks for.
  bool dueAt(std::int64_t step) const {
    return step > std::numeric_limits<std::int64_t>::min() && nextStep(step - 1) == step;
  }
};

/// The smallest multiple of `every` (> 0) that is greater than `step` (>= 0).
inline std::int64_t nextMultiple(std::int64_t step, std::int64_t every) { return (step / every + 1) * every; }

/// Steps `sim` up to `untilStep` (no step when it is already there), observing on the samplers' schedule.
/// The state it starts from is not observed: call observe() for that yourself if wanted. After each
/// stretch (and its observations) `keepGoing`, if given, is called; false stops the loop there (a GUI's
/// frame budget, a progress report, a cancel button). A blow-up ends the loop: the result carries
/// ok = false, the guard's message, and the simulation has been rolled back (Simulation::step). stepsDone
/// counts every step taken, those of a failed stretch included.
StepResult stepObserved(Simulation& sim, std::int64_t untilStep, std::span<Sampler* const> samplers,
                        const std::function<bool()>& keepGoing = {});

/// The energy series: a row every `every` steps (multiples of it), and at `lastStep` if that is not one.
class EnergySampler : public Sampler {
public:
  explicit EnergySampler(std::int64_t every, std::int64_t lastStep = kNever);
  std::int64_t nextStep(std::int64_t step) const override;
  void observe(const Simulation& sim) override { m_rows.push_back(energySample(sim)); }
  const std::vector<EnergySample>& rows() const { return m_rows; }
  std::vector<EnergySample>& rows() { return m_rows; }

private:
  std::int64_t m_every, m_last;
  std::vector<EnergySample> m_rows;
};

/// A height profile averaged over the steps begin, begin + every, ... <= end (physics.md §1.7).
class ProfileWindowSampler : public Sampler {
public:
  ProfileWindowSampler(std::int64_t begin, std::int64_t end, std::int64_t every, double binWidth);
  std::int64_t nextStep(std::int64_t step) const override;
  void observe(const Simulation& sim) override { m_acc.add(sim); }
  std::int64_t begin() const { return m_begin; }
  std::int64_t end() const { return m_end; }
  const ProfileAccumulator& accumulator() const { return m_acc; }

private:
  std::int64_t m_begin, m_end, m_every;
  ProfileAccumulator m_acc;
};

}  // namespace gran
