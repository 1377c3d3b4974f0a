#pragma once
// check-duality's verdicts for a whole scenario, condensed to a row's cells: the duality
// principle, realizability and continuous closed-loop stability per stage and axis
// (algebra/duality.h) and the sampled-data stability at the controller rate
// (analysis/sampled_data.h), as `hic-sim check-duality` computes them.
#include <string>

#include "engine/model.h"

namespace hic::sweep {

struct DualityVerdicts {
  int checks = 0;   // stage-axis pairs (0 for joint-space controllers)
  int failed = 0;   // pairs failing any continuous rule or the sampled-data check
  bool ok = true;   // continuous rules, every pair
  bool sampled_ok = true;
  double max_spectral_radius = 0.0;  // over the pairs checked at the sample rate
  std::string reason;  // the first failure, placed "stage 'press', axis 1: ..."
};

DualityVerdicts duality_verdicts(const engine::Model& model);

}  // namespace hic::sweep
