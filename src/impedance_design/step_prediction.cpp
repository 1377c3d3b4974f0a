#include "impedance_design/step_prediction.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/stage_metrics.h"

namespace hic::impedance_design {

long step_horizon(double spectral_radius) {
  // At most 2 * 10^5 samples (200 s at 1 kHz): a design slower than that is "not settled", and
  // one near-marginal candidate of a grid costs milliseconds, not a second.
  constexpr long kMin = 200, kMax = 200'000;
  // The slowest mode down to 0.1 % of its start: far inside the 2 % band of the settling time.
  constexpr double kDecay = 1e-3;
  if (!(spectral_radius > 0.0)) return kMin;
  if (spectral_radius >= 1.0) return kMax;
  const double n = std::log(kDecay) / std::log(spectral_radius);
  return std::clamp(static_cast<long>(std::ceil(n)), kMin, kMax);
}

namespace {

// The nonzero entries of a matrix, row by row in column order (compressed rows). A product
// over them adds the same terms in the same order as the dense product, less the exact zeros:
// x + 0 * y == x for finite y, so the step response is bit for bit the dense one's. The loop
// is sparse where it is large: each delayed actuation (delay_samples, up to 50) adds a state
// whose row is a single 1, and the law's and plant's rows see a few states only.
struct SparseRows {
  std::vector<std::size_t> start{0};  // row r is [start[r], start[r + 1])
  std::vector<std::size_t> column;
  std::vector<double> value;
};

template <class Matrix>
SparseRows nonzero_rows(const Matrix& m) {
  SparseRows s;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (m(r, c) == 0.0) continue;
      s.column.push_back(static_cast<std::size_t>(c));
      s.value.push_back(m(r, c));
    }
    s.start.push_back(s.column.size());
  }
  return s;
}

double row_times(const SparseRows& s, std::size_t r, const std::vector<double>& x, double acc) {
  for (std::size_t i = s.start[r]; i < s.start[r + 1]; ++i) acc += s.value[i] * x[s.column[i]];
  return acc;
}

}  // namespace

StepPrediction predict_step(const analysis::SampledLoop& loop, ControlMode mode,
                            long horizon_samples) {
  const bool force = mode == ControlMode::Force;
  const auto n = static_cast<std::size_t>(loop.Phi.rows());
  // Compressed rows and plain loops: the loop is small and runs up to 2 * 10^5 samples for each
  // candidate; Eigen's dynamic-size products allocate and dispatch per call.
  const SparseRows phi = nonzero_rows(loop.Phi);
  const SparseRows cv = nonzero_rows(loop.Cv);
  const SparseRows cf = nonzero_rows(loop.CF);
  // Constant command columns: F_m = 1, or v_m = 1 with x_m = k T (the ramp).
  std::vector<double> g_const(n), g_ramp(n, 0.0), xi(n, 0.0), next(n);
  for (std::size_t r = 0; r < n; ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    g_const[r] = force ? loop.Gamma(i, analysis::kInputFm) : loop.Gamma(i, analysis::kInputVm);
    if (!force) g_ramp[r] = loop.Gamma(i, analysis::kInputXm);
  }
  const double T = loop.T;
  StepPrediction p;
  long last_outside = 0;
  double e = 0.0, peak = 0.0;
  for (long k = 0; k < horizon_samples; ++k) {
    const double F = row_times(cf, 0, xi, 0.0);
    const double y = force ? F : row_times(cv, 0, xi, 0.0);
    e = y - 1.0;
    peak = std::max(peak, e);
    p.peak_force = std::max(p.peak_force, std::abs(F));
    if (std::abs(e) > engine::kSettlingBand) last_outside = k;
    const double xm = static_cast<double>(k) * T;
    for (std::size_t r = 0; r < n; ++r) next[r] = row_times(phi, r, xi, g_const[r] + g_ramp[r] * xm);
    xi.swap(next);
  }
  p.final_error = e;
  p.overshoot_percent = 100.0 * std::max(0.0, peak);
  p.horizon = static_cast<double>(horizon_samples) * T;
  if (last_outside < horizon_samples - 1) p.settling_time = static_cast<double>(last_outside) * T;
  return p;
}

}  // namespace hic::impedance_design
