// Joint stops on the serial_chain plant (plants/chain_joint_stops.h): the RP arm read from
// models/rp_arm.urdf with the hand-derived arm's stops (same limits, stiffness and damping)
// follows the revolute_prismatic plant's run into and out of a prismatic stop; a revolute
// joint held on its stop balances the held torque with the stop spring, k (q - high) = u; the
// trace's `limits` column and the summary say so; continuous joints have no stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "arm_test_scenarios.h"
#include "plants/joint_stops.h"
#include "plants/serial_chain_plant.h"

namespace hic::plants::test {

using nlohmann::json;
namespace {

json as_chain(json doc) { return engine::test::as_rp_chain(std::move(doc)); }

// The command of tests/plants/test_joint_stops.cpp: the wrist along +x1 at 0.1 m/s for 1.5 s from
// (0.5, 0), then back, past a prismatic stop at 0.55 m.
json prismatic_command() {
  return engine::test::arm_scenario(0.0, false, {{"x", "0.5 + 0.1*min(ts, 1.5) - 0.1*max(ts - 1.5, 0)"}},
                      {0.5, 0.0}, {0.0, 0.0}, 3.0);
}

TEST(ChainJointStops, ThePrismaticStopOfTheUrdfArmMatchesTheHandDerivedArms) {
  json arm = prismatic_command();
  arm["plant"]["joint_limits"] = {{"q1", {-1.0, 1.0}}, {"q2", {0.2, 0.55}}};
  // The arm's damping (docs/arm-model.md): critical for I1 + m2 q2_max^2 and for m2.
  const double c1 = 2.0 * std::sqrt(kRevoluteStopStiffness * (2.0 + 5.0 * 0.55 * 0.55));
  const double c2 = 2.0 * std::sqrt(kPrismaticStopStiffness * 5.0);
  json chain = as_chain(prismatic_command());
  chain["plant"]["joint_stops"] = {{"limits", {{-1.0, 1.0}, {0.2, 0.55}}}, {"damping", {c1, c2}}};
  const engine::test::SimRun a = engine::test::run_json(arm), c = engine::test::run_json(chain);
  ASSERT_TRUE(a.summary.outcome.ok()) << a.summary.outcome.message;
  ASSERT_TRUE(c.summary.outcome.ok()) << c.summary.outcome.message;
  const auto qa = a.trace->series("q2"), qc = c.trace->series("q2");
  const auto la = a.trace->series("limits"), lc = c.trace->series("limits");
  ASSERT_EQ(qa.size(), qc.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < qa.size(); ++i) worst = std::max(worst, std::abs(qa[i] - qc[i]));
  // Same model to 1e-12 (tests/model); both runs at rtol 1e-10, events located alike.
  EXPECT_LT(worst, 1e-7);
  EXPECT_EQ(la, lc);
  EXPECT_GT(*std::max_element(qc.begin(), qc.end()), 0.55 + 1e-3);  // it did reach the stop
  EXPECT_EQ(static_cast<int>(lc[engine::test::row_at(1.0, 1000.0)]), 8);          // bit 3: joint 2, high stop
  EXPECT_EQ(static_cast<int>(lc[engine::test::row_at(2.9, 1000.0)]), 0);          // released
  EXPECT_GE(c.summary.solver.root_returns, 2);
  // the events name the joint and the side (issue 21: they had "mode": "" only)
  const auto names = [](const engine::test::SimRun& r) {
    std::vector<std::string> out;
    for (const auto& e : r.summary.mode_events) {
      for (const auto& s : e.stops) out.push_back(s.joint + " " + s.side + " " + s.state);
    }
    return out;
  };
  const auto ec = names(c), ea = names(a);
  ASSERT_FALSE(ec.empty());
  EXPECT_EQ(ec.front(), "q2 upper engaged");  // the URDF's joint name
  EXPECT_TRUE(std::any_of(ec.begin(), ec.end(), [](const std::string& e) {
    return e == "q2 upper free" || e == "q2 upper released";
  }));
  ASSERT_FALSE(ea.empty());
  EXPECT_EQ(ea.front(), "q2 upper engaged");
  const auto& w = c.summary.warnings;
  EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const std::string& s) {
    return s.find("limit stop") != std::string::npos;
  }));
}

// The wrist is commanded up along x2 from (0.5, 0) to (0.5, 0.3) in 2 s and held there; q1
// would reach atan(0.6) = 0.54 rad but its stop is at 0.3 rad (no gravity). Held on the stop
// at rest with the tool at rest (spring force 0), the joint's balance is k (q1 - high) = u1.
TEST(ChainJointStops, ARevoluteJointHeldOnItsStopBalancesTheTorqueWithTheStopSpring) {
  json doc = as_chain(engine::test::arm_scenario(0.0, false, {{"x", 0.5}}, {0.5, 0.0}, {0.0, 0.0}, 3.0));
  doc["stages"][0]["axes"][1]["command"] = {{"x", "0.15*min(ts, 2)"}};
  doc["plant"]["joint_stops"] = {{"limits", {{-1.0, 0.3}, nullptr}}};
  // The default stiffness, then a scenario's override (damping: critical for each).
  for (const double k : {kRevoluteStopStiffness, 3e4}) {
    SCOPED_TRACE(k);
    if (k != kRevoluteStopStiffness) doc["plant"]["joint_stops"]["stiffness"] = {k, 1e5};
    const engine::test::SimRun r = engine::test::run_json(doc);
    ASSERT_TRUE(r.summary.outcome.ok()) << r.summary.outcome.message;
    const std::size_t end = r.trace->rows() - 1;
    const double q1 = r.trace->at(end, "q1"), u1 = r.trace->at(end, "u1");
    ASSERT_GT(u1, 10.0);                                         // pressing on the stop
    EXPECT_NEAR(q1 - 0.3, u1 / k, 1e-6 * u1 / k);                // at rest after 1 s on the stop
    EXPECT_EQ(static_cast<int>(r.trace->at(end, "limits")), 2);  // bit 1: joint 1, high stop
  }
}

// Without overrides the URDF decides: rp_arm.urdf's q1 is continuous (no stop), its q2 has
// [0.05, 2] m, so the same revolute command goes through, and the prismatic command stops
// at 2 m only.
TEST(ChainJointStops, ContinuousJointsHaveNoStop) {
  json doc = as_chain(engine::test::arm_scenario(0.0, false, {{"x", 0.5}}, {0.5, 0.0}, {0.0, 0.0}, 3.0));
  doc["stages"][0]["axes"][1]["command"] = {{"x", "0.15*min(ts, 2)"}};
  const engine::test::SimRun r = engine::test::run_json(doc);
  ASSERT_TRUE(r.summary.outcome.ok()) << r.summary.outcome.message;
  const auto q1 = r.trace->series("q1"), limits = r.trace->series("limits");
  EXPECT_NEAR(q1.back(), std::atan(0.6), 1e-3);
  EXPECT_TRUE(std::all_of(limits.begin(), limits.end(), [](double v) { return v == 0.0; }));
}

// planar_3r.urdf: three revolute joints with ranges (+-3, +-2.8, +-2.8 rad): three stops,
// two roots each, and none for the PUMA's continuous joints.
TEST(ChainJointStops, EveryLimitedUrdfJointGetsAStop) {
  json doc = as_chain(engine::test::arm_scenario(0.0, false, {{"x", 0.8}}, {0.8, 0.3}, {0.0, 0.0}, 0.01));
  doc["plant"]["urdf"] = std::string(HIC_SOURCE_DIR) + "/models/planar_3r.urdf";
  doc["plant"]["tip"] = "tool";
  doc["plant"]["posture"] = {{"q", {0.3, 0.5, 0.5}}};
  doc["plant"]["torque_limit"] = {1e6, 1e6, 1e6};
  const scenario::Scenario s = scenario_loader::parse_scenario(doc, "test.json");
  EXPECT_EQ(SerialChainPlant(s).root_count(), 6);
  const scenario::Scenario puma =
      scenario_loader::parse_scenario(engine::test::load_json("scenarios/puma_table_line.json"),
                         std::string(HIC_SOURCE_DIR) + "/scenarios/x.json");
  EXPECT_EQ(SerialChainPlant(puma).root_count(), 1);  // the table's only
}

}  // namespace
}  // namespace hic::plants::test
