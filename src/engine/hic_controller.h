#pragma once
// Hybrid impedance control: in every stage each task axis runs its outer-loop law (eqs. 17,
// 23: position- or force-controlled, control/axis_law.h) on the commands of the stage, and
// the plant's inner loop (eq. 3) turns the task accelerations into its actuation. The stage
// metrics (docs/metrics.md) and the per-axis final values are this controller's summary.
#include <vector>

#include "engine/controller.h"
#include "engine/stage_metrics.h"

namespace hic::engine {

class HicController final : public Controller {
 public:
  HicController(sim::ControlledPlant& plant, sim::StageMachine& machine);

  void control(double t, std::size_t visit, const double* y, const sim::Sensors& sensors,
               sim::AxisCommandValues* commands, double* a) override;
  void finish(const sim::Sensors& sensors, const sim::AxisCommandValues* commands,
              sim::RunSummary& out) const override;

 private:
  sim::ControlledPlant& plant_;
  sim::StageMachine& machine_;
  int n_;
  sim::StageMetricsAccumulator metrics_;
  std::vector<sim::AxisSample> samples_;
};

}  // namespace hic::engine
