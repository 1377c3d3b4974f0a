#pragma once
// Revolute-prismatic arm scenarios for the inner-loop and contact tests.
#include <string>

#include "simulation_support.h"

namespace hic::engine::test {

// The arm of peg_in_hole.json with gravity g (plant and controller model), a tool on a stiff
// spring, optionally the surface x1 = 0.8 with its hole at x2 in [0.3, 0.31] (away from x2 = 0).
inline json arm_scenario(double g, bool surface, const json& x1_command, const json& initial_x,
                         const json& initial_v, double duration) {
  json plant = {{"type", "revolute_prismatic"},
                {"arm", {{"I1", 2.0}, {"m2", 5.0}, {"g", g}}},
                {"tool", {{"mass", 0.2}, {"stiffness", 20000.0}, {"damping", 6.0}}}};
  if (surface) {
    plant["surface"] = {{"surface_x1", 0.8},
                        {"hole_x2_low", 0.3},
                        {"hole_x2_high", 0.31},
                        {"depth", 0.02},
                        {"stiffness", 1e5},
                        {"damping", 50.0},
                        {"mu", 0.2},
                        {"viscous", 5.0},
                        {"stick_stiffness", 5e4},
                        {"stick_damping", 50.0}};
  }
  const json axis_env = "0.2*20000*s/(0.2*s^2 + 20000)";
  return {{"name", "arm_test"},
          {"duration", duration},
          {"plant", plant},
          {"initial", {{"x", initial_x}, {"v", initial_v}}},
          {"controller", {{"type", "hic"}, {"sample_rate", 1000}}},
          {"solver", {{"method", "adams"}, {"rtol", 1e-10}, {"atol", 1e-12}}},
          {"stages",
           {{{"name", "move"},
             {"axes",
              {{{"mode", "position"},
                {"impedance", "s + 40 + 400/s"},
                {"environment", axis_env},
                {"command", x1_command}},
               {{"mode", "position"},
                {"impedance", "s + 40 + 400/s"},
                {"environment", axis_env},
                {"command", {{"v", 0.0}}}}}}}}}};
}

// arm_scenario's arm (I1 = 2 kg m^2, m2 = 5 kg, no gravity) as the serial chain of
// models/rp_arm.urdf (or `urdf`, the same arm edited), with the torque limits lifted (the
// URDF's efforts would clip u2) and the posture q0 = (0, 0.5) the inverse kinematics starts from.
inline json as_rp_chain(json doc, const std::string& urdf = std::string(HIC_SOURCE_DIR) +
                                                           "/models/rp_arm.urdf") {
  doc["plant"] = {{"type", "serial_chain"},
                  {"urdf", urdf},
                  {"base", "base"},
                  {"tip", "link2"},
                  {"task", "xy"},
                  {"gravity", {0.0, 0.0, 0.0}},
                  {"posture", {{"q", {0.0, 0.5}}}},
                  {"torque_limit", {1e6, 1e6}},
                  {"tool", doc["plant"]["tool"]}};
  return doc;
}

}  // namespace hic::engine::test
