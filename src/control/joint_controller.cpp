#include "control/joint_controller.h"

#include "control/computed_torque_controller.h"
#include "control/vsmfc_controller.h"

namespace hic::sim {

std::unique_ptr<JointController> make_joint_controller(const scenario::Scenario& scenario,
                                                       expr::SymbolTable& symbols,
                                                       const Eigen::Vector2d& q0) {
  if (scenario.controller.kind == scenario::ControllerSpec::Kind::Vsmfc) {
    return std::make_unique<VsmfcController>(scenario, symbols, q0);
  }
  return std::make_unique<ComputedTorqueController>(scenario, symbols, q0);
}

}  // namespace hic::sim
