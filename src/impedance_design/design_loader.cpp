#include "impedance_design/design_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "common/did_you_mean.h"
#include "common/identifiers.h"
#include "impedance_design/environment_cases.h"
#include "json/json_document.h"
#include "json/json_fields.h"
#include "json/json_pointer.h"
#include "scenario/input_limits.h"
#include "scenario_loader/scenario_loader.h"
#include "sweep/grid_spacing.h"

namespace hic::impedance_design {

namespace {

using json::JsonObject;
using json::JsonReader;
using json::NumberRule;
using json::json_pointer_append;

const std::vector<std::string> kTopKeys = {
    "$schema", "name",        "description", "scenario", "stage",     "axis",  "sample_rate",
    "delay_samples", "environment", "free", "search", "constraints", "objective", "step",
    "verify"};

// The name becomes file names (<name>.svg, <name>-design/): one directory entry, no more.
void check_design_name(const JsonReader& reader, const std::string& name, const std::string& at) {
  const bool ok = name.size() <= 100 && name.front() != '.' && name.front() != '-' &&
                  std::all_of(name.begin(), name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                           c == '.' || c == '+';
                  });
  if (!ok)
    reader.fail(at, "a design name is at most 100 of [A-Za-z0-9._+-], not starting with '.' or "
                    "'-' (it names the output files)");
}

// `counted`: [low, high, count]; otherwise [low, high] (a parameter the optimiser alone searches).
ParameterRange read_range(const JsonReader& reader, const nlohmann::json& value,
                          const std::string& pointer, bool corners, bool counted = true) {
  const JsonObject p(reader, value, pointer, {"name", "linspace", "logspace"},
                     "a parameter range");
  ParameterRange r;
  r.pointer = pointer;
  r.name = p.string("name");
  const char* form = counted ? "[low, high, count]" : "[low, high]";
  if (p.has("linspace") == p.has("logspace"))
    reader.fail(pointer, std::string("give exactly one of 'linspace' or 'logspace': ") + form);
  const bool log = p.has("logspace");
  const std::string at = p.pointer(log ? "logspace" : "linspace");
  const auto& items = reader.array(p.require(log ? "logspace" : "linspace"), at, 2);
  if (items.size() != (counted ? 3u : 2u))
    reader.fail(at, counted ? "expected [low, high, count]"
                            : "expected [low, high]: only the chart's two axes (the first two "
                              "free parameters) have a count");
  r.low = reader.number(items[0], json_pointer_append(at, 0));
  r.high = reader.number(items[1], json_pointer_append(at, 1));
  r.points = 0;
  if (counted) {
    const int max_points = corners ? kMaxEnvironments : kMaxGridPoints;
    if (!items[2].is_number_integer() || items[2].get<std::int64_t>() < (corners ? 1 : 2) ||
        items[2].get<std::int64_t>() > max_points)
      reader.fail(json_pointer_append(at, 2), "the count is an integer in [" +
                                                  std::to_string(corners ? 1 : 2) + ", " +
                                                  std::to_string(max_points) + "]");
    r.points = static_cast<int>(items[2].get<std::int64_t>());
  }
  if (!(r.low < r.high)) reader.fail(at, "expected low < high");
  if (log && r.low <= 0.0) reader.fail(at, "logspace needs low > 0");
  r.spacing = log ? Spacing::Logarithmic : Spacing::Linear;
  return r;
}

void read_environment(const JsonObject& top, DesignSpec& spec) {
  const JsonReader& reader = top.reader();
  const JsonObject env(reader, top.require("environment"), top.pointer("environment"),
                       {"parameters", "sampling", "impedances"}, "the environment range");
  EnvironmentRange& range = spec.environment;
  range.pointer = env.pointer();
  if (env.has("parameters") == env.has("impedances"))
    reader.fail(env.pointer(), "give exactly one of 'parameters' (ranges of the scenario's "
                               "parameters) or 'impedances' (a list of Ze)");
  if (env.has("impedances")) {
    if (env.has("sampling"))
      reader.fail(env.pointer("sampling"), "'sampling' is for 'parameters' ranges");
    const auto& list = reader.array(env.require("impedances"), env.pointer("impedances"), 1);
    if (list.size() > static_cast<std::size_t>(kMaxEnvironments))
      reader.fail(env.pointer("impedances"), "at most " + std::to_string(kMaxEnvironments) +
                                                 " environments");
    for (std::size_t i = 0; i < list.size(); ++i)
      range.impedances.push_back(
          reader.nonempty_string(list[i], json_pointer_append(env.pointer("impedances"), i)));
    return;
  }
  range.sampling = env.choice_or("sampling", {"corners", "grid"}, 0) == 0
                       ? EnvironmentRange::Sampling::Corners
                       : EnvironmentRange::Sampling::Grid;
  const auto& list = reader.array(env.require("parameters"), env.pointer("parameters"), 1);
  long count = 1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = json_pointer_append(env.pointer("parameters"), i);
    range.ranges.push_back(read_range(reader, list[i], at, true));
    const bool corners = range.sampling == EnvironmentRange::Sampling::Corners;
    count *= corners ? (range.ranges.back().points > 1 ? 2 : 1) : range.ranges.back().points;
    if (count > kMaxEnvironments)
      reader.fail(at, "the range holds more than " + std::to_string(kMaxEnvironments) +
                          " environments");
  }
}

void read_free(const JsonObject& top, DesignSpec& spec) {
  const JsonReader& reader = top.reader();
  const auto& list = reader.array(top.require("free"), top.pointer("free"), 1);
  if (list.size() < 2 || list.size() > static_cast<std::size_t>(kMaxFreeParameters))
    reader.fail(top.pointer("free"),
                "expected 2 to " + std::to_string(kMaxFreeParameters) +
                    " free parameters (the first two are the chart's x and y axes), got " +
                    std::to_string(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) {
    spec.free.push_back(read_range(reader, list[i], json_pointer_append(top.pointer("free"), i),
                                   false, i < 2));
    for (std::size_t k = 0; k < i; ++k)
      if (spec.free[k].name == spec.free[i].name)
        reader.fail(spec.free[i].pointer, "'" + spec.free[i].name + "' is free twice");
  }
}

void read_search(const JsonObject& top, DesignSpec& spec) {
  SearchSpec& search = spec.search;
  const bool many = spec.free.size() > 2;
  search.method = many ? SearchSpec::Method::Optimize : SearchSpec::Method::Grid;
  search.pointer = top.pointer("search");
  if (!top.has("search")) return;
  const JsonReader& reader = top.reader();
  const JsonObject o(reader, top.require("search"), top.pointer("search"),
                     {"method", "evaluations", "tolerance"}, "the search");
  search.method = o.choice_or("method", {"grid", "optimize"}, many ? 1 : 0) == 0
                      ? SearchSpec::Method::Grid
                      : SearchSpec::Method::Optimize;
  if (many && search.method == SearchSpec::Method::Grid)
    reader.fail(o.pointer("method"), "a grid searches the chart's two axes only; " +
                                         std::to_string(spec.free.size()) +
                                         " free parameters need \"optimize\"");
  search.evaluations = static_cast<int>(
      o.integer_or("evaluations", search.evaluations, 10, kMaxEvaluations));
  search.tolerance = o.number_or("tolerance", search.tolerance, NumberRule::Positive);
  if (search.tolerance >= 0.1)
    reader.fail(o.pointer("tolerance"), "the relative tolerance is in (0, 0.1)");
  if (search.method == SearchSpec::Method::Grid && (o.has("evaluations") || o.has("tolerance")))
    reader.fail(o.pointer(o.has("evaluations") ? "evaluations" : "tolerance"),
                "'evaluations' and 'tolerance' are the optimiser's (\"method\": \"optimize\")");
}

void read_constraints(const JsonObject& top, DesignSpec& spec) {
  Constraints& c = spec.constraints;
  if (!top.has("constraints")) return;
  const JsonReader& reader = top.reader();
  const JsonObject o(reader, top.require("constraints"), top.pointer("constraints"),
                     {"duality", "spectral_radius_margin", "max_steady_state_error",
                      "max_overshoot_percent", "max_settling_time", "max_peak_force",
                      "min_bandwidth", "passivity"},
                     "the constraints");
  c.pointer = o.pointer();
  if (o.has("duality")) {
    if (!o.require("duality").is_boolean())
      reader.fail(o.pointer("duality"), "expected true or false");
    c.duality = o.require("duality").get<bool>();
  }
  c.radius_margin = o.number_or("spectral_radius_margin", 0.0, NumberRule::NonNegative);
  if (c.radius_margin >= 1.0)
    reader.fail(o.pointer("spectral_radius_margin"), "the margin delta is in [0, 1)");
  auto optional_number = [&](const char* key, std::optional<double>& out) {
    if (o.has(key)) out = o.number(key, NumberRule::NonNegative);
  };
  optional_number("max_steady_state_error", c.max_steady_state_error);
  optional_number("max_overshoot_percent", c.max_overshoot_percent);
  optional_number("max_settling_time", c.max_settling_time);
  optional_number("max_peak_force", c.max_peak_force);
  optional_number("min_bandwidth", c.min_bandwidth);
  if (o.has("passivity")) {
    const JsonObject p(reader, o.require("passivity"), o.pointer("passivity"),
                       {"robot_damping", "enforce"}, "the passivity constraint");
    c.robot_damping = p.number("robot_damping", NumberRule::NonNegative);
    c.show_passivity = true;
    c.passivity = true;
    if (p.has("enforce")) {
      if (!p.require("enforce").is_boolean())
        reader.fail(p.pointer("enforce"), "expected true or false");
      c.passivity = p.require("enforce").get<bool>();
    }
  }
}

void read_options(const JsonObject& top, DesignSpec& spec) {
  const JsonReader& reader = top.reader();
  spec.sample_rate = top.number_or("sample_rate", spec.base.controller.sample_rate,
                                   NumberRule::Positive);
  // Default: the base scenario's own loop delay.
  spec.delay_samples = static_cast<int>(top.integer_or(
      "delay_samples", spec.base.controller.delay_samples, 0, scenario::kMaxDelaySamples));
  spec.step = top.number_or("step", 1.0, NumberRule::Positive);
  if (top.has("objective")) {
    const JsonObject o(reader, top.require("objective"), top.pointer("objective"),
                       {"minimize", "maximize"}, "the objective");
    if (o.json().size() != 1)
      reader.fail(o.pointer(), "give exactly one of 'minimize' or 'maximize'");
    if (o.has("minimize")) {
      spec.objective = o.choice_or("minimize", {"settling_estimate", "settling_time"}, 0) == 0
                           ? Objective::SettlingEstimate
                           : Objective::SettlingTime;
    } else {
      o.choice_or("maximize", {"passivity_margin"}, 0);
      spec.objective = Objective::PassivityMargin;
      if (!spec.constraints.show_passivity)
        reader.fail(o.pointer("maximize"),
                    "maximising the passivity margin needs constraints.passivity.robot_damping");
    }
  }
  if (top.has("verify")) {
    const JsonObject v(reader, top.require("verify"), top.pointer("verify"),
                       {"simulate", "tolerance"}, "the verification");
    if (v.has("simulate")) {
      if (!v.require("simulate").is_boolean())
        reader.fail(v.pointer("simulate"), "expected true or false");
      spec.verify = v.require("simulate").get<bool>();
    }
    spec.verify_tolerance = v.number_or("tolerance", spec.verify_tolerance, NumberRule::Positive);
  }
}

const scenario::AxisStage& design_axis(const JsonObject& top, const DesignSpec& spec) {
  const JsonReader& reader = top.reader();
  std::vector<std::string> names;
  for (const auto& stage : spec.base.stages) {
    names.push_back(stage.name);
    if (stage.name != spec.stage) continue;
    if (spec.axis > static_cast<int>(stage.axes.size()))
      reader.fail(top.pointer("axis"), "stage '" + spec.stage + "' has " +
                                           std::to_string(stage.axes.size()) + " axes");
    return stage.axes[static_cast<std::size_t>(spec.axis - 1)];
  }
  reader.fail(top.pointer("stage"), "the scenario has no stage '" + spec.stage + "'" +
                                        did_you_mean(spec.stage, names));
}

// Every named parameter is a number of the scenario read by the impedance it changes, and no
// expression parameter of the scenario derives from it (the grid substitutes it directly).
void check_names(const JsonObject& top, const DesignSpec& spec) {
  const JsonReader& reader = top.reader();
  if (spec.base.controller.joint_space())
    reader.fail(top.pointer("scenario"), "the scenario's controller is not a hybrid impedance "
                                         "controller: nothing to design");
  const scenario::AxisStage& axis = design_axis(top, spec);
  const nlohmann::json params = spec.scenario_document.value("parameters", nlohmann::json::object());
  std::vector<std::string> known;
  for (const auto& [name, value] : spec.base.parameters) known.push_back(name);
  auto check = [&](const ParameterRange& r, const std::string& text, const char* what) {
    if (!spec.base.parameters.contains(r.name))
      reader.fail(json_pointer_append(r.pointer, "name"),
                  "the scenario has no parameter '" + r.name + "'" + did_you_mean(r.name, known));
    if (!identifiers(text).contains(r.name))
      reader.fail(json_pointer_append(r.pointer, "name"), std::string(what) + " '" + text +
                                                              "' does not read '" + r.name + "'");
    for (const auto& [name, value] : params.items()) {
      if (value.is_string() && identifiers(value.get<std::string>()).contains(r.name))
        reader.fail(json_pointer_append(r.pointer, "name"),
                    "the scenario's parameter '" + name + "' is an expression of '" + r.name +
                        "'; give it as a number to design over '" + r.name + "'");
    }
    if (params.contains(r.name) && params[r.name].is_string())
      reader.fail(json_pointer_append(r.pointer, "name"),
                  "the scenario gives '" + r.name + "' as an expression; give it as a number");
  };
  for (const auto& r : spec.free) check(r, axis.manipulator.text, "the axis's Zm");
  for (const auto& r : spec.environment.ranges) check(r, axis.environment.text, "the axis's Ze");
  for (const auto& f : spec.free) {
    for (const auto& e : spec.environment.ranges)
      if (f.name == e.name) reader.fail(e.pointer, "'" + e.name + "' is also a free parameter");
  }
}

}  // namespace

DesignSpec parse_design(const nlohmann::json& document, const std::string& file_label,
                        const std::string& base_dir) {
  const scenario::ParameterMap none;
  const JsonReader reader(file_label, none);
  const JsonObject top(reader, document, "", kTopKeys, "the design");
  DesignSpec spec;
  spec.file = file_label;
  if (top.has("$schema")) top.string("$schema");
  spec.name = reader.nonempty_string(top.require("name"), top.pointer("name"));
  check_design_name(reader, spec.name, top.pointer("name"));
  spec.description = top.string_or("description", "");
  const std::string relative =
      reader.nonempty_string(top.require("scenario"), top.pointer("scenario"));
  const std::filesystem::path path = std::filesystem::path(relative).is_absolute()
                                         ? std::filesystem::path(relative)
                                         : std::filesystem::path(base_dir) / relative;
  spec.scenario_file = path.lexically_normal().string();
  try {
    spec.scenario_document = json::read_json_file(spec.scenario_file);
    spec.base = scenario_loader::parse_scenario(spec.scenario_document, spec.scenario_file);
  } catch (const InputError& e) {
    reader.fail(top.pointer("scenario"), "cannot load the scenario: " + std::string(e.what()));
  }
  spec.stage = reader.nonempty_string(top.require("stage"), top.pointer("stage"));
  spec.axis = static_cast<int>(top.integer_or("axis", 1, 1, 64));
  read_environment(top, spec);
  read_free(top, spec);
  read_search(top, spec);
  read_constraints(top, spec);
  read_options(top, spec);
  check_names(top, spec);
  (void)environment_cases(spec);  // every environment parses, with its error placed
  return spec;
}

DesignSpec load_design(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_design(json::read_json_file(path), path, dir.empty() ? "." : dir);
}

const char* to_string(Objective objective) {
  switch (objective) {
    case Objective::SettlingEstimate:
      return "settling_estimate";
    case Objective::SettlingTime:
      return "settling_time";
    case Objective::PassivityMargin:
      return "passivity_margin";
  }
  return "?";
}

}  // namespace hic::impedance_design
