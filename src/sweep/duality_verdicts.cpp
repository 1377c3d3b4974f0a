#include "sweep/duality_verdicts.h"

#include <algorithm>

namespace hic::sweep {

DualityVerdicts duality_verdicts(const analysis::DesignCheckReport& checks) {
  DualityVerdicts out;
  out.checks = static_cast<int>(checks.axes.size());
  for (const auto& a : checks.axes) {
    out.ok = out.ok && a.duality.ok();
    if (a.sampled) {
      out.max_spectral_radius = std::max(out.max_spectral_radius, a.sampled->spectral_radius);
      out.sampled_ok = out.sampled_ok && a.sampled->ok();
    }
    if (a.ok()) continue;
    ++out.failed;
    if (out.reason.empty()) out.reason = a.reason;
  }
  return out;
}

}  // namespace hic::sweep
