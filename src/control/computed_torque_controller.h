#pragma once
// Inverse-dynamics (computed-torque) tracking of the reference model with the controller's
// model of the arm (scenario controller_model), for comparison with VSMFC:
//   u = M^(q) (qr_dd + Kd e_d + Kp e) + C^(q, qd) + G^(q) + J(q)^T F
// With an exact model the error obeys e_dd + Kd e_d + Kp e = 0 (up to the sample hold); with
// a payload mismatch it settles, for a constant reference, at e = M^^-1 (G - G^) / Kp.
#include "model/revolute_prismatic_arm.h"
#include "control/joint_tracking.h"

namespace hic::sim {

class ComputedTorqueController final : public JointController {
 public:
  ComputedTorqueController(const scenario::Scenario& scenario, expr::SymbolTable& symbols,
                           const Eigen::Vector2d& q0);

  Eigen::Vector2d torque(double t, const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                         const Eigen::Vector2d& F) override;
  const JointReference& reference() const override { return tracker_.reference(); }
  std::vector<std::string> columns() const override;
  void values(double* out) const override;
  std::vector<JointSummary> summary(double simulated_time) const override {
    return tracker_.summary(simulated_time);
  }

 private:
  JointTracker tracker_;
  model::ArmParameters model_;
  Eigen::Vector2d Kp_, Kd_;  // 1/s^2, 1/s
};

}  // namespace hic::sim
