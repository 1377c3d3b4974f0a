// What the URDF-to-KDL conversion refuses, and that each message names the URDF element (or
// link) at fault and the file. One small robot, edited per case.
#include "model/urdf_chain.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace hic::model {
namespace {

// base -j1(revolute)-> l1 -j2(JOINT2)-> l2
std::string robot(const std::string& joint2_type, const std::string& joint2_extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j2" type=")" +
         joint2_type + R"(">
    <parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>)" +
         joint2_extra + R"(
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)";
}

std::string error_of(const std::string& text, const std::string& base = "base",
                     const std::string& tip = "l2") {
  try {
    urdf_chain_from_text(text, base, tip, "robot.urdf");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "robot.urdf");
    return e.message();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(UrdfChain, AcceptsRevolutePrismaticContinuousFixed) {
  for (const char* type : {"revolute", "prismatic", "continuous"}) {
    EXPECT_EQ(urdf_chain_from_text(robot(type), "base", "l2", "r").joints.size(), 2u) << type;
  }
  const UrdfChain fixed = urdf_chain_from_text(robot("fixed"), "base", "l2", "r");
  EXPECT_EQ(fixed.joints.size(), 1u);
  EXPECT_EQ(fixed.chain.getNrOfSegments(), 2u);
}

TEST(UrdfChain, RefusesFloatingAndPlanarJointsNamingTheElement) {
  EXPECT_NE(error_of(robot("floating")).find("<joint name=\"j2\" type=\"floating\">"),
            std::string::npos);
  EXPECT_NE(error_of(robot("planar")).find("<joint name=\"j2\" type=\"planar\">"),
            std::string::npos);
}

TEST(UrdfChain, RefusesMimicAndNegativeFriction) {
  EXPECT_NE(error_of(robot("revolute", "<mimic joint=\"j1\" multiplier=\"1\"/>")).find("<mimic>"),
            std::string::npos);
  const std::string m = error_of(robot("revolute", "<dynamics damping=\"0.1\" friction=\"-0.5\"/>"));
  EXPECT_NE(m.find("<joint name=\"j2\" type=\"revolute\"><dynamics friction>: must be finite and >= 0"),
            std::string::npos)
      << m;
}

TEST(UrdfChain, ReadsDamping) {
  const UrdfChain c =
      urdf_chain_from_text(robot("revolute", "<dynamics damping=\"0.25\"/>"), "base", "l2", "r");
  EXPECT_EQ(c.joints[1].damping, 0.25);
  EXPECT_EQ(c.joints[0].damping, 0.0);
}

// Coulomb joint friction (issue 21: it was refused) reaches every joint that has it.
TEST(UrdfChain, ReadsCoulombFrictionOfEveryJoint) {
  for (const char* type : {"revolute", "prismatic", "continuous"}) {
    std::string text = robot(type, "<dynamics damping=\"0.25\" friction=\"1.5\"/>");
    const std::string j1 = "<joint name=\"j1\" type=\"revolute\">";
    text.replace(text.find(j1), j1.size(), j1 + "<dynamics friction=\"0.75\"/>");
    const UrdfChain c = urdf_chain_from_text(text, "base", "l2", "r");
    EXPECT_EQ(c.joints[0].friction, 0.75) << type;
    EXPECT_EQ(c.joints[1].friction, 1.5) << type;
    EXPECT_EQ(c.joints[1].damping, 0.25) << type;
  }
  EXPECT_EQ(urdf_chain_from_text(robot("revolute"), "base", "l2", "r").joints[1].friction, 0.0);
}

TEST(UrdfChain, UnknownLinkSuggestsANearName) {
  const std::string m = error_of(robot("revolute"), "base", "l3");
  EXPECT_NE(m.find("tip link 'l3'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'l1'"), std::string::npos) << m;
}

TEST(UrdfChain, TipNotBelowBase) {
  const std::string m = error_of(robot("revolute"), "l2", "l1");
  EXPECT_NE(m.find("not below base link 'l2'"), std::string::npos) << m;
}

TEST(UrdfChain, InvalidXmlIsAnInputErrorWithUrdfdomsReason) {
  const std::string m = error_of("<robot name=\"x\"><link name=\"a\"/>");
  EXPECT_NE(m.find("not a valid URDF"), std::string::npos) << m;
}

TEST(UrdfChain, MissingFileIsAnInputError) {
  EXPECT_THROW(urdf_chain_from_file("/nonexistent/robot.urdf", "base", "tip"), InputError);
}

}  // namespace
}  // namespace hic::model
