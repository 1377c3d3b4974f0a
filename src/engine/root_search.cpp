#include "engine/root_search.h"

#include <algorithm>

namespace hic::sim {
namespace {
constexpr int kMaxRootIterations = 200;
}  // namespace

double earliest_root(const Plant& plant, double t, double h, const RootBracket& bracket,
                     double width, const StepInterpolant& interpolant, double* tmp, double* gm) {
  double earliest = 1.0;
  for (int i = 0; i < bracket.count; ++i) {
    if (!bracket.active[i] || bracket.g1[i] > 0.0) continue;
    double a = 0.0, b = 1.0, ga = bracket.g0[i], gb = bracket.g1[i];
    if (b > earliest) {
      // Only a crossing before the earliest so far matters: is it already crossed there?
      interpolant(earliest, tmp);
      plant.roots(t + earliest * h, tmp, gm);
      if (gm[i] > 0.0) continue;
      b = earliest;
      gb = gm[i];
    }
    int side = 0;
    for (int it = 0; it < kMaxRootIterations && b - a > width && gb < 0.0; ++it) {
      double c = b - gb * (b - a) / (gb - ga);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
      interpolant(c, tmp);
      plant.roots(t + c * h, tmp, gm);
      const double gc = gm[i];
      if (gc <= 0.0) {
        b = c;
        gb = gc;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = c;
        ga = gc;
        if (side == +1) gb *= 0.5;
        side = +1;
      }
    }
    earliest = std::min(earliest, b);
  }
  return earliest;
}

}  // namespace hic::sim
