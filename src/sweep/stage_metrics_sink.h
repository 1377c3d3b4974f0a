#pragma once
// Per-stage, per-axis figures of one run, computed from every trace row as it passes (nothing
// is stored per sample). Stands in for engine/stage_metrics.h until that lands: it sees the
// same rows any TraceSink sees and could be replaced by the engine's figures one for one.
//
// Over the samples of each stage visit (a stage entered twice accumulates both visits), per
// task axis i:
//   max_abs_F     max |F_i|                                             N
//   rms_x_error   sqrt(mean (x_i - xm_i)^2), position-mode axes         m
//   rms_F_error   sqrt(mean (F_i - Fm_i)^2), force-mode axes            N
//   F_overshoot   force-mode axes: the largest excursion of F_i past Fm_i in the direction
//                 F moved towards it from the stage's first sample, >= 0  N
//   F_settling    force-mode axes: time from stage entry to the last sample outside the band
//                 |F_i - Fm_i| <= max(relative |Fm_i|, absolute); NaN when the stage's last
//                 sample is outside it                                  s
#include <string>
#include <string_view>
#include <vector>

#include "engine/trace_sink.h"
#include "scenario/scenario.h"
#include "sweep/sweep_spec.h"

namespace hic::sweep {

struct AxisStageMetrics {
  double max_abs_F = 0.0;
  double rms_x_error = 0.0, rms_F_error = 0.0;
  double F_overshoot = 0.0, F_settling = 0.0;
  bool visited = false;
  bool force_mode = false;
};

class StageMetricsSink : public sim::TraceSink {
 public:
  StageMetricsSink(const scenario::Scenario& scenario, const std::vector<std::string>& columns,
                   const SettlingBand& band, sim::TraceSink* next = nullptr, int next_every = 1);
  void row(double t, std::string_view stage, const double* values) override;
  // Metrics[stage][axis], in the scenario's stage order; call after the run.
  std::vector<std::vector<AxisStageMetrics>> finish() const;

 private:
  struct Accumulator {
    double max_abs_F = 0.0, sum_x2 = 0.0, sum_F2 = 0.0;
    long count = 0;
    double entry_time = 0.0, last_outside = -1.0;
    double direction = 0.0;  // sign of Fm - F at the first sample
    double above = 0.0, below = 0.0;  // max of F - Fm and of Fm - F
    bool last_inside = true;
  };
  const scenario::Scenario* scenario_;
  SettlingBand band_;
  std::vector<int> x_, xm_, F_, Fm_;  // column of each axis
  std::vector<std::vector<Accumulator>> acc_;
  int current_ = -1;
  std::string current_name_;
  sim::TraceSink* next_;
  int next_every_;
  long rows_ = 0;
};

}  // namespace hic::sweep
