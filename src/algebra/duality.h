#pragma once
// The duality principle of section III-C: the manipulator must respond as the dual of the
// environment, which gives zero steady-state error to a step (eqs. 6-9). docs/duality.md.
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "algebra/impedance_class.h"
#include "algebra/rational.h"

namespace hic {

enum class ControlMode {
  Position,  // Norton port: v = Zm/(Zm+Ze) v_m + 1/(Zm+Ze) F_e (eq. 14)
  Force,     // Thevenin port: F = Ze/(Zm+Ze) F_m - Ze Zm/(Zm+Ze) v_e (eq. 19, sign corrected)
};

std::string to_string(ControlMode mode);  // "position", "force"
// "position" or "force"; throws InputError naming the word and the nearest choice.
ControlMode parse_control_mode(std::string_view word);

// A closed-loop pole counts as stable when Re p < -kStabilityTolerance * max(1, |p|)
// (p in rad/s): round-off puts the poles of an undamped loop at Re ~ 1e-14 |p|, and a time
// constant beyond 1e9 s is no decay at all.
inline constexpr double kStabilityTolerance = 1e-9;

struct DualityResult {
  ImpedanceClass environment_class = ImpedanceClass::Inertial;
  ImpedanceClass manipulator_class = ImpedanceClass::Inertial;
  ControlMode mode = ControlMode::Position;
  bool dual = false;                 // the table of docs/duality.md
  bool realizable = false;           // Zm = M s + Zrem, M > 0, Zrem proper (eqs. 16, 22)
  std::string realizability_reason;  // "" when realizable
  bool closed_loop_stable = false;   // roots of the reduced numerator of Zm + Ze
  std::vector<std::complex<double>> closed_loop_poles;  // rad/s
  // Unit-step error: velocity error v - v_m (m/s, eq. 7) under position control, force error
  // F - F_m (N, eq. 9) under force control; nullopt when the loop is not asymptotically stable.
  std::optional<double> steady_state_error;
  std::string reason;  // every failed rule, "; "-separated; "" when everything passes
  bool ok() const { return dual && realizable && closed_loop_stable; }
};

DualityResult check_duality(const Rational& Ze, const Rational& Zm, ControlMode mode);

}  // namespace hic
