#pragma once
// Verification by simulation (docs/design.md, "Verification"): the chosen design run through
// the library's run pipeline (analysis/run_pipeline.h, as `hic-sim run`) against the worst
// environment and the corners of the range, the measured metrics of docs/metrics.md beside the
// predicted ones (step_prediction.h, duality.h), and a warning where they disagree beyond the
// design's tolerance.
#include <optional>
#include <string>
#include <vector>

#include "impedance_design/candidate_evaluation.h"

namespace hic::impedance_design {

struct Comparison {
  // "steady_state_error", "overshoot_percent", "settling_time", "peak_force"
  std::string quantity;
  std::optional<double> predicted, measured;
  double allowed = 0.0;  // the largest |predicted - measured| that agrees
  bool agrees = true;
};

struct VerifiedRun {
  int environment = 0;      // index into the evaluator's environments
  std::string label;
  std::string outcome;      // the run's outcome word
  bool complete = false;    // every sample simulated
  double step = 0.0;        // the run's measured step (N or m/s)
  std::vector<Comparison> comparisons;
  bool agrees() const;  // complete, and every comparison agrees
};

// The environments to simulate: the worst one of `best` first, then every other of the range
// when it has at most 8, else its first and last.
std::vector<int> verification_environments(const CandidateResult& best, std::size_t count);

// `best` evaluated in detail (CandidateEvaluator::evaluate(..., true)).
std::vector<VerifiedRun> verify_design(const CandidateEvaluator& evaluator,
                                       const CandidateResult& best);

// One line per disagreement: "k=500: overshoot_percent predicted 12.1, simulated 18.4 ...".
std::vector<std::string> verification_warnings(const std::vector<VerifiedRun>& runs,
                                               double tolerance);

}  // namespace hic::impedance_design
