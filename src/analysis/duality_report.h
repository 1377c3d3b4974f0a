#pragma once
// The duality principle (section III-C, algebra/duality.h) checked for every stage and axis of
// a scenario, or for one environment/manipulator pair, with the sampled-data verdict at the
// scenario's controller rate; and its JSON form (the output of `check-duality --json`, also
// returned by the Python module's hicsim.check_duality).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algebra/duality.h"
#include "algebra/rational.h"
#include "analysis/sampled_data.h"
#include "scenario/scenario.h"

namespace hic::analysis {

struct DualityCheck {
  std::optional<std::string> stage;  // none for a pair given on its own
  int axis = 1;                      // 1-based
  std::string environment_text;
  std::string manipulator_text;
  Rational environment;
  Rational manipulator;
  DualityResult result;
  std::string reason;  // result.reason, placed: "stage 'push', axis 1: ..."
  // At the scenario's controller rate, with the realisation the simulator uses (docs/analysis.md);
  // none for a pair given on its own, which has no rate.
  std::optional<SampledDataResult> sampled;
  bool ok() const { return result.ok() && (!sampled || sampled->ok()); }
};

// One pair: the duality check of Ze and Zm for `mode` (no sampled-data verdict).
DualityCheck make_duality_check(std::optional<std::string> stage, int axis,
                                std::string environment_text, Rational environment,
                                std::string manipulator_text, Rational manipulator,
                                ControlMode mode);

// Every stage and axis of a scenario, stage-major, with the sampled-data verdicts.
std::vector<DualityCheck> duality_checks(const scenario::Scenario& scenario);

bool all_ok(const std::vector<DualityCheck>& checks);

// {"ok": ..., "checks": [...]}: the fields are listed in docs/duality.md.
nlohmann::json duality_report_json(const std::vector<DualityCheck>& checks, bool ok);

}  // namespace hic::analysis
