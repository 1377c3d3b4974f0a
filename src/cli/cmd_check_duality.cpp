// hic-sim check-duality: the duality principle (section III-C, algebra/duality.h) for every
// stage and axis of a scenario, or for one environment/manipulator pair given on the command
// line. The library decides; this file only gathers the pairs and prints.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "algebra/duality.h"
#include "algebra/impedance_parser.h"
#include "algebra/polynomial.h"
#include "analysis/duality_report.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "common/error.h"
#include "io/scenario_loader.h"

namespace hic::cli {

namespace {

struct CheckDualityOptions {
  std::string scenario;
  std::string environment;
  std::string manipulator;
  std::string mode;
  std::vector<std::string> parameters;  // NAME=VALUE
  bool json = false;
};

// The checks and their JSON live in the library (analysis/duality_report.h), shared with the
// Python module.
using Check = analysis::DualityCheck;

std::vector<Check> checks_of_scenario(const CheckDualityOptions& options) {
  return analysis::duality_checks(
      io::load_scenario(options.scenario, io::parse_parameter_assignments(options.parameters)));
}

Rational parse_option_impedance(const std::string& option, const std::string& text,
                                const scenario::ParameterMap& parameters) {
  try {
    return parse_impedance(text, parameters);
  } catch (const InputError& e) {
    throw e.within(option, "");
  }
}

std::vector<Check> checks_of_options(const CheckDualityOptions& options) {
  if (options.environment.empty() || options.manipulator.empty() || options.mode.empty()) {
    throw InputError(
        "give a SCENARIO file, or all of --env, --manipulator and --mode (see --help)");
  }
  const auto parameters = io::parse_parameter_assignments(options.parameters);
  // One statement each: the errors come in the order of the options.
  Rational environment = parse_option_impedance("--env", options.environment, parameters);
  Rational manipulator = parse_option_impedance("--manipulator", options.manipulator, parameters);
  const ControlMode mode = parse_control_mode(options.mode);
  return {analysis::make_duality_check(std::nullopt, 1, options.environment,
                                       std::move(environment), options.manipulator,
                                       std::move(manipulator), mode)};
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
  const auto checks = from_file ? checks_of_scenario(options) : checks_of_options(options);
  const bool ok = analysis::all_ok(checks);
  if (options.json) {
    std::cout << analysis::duality_report_json(checks, ok).dump(2) << '\n';
  } else {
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
                  "Parameter value; with a SCENARIO it overrides the file's; repeatable")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  sub->add_flag("--json", options->json, "Print the checks as JSON");
  sub->callback([options, &exit_code]() {
    exit_code = guarded([&] { return run_check_duality(*options); });
  });
}

}  // namespace hic::cli
