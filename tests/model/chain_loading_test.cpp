// Real arms as users bring them (issue 21): inverse kinematics that stays inside the joint
// limits, the links below the tip lumped into it, a payload on the tip, and refusals that
// name every joint at fault.
//
// References: the lumped chain against the same URDF with the tip moved to the last link
// below it (KDL merges fixed segments itself, so D and g there are KDL's own); a point-mass
// payload against the same mass written as one more fixed URDF link; IK results against the
// forward kinematics (1e-12 m) and the ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/error.h"
#include "model/operational_space.h"
#include "model/serial_chain.h"
#include "model/urdf_chain.h"

namespace hic::model {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

std::string model_path(const std::string& file) {
  return std::string(HIC_SOURCE_DIR) + "/models/" + file;
}

// --- inverse kinematics inside the ranges ----------------------------------------------------

void expect_inside_and_at(const SerialChain& chain, const TaskSpace& task, const VectorXd& q,
                          const JointRanges& r, const Eigen::Vector2d& x) {
  for (int j = 0; j < chain.joints(); ++j) {
    EXPECT_TRUE(r.contains(j, q(j))) << "joint " << j << " " << q(j);
  }
  EXPECT_LT((task_position(chain, task, q) - x).norm(), 1e-12);
}

// The planar 3R (links 0.5, 0.4, 0.3 m) reaching (0.8, 0.6) from zeros: unconstrained, the
// nearest branch has q3 = 0.58 rad; with q3 in [-0.2, 0.2] another solution lies inside.
TEST(InverseKinematicsInRanges, StaysInsideAndReaches) {
  const SerialChain chain(urdf_chain_from_file(model_path("planar_3r.urdf"), "base", "tool"),
                          Vector3d(0, -9.81, 0));
  const TaskSpace task{{0, 1}};
  const Eigen::Vector2d x(0.8, 0.6);
  const VectorXd start = VectorXd::Zero(3);
  const VectorXd free = inverse_kinematics(chain, task, x, start, JointRanges::none(3));
  ASSERT_GT(free(2), 0.2);  // the case is not vacuous
  JointRanges r = JointRanges::of_urdf(chain);
  r.lower(2) = -0.2;
  r.upper(2) = 0.2;
  expect_inside_and_at(chain, task, inverse_kinematics(chain, task, x, start, r), r, x);
}

// A start outside the ranges is clamped first: the result is inside.
TEST(InverseKinematicsInRanges, StartOutsideIsClampedIn) {
  const SerialChain chain(urdf_chain_from_file(model_path("planar_3r.urdf"), "base", "tool"),
                          Vector3d(0, -9.81, 0));
  const TaskSpace task{{0, 1}};
  const Eigen::Vector2d x(0.7, 0.7);
  VectorXd start(3);
  start << 0.1, 2.95, -2.95;  // q2, q3 beyond +-2.8 (the URDF's limits)
  expect_inside_and_at(chain, task, inverse_kinematics(chain, task, x, start),
                       JointRanges::of_urdf(chain), x);
}

// Out of reach inside the ranges: a refusal naming the joints held at a bound.
TEST(InverseKinematicsInRanges, RefusalNamesTheJointsAtTheirLimits) {
  const SerialChain chain(urdf_chain_from_file(model_path("planar_3r.urdf"), "base", "tool"),
                          Vector3d(0, -9.81, 0));
  const TaskSpace task{{0, 1}};
  JointRanges r = JointRanges::of_urdf(chain);
  r.lower(1) = r.lower(2) = -1.0;
  r.upper(1) = r.upper(2) = 1.0;  // the arm cannot fold below a radius of 0.85 m
  try {
    inverse_kinematics(chain, task, Eigen::Vector2d(0.6, 0.5), VectorXd::Zero(3), r);
    ADD_FAILURE() << "no refusal";
  } catch (const std::domain_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("joint 'j2' at its upper limit 1"), std::string::npos) << m;
    EXPECT_NE(m.find("joint 'j3' at its upper limit 1"), std::string::npos) << m;
  }
}

// --- links below the tip, payload ---------------------------------------------------------

// base -j1-> l1 -j2-> l2 (the chosen tip) -wrist(revolute)-> hand -fixed-> finger
const char* kArmWithHand = R"(<?xml version="1.0"?>
<robot name="hand">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="l2"><inertial><origin xyz="0.15 0 0"/><mass value="1"/>
    <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="wrist" type="revolute"><parent link="l2"/><child link="hand"/>
    <origin xyz="0.3 0 0.02" rpy="0.3 -0.2 0.1"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="hand"><inertial><origin xyz="0.05 0.01 0" rpy="0.2 0 0"/><mass value="0.73"/>
    <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/></inertial></link>
  <joint name="finger_mount" type="fixed"><parent link="hand"/><child link="finger"/>
    <origin xyz="0.08 0 0"/></joint>
  <link name="finger"><inertial><origin xyz="0.02 0 0"/><mass value="0.1"/>
    <inertia ixx="1e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial></link>
</robot>)";

// The same URDF with the wrist fixed at 0: the chain to "finger" is then KDL's own merge.
std::string with_fixed_wrist() {
  std::string t = kArmWithHand;
  const std::string from = R"(<joint name="wrist" type="revolute">)";
  t.replace(t.find(from), from.size(), R"(<joint name="wrist" type="fixed">)");
  return t;
}

void expect_same_dynamics(const SerialChain& a, const SerialChain& b, double tol) {
  ASSERT_EQ(a.joints(), b.joints());
  MatrixXd Da, Db;
  VectorXd ga, gb;
  for (const double s : {0.0, 0.7, -1.3}) {
    const VectorXd q = VectorXd::Constant(a.joints(), s) + VectorXd::LinSpaced(a.joints(), 0.0, 0.4);
    a.mass_matrix(q, Da);
    b.mass_matrix(q, Db);
    a.gravity_torque(q, ga);
    b.gravity_torque(q, gb);
    EXPECT_LT((Da - Db).cwiseAbs().maxCoeff(), tol) << Da << "\n" << Db;
    EXPECT_LT((ga - gb).cwiseAbs().maxCoeff(), tol) << ga.transpose() << " / " << gb.transpose();
    // the recursive dynamics carries the same inertia
    const VectorXd zero = VectorXd::Zero(a.joints());
    VectorXd h(a.joints());
    a.recursive().kinematics(q.data(), zero.data());
    a.recursive().bias_torque(h.data());
    EXPECT_LT((h - gb).cwiseAbs().maxCoeff(), tol);
  }
}

TEST(LinksBelowTip, LumpedByDefaultAsKdlMergesFixedLinks) {
  const Vector3d g(0, 0, -9.81);
  const UrdfChain lumped = urdf_chain_from_text(kArmWithHand, "base", "l2", "hand.urdf");
  EXPECT_EQ(lumped.lumped_links, (std::vector<std::string>{"hand", "finger"}));
  const SerialChain a(lumped, g);
  const SerialChain b(urdf_chain_from_text(with_fixed_wrist(), "base", "finger", "fixed.urdf"), g);
  expect_same_dynamics(a, b, 1e-12);
}

TEST(LinksBelowTip, DropLeavesThemOutAndTheGravityErrorIsTheHandsWeight) {
  const Vector3d g(0, 0, -9.81);
  const UrdfChain dropped = urdf_chain_from_text(kArmWithHand, "base", "l2", "hand.urdf", false);
  EXPECT_TRUE(dropped.lumped_links.empty());
  const SerialChain a(urdf_chain_from_text(kArmWithHand, "base", "l2", "hand.urdf"), g);
  const SerialChain d(dropped, g);
  // arm horizontal (q = 0): joint 2's axis is horizontal, the hand and finger hang off it
  VectorXd ga, gd;
  a.gravity_torque(VectorXd::Zero(2), ga);
  d.gravity_torque(VectorXd::Zero(2), gd);
  EXPECT_GT(std::abs(ga(1) - gd(1)), 0.73 * 9.81 * 0.3);  // at least the hand at the wrist
}

TEST(Payload, PointMassEqualsOneMoreFixedLink) {
  const Vector3d g(0.3, -1.0, -9.81);
  UrdfChain with = urdf_chain_from_text(kArmWithHand, "base", "l2", "hand.urdf", false);
  add_tip_inertia(with, KDL::RigidBodyInertia(1.5, KDL::Vector(0.1, -0.02, 0.03)));
  std::string t = kArmWithHand;
  const std::string end = "</robot>";
  t.replace(t.find(end), end.size(), R"(<joint name="payload_mount" type="fixed">
    <parent link="l2"/><child link="payload"/><origin xyz="0.1 -0.02 0.03"/></joint>
  <link name="payload"><inertial><mass value="1.5"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
</robot>)");
  const SerialChain a(with, g);
  const SerialChain b(urdf_chain_from_text(t, "base", "payload", "p.urdf", false), g);
  expect_same_dynamics(a, b, 1e-12);
}

// --- every offending joint named ---------------------------------------------------------

TEST(UrdfRefusal, NamesEveryJointWithNegativeFriction) {
  std::string t = kArmWithHand;
  for (const char* j : {"j1", "j2"}) {
    const std::string tag = std::string("<joint name=\"") + j + "\" type=\"revolute\">";
    t.replace(t.find(tag), tag.size(), tag + "<dynamics friction=\"-0.4\"/>");
  }
  try {
    urdf_chain_from_text(t, "base", "l2", "six.urdf");
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    const std::string m = e.message();
    EXPECT_NE(m.find("<joint name=\"j1\" type=\"revolute\">, <joint name=\"j2\" type=\"revolute\">"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("<dynamics friction>: must be finite and >= 0"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hic::model
