#pragma once
// The one run pipeline (docs/engine.md, "The run pipeline") that `hic-sim run`, hicsim.run and
// every sweep variant go through, in this order: the design checks of check-duality
// (design_checks.h); with `strict`, a refusal when one failed (nothing is built or
// simulated); the simulation, built once the checks are done (it throws InputError for designs
// that cannot be simulated); the run and its summary (with the metrics of docs/metrics.md);
// the report context of io/run_report.h. Callers add only their own options and output
// (trace files, printing, Python arrays, sweep rows).
#include <memory>
#include <string>
#include <vector>

#include "analysis/design_checks.h"
#include "engine/run_summary.h"
#include "engine/simulation.h"
#include "engine/trace_sink.h"
#include "io/run_report.h"
#include "scenario/scenario.h"

namespace hic::analysis {

struct RunPolicy {
  bool strict = false;  // a failed design check refuses the run
};

class RunPipeline {
 public:
  explicit RunPipeline(std::shared_ptr<const scenario::Scenario> scenario, RunPolicy policy = {});

  const scenario::Scenario& scenario() const { return *scenario_; }
  const DesignCheckReport& checks() const { return checks_; }
  // Strict and a design check failed: there is no simulation and run() throws.
  bool refused() const { return !simulation_; }
  // One line per failed axis ("stage 'push', axis 1: ..."); empty unless refused().
  std::vector<std::string> refusal_reasons() const;
  const std::vector<std::string>& trace_columns() const;

  // Rows to `sink` (may be null) every `every` samples (0: the scenario's output.every).
  sim::RunSummary run(sim::TraceSink* sink, int every = 0);

  // What the report says besides the summary; the caller sets the trace's path and state.
  io::RunContext context() const;

 private:
  std::shared_ptr<const scenario::Scenario> scenario_;
  DesignCheckReport checks_;
  std::unique_ptr<sim::Simulation> simulation_;
};

}  // namespace hic::analysis
