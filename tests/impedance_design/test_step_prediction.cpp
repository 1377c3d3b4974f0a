// The sampled step response of step_prediction.h against closed forms of first- and
// second-order sampled loops, and against the full dense recursion on loops the design tool
// builds (a 50-sample delay, the x_m ramp of position control).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "algebra/impedance_parser.h"
#include "analysis/sampled_data.h"
#include "engine/stage_metrics.h"
#include "impedance_design/step_prediction.h"

namespace hic::impedance_design {
namespace {

constexpr double kBand = engine::kSettlingBand;

analysis::SampledLoop empty_loop(int n, double T) {
  analysis::SampledLoop loop;
  loop.Phi = Eigen::MatrixXd::Zero(n, n);
  loop.Gamma = Eigen::MatrixXd::Zero(n, 4);
  loop.Cv = Eigen::RowVectorXd::Zero(n);
  loop.CF = Eigen::RowVectorXd::Zero(n);
  loop.T = T;
  return loop;
}

// Metrics of an error sequence e_k and force F_k, k < N, by the definitions of docs/metrics.md.
struct Expected {
  double overshoot = 0.0, peak_force = 0.0, final_error = 0.0;
  std::optional<long> settled_at;
};
template <class Error, class Force>
Expected metrics_of(long N, Error e, Force F) {
  Expected x;
  long last_outside = 0;
  double peak = 0.0;
  for (long k = 0; k < N; ++k) {
    peak = std::max(peak, e(k));
    x.peak_force = std::max(x.peak_force, std::abs(F(k)));
    if (std::abs(e(k)) > kBand) last_outside = k;
  }
  x.overshoot = 100.0 * peak;
  x.final_error = e(N - 1);
  if (last_outside < N - 1) x.settled_at = last_outside;
  return x;
}

TEST(StepHorizon, CoversTheSlowestModeToOnePermilleWithinItsBounds) {
  // ln(1e-3) / ln(0.999) = 6904.3 samples.
  EXPECT_EQ(step_horizon(0.999), 6905);
  EXPECT_LE(std::pow(0.999, step_horizon(0.999)), 1e-3);
  EXPECT_GT(std::pow(0.999, step_horizon(0.999) - 1), 1e-3);
  EXPECT_EQ(step_horizon(0.5), 200);  // 10 samples, raised to the minimum
  EXPECT_EQ(step_horizon(0.0), 200);
  EXPECT_EQ(step_horizon(1.0 - 1e-9), 200'000);
  EXPECT_EQ(step_horizon(1.0), 200'000);
  EXPECT_EQ(step_horizon(0.99999), 200'000);  // 690,772 samples to 1e-3, capped
}

// F_{k+1} = a F_k + (1 - a) F_m: F_k = 1 - a^k for a unit step from rest.
TEST(StepPrediction, FirstOrderForceLoopIsItsClosedForm) {
  const double a = 0.95, T = 1e-3;
  analysis::SampledLoop loop = empty_loop(1, T);
  loop.Phi(0, 0) = a;
  loop.Gamma(0, analysis::kInputFm) = 1.0 - a;
  loop.CF(0) = 1.0;
  const long N = step_horizon(a);
  const StepPrediction p = predict_step(loop, ControlMode::Force, N);
  // No overshoot; |e_k| = a^k leaves the 2 % band after k = floor(ln 0.02 / ln a) = 76.
  EXPECT_DOUBLE_EQ(p.overshoot_percent, 0.0);
  ASSERT_TRUE(p.settling_time);
  EXPECT_NEAR(*p.settling_time, 76 * T, 1e-15);
  EXPECT_NEAR(p.final_error, -std::pow(a, N - 1), 1e-14);
  EXPECT_NEAR(p.peak_force, 1.0 - std::pow(a, N - 1), 1e-14);
  EXPECT_DOUBLE_EQ(p.horizon, N * T);
}

// A pair of modes r e^{+-j theta}: Phi = r R(theta), Gamma_vm = (I - Phi) [1 0]', outputs
// v = xi_0 and F = xi_1. From rest xi_k = (I - Phi^k) [1 0]' with Phi^k = r^k R(k theta):
// v_k - 1 = -r^k cos(k theta), F_k = -r^k sin(k theta). Position mode, with a third state
// x_{k+1} = x_k + T v_k + T x_m that no output sees (the ramp and the decoupled integrator).
TEST(StepPrediction, SecondOrderPositionLoopIsItsClosedForm) {
  const double r = 0.99, theta = 0.1, T = 1e-3;
  analysis::SampledLoop loop = empty_loop(3, T);
  loop.Phi.topLeftCorner(2, 2) << r * std::cos(theta), -r * std::sin(theta), r * std::sin(theta),
      r * std::cos(theta);
  loop.Gamma.block(0, analysis::kInputVm, 2, 1) =
      (Eigen::Matrix2d::Identity() - loop.Phi.topLeftCorner(2, 2)) * Eigen::Vector2d(1.0, 0.0);
  loop.Phi(2, 0) = T;
  loop.Phi(2, 2) = 1.0;
  loop.Gamma(2, analysis::kInputXm) = T;
  loop.Cv(0) = 1.0;
  loop.CF(1) = 1.0;
  loop.position_integrator_decoupled = true;
  const long N = step_horizon(r);
  const StepPrediction p = predict_step(loop, ControlMode::Position, N);
  const Expected x = metrics_of(
      N, [&](long k) { return -std::pow(r, k) * std::cos(k * theta); },
      [&](long k) { return -std::pow(r, k) * std::sin(k * theta); });
  ASSERT_GT(x.overshoot, 50.0);  // the case has overshoot to compare
  EXPECT_NEAR(p.overshoot_percent, x.overshoot, 1e-11);
  EXPECT_NEAR(p.peak_force, x.peak_force, 1e-13);
  EXPECT_NEAR(p.final_error, x.final_error, 1e-13);
  ASSERT_TRUE(p.settling_time && x.settled_at);
  EXPECT_NEAR(*p.settling_time, static_cast<double>(*x.settled_at) * T, 1e-15);
}

// The dense recursion xi_{k+1} = Phi xi_k + Gamma w_k over every entry of Phi, as
// predict_step computed it before it skipped the zeros.
StepPrediction dense_step(const analysis::SampledLoop& loop, ControlMode mode, long N) {
  const bool force = mode == ControlMode::Force;
  const Eigen::Index n = loop.Phi.rows();
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(n), next(n);
  std::vector<double> e, F;
  for (long k = 0; k < N; ++k) {
    double f = 0.0, v = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      f += loop.CF(i) * xi(i);
      v += loop.Cv(i) * xi(i);
    }
    F.push_back(f);
    e.push_back((force ? f : v) - 1.0);
    const double xm = static_cast<double>(k) * loop.T;
    for (Eigen::Index r = 0; r < n; ++r) {
      double acc = force ? loop.Gamma(r, analysis::kInputFm)
                         : loop.Gamma(r, analysis::kInputVm) + loop.Gamma(r, analysis::kInputXm) * xm;
      for (Eigen::Index c = 0; c < n; ++c) acc += loop.Phi(r, c) * xi(c);
      next(r) = acc;
    }
    xi.swap(next);
  }
  const auto at = [](const std::vector<double>& s) {
    return [&s](long k) { return s[static_cast<std::size_t>(k)]; };
  };
  const Expected x = metrics_of(N, at(e), at(F));
  StepPrediction p;
  p.overshoot_percent = x.overshoot;
  p.peak_force = x.peak_force;
  p.final_error = x.final_error;
  if (x.settled_at) p.settling_time = static_cast<double>(*x.settled_at) * loop.T;
  return p;
}

analysis::SampledPort port(const char* ze, const char* zm, ControlMode mode, int delay) {
  analysis::SampledPort p;
  p.Ze = parse_impedance(ze, {});
  p.Zm = parse_impedance(zm, {});
  p.zm_text = zm;
  p.mode = mode;
  p.sample_rate = 1000.0;
  p.delay_samples = delay;
  return p;
}

// Loops of the shipped problems' kind (Fig. 5's position axis, Fig. 2's force axis), with and
// without a 50-sample delay. Skipping the exact zeros of Phi adds the same nonzero terms in the
// same order, so the result is the dense recursion's to the last bit.
TEST(StepPrediction, EqualsTheDenseRecursionOnDesignLoops) {
  const analysis::SampledPort ports[] = {
      port("5*s + 1", "s + 30 + 300/s", ControlMode::Position, 0),
      port("5*s + 1", "s + 30 + 300/s", ControlMode::Position, 50),
      port("0.5*s", "s + 2 + 10/s", ControlMode::Position, 50),
      port("s + 40 + 5000/s", "2*s + 200", ControlMode::Force, 0),
      port("s + 40 + 5000/s", "50*s + 200", ControlMode::Force, 50),
  };
  for (const auto& sp : ports) {
    SCOPED_TRACE(sp.zm_text + " delay " + std::to_string(sp.delay_samples));
    const analysis::SampledLoop loop = analysis::build_sampled_loop(sp);
    const analysis::SampledDataResult s = analysis::sampled_data_stability(sp);
    ASSERT_TRUE(s.ok()) << s.message;
    const long N = step_horizon(s.spectral_radius);
    const StepPrediction p = predict_step(loop, sp.mode, N);
    const StepPrediction q = dense_step(loop, sp.mode, N);
    EXPECT_EQ(p.overshoot_percent, q.overshoot_percent);
    EXPECT_EQ(p.peak_force, q.peak_force);
    EXPECT_EQ(p.final_error, q.final_error);
    EXPECT_EQ(p.settling_time, q.settling_time);
  }
}

}  // namespace
}  // namespace hic::impedance_design
