#pragma once
// check-duality's verdicts for a whole scenario, condensed to a row's cells: the design checks
// the run pipeline made (analysis/design_checks.h, the one implementation) summed over the
// stages and axes.
#include <string>

#include "analysis/design_checks.h"

namespace hic::sweep {

struct DualityVerdicts {
  int checks = 0;   // stage-axis pairs (0 for joint-space controllers)
  int failed = 0;   // pairs failing any continuous rule or the sampled-data check
  bool ok = true;   // continuous rules, every pair
  bool sampled_ok = true;
  double max_spectral_radius = 0.0;  // over the pairs checked at the sample rate
  std::string reason;  // the first failing pair's reasons, placed "stage 'press', axis 1: ..."
};

DualityVerdicts duality_verdicts(const analysis::DesignCheckReport& checks);

}  // namespace hic::sweep
