#pragma once
// The controller of a scenario: HIC, or a joint-space tracking law (VSMFC, computed torque;
// docs/vsmfc.md), and its sample rate.
#include <optional>
#include <string>
#include <vector>

#include "scenario/gravity.h"
#include "scenario/signal_spec.h"

namespace hic::scenario {

// --- joint-space tracking controllers (VSMFC, computed torque; docs/vsmfc.md) ---------------
// Units per joint i: joint 1 rad (torque N m), joint 2 m (force N). "rad|m" below means the
// joint's own unit.

// One joint of a joint-space tracking controller: the reference model (3a) for that joint,
//   qr_dd = Ar1 qr + Ar2 qr_d + Br2 r                (from wn, zeta: -wn^2, -2 zeta wn, wn^2)
// driven by r(t), and the gains of the controller in use.
struct JointTrackingSpec {
  double Ar1 = 0.0;                        // 1/s^2 (< 0 for a stable model)
  double Ar2 = 0.0;                        // 1/s   (< 0)
  double Br2 = 0.0;                        // 1/s^2
  Signal r;                                // rad|m, reference input, absolute clock (t, parameters)
  std::optional<double> initial_position;  // rad|m, qr(0); default: the arm's q(0)
  double initial_velocity = 0.0;           // rad/s|m/s, qr_d(0)
  // VSMFC: s = c e + e_d (eq. 6 with G = [C I]), e = qr - q (eq. 5)
  double c = 0.0;    // 1/s (> 0): the sliding dynamics e_d = -c e
  double eta = 0.0;  // rad/s^2|m/s^2 (> 0): reaching rate, s ds/dt <= -eta |s|
  double phi = 0.0;  // rad/s|m/s (>= 0): boundary-layer width in s; 0 = pure switching
  // computed torque: qdd_cmd = qr_dd + Kd e_d + Kp e
  double Kp = 0.0;  // 1/s^2
  double Kd = 0.0;  // 1/s
  std::string pointer;
};

// Element-wise bounds, over the task's range, of the terms of the plant (1)
//   J(q) qdd = G(q) g + F(q, qd) + u
// (for the arm: J = M(q), G g = -gravity(q), F = -C(q, qd) plus any unmodelled torque,
// such as the tool's spring).
struct JointBounds {
  double J_low[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // kg m^2 (1,1), kg m (1,2 / 2,1), kg (2,2)
  double J_high[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  double gravity_low[2] = {0.0, 0.0};  // N m, N: bounds of G(q) g
  double gravity_high[2] = {0.0, 0.0};
  double F_low[2] = {0.0, 0.0};  // N m, N: bounds of F(q, qd)
  double F_high[2] = {0.0, 0.0};
  std::string pointer;
};

// Plant-parameter and state ranges from which hic-sim derives JointBounds for the arm
// (docs/vsmfc.md, "Bounds from a parameter range").
struct ArmRange {
  double I1[2] = {0.0, 0.0};           // kg m^2, [low, high]
  double m2[2] = {0.0, 0.0};           // kg
  double q1[2] = {0.0, 0.0};           // rad, the task's range of q1
  double q2[2] = {0.0, 0.0};           // m, the task's range of q2
  double qd_max[2] = {0.0, 0.0};       // rad/s, m/s: |q1d|, |q2d| bounds over the task
  double disturbance[2] = {0.0, 0.0};  // N m, N: bound of unmodelled joint torques (tool)
  double g = kStandardGravity;         // m/s^2
  std::string pointer;
};

struct ControllerSpec {
  enum class Kind { Hic, Vsmfc, ComputedTorque };
  enum class Discretization { Zoh, Tustin };
  Kind kind = Kind::Hic;
  double sample_rate = 1000.0;                   // Hz
  Discretization zrem = Discretization::Tustin;  // how Zrem becomes a discrete filter
  // Hic on a port plant: whole samples between a measurement and the actuation computed from
  // it (engine/actuation_delay.h); the sampled-data analysis models the same delay.
  int delay_samples = 0;
  // Vsmfc and ComputedTorque (revolute-prismatic arm only): one entry per joint.
  std::vector<JointTrackingSpec> joints;
  // Vsmfc: the bounds, given or derived from `range` (exactly one of the two in the file).
  std::optional<JointBounds> bounds;
  std::optional<ArmRange> range;
  std::string pointer;  // of the controller object
  bool joint_space() const { return kind != Kind::Hic; }
};

}  // namespace hic::scenario
