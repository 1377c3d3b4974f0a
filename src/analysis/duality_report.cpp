#include "analysis/duality_report.h"

#include "analysis/design_checks.h"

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

// The checks `run` performs too (design_checks.h), in the form of a duality report.
std::vector<DualityCheck> duality_checks(const scenario::Scenario& scenario) {
  std::vector<DualityCheck> checks;
  for (auto& a : check_design(scenario).axes) {
    checks.push_back({a.stage, a.axis, std::move(a.environment_text),
                      std::move(a.manipulator_text), std::move(a.environment),
                      std::move(a.manipulator), std::move(a.duality), std::move(a.reason),
                      std::move(a.sampled)});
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
                                              {"hidden_spectral_radius", c.sampled->hidden_radius},
                                              {"message", c.sampled->message}}
                             : nlohmann::json(nullptr)},
        {"poles", poles},
    });
  }
  return out;
}

}  // namespace hic::analysis
