#include "algebra/duality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algebra/realization.h"
#include "common/did_you_mean.h"
#include "common/error.h"

namespace hic {

namespace {

// The duality table (section III-C; docs/duality.md).
bool is_dual(ImpedanceClass environment, ImpedanceClass manipulator, ControlMode mode) {
  switch (environment) {
    case ImpedanceClass::Capacitive:
      return mode == ControlMode::Force && manipulator != ImpedanceClass::Capacitive;
    case ImpedanceClass::Inertial:
      return mode == ControlMode::Position && manipulator != ImpedanceClass::Inertial;
    case ImpedanceClass::Resistive:
      return mode == ControlMode::Position ? manipulator == ImpedanceClass::Capacitive
                                           : manipulator == ImpedanceClass::Inertial;
  }
  return false;
}

// The rule a non-dual pair breaks.
std::string broken_rule(ImpedanceClass environment, ImpedanceClass manipulator, ControlMode mode) {
  const std::string zm_is = "; Zm is " + to_string(manipulator);
  const bool position = mode == ControlMode::Position;
  switch (environment) {
    case ImpedanceClass::Capacitive:
      if (position) {
        return "capacitive environment requires force control, but the axis is "
               "position-controlled";
      }
      return "capacitive environment under force control requires a non-capacitive "
             "manipulator impedance (Zm(0) finite)" +
             zm_is;
    case ImpedanceClass::Inertial:
      if (!position) {
        return "inertial environment requires position control, but the axis is "
               "force-controlled";
      }
      return "inertial environment under position control requires a non-inertial "
             "manipulator impedance (Zm(0) non-zero)" +
             zm_is;
    case ImpedanceClass::Resistive:
      if (position) {
        return "resistive environment under position control requires a capacitive "
               "manipulator impedance (Zm(0) infinite)" +
               zm_is;
      }
      return "resistive environment under force control requires an inertial manipulator "
             "impedance (Zm(0) = 0)" +
             zm_is;
  }
  return "";
}

std::string format_complex(std::complex<double> z) {
  constexpr int kDigits = 4;
  if (z.imag() == 0.0) return format_number(z.real(), kDigits);
  const std::string imag = format_number(std::abs(z.imag()), kDigits) + "j";
  if (z.real() == 0.0) return (z.imag() < 0 ? "-" : "") + imag;
  return format_number(z.real(), kDigits) + (z.imag() < 0 ? "-" : "+") + imag;
}

bool is_stable_pole(std::complex<double> p) {
  return p.real() < -kStabilityTolerance * std::max(1.0, std::abs(p));
}

// "closed loop is unstable: pole at 0.5+2j" (or "only marginally stable"), "" when stable.
std::string stability_reason(const std::vector<std::complex<double>>& poles) {
  std::vector<std::complex<double>> bad;
  bool growing = false;
  for (const auto& p : poles) {
    if (is_stable_pole(p)) continue;
    bad.push_back(p);
    growing = growing || p.real() > kStabilityTolerance * std::max(1.0, std::abs(p));
  }
  if (bad.empty()) return "";
  std::string list;
  for (const auto& p : bad) list += (list.empty() ? "" : ", ") + format_complex(p);
  return std::string(growing ? "closed loop is unstable: "
                             : "closed loop is only marginally "
                               "stable: ") +
         (bad.size() == 1 ? "pole at " : "poles at ") + list;
}

double limit_value(const Limit& limit) {
  return limit.is_finite() ? limit.value : limit.value * std::numeric_limits<double>::infinity();
}

void append(std::string& reasons, const std::string& reason) {
  if (reason.empty()) return;
  reasons += (reasons.empty() ? "" : "; ") + reason;
}

}  // namespace

std::string to_string(ControlMode mode) {
  return mode == ControlMode::Position ? "position" : "force";
}

ControlMode parse_control_mode(std::string_view word) {
  if (word == "position") return ControlMode::Position;
  if (word == "force") return ControlMode::Force;
  throw InputError("unknown control mode '" + std::string(word) + "'" +
                   did_you_mean(word, {"position", "force"}) + "; expected 'position' or 'force'");
}

DualityResult check_duality(const Rational& Ze, const Rational& Zm, ControlMode mode) {
  DualityResult result;
  result.environment_class = classify(Ze);
  result.manipulator_class = classify(Zm);
  result.mode = mode;
  result.dual = is_dual(result.environment_class, result.manipulator_class, mode);

  const SplitResult split = split_inertia(Zm);
  result.realizable = split.split.has_value();
  result.realizability_reason = split.reason;

  // Closed-loop poles: roots of the numerator of Zm + Ze, common factors cancelled (eqs. 6, 8).
  const Rational sum = (Zm + Ze).reduced();
  std::string stability;
  if (sum.is_zero()) {
    stability = "Zm + Ze is identically zero, so the closed loop (eqs. 6, 8) is undefined";
  } else {
    result.closed_loop_poles = sum.num().roots();
    stability = stability_reason(result.closed_loop_poles);
  }
  result.closed_loop_stable = stability.empty();

  if (result.closed_loop_stable) {
    // e = lim_{s->0} -Ze/(Zm+Ze) (eq. 7) or -Zm/(Zm+Ze) (eq. 9), as a limit of the reduced
    // function so that Ze(0) = Zm(0) = inf still gives a finite number.
    const Rational& own = mode == ControlMode::Position ? Ze : Zm;
    // Not reduced(): cancelling by root matching perturbs coefficients, and the limit reads
    // the lowest-order coefficients directly, so an exact zero (Ze(0) = 0) stays exact.
    result.steady_state_error = limit_value(((-own) / sum).limit_at_zero());
  }

  if (!result.dual) {
    std::string rule = broken_rule(result.environment_class, result.manipulator_class, mode);
    if (result.steady_state_error) {
      rule += ", so the step error is " + format_number(*result.steady_state_error, 3);
    }
    append(result.reason, rule);
  }
  append(result.reason, result.realizability_reason);
  append(result.reason, stability);
  return result;
}

}  // namespace hic
