// Untrusted URDF text (docs/reliability.md, "URDF files"): what the checks around urdfdom
// refuse, that each message names the element, and that the refusal comes before any parser
// recursion or endless walk (nesting, loops), so a hostile file costs milliseconds.
#include "model/urdf_validation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "common/error.h"
#include "model/urdf_chain.h"

namespace hic::model {
namespace {

const char* kInertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";

// base -j1-> l1 -j2-> l2; LINK2 is l2's <inertial> body, AXIS j2's axis, EXTRA more elements.
std::string robot(const std::string& inertial2 = std::string(R"(<mass value="1"/>)") + kInertia,
                  const std::string& axis = "0 0 1", const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l1"><inertial><mass value="1"/>)" +
         std::string(kInertia) + R"(</inertial></link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz=")" +
         axis + R"("/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="l2"><inertial>)" +
         inertial2 + R"(</inertial></link>)" + extra + R"(
</robot>)";
}

std::string error_of(const std::string& text, const std::string& tip = "l2") {
  try {
    urdf_chain_from_text(text, "base", tip, "robot.urdf");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "robot.urdf");
    return e.message();
  }
  return "(accepted)";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(UrdfValidation, TheTestRobotIsAccepted) {
  EXPECT_EQ(error_of(robot()), "(accepted)");
  EXPECT_EQ(urdf_chain_from_text(robot(), "base", "l2", "r").joints.size(), 2U);
}

TEST(UrdfValidation, DeepNestingIsRefusedBeforeTheParser) {
  std::string deep;
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 0 1", deep));
  EXPECT_HAS(message, "nested more than 64 deep");
  EXPECT_HAS(message, "line 13");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  std::string ok;
  for (int k = 0; k < 50; ++k) ok += "<a>";
  for (int k = 0; k < 50; ++k) ok += "</a>";
  EXPECT_NO_THROW(check_urdf_text(ok, "x"));
}

TEST(UrdfValidation, DoctypeAndUnknownEntitiesAreRefused) {
  // An external entity (XXE) is never read: the declaration itself is refused.
  const std::string xxe = R"(<?xml version="1.0"?>
<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>
<robot name="&x;"><link name="base"/></robot>)";
  EXPECT_HAS(error_of(xxe), "no document type declaration");
  EXPECT_HAS(error_of(robot(std::string(R"(<mass value="&one;"/>)") + kInertia)),
             "the entity reference '&one;");
  // XML's own references are fine: a name with &amp; and a character reference.
  EXPECT_NO_THROW(check_urdf_text(R"(<robot name="a &amp; b &#65; &#x42;"/>)", "x"));
}

// TinyXML skips as many bytes as a UTF-8 lead byte announces: a lead byte in the text's last
// byte made it read past the end (heap-buffer-overflow under ASan, found by the urdf harness's
// 10^6-execution campaign; tests/fuzz/corpus/urdf/class2-truncated-utf8). Text that is not
// UTF-8 is refused, at its line and column, before any parser sees it.
TEST(UrdfValidation, TextThatIsNotUtf8IsRefusedBeforeTheParser) {
  EXPECT_HAS(error_of(robot() + "<a>\xdc"), "not UTF-8 text (byte 0xdc)");
  EXPECT_HAS(error_of(robot() + "<a b=\"\xff\"/>"), "byte 0xff");
  EXPECT_HAS(error_of(std::string("<robot name=\"a\0b\"/>", 18)), "byte 0x00");
  EXPECT_HAS(error_of("<robot>\n<a>\xed\xa0\x80</a>"), "line 2, column 4");  // a surrogate
  EXPECT_HAS(error_of("<robot name=\"\xe2\x82\"/>"), "byte 0xe2");           // cut short
  // Well-formed multi-byte text (a BOM, a name in Greek, an emoji in a comment) is fine.
  EXPECT_NO_THROW(check_urdf_text("\xef\xbb\xbf<robot name=\"\xce\xb1\xce\xb2\"><!-- \xf0\x9f\xa4\x96 --></robot>", "x"));
}

TEST(UrdfValidation, KinematicLoopsAreRefused) {
  const std::string own_parent = robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 0 1",
                                       R"(<joint name="j3" type="fixed"><parent link="l3"/><child link="l3"/></joint>
  <link name="l3"/>)");
  EXPECT_HAS(error_of(own_parent), "kinematic loop");
  const std::string each_other = robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 0 1",
                                       R"(<joint name="j3" type="fixed"><parent link="l3"/><child link="l4"/></joint>
  <joint name="j4" type="fixed"><parent link="l4"/><child link="l3"/></joint>
  <link name="l3"/><link name="l4"/>)");
  EXPECT_HAS(error_of(each_other), "kinematic loop");
}

TEST(UrdfValidation, EveryInertialValueIsUsedAsWrittenOrRefused) {
  const auto with = [](const std::string& mass, const std::string& inertia) {
    return robot(R"(<mass value=")" + mass + R"("/><inertia )" + inertia + "/>");
  };
  const std::string unit = R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0")";
  EXPECT_HAS(error_of(with("nan", unit + R"( izz="1")")),
             R"(<link name="l2"><inertial><mass value="nan">: expected a finite number)");
  EXPECT_HAS(error_of(with("1 kg", unit + R"( izz="1")")), "<mass value=\"1 kg\">");
  EXPECT_HAS(error_of(with("-1", unit + R"( izz="1")")), "<mass value>: must be >= 0");
  EXPECT_HAS(error_of(with("1", unit + R"( izz="x")")), "<inertia izz=\"x\">: expected a finite number");
  EXPECT_HAS(error_of(with("1", unit)), "<inertia>: has no izz attribute");
  EXPECT_HAS(error_of(with("1", unit + R"( izz="-1")")), "<inertia>: not positive semidefinite");
  // Positive diagonal, indefinite tensor: eigenvalues -1, 1, 3.
  EXPECT_HAS(error_of(with("1", R"(ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1")")),
             "<inertia>: not positive semidefinite");
  // Reduced models break the triangle inequality (1 + 1 < 3; the shipped PUMA's link 1 has
  // only izz): accepted, as written.
  EXPECT_EQ(error_of(with("1", unit + R"( izz="3")")), "(accepted)");
  EXPECT_HAS(error_of(robot(R"(<mass value="1"/>)")), "<inertial>: has no <inertia");
  // A point mass (zero tensor) and a thin rod (0, 1, 1) are rigid bodies.
  EXPECT_EQ(error_of(with("1", R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")")), "(accepted)");
  EXPECT_EQ(error_of(with("1", R"(ixx="0" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")")), "(accepted)");
}

TEST(UrdfValidation, JointValuesAreCheckedAndAZeroAxisRefused) {
  EXPECT_HAS(error_of(robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 0 0")),
             R"(<joint name="j2" type="revolute"><axis xyz>: the axis of a moving joint must not be zero)");
  EXPECT_HAS(error_of(robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 0 inf")),
             "<joint name=\"j2\" type=\"revolute\"><axis xyz=\"0 0 inf\">: expected three finite numbers");
  EXPECT_HAS(error_of(robot(std::string(R"(<mass value="1"/>)") + kInertia, "0 1")),
             "<axis xyz=\"0 1\">: expected three finite numbers");
  // A limit urdfdom reads as a number, nan, is not one of ours.
  std::string bad_limit = robot();
  bad_limit.replace(bad_limit.rfind("effort=\"10\""), 11, "effort=\"nan\"");
  EXPECT_HAS(error_of(bad_limit), "effort");
}

}  // namespace
}  // namespace hic::model
