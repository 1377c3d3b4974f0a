#include "analysis/run_pipeline.h"

#include <stdexcept>

namespace hic::analysis {

RunPipeline::RunPipeline(std::shared_ptr<const scenario::Scenario> scenario, RunPolicy policy)
    : scenario_(std::move(scenario)), checks_(check_design(*scenario_)) {
  if (policy.strict && !checks_.ok()) return;
  simulation_ = std::make_unique<sim::Simulation>(scenario_);
}

std::vector<std::string> RunPipeline::refusal_reasons() const {
  std::vector<std::string> out;
  if (!refused()) return out;
  for (const auto& a : checks_.axes) {
    if (!a.ok()) out.push_back(a.reason);
  }
  return out;
}

const std::vector<std::string>& RunPipeline::trace_columns() const {
  if (refused()) throw std::logic_error("RunPipeline: the run was refused (strict)");
  return simulation_->trace_columns();
}

sim::RunSummary RunPipeline::run(sim::TraceSink* sink, int every) {
  if (refused()) throw std::logic_error("RunPipeline: the run was refused (strict)");
  return simulation_->run(sink, every > 0 ? every : scenario_->output.every);
}

io::RunContext RunPipeline::context() const {
  return {scenario_->name, scenario_->file, "", true, checks_.summary()};
}

}  // namespace hic::analysis
