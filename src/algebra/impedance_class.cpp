#include "algebra/impedance_class.h"

namespace hic {

ImpedanceClass classify(const Rational& z) {
  const Limit at_zero = z.limit_at_zero();
  if (!at_zero.is_finite()) return ImpedanceClass::Capacitive;
  return at_zero.value == 0.0 ? ImpedanceClass::Inertial : ImpedanceClass::Resistive;
}

std::string to_string(ImpedanceClass c) {
  switch (c) {
    case ImpedanceClass::Inertial:
      return "inertial";
    case ImpedanceClass::Resistive:
      return "resistive";
    case ImpedanceClass::Capacitive:
      return "capacitive";
  }
  return "unknown";
}

}  // namespace hic
