// The sampled-data closed loop against closed forms, the continuous limit and the simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>

#include "algebra/impedance_parser.h"
#include "common/error.h"
#include "analysis/closed_loop.h"
#include "analysis/sampled_data.h"
#include "sampled_port.h"
#include "scenario_loader/scenario_loader.h"
#include "engine/model.h"
#include "engine/simulation.h"

namespace hic::analysis {
namespace {

using C = std::complex<double>;

using test::port;

std::vector<C> sorted_eigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  std::vector<C> out(es.eigenvalues().data(), es.eigenvalues().data() + m.rows());
  std::sort(out.begin(), out.end(), [](C a, C b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

std::vector<C> quadratic_roots(double b, double c) {  // z^2 + b z + c
  const C d = std::sqrt(C(b * b - 4.0 * c, 0.0));
  std::vector<C> r{(-b - d) / 2.0, (-b + d) / 2.0};
  std::sort(r.begin(), r.end(), [](C x, C y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return r;
}

// Eigenvalues of 2x2 and 3x3 matrices of O(1) entries: round-off ~1e-15; 1e-12 is tight.
constexpr double kEig = 1e-12;

// A free unit mass under Hogan's law M s + B + K/s with M = m_r = 1: u = -K x - B v held.
// ZOH: Phi = [[1 - K T^2/2, T - B T^2/2], [-K T, 1 - B T]], so
// z^2 - (2 - K T^2/2 - B T) z + (1 - B T + K T^2/2) = 0; Jury: stable iff T < min(2/B, 2B/K).
TEST(SampledData, FreeMassSpringDamperMatchesClosedForm) {
  const double B = 30.0, K = 300.0, T = 0.01;
  const SampledLoop loop =
      build_sampled_loop(port("0", "s + 30 + 300/s", ControlMode::Position, 1.0 / T));
  ASSERT_EQ(loop.Phi.rows(), 2);
  EXPECT_FALSE(loop.position_integrator_decoupled);
  const auto z = sorted_eigenvalues(loop.Phi);
  const auto expected =
      quadratic_roots(-(2.0 - K * T * T / 2 - B * T), 1.0 - B * T + K * T * T / 2);
  for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(z[i] - expected[i]), kEig) << i;

  // The edge: T < 2/B = 1/15 s, i.e. rate > 15 Hz (2B/K = 0.2 s is looser).
  const auto edges = stability_edges(port("0", "s + 30 + 300/s", ControlMode::Position, 1000.0));
  ASSERT_TRUE(edges.min_sample_rate.has_value());
  EXPECT_NEAR(*edges.min_sample_rate, 15.0, 15.0 * 2e-6);  // bisection to 1e-6 in log(rate)
  EXPECT_TRUE(
      sampled_data_stability(port("0", "s + 30 + 300/s", ControlMode::Position, 16.0)).ok());
  const auto low = sampled_data_stability(port("0", "s + 30 + 300/s", ControlMode::Position, 14.0));
  EXPECT_EQ(low.verdict, SampledVerdict::UnstableSampled);
  EXPECT_TRUE(low.continuous_stable);
  EXPECT_NE(low.message.find("sampled-data instability"), std::string::npos);
}

// Without damping the same loop has det Phi = 1 + K T^2/2 > 1: unstable at every rate
// (continuous poles on the imaginary axis).
TEST(SampledData, UndampedSpringGrowsAtEveryRate) {
  const double K = 300.0, T = 0.001;
  const auto r = sampled_data_stability(port("0", "s + 300/s", ControlMode::Position, 1.0 / T));
  EXPECT_EQ(r.verdict, SampledVerdict::UnstableContinuous);
  EXPECT_NEAR(r.spectral_radius, std::sqrt(1.0 + K * T * T / 2.0), kEig);
}

// A carried mass Ze = Me s under force control Zm = M s + B with M != m_r: F_k contains the
// held u_{k-1} (F = u - m_r xdd = Me/(m_r + Me) u), so u_{k-1} is a state. With m = m_r + Me,
// c = (1 - m_r/M) Me/m:  u_k = -(m_r B/M) v_k + c u_{k-1},  v_{k+1} = v_k + (T/m) u_k.
TEST(SampledData, CarriedMassFeedsTheHeldActuationBack) {
  const double m_r = 2.0, Me = 3.0, M = 0.5, B = 10.0, T = 0.001, m = m_r + Me;
  const double c = (1.0 - m_r / M) * Me / m;
  Eigen::Matrix2d expected;
  expected << 1.0 - T * m_r * B / (M * m), T * c / m, -m_r * B / M, c;
  const SampledPort p = port("3*s", "0.5*s + 10", ControlMode::Force, 1.0 / T, m_r);
  const SampledLoop loop = build_sampled_loop(p);
  ASSERT_EQ(loop.Phi.rows(), 3);  // x, v, u_{k-1}
  EXPECT_TRUE(loop.position_integrator_decoupled);
  const auto z = sorted_eigenvalues(loop.Phi.bottomRightCorner(2, 2));
  const auto z0 = sorted_eigenvalues(expected);
  for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(z[i] - z0[i]), kEig) << i;
  // |c| = 1.8 > 1: stable in continuous time ((M + Me) s + B), unstable at any rate
  const auto r = sampled_data_stability(p);
  EXPECT_TRUE(r.continuous_stable);
  EXPECT_EQ(r.verdict, SampledVerdict::UnstableSampled);
  EXPECT_TRUE(r.integrator_mode_excluded);
  // with M = m_r the actuation is not fed back (c = 0) and the loop is stable
  EXPECT_TRUE(
      sampled_data_stability(port("3*s", "2*s + 10", ControlMode::Force, 1.0 / T, m_r)).ok());
}

// As T -> 0 the discrete modes approach exp(p T) for the continuous closed-loop poles p of the
// Fig. 6 design (Tustin-prewarped notch filter, capacitive environment). The ZOH and the one
// sample of force-feedback delay move them by O(|p| T) relative: at 20 kHz and |p| <= 100
// rad/s that is <= 0.5%; 2% is the tolerance.
TEST(SampledData, ApproachesTheContinuousPolesAtHighRate) {
  const SampledPort p =
      port("20 + 2000/s", "s + 50*(s + 60)^2/(s^2 + 3600)", ControlMode::Force, 20000.0);
  const SampledLoop loop = build_sampled_loop(p);
  ASSERT_TRUE(loop.position_integrator_decoupled);
  const Eigen::MatrixXd io = loop.Phi.bottomRightCorner(loop.Phi.rows() - 1, loop.Phi.cols() - 1);
  const auto z = sorted_eigenvalues(io);
  const auto tf = port_transfer_functions(p.Ze, p.Zm, p.mode)[0];
  const auto poles = tf.H.den().roots();
  ASSERT_EQ(poles.size(), 4u);
  ASSERT_EQ(z.size(), 4u);
  for (const C& pole : poles) {
    double best = 1e300;
    for (const C& zi : z) best = std::min(best, std::abs(std::log(zi) * 20000.0 - pole));
    EXPECT_LT(best, 0.02 * std::abs(pole)) << pole;
  }
  // and the sampled command response approaches F/F_m = Ze/(Zm + Ze)
  for (double w : {1.0, 20.0, 100.0}) {
    const C hd = sampled_response(loop, SampledOutput::Force, ControlMode::Force, w);
    const C hc = tf.H(C(0.0, w));
    EXPECT_LT(std::abs(hd - hc), 0.02 * std::abs(hc)) << w;
  }
}

// Position loop v/v_m with x_m and dv_m/dt riding along, same limit (fig. 5 design).
TEST(SampledData, SampledVelocityResponseApproachesEq6) {
  const SampledPort p = port("2*s + 5", "s + 30 + 300/s", ControlMode::Position, 20000.0);
  const SampledLoop loop = build_sampled_loop(p);
  const auto tf = port_transfer_functions(p.Ze, p.Zm, p.mode)[0];
  for (double w : {0.5, 10.0, 50.0}) {
    const C hd = sampled_response(loop, SampledOutput::Velocity, ControlMode::Position, w);
    const C hc = tf.H(C(0.0, w));
    EXPECT_LT(std::abs(hd - hc), 0.02 * std::abs(hc)) << w;
  }
}

// --- against the simulator itself ----------------------------------------------------------

struct ForceRecorder : engine::TraceSink {
  std::size_t column = 0;
  std::vector<double> t, F;
  void row(double time, std::string_view, const double* values) override {
    t.push_back(time);
    F.push_back(values[column]);
  }
  double range(double from, double to) const {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= from && t[i] < to) lo = std::min(lo, F[i]), hi = std::max(hi, F[i]);
    }
    return hi - lo;
  }
};

ForceRecorder simulate(double rate) {
  const auto s = scenario_loader::load_scenario(
      HIC_SOURCE_DIR "/tests/analysis/scenarios/tool_resonance_port.json", {{"rate", rate}});
  engine::Simulation simulation(s);
  ForceRecorder rec;
  const auto names = simulation.trace_columns();
  rec.column =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "F1") - names.begin());
  const auto summary = simulation.run(&rec, 1);
  EXPECT_TRUE(summary.outcome.ok() || summary.outcome.status == engine::Outcome::Status::Diverged);
  return rec;
}

// An undamped tool behind a 6 kg robot with M = 1 kg (tests/analysis/scenarios/...): the
// analysis puts the edge near 1247 Hz; the simulator's force oscillation must grow below it
// and die out above it. Growth is judged between [0.5, 1) s and [5, 6) s: a mode with
// |z| = 1 +- 1e-4 changes by a factor e^(+-0.5) or more over those 4.5 s at 1.2 kHz.
TEST(SampledData, VerdictAgreesWithTheSimulation) {
  const auto s =
      scenario_loader::load_scenario(HIC_SOURCE_DIR "/tests/analysis/scenarios/tool_resonance_port.json");
  const auto ports = scenario_ports(*engine::compile(s));
  ASSERT_EQ(ports.size(), 1u);
  SampledPort p = ports[0].port;
  const auto edges = stability_edges(p);
  ASSERT_TRUE(edges.min_sample_rate.has_value());
  EXPECT_GT(*edges.min_sample_rate, 1200.0);
  EXPECT_LT(*edges.min_sample_rate, 1300.0);
  p.sample_rate = 1200.0;
  EXPECT_EQ(sampled_data_stability(p).verdict, SampledVerdict::UnstableSampled);
  p.sample_rate = 1300.0;
  EXPECT_TRUE(sampled_data_stability(p).ok());

  const ForceRecorder low = simulate(1200.0);
  EXPECT_GT(low.range(5.0, 6.0), 1.5 * low.range(0.5, 1.0));
  const ForceRecorder high = simulate(1300.0);
  EXPECT_LT(high.range(5.0, 6.0), 0.67 * high.range(0.5, 1.0));
}

// A loop delay (controller.delay_samples, engine/actuation_delay.h) in the simulator is the
// delay of the sampled loop: the force of Fig. 2(c) at every sample, from the loop's Phi, Gamma
// and CF driven by the trace's own F_m, equals the simulated one with 0 and with 3 samples of
// delay (exact ZOH on both sides: 1e-9 N against a 10 N step), and the delay changes the
// response by far more than that.
struct SampleRecorder : engine::TraceSink {
  std::size_t f = 0, fm = 0;
  std::vector<double> F, Fm;
  void row(double, std::string_view, const double* values) override {
    F.push_back(values[f]);
    Fm.push_back(values[fm]);
  }
};

SampleRecorder simulate_fig2(int delay) {
  auto doc = nlohmann::json::parse(std::ifstream(HIC_SOURCE_DIR "/scenarios/fig2_capacitive.json"));
  doc["duration"] = 0.4;
  doc["controller"]["delay_samples"] = delay;
  doc.erase("output");
  const auto s = std::make_shared<const scenario::Scenario>(
      scenario_loader::parse_scenario(doc, "fig2_capacitive.json"));
  engine::Simulation simulation(s);
  SampleRecorder rec;
  const auto names = simulation.trace_columns();
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  rec.f = column("F1");
  rec.fm = column("Fm1");
  EXPECT_TRUE(simulation.run(&rec, 1).outcome.ok());
  return rec;
}

std::vector<double> predicted_force(int delay, const std::vector<double>& Fm) {
  auto doc = nlohmann::json::parse(std::ifstream(HIC_SOURCE_DIR "/scenarios/fig2_capacitive.json"));
  doc["controller"]["delay_samples"] = delay;
  const auto ports = scenario_ports(*engine::compile(scenario_loader::parse_scenario(doc, "f")));
  EXPECT_EQ(ports.at(0).port.delay_samples, delay);
  const SampledLoop loop = build_sampled_loop(ports.at(0).port);
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(loop.Phi.rows());
  std::vector<double> F;
  for (const double command : Fm) {
    F.push_back(loop.CF.dot(xi));
    xi = loop.Phi * xi + loop.Gamma.col(kInputFm) * command;
  }
  return F;
}

TEST(SampledData, ALoopDelayIsTheSimulatorsSampleForSample) {
  std::vector<double> undelayed;
  for (const int delay : {0, 3}) {
    const SampleRecorder sim = simulate_fig2(delay);
    ASSERT_EQ(sim.F.size(), 401u);
    const std::vector<double> F = predicted_force(delay, sim.Fm);
    double worst = 0.0;
    for (std::size_t k = 0; k < F.size(); ++k) worst = std::max(worst, std::abs(F[k] - sim.F[k]));
    EXPECT_LT(worst, 1e-9) << "delay " << delay;
    if (delay == 0) {
      undelayed = sim.F;
    } else {
      double apart = 0.0;
      for (std::size_t k = 0; k < F.size(); ++k)
        apart = std::max(apart, std::abs(undelayed[k] - sim.F[k]));
      EXPECT_GT(apart, 0.1) << "3 samples of delay barely change the response";
    }
  }
}

TEST(SampledData, ALoopDelayOnAnotherPlantIsRefused) {
  auto doc = nlohmann::json::parse(std::ifstream(HIC_SOURCE_DIR "/scenarios/peg_in_hole.json"));
  doc["controller"]["delay_samples"] = 2;
  try {
    (void)scenario_loader::parse_scenario(doc, "peg_in_hole.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/controller/delay_samples: a loop delay is simulated on a port plant only"),
              std::string::npos)
        << e.what();
  }
}

TEST(SampledData, UnrealisableDesignIsReportedNotThrown) {
  const auto r = sampled_data_stability(port("10/s", "30 + 300/s", ControlMode::Force, 1000.0));
  EXPECT_EQ(r.verdict, SampledVerdict::NotRealizable);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.message.empty());
}

}  // namespace
}  // namespace hic::analysis
