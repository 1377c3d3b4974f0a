#include "sweep/stage_metrics_sink.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hic::sweep {

namespace {

int column_of(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

}  // namespace

StageMetricsSink::StageMetricsSink(const scenario::Scenario& scenario,
                                   const std::vector<std::string>& columns,
                                   const SettlingBand& band, sim::TraceSink* next, int next_every)
    : scenario_(&scenario), band_(band), next_(next), next_every_(next_every) {
  const int axes = scenario.axes();
  for (int i = 1; i <= axes; ++i) {
    const std::string n = std::to_string(i);
    x_.push_back(column_of(columns, "x" + n));
    xm_.push_back(column_of(columns, "xm" + n));
    F_.push_back(column_of(columns, "F" + n));
    Fm_.push_back(column_of(columns, "Fm" + n));
  }
  acc_.assign(scenario.stages.size(), std::vector<Accumulator>(static_cast<std::size_t>(axes)));
}

void StageMetricsSink::row(double t, std::string_view stage, const double* values) {
  if (next_ != nullptr && rows_++ % next_every_ == 0) next_->row(t, stage, values);
  const bool entered = current_ < 0 || stage != current_name_;
  if (entered) {
    current_ = -1;
    current_name_ = std::string(stage);
    for (std::size_t k = 0; k < scenario_->stages.size(); ++k)
      if (scenario_->stages[k].name == stage) current_ = static_cast<int>(k);
    if (current_ < 0) return;
  }
  if (current_ < 0) return;
  const auto& modes = scenario_->stages[static_cast<std::size_t>(current_)].axes;
  auto& accs = acc_[static_cast<std::size_t>(current_)];
  for (std::size_t i = 0; i < accs.size(); ++i) {
    Accumulator& a = accs[i];
    const double F = F_[i] >= 0 ? values[F_[i]] : 0.0;
    const double Fm = Fm_[i] >= 0 ? values[Fm_[i]] : std::numeric_limits<double>::quiet_NaN();
    if (a.count == 0 || entered) {
      if (a.count == 0) a.entry_time = t;
      a.direction = (Fm - F) >= 0 ? 1.0 : -1.0;
    }
    ++a.count;
    a.max_abs_F = std::max(a.max_abs_F, std::abs(F));
    if (x_[i] >= 0 && xm_[i] >= 0) {
      const double e = values[x_[i]] - values[xm_[i]];
      a.sum_x2 += e * e;
    }
    const bool force = i < modes.size() && modes[i].mode == ControlMode::Force;
    if (force && std::isfinite(Fm)) {
      const double e = F - Fm;
      a.sum_F2 += e * e;
      a.above = std::max(a.above, e);
      a.below = std::max(a.below, -e);
      const bool inside = std::abs(e) <= std::max(band_.relative * std::abs(Fm), band_.absolute);
      if (!inside) a.last_outside = t;
      a.last_inside = inside;
    }
  }
}

std::vector<std::vector<AxisStageMetrics>> StageMetricsSink::finish() const {
  std::vector<std::vector<AxisStageMetrics>> out(acc_.size());
  for (std::size_t s = 0; s < acc_.size(); ++s) {
    const auto& modes = scenario_->stages[s].axes;
    for (std::size_t i = 0; i < acc_[s].size(); ++i) {
      const Accumulator& a = acc_[s][i];
      AxisStageMetrics m;
      m.visited = a.count > 0;
      m.force_mode = i < modes.size() && modes[i].mode == ControlMode::Force;
      if (m.visited) {
        const double n = static_cast<double>(a.count);
        m.max_abs_F = a.max_abs_F;
        m.rms_x_error = std::sqrt(a.sum_x2 / n);
        m.rms_F_error = std::sqrt(a.sum_F2 / n);
        m.F_overshoot = a.direction > 0 ? a.above : a.below;
        m.F_settling = !a.last_inside ? std::numeric_limits<double>::quiet_NaN()
                       : a.last_outside < 0 ? 0.0
                                            : a.last_outside - a.entry_time;
      }
      out[s].push_back(m);
    }
  }
  return out;
}

}  // namespace hic::sweep
