#pragma once
// The split Zm = M s + Zrem with M > 0 and Zrem proper (eqs. 16, 22): the form in which the
// outer loops (17) and (23) need no differentiators.
#include <optional>
#include <string>

#include "algebra/rational.h"

namespace hic {

struct ImpedanceSplit {
  double M = 0.0;  // apparent inertia of the manipulator port (kg, or kg m^2 for a rotation)
  Rational Zrem;   // the proper remainder Zm - M s (N s/m), reduced
};

struct SplitResult {
  std::optional<ImpedanceSplit> split;  // empty when Zm cannot be realised
  std::string reason;                   // why not, in a control engineer's words; "" when ok
};

// Zm is reduced first, then num = (M s + q0) den + r by polynomial division, so
// Zrem = q0 + r/den. Refused: a proper Zm (relative degree >= 0: no M s term), M <= 0,
// and relative degree < -1 (Zrem would be improper).
SplitResult split_inertia(const Rational& Zm);

}  // namespace hic
