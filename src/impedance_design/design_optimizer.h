#pragma once
// The bounded search over every free parameter (docs/design.md, "Search"): NLopt's DIRECT-L
// (Gablonsky and Kelley 2001, deterministic and global over the box) on most of the budget,
// then Subplex (Rowan 1990, a local derivative-free method that tolerates the kinks where a
// constraint becomes active) from DIRECT-L's best point. Both minimise one number per
// candidate: the objective squashed into [-1, 1) when the candidate is feasible, and
// 1 + v / (1 + v) in [1, 2) for a candidate whose constraints fail by v (the summed relative
// excess, candidate_evaluation.h), so that any feasible candidate beats any infeasible one
// and the search is led back to feasibility. The answer is the best feasible candidate of all
// evaluated (CandidateEvaluator::better, earlier on ties): the same for a given file on every
// machine and thread count, since the evaluations run in NLopt's order on the calling thread.
#include <optional>
#include <vector>

#include "impedance_design/candidate_evaluation.h"

namespace hic::impedance_design {

struct OptimizerResult {
  std::optional<CandidateResult> best;  // the best feasible candidate evaluated
  int evaluations = 0;                  // candidates evaluated, both phases
  int feasible = 0;                     // of which feasible
  double seconds = 0.0;
  bool interrupted = false;  // stopped by a stop request (common/interrupt.h): no best
};

OptimizerResult optimize_design(const CandidateEvaluator& evaluator);

// A free parameter's value at the fraction u in [0, 1] of its range (geometric for a logspace
// range), and the inverse: the optimiser searches the unit box.
double range_point(const ParameterRange& range, double u);
double range_fraction(const ParameterRange& range, double value);

}  // namespace hic::impedance_design
