// The bounded optimiser (impedance_design/design_optimizer.h), against brute force: its answer
// is feasible and at least as good as the best of a fine grid over the same box (two and three
// free parameters), it is the same on every run, it keeps to its budget, and a stop request
// ends it without an answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"
#include "common/interrupt.h"
#include "design_fixture.h"
#include "impedance_design/design_grid.h"
#include "impedance_design/design_optimizer.h"
#include "impedance_design/design_study.h"
#include "impedance_design/nlopt_library.h"

namespace hic::impedance_design {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

nlohmann::json optimized(nlohmann::json doc, int evaluations) {
  doc["search"] = {{"method", "optimize"}, {"evaluations", evaluations}};
  return doc;
}

TEST(DesignOptimizer, RangePointsAndFractionsInvert) {
  const ParameterRange lin{"a", 2.0, 10.0, Spacing::Linear, 5, ""};
  const ParameterRange log{"b", 0.1, 1000.0, Spacing::Logarithmic, 5, ""};
  EXPECT_EQ(range_point(lin, 0.0), 2.0);
  EXPECT_EQ(range_point(lin, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(range_point(lin, 0.25), 4.0);
  EXPECT_EQ(range_point(log, 1.0), 1000.0);
  EXPECT_NEAR(range_point(log, 0.5), 10.0, 1e-12);
  for (const double u : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0}) {
    EXPECT_NEAR(range_fraction(lin, range_point(lin, u)), u, 1e-15);
    EXPECT_NEAR(range_fraction(log, range_point(log, u)), u, 1e-15);
  }
}

// Two free parameters, the slowest mode's settling estimate: the optimiser alone (DIRECT-L,
// then Subplex, 3000 evaluations) against the 120 x 120 grid's best cell (14,400 evaluations).
// The optimum is a point of the continuous box, so the optimiser may only do as well or
// better, up to the 0.1 % by which its stopping tolerance may leave it short of a grid point
// nearer the optimum.
TEST(DesignOptimizer, TwoParametersAsGoodAsAFineGrid) {
  auto doc = testing::force_design();
  doc["free"][0]["linspace"][2] = 120;
  doc["free"][1]["logspace"][2] = 120;
  const DesignSpec spec = testing::parse(optimized(doc, 3000));
  const CandidateEvaluator evaluator(spec);
  const DesignGrid grid = run_grid(evaluator, 2);
  ASSERT_TRUE(grid.best);
  const OptimizerResult result = optimize_design(evaluator);
  ASSERT_TRUE(result.best);
  EXPECT_TRUE(result.best->feasible);
  EXPECT_EQ(result.best->violation, 0.0);
  const double grid_best = grid.cells[*grid.best].objective;
  EXPECT_LE(result.best->objective, grid_best * (1.0 + 1e-3))
      << "optimizer " << result.best->objective << " grid " << grid_best;
  EXPECT_LE(result.evaluations, 3000);
  EXPECT_GT(result.feasible, 0);
}

// Three free parameters, the step response's settling time with overshoot and force bounds:
// against every point of a 20^3 grid of the box (8,000 evaluations), the optimiser's design
// settles at least as fast, to one sample (the settling time is counted in samples).
TEST(DesignOptimizer, ThreeParametersAsGoodAsABruteForceGrid) {
  const DesignSpec spec = testing::parse(testing::position_design_three());
  const CandidateEvaluator evaluator(spec);
  std::optional<CandidateResult> brute;
  constexpr int kPoints = 20;
  for (int i = 0; i < kPoints; ++i)
    for (int j = 0; j < kPoints; ++j)
      for (int k = 0; k < kPoints; ++k) {
        std::vector<double> v;
        for (const int n : {i, j, k})
          v.push_back(range_point(spec.free[v.size()], n / (kPoints - 1.0)));
        CandidateResult c = evaluator.evaluate(v);
        if (c.feasible && (!brute || evaluator.better(c, *brute))) brute = std::move(c);
      }
  ASSERT_TRUE(brute);
  const OptimizerResult result = optimize_design(evaluator);
  ASSERT_TRUE(result.best);
  EXPECT_TRUE(result.best->feasible);
  EXPECT_LE(result.best->objective, brute->objective + 1.0 / spec.sample_rate)
      << "optimizer " << result.best->objective << " brute force " << brute->objective;
  ASSERT_EQ(result.best->values.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_GE(result.best->values[k], spec.free[k].low);
    EXPECT_LE(result.best->values[k], spec.free[k].high);
  }
}

TEST(DesignOptimizer, TheSameAnswerOnEveryRunAndThreadCount) {
  const DesignSpec spec = testing::parse(testing::position_design_three());
  const DesignStudy one(spec, {1, false}), two(spec, {2, false});
  ASSERT_TRUE(one.best() && two.best());
  ASSERT_TRUE(one.optimizer() && two.optimizer());
  EXPECT_EQ(one.optimizer()->evaluations, two.optimizer()->evaluations);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_TRUE(same_bits(one.best()->values[k], two.best()->values[k])) << k;
  EXPECT_TRUE(same_bits(one.best()->objective, two.best()->objective));
  // The chart's grid lies through the optimum's third parameter.
  EXPECT_TRUE(same_bits(one.grid().through[2], one.best()->values[2]) ||
              one.report_json()["search"]["found_by"] == "grid");
  // Everything but the wall times.
  EXPECT_EQ(one.report_json()["best"].dump(), two.report_json()["best"].dump());
}

// Feasibility is the constraints' verdict; the violation that guides the optimiser is zero
// exactly when a candidate is feasible.
TEST(DesignOptimizer, ViolationIsZeroExactlyWhenFeasible) {
  const DesignSpec spec = testing::parse(testing::position_design_three());
  const CandidateEvaluator evaluator(spec);
  const DesignGrid grid = run_grid(evaluator, 2, {0.0, 0.0, 1.0});
  std::size_t infeasible = 0;
  for (const auto& c : grid.cells) {
    if (c.feasible) {
      EXPECT_EQ(c.violation, 0.0);
    } else {
      EXPECT_GT(c.violation, 0.0);
      ++infeasible;
    }
  }
  EXPECT_GT(infeasible, 0u);
  EXPECT_LT(infeasible, grid.cells.size());
}

TEST(DesignOptimizer, NothingFeasibleIsNoAnswer) {
  auto doc = testing::position_design_three();
  doc["constraints"]["max_settling_time"] = 1e-4;  // under one sample
  const DesignSpec spec = testing::parse(optimized(doc, 200));
  const CandidateEvaluator evaluator(spec);
  const OptimizerResult result = optimize_design(evaluator);
  EXPECT_FALSE(result.best);
  EXPECT_EQ(result.feasible, 0);
  EXPECT_GT(result.evaluations, 0);
  EXPECT_LE(result.evaluations, 200);
}

TEST(DesignOptimizer, AStopRequestEndsItWithoutAnAnswer) {
  const DesignSpec spec = testing::parse(testing::position_design_three());
  const CandidateEvaluator evaluator(spec);
  request_interrupt(2);
  const OptimizerResult result = optimize_design(evaluator);
  interrupt_signal().store(0);
  EXPECT_TRUE(result.interrupted);
  EXPECT_FALSE(result.best);
  EXPECT_EQ(result.evaluations, 0);
}

}  // namespace
}  // namespace hic::impedance_design

namespace hic::impedance_design {
namespace {

// NLopt is loaded by dlopen (nlopt_library.h): installed, every entry point resolves; missing,
// the error is an I/O error (exit 3) that names the library and its Debian package.
TEST(NloptLibrary, LoadsEveryEntryPointOrNamesWhatIsMissing) {
  const NloptLibrary& lib = nlopt_library();
  EXPECT_NE(lib.create, nullptr);
  EXPECT_NE(lib.force_stop, nullptr);
  try {
    load_nlopt("libnlopt-that-is-not-installed.so.0");
    FAIL() << "loaded a library that does not exist";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libnlopt-that-is-not-installed.so.0"), std::string::npos) << what;
    EXPECT_NE(what.find("libnlopt0"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hic::impedance_design
