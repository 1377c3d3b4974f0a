#include "analysis/run_report.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace hic::analysis {
namespace {

// JSON has no NaN: a value that does not apply (a position command on a force axis) is null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string fixed(double v, int digits = 6) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

nlohmann::json axis_json(const engine::AxisFinal& a, int index) {
  nlohmann::json j{{"axis", index},      {"mode", a.mode},    {"x", number(a.x)},
                   {"v", number(a.v)},   {"F", number(a.F)},  {"xm", number(a.xm)},
                   {"vm", number(a.vm)}, {"Fm", number(a.Fm)}};
  if (a.mode == "position") {
    j["velocity_error"] = number(a.velocity_error);
    j["position_error"] = number(a.position_error);
  } else {
    j["force_error"] = number(a.force_error);
  }
  return j;
}

// Joint-space controllers: tracking error and chattering per joint (docs/vsmfc.md).
nlohmann::json joint_json(const control::JointSummary& j, int index) {
  return {{"joint", index},
          {"rms_error", number(j.rms_error)},
          {"max_error", number(j.max_error)},
          {"final_error", number(j.final_error)},
          {"control_total_variation", number(j.control_total_variation)},
          {"switching_rate", number(j.switching_rate)},
          {"reaching_time", number(j.reaching_time)},
          {"max_s_after_reaching", number(j.max_s_after_reaching)},
          {"band", number(j.band)}};
}

void print_joint(std::ostream& out, const control::JointSummary& j, std::size_t i) {
  const char* unit = i == 0 ? "rad" : "m";
  const char* torque = i == 0 ? "N m" : "N";
  out << "joint " << i + 1 << "   e = qr - q: RMS " << fixed(j.rms_error) << " " << unit << ", max "
      << fixed(j.max_error) << " " << unit << ", final " << fixed(j.final_error) << " " << unit
      << "; control total variation " << fixed(j.control_total_variation) << " " << torque;
  if (std::isfinite(j.switching_rate)) {
    out << "; switching " << fixed(j.switching_rate) << " Hz, reached at " << fixed(j.reaching_time)
        << " s, max |s| after " << fixed(j.max_s_after_reaching) << " (band " << fixed(j.band)
        << ")";
  }
  out << '\n';
}

const char* mode_name(ControlMode mode) {
  return mode == ControlMode::Position ? "position" : "force";
}

// Stage metrics (docs/metrics.md, engine/stage_metrics.h): per stage visit and axis.
nlohmann::json stage_metrics_json(const engine::StageMetrics& m) {
  nlohmann::json axes = nlohmann::json::array();
  for (std::size_t i = 0; i < m.axes.size(); ++i) {
    const auto& a = m.axes[i];
    axes.push_back({{"axis", static_cast<int>(i) + 1},
                    {"mode", mode_name(a.mode)},
                    {"rms_position_error", number(a.rms_position_error)},
                    {"max_position_error", number(a.max_position_error)},
                    {"rms_force_error", number(a.rms_force_error)},
                    {"max_force_error", number(a.max_force_error)},
                    {"peak_force", number(a.peak_force)},
                    {"step_quantity", engine::to_string(a.quantity)},
                    {"step_time", number(a.step_time)},
                    {"step", number(a.step)},
                    {"overshoot", number(a.overshoot)},
                    {"overshoot_percent", number(a.overshoot_percent)},
                    {"settling_time", number(a.settling_time)}});
  }
  return {{"stage", m.stage},     {"entered", m.entered}, {"left", m.left},
          {"samples", m.samples}, {"axes", axes}};
}

const char* unit_of(engine::StepQuantity q) {
  switch (q) {
    case engine::StepQuantity::Position: return " m";
    case engine::StepQuantity::Velocity: return " m/s";
    case engine::StepQuantity::Force: return " N";
  }
  return "";
}

void print_stage_metrics(std::ostream& out, const engine::StageMetrics& m) {
  out << "metrics   stage '" << m.stage << "' " << fixed(m.entered) << " to " << fixed(m.left)
      << " s (docs/metrics.md: 2 % settling band of the step):\n";
  for (std::size_t i = 0; i < m.axes.size(); ++i) {
    const auto& a = m.axes[i];
    const bool position = a.mode == ControlMode::Position;
    out << "            axis " << i + 1 << " " << mode_name(a.mode) << ": "
        << (position ? "x - xm RMS " + fixed(a.rms_position_error) + " max " +
                           fixed(a.max_position_error) + " m"
                     : "F - Fm RMS " + fixed(a.rms_force_error) + " max " +
                           fixed(a.max_force_error) + " N")
        << ", peak |F| " << fixed(a.peak_force) << " N";
    const char* q = engine::to_string(a.quantity);
    if (!std::isfinite(a.step)) {
      out << ", no step in " << q << "\n";
      continue;
    }
    const char* unit = unit_of(a.quantity);
    out << ", step in " << q << " " << fixed(a.step) << unit << " at " << fixed(a.step_time)
        << " s, overshoot " << fixed(a.overshoot) << unit << " (" << fixed(a.overshoot_percent, 3)
        << " %), settled "
        << (std::isfinite(a.settling_time) ? "after " + fixed(a.settling_time) + " s" : "never")
        << '\n';
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void print_checks(std::ostream& out, const DesignChecks& c) {
  if (!c.note.empty()) out << "checks    " << c.note << '\n';
  if (!c.passed.empty()) out << "checks    passed: " << joined(c.passed) << '\n';
  if (!c.failed.empty()) out << "checks    FAILED: " << joined(c.failed) << '\n';
  for (const auto& w : c.warnings) out << "warning   design check: " << w << '\n';
}

}  // namespace

nlohmann::json run_report_json(const engine::RunSummary& s, const RunContext& c) {
  nlohmann::json j;
  j["scenario"] = {{"name", c.scenario_name}, {"file", c.scenario_file}};
  j["ok"] = s.outcome.ok();
  j["outcome"] = {{"status", engine::to_string(s.outcome.status)},
                  {"message", s.outcome.message},
                  {"time", s.outcome.time},
                  {"stage", s.outcome.stage},
                  {"complete", s.outcome.complete()}};
  j["stages"] = nlohmann::json::array();
  for (const auto& e : s.stages) j["stages"].push_back({{"name", e.name}, {"entered", e.time}});
  j["mode_events"] = nlohmann::json::array();
  for (const auto& e : s.mode_events) {
    nlohmann::json stops = nlohmann::json::array();
    for (const auto& st : e.stops) {
      stops.push_back({{"joint", st.joint}, {"side", st.side}, {"state", st.state}});
    }
    nlohmann::json event = {{"time", e.time}, {"mode", e.mode}, {"joint_stops", stops}};
    if (!e.friction.empty()) {  // only chains with <dynamics friction> have the key
      event["joint_friction"] = nlohmann::json::array();
      for (const auto& f : e.friction) {
        event["joint_friction"].push_back({{"joint", f.joint}, {"state", f.state}});
      }
    }
    j["mode_events"].push_back(event);
  }
  j["axes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    j["axes"].push_back(axis_json(s.axes[i], static_cast<int>(i) + 1));
  }
  j["stage_metrics"] = nlohmann::json::array();
  for (const auto& m : s.stage_metrics) j["stage_metrics"].push_back(stage_metrics_json(m));
  j["controller"] = s.controller;
  if (!s.joints.empty()) {
    j["joints"] = nlohmann::json::array();
    for (std::size_t i = 0; i < s.joints.size(); ++i) {
      j["joints"].push_back(joint_json(s.joints[i], static_cast<int>(i) + 1));
    }
  }
  j["plant"] = nlohmann::json::object();
  for (const auto& [name, value] : s.plant_values) j["plant"][name] = number(value);
  j["warnings"] = s.warnings;
  if (c.checks.performed) {
    j["design_checks"] = {{"ok", c.checks.failed.empty()},
                          {"passed", c.checks.passed},
                          {"failed", c.checks.failed},
                          {"warnings", c.checks.warnings},
                          {"note", c.checks.note}};
    for (const auto& w : c.checks.warnings) j["warnings"].push_back("design check: " + w);
  }
  j["solver"] = {{"method", s.solver.method},
                 {"steps", s.solver.steps},
                 {"rhs_evaluations", s.solver.rhs_evaluations},
                 {"restarts", s.solver.restarts},
                 {"root_returns", s.solver.root_returns},
                 {"error_test_failures", s.solver.error_test_failures},
                 {"nonlinear_failures", s.solver.nonlinear_failures}};
  j["samples"] = s.samples;
  j["simulated_time"] = s.simulated_time;
  j["wall_time"] = s.wall_time;
  j["real_time_factor"] = s.real_time_factor();
  j["trace"] = {{"path", c.trace_path}, {"complete", c.trace_complete}};
  return j;
}

void print_run_report(std::ostream& out, const engine::RunSummary& s, const RunContext& c) {
  out << "scenario  " << c.scenario_name;
  if (!c.scenario_file.empty()) out << " (" << c.scenario_file << ")";
  out << "\noutcome   " << engine::to_string(s.outcome.status) << " at t = " << fixed(s.outcome.time)
      << " s in stage '" << s.outcome.stage << "': " << s.outcome.message << '\n';
  for (const auto& e : s.stages)
    out << "stage     " << e.name << " entered at " << fixed(e.time) << " s\n";
  std::string shown;  // the contact mode last printed
  for (const auto& e : s.mode_events) {
    // a joint's event (a stop, its friction) repeats the contact mode: printed only if it changed
    const bool joints_only = !e.stops.empty() || !e.friction.empty();
    if (!joints_only || (!e.mode.empty() && e.mode != shown)) {
      out << "contact   " << e.mode << " at " << fixed(e.time) << " s\n";
      shown = e.mode;
    }
    for (const auto& st : e.stops) {
      out << "stop      joint '" << st.joint << "' " << st.side << " stop " << st.state << " at "
          << fixed(e.time) << " s\n";
    }
    for (const auto& f : e.friction) {
      out << "friction  joint '" << f.joint << "' " << f.state << " at " << fixed(e.time) << " s\n";
    }
  }
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    const auto& a = s.axes[i];
    out << "axis " << i + 1 << "    " << a.mode << ": x = " << fixed(a.x)
        << " m, v = " << fixed(a.v) << " m/s, F = " << fixed(a.F) << " N; ";
    if (a.mode == "position") {
      out << "v - vm = " << fixed(a.velocity_error) << " m/s, x - xm = " << fixed(a.position_error)
          << " m\n";
    } else {
      out << "F - Fm = " << fixed(a.force_error) << " N\n";
    }
  }
  for (const auto& m : s.stage_metrics) print_stage_metrics(out, m);
  if (!s.joints.empty()) out << "control   " << s.controller << '\n';
  for (std::size_t i = 0; i < s.joints.size(); ++i) print_joint(out, s.joints[i], i);
  for (const auto& [name, value] : s.plant_values)
    out << "plant     " << name << " = " << fixed(value) << '\n';
  if (c.checks.performed) print_checks(out, c.checks);
  for (const auto& w : s.warnings) out << "warning   " << w << '\n';
  out << "solver    " << s.solver.method << ": " << s.solver.steps << " steps, " << s.solver.rhs_evaluations
      << " RHS evaluations, " << s.solver.restarts << " restarts, " << s.solver.root_returns
      << " root returns, " << s.solver.error_test_failures << " error-test failures\n";
  out << "speed     " << fixed(s.simulated_time) << " s simulated in "
      << fixed(s.wall_time * 1e3, 4) << " ms: " << fixed(s.real_time_factor(), 4) << "x real time ("
      << s.samples << " samples)\n";
  if (!c.trace_path.empty()) {
    out << "trace     " << c.trace_path << (c.trace_complete ? "" : " (incomplete)") << '\n';
  }
}

}  // namespace hic::analysis
