// The design chart and predictions against independent references (issue 23, "Done when"):
//  - the passivity boundary of a chart over (K, B) for the sampled spring-damper wall on a
//    mass reproduces Colgate-Schenkel's closed form b = K T/2 + |B| within the grid's cells;
//  - the chart's stability edge separates designs that the existing sampled-data verdict
//    (analysis/sampled_data.h) and a simulation (analysis/run_pipeline.h) find stable from
//    those they find unstable;
//  - the predicted steady-state error equals the simulated run's.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "analysis/run_pipeline.h"
#include "analysis/sampled_data.h"
#include "design_fixture.h"
#include "impedance_design/design_study.h"
#include "impedance_design/design_chart.h"
#include "impedance_design/design_scenario.h"
#include "impedance_design/design_verification.h"
#include "scenario_loader/scenario_loader.h"

namespace hic::impedance_design {
namespace {

// Fig. 5's axis: Zm = M s + B + K/s with M = 1 kg = the robot mass, so the inner loop's gain
// m_r/M is 1 and the controller's law is exactly the wall K + B (1 - z^-1)/T.
nlohmann::json wall_design(double b) {
  auto doc = nlohmann::json::parse(R"({
    "name": "t_wall",
    "scenario": "fig5_resistive_position.json",
    "stage": "move",
    "environment": {"impedances": ["Me*s + Be"]},
    "free": [{"name": "K", "linspace": [0, 4000, 81]}, {"name": "B", "linspace": [-3, 3, 61]}],
    "constraints": {"duality": false, "passivity": {"robot_damping": 0}}
  })");
  doc["constraints"]["passivity"]["robot_damping"] = b;
  return doc;
}

TEST(DesignReferences, PassivityBoundaryIsColgateSchenkelsClosedForm) {
  const double b = 2.0, T = 1e-3;
  const DesignSpec spec = testing::parse(wall_design(b));
  const CandidateEvaluator evaluator(spec);
  const DesignGrid grid = run_grid(evaluator, 2);
  const ChartLines lines = chart_lines(spec, grid);
  ASSERT_GT(lines.passivity_boundary.size(), 20u);
  const double dK = 4000.0 / 80, dB = 6.0 / 60;
  // Every boundary point lies within one cell of the line |B| = b - K T/2.
  for (const auto& s : lines.passivity_boundary) {
    for (const auto& [K, B] : {std::pair{s.x0, s.y0}, std::pair{s.x1, s.y1}}) {
      const double miss_B = std::abs(std::abs(B) - (b - K * T / 2.0));
      EXPECT_LE(miss_B, dB + dK * T / 2.0) << "K=" << K << " B=" << B;
    }
  }
  // And the cells agree with the closed form away from the boundary.
  for (std::size_t j = 0; j < grid.y.size(); ++j) {
    for (std::size_t i = 0; i < grid.x.size(); ++i) {
      const double K = grid.x[i], B = grid.y[j];
      const double closed = b - (K * T / 2.0 + std::abs(B));
      if (std::abs(closed) < 1e-3) continue;
      EXPECT_EQ(grid.at(i, j).passivity_margin > 0.0, closed > 0.0) << "K=" << K << " B=" << B;
    }
  }
}

// One environment (k = 5000 N/m) of the force design: the stability edge in (B, M).
nlohmann::json edge_design() {
  auto doc = testing::force_design();
  doc["environment"] = nlohmann::json::parse(R"({"impedances": ["m*s + b + k/s"]})");
  doc["constraints"] = nlohmann::json::object();
  return doc;
}

// Simulates the design's scenario for (B, M); true when it stays bounded and settles.
bool simulation_stable(const DesignSpec& spec, double B, double M) {
  nlohmann::json doc = design_scenario_document(spec, {B, M});
  doc["duration"] = 0.6;
  auto scenario = std::make_shared<const scenario::Scenario>(scenario_loader::parse_scenario(doc, "edge"));
  analysis::RunPipeline pipeline(scenario);
  const engine::RunSummary s = pipeline.run(nullptr);
  if (!s.outcome.complete()) return false;
  return std::abs(s.axes.at(0).force_error) < 0.5;  // of a 10 N step, 0.5 s after it
}

TEST(DesignReferences, StabilityEdgeAgreesWithTheVerdictAndWithSimulation) {
  const DesignSpec spec = testing::parse(edge_design());
  const CandidateEvaluator evaluator(spec);
  const DesignGrid grid = run_grid(evaluator, 2);
  const ChartLines lines = chart_lines(spec, grid);
  ASSERT_FALSE(lines.stability_edge.empty());
  int checked = 0;
  for (std::size_t k = 0; k < lines.stability_edge.size(); k += 7) {
    const Segment& s = lines.stability_edge[k];
    const double B = 0.5 * (s.x0 + s.x1), M = std::sqrt(s.y0 * s.y1);
    // 15 % either side in M (the edge runs across the M axis: heavier is slower and stable).
    const CandidateResult lo = evaluator.evaluate(B, M / 1.15, true);
    const CandidateResult hi = evaluator.evaluate(B, M * 1.15, true);
    const bool lo_stable = lo.pairs[0].sampled_ok, hi_stable = hi.pairs[0].sampled_ok;
    if (lo_stable == hi_stable) continue;  // the edge turns here: not a crossing in M
    // The existing verdict, called directly on the port.
    analysis::SampledPort port;
    port.robot_mass = evaluator.robot_mass();
    port.Ze = evaluator.environments()[0].Ze;
    port.Zm = evaluator.manipulator(B, lo_stable ? M / 1.15 : M * 1.15);
    port.zm_text = "M*s + B";
    port.mode = ControlMode::Force;
    port.sample_rate = 1000.0;
    EXPECT_TRUE(analysis::sampled_data_stability(port).ok());
    port.Zm = evaluator.manipulator(B, lo_stable ? M * 1.15 : M / 1.15);
    EXPECT_FALSE(analysis::sampled_data_stability(port).ok());
    EXPECT_EQ(simulation_stable(spec, B, M / 1.15), lo_stable) << "B=" << B << " M=" << M / 1.15;
    EXPECT_EQ(simulation_stable(spec, B, M * 1.15), hi_stable) << "B=" << B << " M=" << M * 1.15;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(DesignReferences, PredictedSteadyStateErrorEqualsTheRuns) {
  // Not dual on purpose: Zm = M s + B (resistive) under position control of a resistive Ze
  // leaves the velocity error Be/(B + Be) of eq. 7 per unit step.
  auto doc = nlohmann::json::parse(R"({
    "name": "t_ess",
    "scenario": "fig5_resistive_position.json",
    "stage": "move",
    "environment": {"parameters": [{"name": "Be", "linspace": [2, 20, 2]}]},
    "free": [{"name": "B", "linspace": [20, 60, 3]}, {"name": "K", "linspace": [0, 300, 2]}],
    "constraints": {"duality": false},
    "verify": {"tolerance": 0.01}
  })");
  const DesignSpec spec = testing::parse(doc);
  const CandidateEvaluator evaluator(spec);
  for (const double K : {0.0, 300.0}) {
    const CandidateResult c = evaluator.evaluate(40.0, K, true);
    const auto runs = verify_design(evaluator, c);
    ASSERT_EQ(runs.size(), 2u);
    for (const auto& run : runs) {
      const Comparison& e = run.comparisons.at(0);
      ASSERT_EQ(e.quantity, "steady_state_error");
      ASSERT_TRUE(e.predicted && e.measured) << run.label;
      const double Be = evaluator.environments()[static_cast<std::size_t>(run.environment)].values[0].second;
      // eq. 7 by hand: e = -Ze(0)/(Zm(0) + Ze(0)) v = -Be/(B + Be) * 0.1 without K, 0 with K.
      const double by_hand = K == 0.0 ? -Be / (40.0 + Be) * 0.1 : 0.0;
      EXPECT_NEAR(*e.predicted, by_hand, 1e-12) << run.label;
      EXPECT_NEAR(*e.measured, *e.predicted, 1e-6) << run.label << " K=" << K;
    }
  }
}

// A delayed design is simulated with its delay (controller.delay_samples): the position design
// with 20 samples of delay at 1 kHz against Me in [0.5, 5] kg, Be in [1, 10] N s/m (its choice
// settles within the base scenario's 3 s), its chosen design's overshoot, settling time, peak force
// and error predicted by the delayed sampled loop and measured in the four runs agree within
// the verification's 1 %; and without the delay the prediction's peak force is another.
TEST(DesignReferences, ADelayedDesignIsVerifiedWithItsDelay) {
  auto doc = nlohmann::json::parse(R"({
    "name": "t_delay",
    "scenario": "fig5_resistive_position.json",
    "stage": "move",
    "delay_samples": 20,
    "environment": {"parameters": [{"name": "Me", "linspace": [0.5, 5, 2]},
                                   {"name": "Be", "linspace": [1, 10, 2]}]},
    "free": [{"name": "B", "linspace": [2, 400, 24]}, {"name": "K", "logspace": [10, 20000, 24]}],
    "constraints": {"spectral_radius_margin": 0.0005, "max_overshoot_percent": 20},
    "objective": {"minimize": "settling_time"},
    "step": 0.1,
    "verify": {"tolerance": 0.01}
  })");
  const DesignSpec spec = testing::parse(doc);
  const DesignStudy study(spec, {2, true});
  ASSERT_TRUE(study.best());
  ASSERT_EQ(study.verification().size(), 4u);
  for (const auto& run : study.verification()) {
    EXPECT_TRUE(run.complete) << run.label;
    EXPECT_TRUE(run.agrees()) << run.label;
    EXPECT_EQ(run.comparisons.size(), 4u) << run.label;
  }
  EXPECT_EQ(design_scenario_document(spec, study.best()->values)["controller"]["delay_samples"], 20);
  doc["delay_samples"] = 0;
  const DesignSpec undelayed = testing::parse(doc);
  const CandidateResult same = CandidateEvaluator(undelayed).evaluate(study.best()->values, true);
  // The delay is in the prediction: without it the same design's peak force differs by more
  // than 5 % on some environment.
  double apart = 0.0;
  for (std::size_t i = 0; i < same.pairs.size(); ++i) {
    const StepPrediction& a = *study.best()->pairs[i].step;
    const StepPrediction& b = *same.pairs[i].step;
    apart = std::max(apart, std::abs(a.peak_force - b.peak_force) / b.peak_force);
  }
  EXPECT_GT(apart, 0.05);
}

}  // namespace
}  // namespace hic::impedance_design
