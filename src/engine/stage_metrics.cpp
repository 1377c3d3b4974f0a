#include "engine/stage_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hic::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Tracked {
  double y, ym;
};

Tracked tracked(const AxisSample& s, StepQuantity q) {
  switch (q) {
    case StepQuantity::Position: return {s.x, s.xm};
    case StepQuantity::Velocity: return {s.v, s.vm};
    case StepQuantity::Force: return {s.F, s.Fm};
  }
  return {kNaN, kNaN};
}

StepQuantity step_quantity(const std::vector<AxisSample>& visit) {
  if (visit.back().mode == ControlMode::Force) return StepQuantity::Force;
  return visit.back().vm != 0.0 ? StepQuantity::Velocity : StepQuantity::Position;
}

// Tracking error, step, overshoot and settling of one axis over one visit (header).
AxisStageMetrics axis_metrics(const std::vector<double>& t, const std::vector<AxisSample>& s) {
  AxisStageMetrics m;
  m.mode = s.front().mode;
  const bool position = m.mode == ControlMode::Position;
  double sum2 = 0.0, max_error = 0.0;
  for (const AxisSample& a : s) {
    const double e = position ? a.x - a.xm : a.F - a.Fm;
    sum2 += e * e;
    max_error = std::max(max_error, std::abs(e));
    m.peak_force = std::max(m.peak_force, std::abs(a.F));
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(s.size()));
  m.rms_position_error = position ? rms : kNaN;
  m.max_position_error = position ? max_error : kNaN;
  m.rms_force_error = position ? kNaN : rms;
  m.max_force_error = position ? kNaN : max_error;

  m.quantity = step_quantity(s);
  m.step = m.overshoot = m.overshoot_percent = m.settling_time = kNaN;
  const double ym_entry = tracked(s.front(), m.quantity).ym;
  std::size_t start = 0;
  while (start + 1 < s.size() && tracked(s[start], m.quantity).ym == ym_entry) ++start;
  if (tracked(s[start], m.quantity).ym == ym_entry) start = 0;  // the command never changed
  m.step_time = t[start];
  const double y0 = tracked(s[start], m.quantity).y, y_end = tracked(s.back(), m.quantity).ym;
  const double step = y_end - y0;
  if (!std::isfinite(step)) return m;
  // No step (the axis entered at its command): overshoot and settling have no meaning.
  if (!(std::abs(step) > kMinimumStep * std::max(std::abs(y0), std::abs(y_end)))) return m;
  m.step = step;
  const double direction = step > 0.0 ? 1.0 : -1.0;
  const double band = kSettlingBand * std::abs(step);
  double peak = 0.0;
  std::size_t last_outside = s.size();  // none
  for (std::size_t k = start; k < s.size(); ++k) {
    const Tracked p = tracked(s[k], m.quantity);
    peak = std::max(peak, direction * (p.y - y_end));
    if (!(std::abs(p.y - p.ym) <= band)) last_outside = k;
  }
  m.overshoot = peak;
  m.overshoot_percent = 100.0 * peak / std::abs(step);
  if (last_outside == s.size() - 1) return m;  // the last sample is outside: not settled
  m.settling_time = last_outside == s.size() ? 0.0 : t[last_outside] - t[start];
  return m;
}

}  // namespace

const char* to_string(StepQuantity q) {
  switch (q) {
    case StepQuantity::Position: return "x";
    case StepQuantity::Velocity: return "v";
    case StepQuantity::Force: return "F";
  }
  return "?";
}

StageMetricsAccumulator::StageMetricsAccumulator(int axes)
    : axes_(axes), samples_(static_cast<std::size_t>(axes)) {}

void StageMetricsAccumulator::sample(double t, std::size_t visit, std::string_view stage,
                                     const AxisSample* axes) {
  if (open_ && visit != visit_) close_visit();
  if (!open_) {
    open_ = true;
    visit_ = visit;
    current_ = StageMetrics{std::string(stage), t, t, 0, {}};
  }
  current_.left = t;
  ++current_.samples;
  times_.push_back(t);
  for (int i = 0; i < axes_; ++i) samples_[static_cast<std::size_t>(i)].push_back(axes[i]);
}

void StageMetricsAccumulator::close_visit() {
  for (auto& s : samples_) {
    current_.axes.push_back(axis_metrics(times_, s));
    s.clear();
  }
  times_.clear();
  done_.push_back(std::move(current_));
  current_ = {};
  open_ = false;
}

std::vector<StageMetrics> StageMetricsAccumulator::results() const {
  StageMetricsAccumulator copy = *this;
  if (copy.open_) copy.close_visit();
  return copy.done_;
}

}  // namespace hic::sim
