#pragma once
// Joint limits as stiff one-sided stops (docs/arm-model.md, "Joint limits"): beyond a limit
// a spring-damper pushes the joint back, tau = k (limit - q) - c qd, never pulling. Engaging
// and releasing a stop are events found by CVODE's root finding, like contact:
//   free side:  g = q - low  (or high - q), falling through 0 engages the stop;
//   engaged:    g = the stop's push,        falling through 0 releases it.
// k: 1e4 N m/rad (joint 1) and 1e5 N/m (joint 2); c critically damps the stop with the
// joint's largest inertia within the limits.
#include <Eigen/Core>

#include "model/revolute_prismatic_arm.h"
#include "scenario/scenario.h"

namespace hic::sim {

class JointStops {
 public:
  static constexpr int kRootCount = 4;  // per joint: the low side, then the high side

  JointStops(const scenario::Limits2& limits, const model::ArmParameters& arm);
  void initialise(const Eigen::Vector2d& q);  // a joint outside its range starts engaged
  void roots(const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double* g) const;
  bool on_roots(const int* directions);  // true when a stop engaged or released
  Eigen::Vector2d torque(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const;  // N m, N
  // Bit 2j: joint j+1 on its low stop; bit 2j+1: on its high stop.
  int engaged_mask() const;

 private:
  double push(int side, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const;

  double limit_[4];     // q1 low, q1 high, q2 low, q2 high (rad, m)
  double k_[2], c_[2];  // stop stiffness and damping per joint
  bool engaged_[4] = {false, false, false, false};
};

}  // namespace hic::sim
