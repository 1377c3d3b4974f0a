#pragma once
// A design study from file to answer (docs/design.md): the search (the optimiser over every
// free parameter when the file asks for it, then the chart's grid through its optimum), the
// chosen design
// evaluated in detail per environment, its verification by simulation, and the report
// (text table and JSON) that `hic-sim design` and hicsim.design print.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impedance_design/candidate_evaluation.h"
#include "impedance_design/design_grid.h"
#include "impedance_design/design_optimizer.h"
#include "impedance_design/design_verification.h"

namespace hic::impedance_design {

struct StudyOptions {
  int threads = 0;       // 0: all cores
  bool verify = true;    // and the design file's verify.simulate
};

class DesignStudy {
 public:
  DesignStudy(const DesignSpec& spec, const StudyOptions& options);
  const DesignSpec& spec() const { return *spec_; }
  const CandidateEvaluator& evaluator() const { return evaluator_; }
  const DesignGrid& grid() const { return grid_; }
  // The optimiser's search (none for a grid search).
  const std::optional<OptimizerResult>& optimizer() const { return optimizer_; }
  const std::optional<CandidateResult>& best() const { return best_; }  // in detail
  const std::vector<VerifiedRun>& verification() const { return verification_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool feasible() const { return best_.has_value(); }
  // Stopped by a stop request during the search: no best design, no verification.
  bool interrupted() const { return interrupted_; }

  nlohmann::json report_json() const;
  std::string report_text() const;
  // The ready-to-run scenario of the chosen design (none when nothing is feasible).
  std::optional<nlohmann::json> scenario_document() const;

 private:
  const DesignSpec* spec_;
  CandidateEvaluator evaluator_;
  std::optional<OptimizerResult> optimizer_;
  DesignGrid grid_;
  bool interrupted_ = false;
  std::optional<CandidateResult> best_;
  bool by_grid_ = true;  // the chosen design is the grid's best cell, not the optimiser's
  const char* found_by() const { return by_grid_ ? "grid" : "optimizer"; }
  std::vector<VerifiedRun> verification_;
  std::vector<std::string> warnings_;

  void choose_best();
  void warn_on_edges();
  void verify(const StudyOptions& options);
};

}  // namespace hic::impedance_design
