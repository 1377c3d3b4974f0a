// Coulomb joint friction on the serial_chain plant in closed loop: models/rp_arm.urdf with
// <dynamics friction> on both joints (issue 21: it was refused), the wrist moved along x1 and
// held. The integral action of the position impedance builds torque against the stuck joints
// until they break away: stick-slip. While the run summary has a joint stuck, its q in the
// trace does not move at all; the events name the joint and the state, in the summary, its
// text report and its JSON; the same run with erk locates the same events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/run_report.h"
#include "arm_test_scenarios.h"
#include "common/read_bounded.h"
#include "engine/outcome.h"

namespace hic::plants::test {

using nlohmann::json;
namespace {

// rp_arm.urdf with friction f1 (N m) on q1 and f2 (N) on q2, written to the tests' temporary folder.
std::string urdf_with_friction(double f1, double f2) {
  std::string t = read_bounded(std::string(HIC_SOURCE_DIR) + "/models/rp_arm.urdf", "rp_arm");
  for (const auto& [joint, f] : {std::pair{"q1", f1}, std::pair{"q2", f2}}) {
    const std::string limit_end = "<joint name=\"" + std::string(joint) + "\"";
    const std::size_t at = t.find("</joint>", t.find(limit_end));
    t.insert(at, "<dynamics friction=\"" + std::to_string(f) + "\"/>\n  ");
  }
  // one file per test: ctest runs the tests of this binary in parallel processes
  const std::string path = ::testing::TempDir() + "rp_arm_friction_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".urdf";
  std::ofstream(path) << t;
  return path;
}

json friction_scenario(const char* method) {
  json doc = engine::test::arm_scenario(0.0, false, {{"x", "0.5 + 0.1*min(ts, 1)"}}, {0.5, 0.0},
                                        {0.0, 0.0}, 2.5);
  doc = engine::test::as_rp_chain(doc, urdf_with_friction(2.0, 6.0));
  doc["solver"]["method"] = method;
  return doc;
}

struct Change {
  double t;
  std::string joint, state;
};

std::vector<Change> friction_changes(const engine::RunSummary& s) {
  std::vector<Change> out;
  for (const auto& e : s.mode_events) {
    for (const auto& f : e.friction) out.push_back({e.time, f.joint, f.state});
  }
  return out;
}

TEST(ChainJointFriction, AStuckJointDoesNotMoveAndTheEventsNameIt) {
  const engine::test::SimRun r = engine::test::run_json(friction_scenario("adams"));
  ASSERT_TRUE(r.summary.outcome.ok()) << r.summary.outcome.message;
  const std::vector<Change> changes = friction_changes(r.summary);
  int sticks = 0;
  for (const Change& c : changes) {
    ASSERT_TRUE(c.joint == "q1" || c.joint == "q2") << c.joint;
    ASSERT_TRUE(c.state == "stick" || c.state == "slip_positive" || c.state == "slip_negative");
    sticks += c.state == "stick";
  }
  ASSERT_GE(sticks, 2);  // stick-slip, not one stop
  // the start: both joints' states at t = 0 (q1 held, q2 pushed into slip by the first torque)
  ASSERT_GE(changes.size(), 2u);
  EXPECT_EQ(changes[0].t, 0.0);
  EXPECT_EQ(changes[0].joint + " " + changes[0].state, "q1 stick");
  EXPECT_EQ(changes[1].t, 0.0);
  EXPECT_EQ(changes[1].joint, "q2");
  // every stuck interval: q frozen to the bit, qd exactly 0, at every trace row inside it
  int rows_checked = 0;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    if (changes[i].state != "stick") continue;
    double end = r.summary.simulated_time;
    for (std::size_t k = i + 1; k < changes.size(); ++k) {
      if (changes[k].joint == changes[i].joint) {
        end = changes[k].t;
        break;
      }
    }
    const std::string q = changes[i].joint, qd = "qd" + q.substr(1);
    double held = 0.0;
    bool first = true;
    for (std::size_t row = 0; row < r.trace->rows(); ++row) {
      const double t = r.trace->t(row);
      if (!(t > changes[i].t && t < end)) continue;
      if (first) held = r.trace->at(row, q);
      first = false;
      ASSERT_EQ(r.trace->at(row, q), held) << q << " at " << t;
      ASSERT_EQ(r.trace->at(row, qd), 0.0) << qd << " at " << t;
      const int bit = 1 << (std::stoi(q.substr(1)) - 1);
      ASSERT_EQ(static_cast<int>(r.trace->at(row, "stuck")) & bit, bit) << t;
      ++rows_checked;
    }
  }
  EXPECT_GT(rows_checked, 100);
  // the report: a line per change, and the JSON's joint_friction lists
  std::ostringstream text;
  analysis::RunContext context;
  analysis::print_run_report(text, r.summary, context);
  EXPECT_NE(text.str().find("friction  joint 'q2' stick at "), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("contact    at"), std::string::npos) << text.str();  // no empty mode
  const json j = analysis::run_report_json(r.summary, context);
  int listed = 0;
  for (const auto& e : j["mode_events"]) {
    if (e.contains("joint_friction")) listed += static_cast<int>(e["joint_friction"].size());
  }
  EXPECT_EQ(listed, static_cast<int>(changes.size()));
}

TEST(ChainJointFriction, AnotherSchemeLocatesTheSameEvents) {
  const engine::test::SimRun a = engine::test::run_json(friction_scenario("adams"));
  const engine::test::SimRun e = engine::test::run_json(friction_scenario("erk"));
  ASSERT_TRUE(a.summary.outcome.ok() && e.summary.outcome.ok());
  const std::vector<Change> ca = friction_changes(a.summary), ce = friction_changes(e.summary);
  ASSERT_EQ(ca.size(), ce.size());
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].joint, ce[i].joint);
    EXPECT_EQ(ca[i].state, ce[i].state);
    // both at rtol 1e-10; a change at a sample (the held torque jumped) is at the same instant
    EXPECT_NEAR(ca[i].t, ce[i].t, 1e-6) << i;
  }
  const auto qa = a.trace->series("q2"), qe = e.trace->series("q2");
  double worst = 0.0;
  for (std::size_t i = 0; i < qa.size(); ++i) worst = std::max(worst, std::abs(qa[i] - qe[i]));
  EXPECT_LT(worst, 1e-7);
}

// The PUMA 560 of scenarios/puma_table_line.json with 1 N m of friction in each of its six
// joints: several joints stuck at once while the tool presses on the table. The run is sound
// (its press may end short of the target force, held by the friction), the joints' events are
// reported, and the text report prints a contact line only when the contact mode changes (a
// joint's event no longer repeats the table's mode).
TEST(ChainJointFriction, ASixJointArmWithFrictionInEveryJointPressesOnTheTable) {
  json doc = engine::test::load_json("scenarios/puma_table_line.json");
  std::string t = read_bounded(std::string(HIC_SOURCE_DIR) + "/models/puma560.urdf", "puma");
  int joints = 0;
  for (std::size_t at = t.find("<joint name="); at != std::string::npos;
       at = t.find("<joint name=", at + 1)) {
    const std::size_t end = t.find('>', at) + 1;
    if (t.substr(at, end - at).find("type=\"fixed\"") != std::string::npos) continue;
    t.insert(end, "<dynamics friction=\"1.0\"/>");
    ++joints;
  }
  ASSERT_EQ(joints, 6);
  const std::string path = ::testing::TempDir() + "puma_friction.urdf";
  std::ofstream(path) << t;
  doc["plant"]["urdf"] = path;
  const engine::test::SimRun r = engine::test::run_scenario(scenario_loader::parse_scenario(
      doc, std::string(HIC_SOURCE_DIR) + "/scenarios/puma_friction.json"));
  using Status = engine::Outcome::Status;
  const Status status = r.summary.outcome.status;
  ASSERT_TRUE(status == Status::Completed || status == Status::StageTimedOut ||
              status == Status::GuardNeverFired)
      << r.summary.outcome.message;
  const std::vector<Change> changes = friction_changes(r.summary);
  EXPECT_GE(changes.size(), 3u);
  std::ostringstream text;
  analysis::print_run_report(text, r.summary, analysis::RunContext{});
  std::istringstream lines(text.str());
  std::string line, last;
  int contacts = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("contact   ", 0) != 0) continue;
    const std::string mode = line.substr(10, line.find(" at ") - 10);
    EXPECT_NE(mode, last) << text.str();  // the table's events alternate free and table
    last = mode;
    ++contacts;
  }
  EXPECT_GE(contacts, 2);
}

}  // namespace
}  // namespace hic::plants::test
