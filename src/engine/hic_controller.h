#pragma once
// Hybrid impedance control: in every stage each task axis runs its outer-loop law (eqs. 17,
// 23: position- or force-controlled, control/axis_law.h) on the commands of the stage, and
// the plant's inner loop (eq. 3) turns the task accelerations into its actuation. The stage
// metrics (docs/metrics.md) and the per-axis final values are this controller's summary.
// With a loop delay (actuation_delay.h) the inner loop acts on the inputs of d samples ago.
#include <optional>
#include <vector>

#include "engine/actuation_delay.h"
#include "engine/controller.h"
#include "engine/stage_metrics.h"

namespace hic::engine {

class HicController final : public Controller {
 public:
  HicController(plants::ControlledPlant& plant, engine::StageMachine& machine,
                int delay_samples = 0);

  void control(double t, std::size_t visit, const double* y, const plants::Sensors& sensors,
               engine::AxisCommandValues* commands, double* a) override;
  void finish(const plants::Sensors& sensors, const engine::AxisCommandValues* commands,
              engine::RunSummary& out) const override;

 private:
  plants::ControlledPlant& plant_;
  engine::StageMachine& machine_;
  int n_;
  engine::StageMetricsAccumulator metrics_;
  std::vector<engine::AxisSample> samples_;
  std::optional<ActuationDelay> delay_;
};

}  // namespace hic::engine
