#include "sweep/duality_verdicts.h"

#include <algorithm>

#include "algebra/duality.h"
#include "analysis/sampled_data.h"

namespace hic::sweep {

DualityVerdicts duality_verdicts(const engine::Model& model) {
  const scenario::Scenario& scenario = model.spec();
  DualityVerdicts out;
  std::vector<bool> realizable;
  std::vector<bool> pair_ok;
  for (const auto& stage : scenario.stages) {
    for (std::size_t i = 0; i < stage.axes.size(); ++i) {
      const auto& axis = stage.axes[i];
      const DualityResult r = check_duality(axis.environment.Z, axis.manipulator.Z, axis.mode);
      realizable.push_back(r.realizable);
      pair_ok.push_back(r.ok());
      out.ok = out.ok && r.ok();
      if (!r.ok() && out.reason.empty())
        out.reason = "stage '" + stage.name + "', axis " + std::to_string(i + 1) + ": " + r.reason;
    }
  }
  out.checks = static_cast<int>(pair_ok.size());
  // scenario_ports comes in the same stage-major order (as in cmd_check_duality.cpp).
  const auto ports = analysis::scenario_ports(model);
  for (std::size_t k = 0; k < ports.size() && k < realizable.size(); ++k) {
    if (!realizable[k]) continue;
    const auto sampled = analysis::sampled_data_stability(ports[k].port);
    out.max_spectral_radius = std::max(out.max_spectral_radius, sampled.spectral_radius);
    if (sampled.ok()) continue;
    out.sampled_ok = false;
    pair_ok[k] = false;
    if (out.reason.empty())
      out.reason = "stage '" + ports[k].stage + "', axis " + std::to_string(ports[k].axis) + ": " +
                   sampled.message;
  }
  out.failed = static_cast<int>(std::count(pair_ok.begin(), pair_ok.end(), false));
  return out;
}

}  // namespace hic::sweep
