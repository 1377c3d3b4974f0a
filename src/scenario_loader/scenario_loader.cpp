#include "scenario_loader/scenario_loader.h"

#include <charconv>
#include <cmath>
#include <map>

#include "common/did_you_mean.h"
#include "expr/symbol_table.h"
#include "scenario_loader/dependency_order.h"
#include "scenario/input_limits.h"
#include "json/json_document.h"
#include "json/json_fields.h"
#include "json/json_pointer.h"
#include "scenario_loader/scenario_loader_parts.h"
#include "scenario_loader/schema_validator.h"

namespace hic::scenario_loader {

using namespace scenario;

namespace {

const std::vector<std::string> kTopLevelKeys = {
    "$schema", "name",    "description", "seed",   "duration", "parameters",
    "plant",   "initial", "controller",  "solver", "output",   "stages"};

bool is_measured_name(std::string_view name) {
  for (const std::string_view base : {"xm", "vm", "Fm", "x", "v", "F"}) {
    if (name.size() > base.size() && name.substr(0, base.size()) == base &&
        name.find_first_not_of("0123456789", base.size()) == std::string_view::npos) {
      return true;
    }
  }
  return false;
}

// A parameter given as an expression over other parameters.
struct PendingParameter {
  std::string name;
  std::string text;
  std::string pointer;
};

// The parameter that closes a cycle: its own error (an unknown name, a syntax error) if it has
// one, with the other pending parameters assumed known; otherwise the cycle itself.
[[noreturn]] void report_cycle(const json::JsonReader& reader,
                               const std::vector<PendingParameter>& pending, std::size_t at,
                               const ParameterMap& parameters) {
  ParameterMap assumed = parameters;
  for (const auto& other : pending) assumed.emplace(other.name, 1.0);
  assumed.erase(pending[at].name);
  const json::JsonReader all(reader.file(), assumed);
  all.number(nlohmann::json(pending[at].text), pending[at].pointer);
  reader.fail(pending[at].pointer,
              "parameter '" + pending[at].name + "' depends, through other parameters, on itself");
}

// Evaluates expression parameters once each, after the parameters they use.
void resolve_parameters(const json::JsonReader& reader, const std::vector<PendingParameter>& pending,
                        ParameterMap& parameters) {
  std::map<std::string_view, std::size_t, std::less<>> index;
  for (std::size_t i = 0; i < pending.size(); ++i) index.emplace(pending[i].name, i);
  std::vector<std::vector<std::size_t>> uses(pending.size());
  for (std::size_t i = 0; i < pending.size(); ++i) {
    for (const auto name : identifiers_in(pending[i].text)) {
      if (const auto it = index.find(name); it != index.end()) uses[i].push_back(it->second);
    }
  }
  const DependencyOrder order = dependency_order(uses);
  if (order.cycle) report_cycle(reader, pending, *order.cycle, parameters);
  for (const std::size_t i : order.order) {
    const json::JsonReader known(reader.file(), parameters);
    parameters[pending[i].name] = known.number(nlohmann::json(pending[i].text), pending[i].pointer);
  }
}

ParameterMap read_parameters(const json::JsonObject& top, const ParameterMap& overrides) {
  const json::JsonReader& reader = top.reader();
  nlohmann::json values = nlohmann::json::object();
  const std::string at = top.pointer("parameters");
  if (top.has("parameters")) {
    values = top.require("parameters");
    if (!values.is_object())
      reader.fail(at, "expected an object of parameters, got " + json::json_kind(values));
  }
  std::vector<std::string> known;
  for (const auto& [name, value] : values.items()) known.push_back(name);
  for (const auto& [name, value] : overrides) {
    if (!values.contains(name)) {
      reader.fail(at, "cannot override parameter '" + name + "': the scenario does not define it" +
                          did_you_mean(name, known));
    }
    if (!std::isfinite(value))
      reader.fail(at, "override of parameter '" + name + "' is not finite");
    values[name] = value;
  }
  ParameterMap parameters;
  std::vector<PendingParameter> pending;
  for (const auto& [name, value] : values.items()) {
    const std::string name_at = json::json_pointer_append(at, name);
    if (const std::string rule = check_user_name(name); !rule.empty()) {
      reader.fail(name_at, "parameter name '" + name + "': " + rule);
    }
    if (value.is_number()) {
      parameters[name] = reader.number(value, name_at);
    } else if (value.is_string()) {
      pending.push_back({name, reader.nonempty_string(value, name_at), name_at});
    } else {
      reader.fail(name_at, "expected a number or an expression over other parameters for '" + name +
                               "', got " + json::json_kind(value));
    }
  }
  resolve_parameters(reader, pending, parameters);
  return parameters;
}

void read_initial(const json::JsonObject& top, Scenario& scenario) {
  if (!top.has("initial")) return;
  const json::JsonReader& reader = top.reader();
  const json::JsonObject initial(reader, top.require("initial"), top.pointer("initial"),
                           {"x", "v", "q"}, "the initial state");
  for (const char* key : {"x", "v"}) {
    if (!initial.has(key)) continue;
    auto values = reader.numbers(initial.require(key), initial.pointer(key));
    if (values.size() != static_cast<std::size_t>(scenario.axes())) {
      const int axes = scenario.axes();
      reader.fail(initial.pointer(key), "has " + std::to_string(values.size()) +
                                            " entries, the plant has " + std::to_string(axes) +
                                            (axes == 1 ? " axis" : " axes"));
    }
    (key[0] == 'x' ? scenario.initial_x : scenario.initial_v) = std::move(values);
  }
  if (!initial.has("q")) return;
  const auto* chain = std::get_if<SerialChainPlant>(&scenario.plant);
  if (!chain) {
    reader.fail(initial.pointer("q"), "a start configuration is for a serial_chain plant; give "
                                      "the task-space position initial.x");
  }
  if (initial.has("x")) {
    reader.fail(initial.pointer("q"), "give either initial.q (x is then its forward kinematics) "
                                      "or initial.x (q by inverse kinematics), not both");
  }
  scenario.initial_q = reader.numbers(initial.require("q"), initial.pointer("q"));
  if (scenario.initial_q.size() != static_cast<std::size_t>(chain->joints())) {
    reader.fail(initial.pointer("q"), "has " + std::to_string(scenario.initial_q.size()) +
                                          " entries, the chain has " +
                                          std::to_string(chain->joints()) + " moving joints");
  }
}

void read_settings(const json::JsonObject& top, Scenario& scenario) {
  const json::JsonReader& reader = top.reader();
  if (top.has("controller") && detail::is_joint_controller(top.require("controller"))) {
    detail::read_joint_controller(reader, top.require("controller"), top.pointer("controller"),
                                  scenario);
  } else if (top.has("controller")) {
    const json::JsonObject c(reader, top.require("controller"), top.pointer("controller"),
                       {"type", "sample_rate", "zrem_discretization", "delay_samples"}, "the controller");
    c.choice_or("type", {"hic"}, 0);
    scenario.controller.kind = ControllerSpec::Kind::Hic;
    scenario.controller.sample_rate = c.number_or("sample_rate", ControllerSpec{}.sample_rate, json::NumberRule::Positive);
    scenario.controller.zrem = c.choice_or("zrem_discretization", {"tustin", "zoh"}, 0) == 0
                                   ? ControllerSpec::Discretization::Tustin
                                   : ControllerSpec::Discretization::Zoh;
    scenario.controller.delay_samples = static_cast<int>(
        c.integer_or("delay_samples", 0, 0, scenario::kMaxDelaySamples));
    // The delay holds the inner loop's inputs (engine/actuation_delay.h): the delayed
    // actuation for a port, whose u = m_r a + F reads nothing else; not for a plant whose
    // inner loop also reads the present state.
    if (scenario.controller.delay_samples > 0 &&
        !std::holds_alternative<scenario::PortPlant>(scenario.plant))
      reader.fail(c.pointer("delay_samples"), "a loop delay is simulated on a port plant only");
  }
  if (top.has("solver")) {
    const json::JsonObject s(reader, top.require("solver"), top.pointer("solver"),
                       {"method", "rtol", "atol", "max_step", "substeps"}, "the solver");
    const SolverSpec defaults;
    scenario.solver.method = static_cast<SolverSpec::Method>(s.choice_or(
        "method",
        {std::begin(scenario::kSolverMethodNames), std::end(scenario::kSolverMethodNames)},
        static_cast<std::size_t>(defaults.method)));
    scenario.solver.rtol = s.number_or("rtol", defaults.rtol, json::NumberRule::Positive);
    scenario.solver.atol = s.number_or("atol", defaults.atol, json::NumberRule::Positive);
    scenario.solver.max_step = s.number_or("max_step", defaults.max_step, json::NumberRule::NonNegative);
    scenario.solver.substeps =
        static_cast<int>(s.integer_or("substeps", defaults.substeps, 1, scenario::kMaxSubsteps));
  }
  if (top.has("output")) {
    const json::JsonObject o(reader, top.require("output"), top.pointer("output"), {"every"},
                       "the output");
    scenario.output.every =
        static_cast<int>(o.integer_or("every", OutputSpec{}.every, 1, scenario::kMaxOutputEvery));
  }
}

Scenario build_scenario(const nlohmann::json& document, const std::string& file_label,
                        const ParameterMap& overrides) {
  const ParameterMap no_parameters;
  const json::JsonReader bare(file_label, no_parameters);
  const json::JsonObject top_bare(bare, document, "", kTopLevelKeys, "the scenario");

  Scenario scenario;
  scenario.file = file_label;
  scenario.parameters = read_parameters(top_bare, overrides);
  const json::JsonReader reader(file_label, scenario.parameters);
  const json::JsonObject top(reader, document, "", kTopLevelKeys, "the scenario");

  if (top.has("$schema")) top.string("$schema");
  scenario.name = reader.nonempty_string(top.require("name"), top.pointer("name"));
  if (scenario.name.size() > scenario::kMaxScenarioNameLength) {
    reader.fail(top.pointer("name"),
                "a scenario name has at most " + std::to_string(scenario::kMaxScenarioNameLength) +
                    " characters, got " + std::to_string(scenario.name.size()));
  }
  if (scenario.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                      "0123456789_.-") != std::string::npos) {
    reader.fail(top.pointer("name"), "scenario name '" + scenario.name +
                                         "' may only use letters, digits, '_', '-' and '.'");
  }
  scenario.description = top.string_or("description", "");
  scenario.seed = static_cast<std::uint64_t>(top.integer_or("seed", 0, 0, scenario::kMaxSeed));
  scenario.duration = top.number("duration", json::NumberRule::Positive);
  detail::read_plant(reader, top.require("plant"), top.pointer("plant"), scenario);
  read_initial(top, scenario);
  read_settings(top, scenario);
  scenario.stages =
      detail::read_stages(reader, top.require("stages"), top.pointer("stages"), scenario);
  return scenario;
}

}  // namespace

std::string check_user_name(std::string_view name) {
  const auto is_letter = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  };
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  if (name.empty()) return "a name may not be empty";
  if (name.size() > expr::kMaxNameLength) {
    return "a name has at most " + std::to_string(expr::kMaxNameLength) + " characters, got " +
           std::to_string(name.size());
  }
  if (!is_letter(name[0])) return "a name starts with a letter or '_'";
  for (const char c : name) {
    if (!is_letter(c) && !is_digit(c)) return "a name uses only letters, digits and '_'";
  }
  for (const std::string_view reserved : {"s", "t", "ts", "pi"}) {
    if (name == reserved) return "'" + std::string(reserved) + "' is reserved";
  }
  if (name == "q1" || name == "q2" || is_measured_name(name)) {
    return "'" + std::string(name) + "' is the name of a measured signal";
  }
  if (expr::is_reserved_name(name)) {
    return "'" + std::string(name) + "' is reserved by the expression language";
  }
  return "";
}

Scenario parse_scenario(const nlohmann::json& document, const std::string& file_label,
                        const ParameterMap& overrides) {
  // The schema is the contract; the loader's own reading finds the same structural errors
  // with better messages (did you mean, expected ranges), so its error is reported first.
  // It also runs first: its name-length rules hold before any of the schema's patterns is
  // matched (std::regex recurses once per character).
  Scenario scenario = build_scenario(document, file_label, overrides);
  check_scenario_schema(document, file_label);
  return scenario;
}

Scenario reparse_scenario(const nlohmann::json& document, const std::string& file_label,
                          const ParameterMap& overrides) {
  return build_scenario(document, file_label, overrides);
}

Scenario load_scenario(const std::string& path, const ParameterMap& overrides) {
  return parse_scenario(json::read_json_file(path), path, overrides);
}

scenario::ParameterMap parse_parameter_assignments(const std::vector<std::string>& texts) {
  scenario::ParameterMap parameters;
  for (const auto& text : texts) {
    auto [name, value] = parse_parameter_assignment(text);
    if (!parameters.emplace(name, value).second) {
      throw InputError("--param: parameter '" + name + "' is given twice");
    }
  }
  return parameters;
}

std::pair<std::string, double> parse_parameter_assignment(std::string_view text) {
  const std::size_t eq = text.find('=');
  const std::string shown = "'" + std::string(text) + "'";
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("--param " + shown + ": expected NAME=VALUE, e.g. Ke=2000");
  }
  const std::string name(text.substr(0, eq));
  const std::string_view value_text = text.substr(eq + 1);
  if (const std::string rule = check_user_name(name); !rule.empty()) {
    throw InputError("--param " + shown + ": parameter name '" + name + "': " + rule);
  }
  double value = 0.0;
  const auto [end, error] =
      std::from_chars(value_text.data(), value_text.data() + value_text.size(), value);
  if (error != std::errc() || end != value_text.data() + value_text.size() ||
      !std::isfinite(value)) {
    throw InputError("--param " + shown + ": '" + std::string(value_text) +
                     "' is not a finite number");
  }
  return {name, value};
}

}  // namespace hic::scenario_loader
