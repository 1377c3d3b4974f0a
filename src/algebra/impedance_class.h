#pragma once
// The three classes of impedance by their low-frequency behaviour (Defs. 3.1-3.3).
#include <string>

#include "algebra/rational.h"

namespace hic {

enum class ImpedanceClass {
  Inertial,    // |Z(0)| = 0 (Def. 3.1), e.g. a free mass m s; Z = 0 (free space) too
  Resistive,   // 0 < |Z(0)| < inf (Def. 3.2), e.g. a damper b
  Capacitive,  // |Z(0)| = inf (Def. 3.3), e.g. a spring k/s
};

// Read off the lowest-order non-negligible coefficients of num and den (Rational::limit_at_zero),
// so common factors such as s(s+1)/(s(s+2)) need not be cancelled first.
ImpedanceClass classify(const Rational& z);

std::string to_string(ImpedanceClass c);  // "inertial", "resistive", "capacitive"

}  // namespace hic
