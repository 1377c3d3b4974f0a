// hic-sim check-duality: the duality principle (section III-C, algebra/duality.h) for every
// stage and axis of a scenario, or for one environment/manipulator pair given on the command
// line. The library decides; this file only gathers the pairs and prints.
#include <cctype>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algebra/duality.h"
#include "algebra/impedance_parser.h"
#include "algebra/polynomial.h"
#include "analysis/sampled_data.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "cli/inputs.h"
#include "common/error.h"
#include "io/scenario_loader.h"

namespace hic::cli {

namespace {

struct CheckDualityOptions {
  std::string scenario;
  std::string environment;
  std::string manipulator;
  std::string mode;
  std::vector<std::string> parameters;  // NAME=EXPR
  bool json = false;
  double sample_rate = 0.0;  // Hz; > 0: the sampled-data check of the --env/--manipulator pair
  double robot_mass = 1.0;   // kg, m_r behind the inner loop, for that check
  CommonOptions common;
};

struct Check {
  std::optional<std::string> stage;  // none for the command-line form
  int axis = 1;                      // 1-based
  std::string environment_text;
  std::string manipulator_text;
  Rational environment;
  Rational manipulator;
  DualityResult result;
  std::string reason;  // result.reason, placed: "stage 'push', axis 1: ..."
  // At the scenario's controller rate, with the realisation the simulator uses (docs/analysis.md);
  // none for the command-line form, which has no rate.
  std::optional<analysis::SampledDataResult> sampled;
  bool ok() const { return result.ok() && (!sampled || sampled->ok()); }
};

Check make_check(std::optional<std::string> stage, int axis, std::string environment_text,
                 Rational environment, std::string manipulator_text, Rational manipulator,
                 ControlMode mode) {
  Check check{std::move(stage),
              axis,
              std::move(environment_text),
              std::move(manipulator_text),
              std::move(environment),
              std::move(manipulator),
              {},
              "",
              std::nullopt};
  check.result = check_duality(check.environment, check.manipulator, mode);
  if (!check.result.reason.empty()) {
    const std::string where =
        check.stage ? "stage '" + *check.stage + "', axis " + std::to_string(axis) + ": " : "";
    check.reason = where + check.result.reason;
  }
  return check;
}

std::vector<Check> checks_of_scenario(const CheckDualityOptions& options) {
  const auto scenario = load_scenario_arg(options.scenario, options.parameters);
  std::vector<Check> checks;
  for (const auto& stage : scenario.stages) {
    for (std::size_t i = 0; i < stage.axes.size(); ++i) {
      const auto& axis = stage.axes[i];
      checks.push_back(make_check(stage.name, static_cast<int>(i) + 1, axis.environment.text,
                                  axis.environment.Z, axis.manipulator.text, axis.manipulator.Z,
                                  axis.mode));
    }
  }
  // scenario_ports comes in the same stage-major order as the checks above.
  const auto ports = analysis::scenario_ports(scenario);
  for (std::size_t k = 0; k < checks.size() && k < ports.size(); ++k) {
    Check& c = checks[k];
    if (!c.result.realizable) continue;
    c.sampled = analysis::sampled_data_stability(ports[k].port);
    if (!c.sampled->ok()) {
      const std::string where = "stage '" + *c.stage + "', axis " + std::to_string(c.axis) + ": ";
      c.reason += (c.reason.empty() ? where : "; ") + c.sampled->message;
    }
  }
  return checks;
}

Rational parse_option_impedance(const std::string& option, const std::string& text,
                                const scenario::ParameterMap& parameters) {
  try {
    return parse_impedance(text, parameters);
  } catch (const InputError& e) {
    throw e.within(option, "");
  }
}

// The names an impedance or expression text reads: its identifiers.
std::set<std::string> identifiers(const std::string& text) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isalpha(c) || c == '_') {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      out.insert(text.substr(i, j - i));
      i = j;
    } else {
      i += std::isdigit(c) ? std::strspn(text.c_str() + i, "0123456789.eE+-") : 1;
    }
  }
  return out;
}

// Every --param must be read by --env or --manipulator (directly or through another --param),
// as a scenario's overrides must name its parameters: a misspelt name is an error, not a no-op.
void reject_unused(const std::vector<ParamAssignment>& params, const CheckDualityOptions& options) {
  std::set<std::string> used = identifiers(options.environment);
  used.merge(identifiers(options.manipulator));
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& p : params) {
      if (!used.contains(p.name)) continue;
      for (const auto& name : identifiers(p.text)) grew = used.insert(name).second || grew;
    }
  }
  for (const auto& p : params) {
    if (!used.contains(p.name)) {
      throw InputError("--param '" + p.name + "=" + p.text + "': neither --env nor --manipulator "
                       "uses '" + p.name + "'");
    }
  }
}

std::vector<Check> checks_of_options(const CheckDualityOptions& options) {
  if (options.environment.empty() || options.manipulator.empty() || options.mode.empty()) {
    throw InputError(
        "give a SCENARIO file, or all of --env, --manipulator and --mode (see --help)");
  }
  const auto assignments = parse_params(options.parameters);
  reject_unused(assignments, options);
  const auto parameters = evaluate_params(assignments);
  // One statement each: the errors come in the order of the options.
  Rational environment = parse_option_impedance("--env", options.environment, parameters);
  Rational manipulator = parse_option_impedance("--manipulator", options.manipulator, parameters);
  ControlMode mode{};
  try {
    mode = parse_control_mode(options.mode);
  } catch (const InputError& e) {
    throw InputError("--mode '" + options.mode + "': " + e.message());
  }
  Check check = make_check(std::nullopt, 1, options.environment, environment, options.manipulator,
                           manipulator, mode);
  if (options.sample_rate > 0.0 && check.result.realizable) {
    analysis::SampledPort port;
    port.robot_mass = options.robot_mass;
    port.Ze = environment;
    port.Zm = manipulator;
    port.zm_text = options.manipulator;
    port.mode = mode;
    port.sample_rate = options.sample_rate;
    check.sampled = analysis::sampled_data_stability(port);
    if (!check.sampled->ok()) {
      check.reason += (check.reason.empty() ? "" : "; ") + check.sampled->message;
    }
  }
  return {check};
}

nlohmann::json to_json(const std::vector<Check>& checks, bool ok) {
  nlohmann::json out = {{"ok", ok}, {"checks", nlohmann::json::array()}};
  for (const auto& c : checks) {
    const auto& r = c.result;
    nlohmann::json poles = nlohmann::json::array();
    for (const auto& p : r.closed_loop_poles) poles.push_back({p.real(), p.imag()});
    nlohmann::json error = nullptr;
    if (r.steady_state_error && std::isfinite(*r.steady_state_error)) error = *r.steady_state_error;
    out["checks"].push_back({
        {"stage", c.stage ? nlohmann::json(*c.stage) : nlohmann::json(nullptr)},
        {"axis", c.axis},
        {"mode", to_string(r.mode)},
        {"environment",
         {{"impedance", c.environment_text},
          {"reduced", c.environment.to_string()},
          {"class", to_string(r.environment_class)}}},
        {"manipulator",
         {{"impedance", c.manipulator_text},
          {"reduced", c.manipulator.to_string()},
          {"class", to_string(r.manipulator_class)}}},
        {"realizable", r.realizable},
        {"dual", r.dual},
        {"closed_loop_stable", r.closed_loop_stable},
        {"steady_state_error", error},
        {"reason", c.reason},
        {"sampled_data", c.sampled
                             ? nlohmann::json{{"verdict", analysis::to_string(c.sampled->verdict)},
                                              {"stable", c.sampled->ok()},
                                              {"sample_rate", c.sampled->sample_rate},
                                              {"spectral_radius", c.sampled->spectral_radius},
                                              {"message", c.sampled->message}}
                             : nlohmann::json(nullptr)},
        {"poles", poles},
    });
  }
  return out;
}

std::string yes_no(bool value) {
  return value ? "yes" : "NO";
}

std::string error_text(const DualityResult& r) {
  if (!r.steady_state_error) return "-";
  return format_number(*r.steady_state_error, 4);
}

void print_table(const std::vector<Check>& checks, bool ok, std::ostream& out) {
  if (checks.empty()) {
    out << "nothing to check: no stage sets a hybrid impedance controller's axes "
           "(joint-space controller)\n";
    return;
  }
  std::vector<std::vector<std::string>> rows = {{"stage", "axis", "mode", "environment Ze", "class",
                                                 "manipulator Zm", "class", "dual", "realizable",
                                                 "stable", "step error", "sampled"}};
  for (const auto& c : checks) {
    const auto& r = c.result;
    rows.push_back({c.stage.value_or("-"), std::to_string(c.axis), to_string(r.mode),
                    c.environment_text, to_string(r.environment_class), c.manipulator_text,
                    to_string(r.manipulator_class), yes_no(r.dual), yes_no(r.realizable),
                    yes_no(r.closed_loop_stable), error_text(r),
                    c.sampled ? yes_no(c.sampled->ok()) : "-"});
  }
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) width[k] = std::max(width[k], row[k].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      line += row[k];
      if (k + 1 < row.size()) line += std::string(width[k] - row[k].size() + 2, ' ');
    }
    out << line << '\n';
  }
  std::size_t failed = 0;
  for (const auto& c : checks) {
    if (c.ok()) continue;
    ++failed;
    out << "FAIL " << c.reason << '\n';
  }
  if (ok) {
    out << "ok: " << checks.size() << (checks.size() == 1 ? " check" : " checks")
        << ": dual, realizable, closed loop stable"
        << (checks.front().sampled ? ", stable at the sample rate" : "") << '\n';
  } else {
    out << "FAILED: " << failed << " of " << checks.size() << " checks\n";
  }
}

int run_check_duality(const CheckDualityOptions& options) {
  const bool from_file = !options.scenario.empty();
  if (from_file &&
      (!options.environment.empty() || !options.manipulator.empty() || !options.mode.empty())) {
    throw InputError("give either a SCENARIO file or --env/--manipulator/--mode, not both");
  }
  if (from_file && options.sample_rate > 0.0) {
    throw InputError("--sample-rate is for --env/--manipulator; a SCENARIO has its own rate");
  }
  const auto checks = from_file ? checks_of_scenario(options) : checks_of_options(options);
  bool ok = true;
  for (const auto& c : checks) ok = ok && c.ok();
  if (options.json) {
    std::cout << to_json(checks, ok).dump(2) << '\n';
  } else if (!options.common.quiet) {
    if (from_file) std::cout << options.scenario << '\n';
    print_table(checks, ok, std::cout);
  }
  return ok ? kExitOk : kExitFailed;
}

constexpr const char* kFooter =
    R"(For each stage and axis: the class of Ze and of Zm (inertial |Z(0)| = 0, resistive,
capacitive |Z(0)| = inf), whether the pair is dual for the axis's mode (capacitive
environments need force control, inertial ones position control, resistive ones a
capacitive Zm under position or an inertial Zm under force control), whether
Zm = M s + Zrem is realizable (M > 0, Zrem proper), whether the closed loop (roots of
the numerator of Zm + Ze) is stable, and the unit-step error (eqs. 7, 9). See
docs/duality.md.

Examples:
  hic-sim check-duality scenarios/fig6_capacitive_notch.json
  hic-sim check-duality scenarios/peg_in_hole.json --param Bf=300 --json
  hic-sim check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force \
      --param Be=20 --param Ke=2000 --param M=1 --param B=40
  hic-sim check-duality --env "Be + Ke/s" --manipulator "M*s + B" --mode force \
      --param Be=20 --param Ke=2000 --param M=1 --param B=50 --sample-rate 1000

Exit status: 0 every check passes, 1 a design check fails, 2 unreadable or invalid input.)";

}  // namespace

void setup_check_duality(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CheckDualityOptions>();
  CLI::App* sub = app.add_subcommand(
      "check-duality", "Check the duality principle, realizability and stability of a design");
  sub->footer(kFooter);
  sub->add_option("SCENARIO", options->scenario,
                  "Scenario file (JSON): checks every stage and axis");
  sub->add_option("--env", options->environment, "Environment impedance Ze, e.g. \"Be + Ke/s\"")
      ->type_name("EXPR");
  sub->add_option("--manipulator", options->manipulator,
                  "Manipulator impedance Zm, e.g. \"M*s + B + K/s\"")
      ->type_name("EXPR");
  sub->add_option("--mode", options->mode, "Control mode of the axis: position or force")
      ->type_name("position|force");
  sub->add_option("--param", options->parameters,
                  "Parameter (a number or an expression); with a SCENARIO it overrides the "
                  "file's, else --env or --manipulator must use it; repeatable")
      ->type_name("NAME=EXPR")
      ->allow_extra_args(false);
  sub->add_flag("--json", options->json, "Print the checks as JSON");
  CLI::Option* rate =
      sub->add_option("--sample-rate", options->sample_rate,
                      "With --env/--manipulator: also check sampled-data stability at this "
                      "controller rate (Hz), Zrem realised by Tustin as run does")
          ->check(CLI::PositiveNumber)
          ->type_name("HZ");
  sub->add_option("--robot-mass", options->robot_mass,
                  "With --sample-rate: the robot mass m_r behind the inner loop (kg)")
      ->check(CLI::PositiveNumber)
      ->needs(rate)
      ->capture_default_str();
  add_common_options(sub, options->common);
  sub->callback([options, &exit_code]() {
    exit_code = guarded([&] { return run_check_duality(*options); });
  });
}

}  // namespace hic::cli
