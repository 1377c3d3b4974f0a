#include "engine/controller.h"

#include "engine/hic_controller.h"
#include "engine/joint_space_controller.h"
#include "engine/model.h"

namespace hic::engine {

std::unique_ptr<control::JointLaw> make_joint_law_on(const Model& model, plants::ControlledPlant& plant,
                                                 expr::SymbolTable& symbols) {
  const scenario::Scenario& s = model.spec();
  plants::JointActuated* joints = plant.joint_actuated();
  // VSMFC's bounds and the computed torque's model are the revolute-prismatic arm's.
  if (!joints || joints->joints() != 2) {
    throw InputError("a joint-space controller needs a two-joint arm plant",
                     {s.file, s.controller.pointer, std::nullopt});
  }
  std::vector<double> y0(static_cast<std::size_t>(plant.state_size()));
  plant.initial_state(y0.data());
  Eigen::VectorXd q0(joints->joints()), qd0(joints->joints());
  joints->joint_state(y0.data(), q0.data(), qd0.data());
  return control::make_joint_law(s, symbols, q0, model.vsmfc ? &*model.vsmfc : nullptr);
}

std::unique_ptr<Controller> make_controller(const Model& model, plants::ControlledPlant& plant,
                                            engine::StageMachine& machine,
                                            expr::SymbolTable& symbols) {
  const scenario::Scenario& s = model.spec();
  if (!s.controller.joint_space())
    return std::make_unique<HicController>(plant, machine, s.controller.delay_samples);
  return std::make_unique<JointSpaceController>(make_joint_law_on(model, plant, symbols),
                                                *plant.joint_actuated(), plant.axes());
}

}  // namespace hic::engine
