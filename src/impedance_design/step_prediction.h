#pragma once
// The step response of the sampled closed loop (analysis/sampled_data.h), sample by sample,
// and the metrics of docs/metrics.md read off it: what a run of the design would measure at
// its controller samples, without integrating the plant. A force axis gets a step of F_m, a
// position axis a step of v_m (x_m the ramp that goes with it, as Fig. 5).
#include <optional>

#include "algebra/duality.h"
#include "analysis/sampled_data.h"

namespace hic::impedance_design {

struct StepPrediction {
  double final_error = 0.0;       // y - y_m at the last sample, per unit step
  double overshoot_percent = 0.0; // % of the step
  std::optional<double> settling_time;  // s after the step; none when not settled
  double peak_force = 0.0;        // N per unit step, max |F|
  double horizon = 0.0;           // s simulated
};

// `horizon_samples` samples from rest; the step is 1 (N or m/s).
StepPrediction predict_step(const analysis::SampledLoop& loop, ControlMode mode,
                            long horizon_samples);

// A horizon that covers the slowest input-output mode decaying to 1e-3 (from its spectral
// radius), within [200, 2 * 10^5] samples.
long step_horizon(double spectral_radius);

}  // namespace hic::impedance_design
