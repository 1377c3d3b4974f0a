#pragma once
// A rigid body's pose and twist in the base frame, at its reference point: the tool's state
// (rigid_tool.h), the peg's against the solids (contact_geometry/peg_contact.h) and the arm's
// tool frame at the wrist.
#include <Eigen/Core>

namespace hic::model {

struct RigidBodyState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // m, the reference point
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // the body's axes
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      // m/s, of p
  Eigen::Vector3d w = Eigen::Vector3d::Zero();      // rad/s
};

}  // namespace hic::model
