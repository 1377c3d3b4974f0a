// The plant of a scenario: one-DOF ports or the revolute-prismatic arm.
#include "algebra/polynomial.h"
#include "io/json_document.h"
#include "io/json_pointer.h"
#include "io/scenario_loader_parts.h"
#include "scenario/symbols.h"

namespace hic::io::detail {

using namespace scenario;

namespace {

PortPlant read_port(const JsonObject& object, const Scenario& scenario) {
  const JsonReader& reader = object.reader();
  PortPlant plant;
  plant.robot_mass = object.number_or("robot_mass", 1.0, NumberRule::Positive);
  const auto sources = symbols_for(scenario, nullptr, ExpressionContext::Source, 0);
  const auto& list = reader.array(object.require("environment"), object.pointer("environment"), 1);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = json_pointer_append(object.pointer("environment"), i);
    const JsonObject entry(reader, list[i], at, {"impedance", "velocity", "force"},
                           "a port environment");
    PortEnvironment environment;
    environment.pointer = at;
    environment.impedance =
        read_impedance(reader, entry.require("impedance"), entry.pointer("impedance"));
    if (entry.has("velocity")) {
      environment.velocity =
          read_signal(reader, entry.require("velocity"), entry.pointer("velocity"), sources);
    }
    if (entry.has("force")) {
      environment.force =
          read_signal(reader, entry.require("force"), entry.pointer("force"), sources);
    }
    plant.environment.push_back(std::move(environment));
  }
  return plant;
}

ArmModelParameters read_arm_parameters(const JsonReader& reader, const nlohmann::json& value,
                                       const std::string& pointer) {
  const JsonObject object(reader, value, pointer, {"I1", "m2", "g"}, "the arm parameters");
  ArmModelParameters arm;
  arm.I1 = object.number("I1", NumberRule::Positive);
  arm.m2 = object.number("m2", NumberRule::Positive);
  arm.g = object.number_or("g", 9.81, NumberRule::NonNegative);
  return arm;
}

ToolSpec read_tool(const JsonReader& reader, const nlohmann::json& value,
                   const std::string& pointer) {
  const JsonObject object(reader, value, pointer, {"mass", "stiffness", "damping"}, "the tool");
  ToolSpec tool;
  tool.mass = object.number("mass", NumberRule::Positive);
  tool.stiffness = object.number("stiffness", NumberRule::Positive);
  tool.damping = object.number_or("damping", 0.0, NumberRule::NonNegative);
  return tool;
}

SurfaceSpec read_surface(const JsonReader& reader, const nlohmann::json& value,
                         const std::string& pointer) {
  const JsonObject object(reader, value, pointer,
                          {"surface_x1", "hole_x2_low", "hole_x2_high", "depth", "stiffness",
                           "damping", "mu", "viscous", "stick_stiffness", "stick_damping"},
                          "the surface");
  SurfaceSpec s;
  s.pointer = pointer;
  s.surface_x1 = object.number("surface_x1");
  s.hole_x2_low = object.number("hole_x2_low");
  s.hole_x2_high = object.number("hole_x2_high");
  if (s.hole_x2_high <= s.hole_x2_low) {
    reader.fail(object.pointer("hole_x2_high"), "hole_x2_high " + format_number(s.hole_x2_high) +
                                                    " m must be greater than hole_x2_low " +
                                                    format_number(s.hole_x2_low) + " m");
  }
  s.depth = object.number("depth", NumberRule::Positive);
  s.stiffness = object.number("stiffness", NumberRule::Positive);
  s.damping = object.number_or("damping", 0.0, NumberRule::NonNegative);
  s.mu = object.number_or("mu", 0.0, NumberRule::NonNegative);
  s.viscous = object.number_or("viscous", 0.0, NumberRule::NonNegative);
  s.stick_stiffness = object.number_or("stick_stiffness", 0.0, NumberRule::NonNegative);
  s.stick_damping = object.number_or("stick_damping", 0.0, NumberRule::NonNegative);
  return s;
}

void read_interval(const JsonReader& reader, const nlohmann::json& value,
                   const std::string& pointer, const char* unit, double& low, double& high) {
  const auto& pair = reader.array(value, pointer, 2);
  if (pair.size() != 2) {
    reader.fail(pointer, "expected [low, high], got " + std::to_string(pair.size()) + " entries");
  }
  const auto numbers = reader.numbers(pair, pointer);
  low = numbers[0];
  high = numbers[1];
  if (!(low < high)) {
    reader.fail(pointer, "low " + format_number(low) + " " + unit + " must be less than high " +
                             format_number(high) + " " + unit);
  }
}

ArmPlant read_arm(const JsonObject& object) {
  const JsonReader& reader = object.reader();
  ArmPlant plant;
  plant.plant = read_arm_parameters(reader, object.require("arm"), object.pointer("arm"));
  plant.controller_model = object.has("controller_model")
                               ? read_arm_parameters(reader, object.require("controller_model"),
                                                     object.pointer("controller_model"))
                               : plant.plant;
  plant.tool = read_tool(reader, object.require("tool"), object.pointer("tool"));
  if (object.has("surface")) {
    plant.surface = read_surface(reader, object.require("surface"), object.pointer("surface"));
  }
  if (object.has("torque_limit")) {
    const auto& limits = object.require("torque_limit");
    const auto values =
        reader.numbers(limits, object.pointer("torque_limit"), NumberRule::Positive);
    if (values.size() != 2) {
      reader.fail(object.pointer("torque_limit"),
                  "expected [|u1| N m, |u2| N], got " + std::to_string(values.size()) + " entries");
    }
    plant.torque_limit = values;
  }
  if (object.has("joint_limits")) {
    const JsonObject limits(reader, object.require("joint_limits"), object.pointer("joint_limits"),
                            {"q1", "q2"}, "the joint limits");
    Limits2 range;
    read_interval(reader, limits.require("q1"), limits.pointer("q1"), "rad", range.low[0],
                  range.high[0]);
    read_interval(reader, limits.require("q2"), limits.pointer("q2"), "m", range.low[1],
                  range.high[1]);
    plant.joint_limits = range;
  }
  return plant;
}

}  // namespace

void read_plant(const JsonReader& reader, const nlohmann::json& value, const std::string& pointer,
                Scenario& scenario) {
  if (!value.is_object()) {
    reader.fail(pointer, "expected the plant (an object with 'type'), got " + json_kind(value));
  }
  const std::vector<std::string> types = {"port", "revolute_prismatic"};
  if (!value.contains("type")) reader.fail(pointer, "missing required key 'type' in the plant");
  const std::size_t type =
      reader.choice(value.at("type"), json_pointer_append(pointer, "type"), types, "plant type");
  std::size_t axes = 2;
  if (type == 0) {
    const JsonObject object(reader, value, pointer, {"type", "robot_mass", "environment"},
                            "a port plant");
    PortPlant port = read_port(object, scenario);
    axes = port.environment.size();
    scenario.plant = std::move(port);
  } else {
    const JsonObject object(
        reader, value, pointer,
        {"type", "arm", "controller_model", "tool", "surface", "torque_limit", "joint_limits"},
        "a revolute_prismatic plant");
    scenario.plant = read_arm(object);
  }
  scenario.initial_x.assign(axes, 0.0);
  scenario.initial_v.assign(axes, 0.0);
}

}  // namespace hic::io::detail
