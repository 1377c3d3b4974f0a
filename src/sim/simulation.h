#pragma once
// One run of a scenario: the continuous plant integrated by CVODE between the samples of
// the discrete-time controller, which reads the sensors at each sample instant and holds
// its output (zero-order hold) until the next. The sampling semantics are stated in
// docs/simulation.md. A Simulation is self-contained (its own symbol table, plant, solver),
// so several may run in parallel threads.
#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run_summary.h"
#include "sim/trace_sink.h"

namespace hic::sim {

class Simulation {
 public:
  // Builds plant, controller and stage machine; throws InputError for designs that cannot
  // be simulated (improper impedances, unrealisable Zm), naming the scenario's place.
  explicit Simulation(const scenario::Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Column names after `t` and `stage`, with units in docs/trace-format.md.
  std::vector<std::string> trace_columns() const;
  // Runs to the end (or to the first failure); rows go to `sink` (may be null) every
  // `every` samples, and always at the last sample.
  RunSummary run(TraceSink* sink, int every = 1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hic::sim
