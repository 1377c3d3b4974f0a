// The grid search (impedance_design/design_grid.h): the same cells and the same choice
// whatever the thread count, and a choice that is feasible and best among the feasible.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>

#include "design_fixture.h"
#include "impedance_design/design_grid.h"

namespace hic::impedance_design {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(DesignGrid, DeterministicWhateverTheThreadCount) {
  const DesignSpec spec = testing::parse(testing::force_design());
  const CandidateEvaluator evaluator(spec);
  const DesignGrid one = run_grid(evaluator, 1);
  const DesignGrid three = run_grid(evaluator, 3);
  ASSERT_EQ(one.cells.size(), 24u * 24u);
  ASSERT_EQ(one.cells.size(), three.cells.size());
  for (std::size_t k = 0; k < one.cells.size(); ++k) {
    EXPECT_EQ(one.cells[k].feasible, three.cells[k].feasible) << k;
    EXPECT_TRUE(same_bits(one.cells[k].objective, three.cells[k].objective)) << k;
    EXPECT_TRUE(same_bits(one.cells[k].worst_radius, three.cells[k].worst_radius)) << k;
  }
  ASSERT_TRUE(one.best);
  EXPECT_EQ(one.best, three.best);
}

TEST(DesignGrid, TheChoiceIsFeasibleAndBest) {
  const DesignSpec spec = testing::parse(testing::force_design());
  const CandidateEvaluator evaluator(spec);
  const DesignGrid grid = run_grid(evaluator, 2);
  ASSERT_TRUE(grid.best);
  const CandidateResult& best = grid.cells[*grid.best];
  EXPECT_TRUE(best.feasible);
  std::size_t feasible = 0;
  for (const auto& c : grid.cells) {
    if (!c.feasible) continue;
    ++feasible;
    EXPECT_GE(c.objective, best.objective);
    // Feasible means every environment's loop is dual and stable with the margin.
    for (const auto& p : c.pairs) {
      EXPECT_TRUE(p.dual && p.realizable && p.continuous_stable && p.sampled_ok);
      EXPECT_LE(p.spectral_radius, 1.0 - spec.constraints.radius_margin);
    }
  }
  EXPECT_EQ(feasible, grid.feasible);
  // Not everything is feasible: light, strongly damped designs (a high gain B/M) are unstable
  // at 1 kHz.
  EXPECT_LT(feasible, grid.cells.size());
  // The objective is the worst environment's settling estimate.
  const double T = 1.0 / spec.sample_rate;
  double worst = 0.0;
  for (const auto& p : best.pairs) worst = std::max(worst, settling_estimate(p.spectral_radius, T));
  EXPECT_EQ(best.objective, worst);
  EXPECT_EQ(settling_estimate(best.pairs[static_cast<std::size_t>(best.worst)].spectral_radius, T),
            worst);
}

}  // namespace
}  // namespace hic::impedance_design
