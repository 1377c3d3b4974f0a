#include "engine/hic_controller.h"

namespace hic::engine {

HicController::HicController(plants::ControlledPlant& plant, engine::StageMachine& machine,
                             int delay_samples)
    : plant_(plant),
      machine_(machine),
      n_(plant.axes()),
      metrics_(n_),
      samples_(static_cast<std::size_t>(n_)) {
  if (delay_samples > 0) delay_.emplace(n_, delay_samples);
}

void HicController::control(double t, std::size_t visit, const double* y,
                            const plants::Sensors& sensors, engine::AxisCommandValues* commands,
                            double* a) {
  machine_.commands(t, commands);
  for (int i = 0; i < n_; ++i) {
    const engine::AxisCommandValues& c = commands[i];
    const control::AxisInputs in{sensors.x[i], sensors.v[i], sensors.F[i], c.xm, c.vm, c.am, c.Fm};
    a[i] = machine_.law(i).acceleration(in);
  }
  if (delay_) {
    const ActuationDelay::Inputs late = delay_->shift(a, sensors);
    plant_.actuate(t, y, late.a, *late.sensors);
  } else {
    plant_.actuate(t, y, a, sensors);
  }
  for (int i = 0; i < n_; ++i) {
    const engine::AxisCommandValues& c = commands[i];
    samples_[static_cast<std::size_t>(i)] = {machine_.mode(i), sensors.x[i], c.xm,  sensors.v[i],
                                             c.vm,             sensors.F[i], c.Fm};
  }
  metrics_.sample(t, visit, machine_.stage_name(), samples_.data());
}

void HicController::finish(const plants::Sensors& sensors, const engine::AxisCommandValues* commands,
                           engine::RunSummary& out) const {
  for (int i = 0; i < n_; ++i) {
    engine::AxisFinal f;
    f.mode = machine_.mode(i) == hic::ControlMode::Position ? "position" : "force";
    f.x = sensors.x[i];
    f.v = sensors.v[i];
    f.F = sensors.F[i];
    f.xm = commands[i].xm;
    f.vm = commands[i].vm;
    f.Fm = commands[i].Fm;
    f.velocity_error = f.v - f.vm;
    f.position_error = f.x - f.xm;
    f.force_error = f.F - f.Fm;
    out.axes.push_back(f);
  }
  // Not for an interrupted run: the visit cut short has no step end, so its step measures
  // would describe a response that had not finished (docs/metrics.md).
  if (out.outcome.status != engine::Outcome::Status::Interrupted) {
    out.stage_metrics = metrics_.results();
  }
}

}  // namespace hic::engine
