#include "engine/stage_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hic::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct StepMeasures {
  double overshoot = kNaN, overshoot_percent = kNaN, settling_time = kNaN;
};

// Overshoot and settling time of one entry's controlled quantity (definitions in the header).
template <class Points>
StepMeasures step_measures(const Points& points, double entered) {
  StepMeasures out;
  if (points.empty()) return out;
  const double y0 = points.front().y, y_end = points.back().ym;
  if (!std::isfinite(y0) || !std::isfinite(y_end)) return out;
  const double step = y_end - y0;
  // No step (the axis entered at its command): overshoot and settling have no meaning.
  if (!(std::abs(step) > kMinimumStep * std::max(std::abs(y0), std::abs(y_end)))) return out;
  const double direction = step >= 0.0 ? 1.0 : -1.0;
  double peak = 0.0;
  for (const auto& p : points) peak = std::max(peak, direction * (p.y - y_end));
  out.overshoot = peak;
  out.overshoot_percent = 100.0 * peak / std::abs(step);
  const double band = kSettlingBand * std::abs(step);
  // Scan backwards for the last sample outside the band; the next one is where it settled.
  std::size_t settled = points.size();
  while (settled > 0 && std::abs(points[settled - 1].y - points[settled - 1].ym) <= band) --settled;
  if (settled == points.size()) return out;  // the last sample is outside: not settled
  out.settling_time = points[settled].t - entered;
  return out;
}

}  // namespace

StageMetricsAccumulator::StageMetricsAccumulator(int axes)
    : axes_(axes), runs_(static_cast<std::size_t>(axes)) {}

void StageMetricsAccumulator::sample(double t, std::size_t entry, std::string_view stage,
                                     const AxisSample* axes) {
  if (open_ && entry != entry_) close_entry();
  if (!open_) {
    open_ = true;
    entry_ = entry;
    current_ = StageMetrics{std::string(stage), t, t, 0, {}};
    for (int i = 0; i < axes_; ++i) {
      AxisRun& r = runs_[static_cast<std::size_t>(i)];
      r = AxisRun{};
      r.mode = axes[i].mode;
    }
  }
  current_.left = t;
  ++current_.samples;
  for (int i = 0; i < axes_; ++i) {
    const AxisSample& a = axes[i];
    AxisRun& r = runs_[static_cast<std::size_t>(i)];
    r.peak_force = std::max(r.peak_force, std::abs(a.F));
    if (r.mode == ControlMode::Position) {
      r.sum_position_error2 += (a.x - a.xm) * (a.x - a.xm);
      r.points.push_back({t, a.x, a.xm});
    } else {
      r.sum_force_error2 += (a.F - a.Fm) * (a.F - a.Fm);
      r.points.push_back({t, a.F, a.Fm});
    }
  }
}

void StageMetricsAccumulator::close_entry() {
  const auto n = static_cast<double>(current_.samples);
  for (auto& r : runs_) {
    AxisStageMetrics m;
    m.mode = r.mode;
    const bool position = r.mode == ControlMode::Position;
    m.rms_position_error = position ? std::sqrt(r.sum_position_error2 / n) : kNaN;
    m.rms_force_error = position ? kNaN : std::sqrt(r.sum_force_error2 / n);
    m.peak_force = r.peak_force;
    const StepMeasures s = step_measures(r.points, current_.entered);
    m.overshoot = s.overshoot;
    m.overshoot_percent = s.overshoot_percent;
    m.settling_time = s.settling_time;
    current_.axes.push_back(m);
    r.points.clear();
  }
  done_.push_back(std::move(current_));
  current_ = {};
  open_ = false;
}

std::vector<StageMetrics> StageMetricsAccumulator::results() const {
  StageMetricsAccumulator copy = *this;
  if (copy.open_) copy.close_entry();
  return copy.done_;
}

}  // namespace hic::sim
