#pragma once
// The grid search over the chart's two free parameters (docs/design.md, "Search"), the others
// held at given values: every point of the product grid evaluated against every environment
// by `threads` workers, each result stored at its own index, so the grid and the chosen design
// are the same whatever the thread count.
// A stop request (common/interrupt.h: SIGINT, or Python's Ctrl-C polled on the calling thread)
// ends it between candidates, `interrupted` and without a best design.
#include <cstddef>
#include <optional>
#include <vector>

#include "impedance_design/candidate_evaluation.h"

namespace hic::impedance_design {

struct DesignGrid {
  std::vector<double> x, y;             // the chart's two parameters' values (file order)
  std::vector<double> through;          // every free value; the grid replaces the first two
  std::vector<CandidateResult> cells;   // cells[j * x.size() + i] at (x[i], y[j])
  std::optional<std::size_t> best;      // the feasible cell with the best objective
  std::size_t feasible = 0;             // number of feasible cells
  double seconds = 0.0;                 // wall time of the evaluation
  bool interrupted = false;             // stopped by a stop request: cells are incomplete
  const CandidateResult& at(std::size_t i, std::size_t j) const { return cells[j * x.size() + i]; }
};

// threads <= 0: std::thread::hardware_concurrency(). `through`: the values of the free
// parameters beyond the first two (all of them may be given; empty for a two-parameter design).
DesignGrid run_grid(const CandidateEvaluator& evaluator, int threads,
                    std::vector<double> through = {});

}  // namespace hic::impedance_design
