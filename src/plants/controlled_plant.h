#pragma once
// The plant as the controller sees it: sensors read at the sample instants, and the inner
// loop of eq. (3) that turns the outer loop's task-space acceleration a into the actuation
// held until the next sample.
#include <string>
#include <utility>
#include <vector>

#include "plants/joint_actuated.h"
#include "plants/joint_friction.h"
#include "plants/joint_stops.h"
#include "plants/linear_dynamics.h"
#include "plants/plant.h"

namespace hic::plants {

// Task-space measurements at one instant, per axis (sizes fixed at set-up).
struct Sensors {
  std::vector<double> x;  // m, wrist (port) position
  std::vector<double> v;  // m/s
  std::vector<double> F;  // N, force the manipulator exerts on the environment (wrist sensor)
};

class ControlledPlant : public Plant {
 public:
  virtual int axes() const = 0;
  virtual void initial_state(double* y) const = 0;
  // Sensors at time t for state y, under the actuation held now.
  virtual void measure(double t, const double* y, Sensors& out) const = 0;
  // Inner loop (eq. 3): from the outer loop's a (m/s^2 per axis) and the measurements, the
  // actuation to hold until the next sample.
  virtual void actuate(double t, const double* y, const double* a, const Sensors& measured) = 0;
  // After actuate: the held actuation jumped at t, and a mode that depends on it (a joint held
  // by its friction) may change. True when it did (the integrator restarts at t).
  virtual bool on_actuation(double /*t*/, const double* /*y*/) { return false; }
  // Plant-specific trace columns after the per-axis ones (names with units in docs/).
  virtual std::vector<std::string> extra_columns() const { return {}; }
  virtual void extra_values(double /*t*/, const double* /*y*/, double* /*out*/) const {}
  // Values of the plant's own guard names after the per-axis ones (scenario::measured_symbols:
  // q1, q2 for the arm), in that order.
  virtual void extra_symbols(const double* /*y*/, double* /*out*/) const {}
  // The plant's joint-space interface for joint-space controllers; null when it has none.
  virtual JointActuated* joint_actuated() { return nullptr; }
  // The plant's linear form when it is LTI between samples (exact ZOH stepping); else null.
  virtual const LinearDynamics* linear_dynamics() const { return nullptr; }
  // Times at which a source is discontinuous: the integrator must stop there.
  virtual std::vector<double> breakpoints() const { return {}; }
  // A short description of the current contact mode ("" for plants without one).
  virtual std::string mode_name() const { return {}; }
  // The joint stops that changed state at the last on_roots (none for plants without stops).
  virtual std::vector<StopEvent> stop_events() const { return {}; }
  // The joints whose friction state changed at the last on_roots or on_actuation.
  virtual std::vector<FrictionEvent> friction_events() const { return {}; }
  // Plant quantities for the summary at the end of the run (e.g. final peg depth, m).
  virtual std::vector<std::pair<std::string, double>> final_values(const double* /*y*/) const {
    return {};
  }
  // Health warnings counted during the run (e.g. samples with the torque limit active).
  virtual std::vector<std::string> warnings() const { return {}; }
  // Largest state magnitude considered sane; beyond it the run is reported as diverged.
  virtual double divergence_bound() const { return 1e6; }
};

}  // namespace hic::plants
