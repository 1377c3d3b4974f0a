#pragma once
// Per-stage metrics of a HIC run (docs/simulation.md, "Stage metrics"): fed once per controller
// sample with the measured and commanded values of every axis, it reports for each stage
// entry and axis the RMS tracking error of the controlled quantity, the peak |F|, the
// overshoot and the 2 % settling time after the entry. `hic-sim run` prints them; a sweep
// reuses the accumulator for its per-variant rows.
//
// Definitions, for one entry of one stage, axis i, controlled quantity y (x under position
// control, F under force control) with command y_m:
//  - rms_position_error = sqrt(mean (x - x_m)^2) over the entry's samples (position axes),
//    rms_force_error = sqrt(mean (F - F_m)^2) (force axes); NaN for the other mode.
//  - peak_force = max |F| over the entry's samples (either mode).
//  - the step: from y0 = y at the entry's first sample to y_end = y_m at its last sample;
//    there is no step when |y_end - y0| <= 1 % of max(|y0|, |y_end|) (the axis entered at its
//    command, e.g. a force stage that keeps the previous force), and the three measures below
//    are then NaN;
//    overshoot = max(0, max over the entry of sign(y_end - y0) (y - y_end)), in the unit of y;
//    overshoot_percent = 100 overshoot / |y_end - y0|.
//  - settling_time: the time after entry from which |y - y_m| <= 2 % of |y_end - y0| at every
//    later sample of the entry (0 when it always was); NaN when the last sample is outside
//    the band.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "algebra/duality.h"

namespace hic::sim {

// Band of the settling time, as a fraction of the step.
inline constexpr double kSettlingBand = 0.02;
// Smallest step, as a fraction of the larger of its ends, that counts as a step.
inline constexpr double kMinimumStep = 0.01;

struct AxisSample {
  ControlMode mode = ControlMode::Position;
  double x = 0.0, xm = 0.0;  // m, measured and commanded position (xm NaN under force)
  double F = 0.0, Fm = 0.0;  // N, measured and commanded force (Fm NaN under position)
};

struct AxisStageMetrics {
  ControlMode mode = ControlMode::Position;
  double rms_position_error = 0.0;  // m (NaN under force control)
  double rms_force_error = 0.0;     // N (NaN under position control)
  double peak_force = 0.0;          // N
  double overshoot = 0.0;           // m or N: the controlled quantity's unit
  double overshoot_percent = 0.0;   // % of the step
  double settling_time = 0.0;       // s after the stage entry (NaN: not settled)
};

struct StageMetrics {
  std::string stage;
  double entered = 0.0;  // s
  double left = 0.0;     // s, time of the entry's last sample
  long samples = 0;
  std::vector<AxisStageMetrics> axes;
};

class StageMetricsAccumulator {
 public:
  explicit StageMetricsAccumulator(int axes);

  // One controller sample at time t of stage entry `entry` (0 for the first entry, counting
  // every transition, so that a stage entered twice gives two results); `axes` holds one
  // AxisSample per axis. Times increase; a new `entry` value closes the previous entry.
  void sample(double t, std::size_t entry, std::string_view stage, const AxisSample* axes);

  // The metrics of every entry sampled so far, in order of entry.
  std::vector<StageMetrics> results() const;

 private:
  struct Point {
    double t, y, ym;
  };
  struct AxisRun {
    ControlMode mode = ControlMode::Position;
    double sum_position_error2 = 0.0, sum_force_error2 = 0.0, peak_force = 0.0;
    std::vector<Point> points;  // controlled quantity, for the step response measures
  };
  void close_entry();

  int axes_;
  bool open_ = false;
  std::size_t entry_ = 0;
  StageMetrics current_;
  std::vector<AxisRun> runs_;
  std::vector<StageMetrics> done_;
};

}  // namespace hic::sim
