#include "analysis/duality_report.h"

#include <cmath>
#include <utility>

namespace hic::analysis {

DualityCheck make_duality_check(std::optional<std::string> stage, int axis,
                                std::string environment_text, Rational environment,
                                std::string manipulator_text, Rational manipulator,
                                ControlMode mode) {
  DualityCheck check{std::move(stage),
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

std::vector<DualityCheck> duality_checks(const scenario::Scenario& scenario) {
  std::vector<DualityCheck> checks;
  for (const auto& stage : scenario.stages) {
    for (std::size_t i = 0; i < stage.axes.size(); ++i) {
      const auto& axis = stage.axes[i];
      checks.push_back(make_duality_check(stage.name, static_cast<int>(i) + 1,
                                          axis.environment.text, axis.environment.Z,
                                          axis.manipulator.text, axis.manipulator.Z, axis.mode));
    }
  }
  // scenario_ports comes in the same stage-major order as the checks above.
  const auto ports = scenario_ports(scenario);
  for (std::size_t k = 0; k < checks.size() && k < ports.size(); ++k) {
    DualityCheck& c = checks[k];
    if (!c.result.realizable) continue;
    c.sampled = sampled_data_stability(ports[k].port);
    if (!c.sampled->ok()) {
      const std::string where = "stage '" + *c.stage + "', axis " + std::to_string(c.axis) + ": ";
      c.reason += (c.reason.empty() ? where : "; ") + c.sampled->message;
    }
  }
  return checks;
}

bool all_ok(const std::vector<DualityCheck>& checks) {
  bool ok = true;
  for (const auto& c : checks) ok = ok && c.ok();
  return ok;
}

nlohmann::json duality_report_json(const std::vector<DualityCheck>& checks, bool ok) {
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
                             ? nlohmann::json{{"verdict", to_string(c.sampled->verdict)},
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

}  // namespace hic::analysis
