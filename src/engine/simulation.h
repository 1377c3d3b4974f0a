#pragma once
// Runs of a scenario: the continuous plant advanced by an integrator (engine/integrator.h)
// between the samples of the discrete-time controller, which reads the sensors at each
// sample instant and holds its output (zero-order hold) until the next. The sampling
// semantics are stated in docs/simulation.md.
//
// The model (the scenario, shared and never modified) is kept apart from the per-run data
// (plant state, stage machine, controller filters, integrator): every run() builds its own
// from the model and starts from the initial state, so one Simulation can run many times,
// and Simulations built on one scenario run in parallel threads.
#include <memory>
#include <string>
#include <vector>

#include "engine/run_summary.h"
#include "engine/trace_sink.h"
#include "scenario/scenario.h"

namespace hic::sim {

class Simulation {
 public:
  // Builds (and so checks) plant, controller and stage machine; throws InputError for
  // designs that cannot be simulated (improper impedances, unrealisable Zm), naming the
  // scenario's place.
  explicit Simulation(std::shared_ptr<const scenario::Scenario> scenario);
  explicit Simulation(const scenario::Scenario& scenario);  // keeps a copy
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const scenario::Scenario& scenario() const { return *scenario_; }
  // Column names after `t` and `stage`, with units in docs/trace-format.md.
  const std::vector<std::string>& trace_columns() const { return columns_; }
  // Runs from the initial state to the end (or to the first failure); rows go to `sink`
  // (may be null) every `every` samples, and always at the last sample. Every failure is an
  // Outcome in the summary, never an exception.
  RunSummary run(TraceSink* sink, int every = 1);

  struct RunState;  // per-run data (simulation.cpp)

 private:
  std::shared_ptr<const scenario::Scenario> scenario_;
  std::vector<std::string> columns_;
  std::unique_ptr<RunState> fresh_;  // built by the constructor, used by the first run()
};

}  // namespace hic::sim
