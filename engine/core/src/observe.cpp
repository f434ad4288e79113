// SPDX-License-Identifier: MIT
// The observation loop and its standard samplers (observe.hpp).
#include "gran/core/observe.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gran {

EnergySample energySample(const Simulation& sim) {
  const Energies e = sim.energies();
  const ClusterSummary& cl = sim.clusters();
  return {sim.stepCount(), sim.time(), e.translational, e.rotational, e.potential, e.elastic, e.dissipated,
          cl.count,        cl.largest, cl.fraction,     e.meanVx,     e.px,        e.pz};
}

StepResult stepObserved(Simulation& sim, std::int64_t untilStep, std::span<Sampler* const> samplers,
                        const std::function<bool()>& keepGoing) {
  StepResult out;
  std::vector<std::int64_t> due(samplers.size());
  while (sim.stepCount() < untilStep) {
    const std::int64_t s = sim.stepCount();
    std::int64_t next = untilStep;
    for (std::size_t i = 0; i < samplers.size(); ++i) {
      due[i] = samplers[i]->nextStep(s);
      // A sampler that asks for the present or the past would stall the loop.
      if (due[i] <= s)
        throw std::logic_error("Sampler::nextStep(" + std::to_string(s) + ") returned " + std::to_string(due[i]) +
                               ": it must be a later step");
      next = std::min(next, due[i]);
    }
    const StepResult r = sim.step(next - s);
    out.stepsDone += r.stepsDone;
    if (!r.ok) {
      out.ok = false;
      out.message = r.message;
      return out;
    }
    for (std::size_t i = 0; i < samplers.size(); ++i)
      if (due[i] == next) samplers[i]->observe(sim);
    if (keepGoing && !keepGoing()) break;
  }
  return out;
}

EnergySampler::EnergySampler(std::int64_t every, std::int64_t lastStep) : m_every(every), m_last(lastStep) {
  if (every < 1) throw std::invalid_argument("EnergySampler: every = " + std::to_string(every) + " must be >= 1");
}

std::int64_t EnergySampler::nextStep(std::int64_t step) const {
  const std::int64_t m = nextMultiple(step, m_every);
  return step < m_last ? std::min(m, m_last) : m;
}

ProfileWindowSampler::ProfileWindowSampler(std::int64_t begin, std::int64_t end, std::int64_t every, double binWidth)
    : m_begin(begin), m_end(end), m_every(every), m_acc(binWidth) {
  if (every < 1)
    throw std::invalid_argument("ProfileWindowSampler: every = " + std::to_string(every) + " must be >= 1");
}

std::int64_t ProfileWindowSampler::nextStep(std::int64_t step) const {
  if (step < m_begin) return m_begin <= m_end ? m_begin : kNever;
  const std::int64_t k = m_begin + ((step - m_begin) / m_every + 1) * m_every;
  return k <= m_end ? k : kNever;
}

}  // namespace gran
