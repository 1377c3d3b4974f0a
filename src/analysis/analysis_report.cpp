#include "analysis/analysis_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "algebra/impedance_class.h"
#include "common/interrupt.h"
#include "engine/model.h"

namespace hic::analysis {

bool AnalysisReport::ok() const {
  if (joint_space && !joint_space->ok()) return false;
  for (const auto& a : axes) {
    if (!a.sampled.ok()) return false;
  }
  return true;
}

AnalysisReport analyze_scenario(const scenario::Scenario& s, const AnalyzeOptions& options) {
  return analyze_scenario(*engine::compile(s), options);
}

AnalysisReport analyze_scenario(const engine::Model& model, const AnalyzeOptions& options) {
  const scenario::Scenario& s = model.spec();
  AnalysisReport report;
  report.scenario = s.name;
  report.plant = model.plant.type;
  report.sample_rate = s.controller.sample_rate;
  if (s.controller.joint_space()) {
    report.sampled_model =
        "none: a joint-space controller has no hybrid impedance ports (see joint-space "
        "analysis)";
    report.joint_space = analyze_joint_space(s);
    return report;
  }
  const auto ports = scenario_ports(model);
  if (model.plant.type == "port") {  // the port's own mass, not a task inertia
    report.sampled_model = "one-DOF port per axis with the plant's robot mass " +
                           format_number(ports.empty() ? 0.0 : ports.front().port.robot_mass) +
                           " kg and environment";
  } else {
    std::string masses;
    for (std::size_t i = 0; i < ports.size() && i < static_cast<std::size_t>(s.axes()); ++i) {
      masses += (i ? ", " : "") + format_number(ports[i].port.robot_mass);
    }
    report.sampled_model = "each task axis as a one-DOF port with effective mass D_ii(x0) = (" +
                           masses +
                           ") kg (task inertia at the initial position, coupling "
                           "ignored) and the stage's declared environment";
  }
  std::size_t k = 0;
  for (const auto& stage : s.stages) {
    for (std::size_t i = 0; i < stage.axes.size(); ++i, ++k) {
      if (interrupt_requested()) {  // an axis takes milliseconds (the edges search)
        report.interrupted = true;
        return report;
      }
      const auto& axis = stage.axes[i];
      AxisAnalysis a;
      a.stage = stage.name;
      a.axis = static_cast<int>(i) + 1;
      a.mode = axis.mode;
      a.environment_text = axis.environment.text;
      a.manipulator_text = axis.manipulator.text;
      a.Ze = axis.environment.Z.reduced();
      a.Zm = axis.manipulator.Z.reduced();
      a.environment_class = classify(a.Ze);
      a.manipulator_class = classify(a.Zm);
      for (const auto& tf : port_transfer_functions(a.Ze, a.Zm, a.mode)) {
        a.transfers.push_back(analyze_transfer(tf));
      }
      a.port = ports.at(k).port;
      a.sampled = sampled_data_stability(a.port);
      if (options.edges && a.sampled.verdict != SampledVerdict::NotRealizable) {
        a.edges = stability_edges(a.port);
      }
      report.axes.push_back(std::move(a));
    }
  }
  return report;
}

namespace {

std::string num(double v, int digits = 6) {
  return format_number(v, digits);
}

// Roots, a conjugate pair written once as "a ± bj".
std::string roots_text(const std::vector<std::complex<double>>& roots) {
  if (roots.empty()) return "none";
  std::string out;
  for (const auto& r : roots) {
    const double tiny = 1e-12 * std::max(1.0, std::abs(r));
    if (r.imag() < -tiny) continue;
    if (!out.empty()) out += ", ";
    out += r.imag() > tiny ? num(r.real()) + " ± " + num(r.imag()) + "j" : num(r.real());
  }
  return out;
}

std::string limit_text(const Limit& l) {
  if (l.is_finite()) return num(l.value);
  return l.value > 0 ? "inf" : "-inf";
}

void transfer_text(std::ostream& out, const TransferAnalysis& t) {
  out << "  " << t.tf.name << " (" << t.tf.equation << ") = " << t.tf.H.to_string() << '\n';
  out << "    poles (rad/s): " << roots_text(t.poles) << '\n';
  out << "    zeros (rad/s): " << roots_text(t.zeros) << '\n';
  out << "    DC gain: " << limit_text(t.dc_gain) << (t.tf.unit == "1" ? "" : " " + t.tf.unit)
      << '\n';
  if (!t.dominant.empty()) {
    const PoleInfo& d = t.dominant.front();
    std::vector<std::complex<double>> poles;
    for (const auto& p : t.dominant) poles.push_back(p.pole);
    out << "    dominant pole" << (poles.size() > 1 ? "s " : " ") << roots_text(poles)
        << ": natural frequency " << num(d.natural_frequency, 4) << " rad/s, damping ratio "
        << num(d.damping_ratio, 4) << '\n';
  }
  out << "    bandwidth (-3 dB): "
      << (t.bandwidth ? num(*t.bandwidth, 4) + " rad/s" : std::string("none (DC gain 0 or inf)"))
      << '\n';
}

void sampled_text(std::ostream& out, const AxisAnalysis& a) {
  out << "  sampled data at " << num(a.sampled.sample_rate)
      << " Hz (m_r = " << num(a.port.robot_mass, 4) << " kg): " << to_string(a.sampled.verdict)
      << '\n';
  out << "    " << a.sampled.message << '\n';
  if (a.sampled.verdict == SampledVerdict::NotRealizable) return;
  out << "    eigenvalues |z|: ";
  for (std::size_t i = 0; i < a.sampled.eigenvalues.size(); ++i) {
    out << (i ? ", " : "") << num(std::abs(a.sampled.eigenvalues[i]), 9);
  }
  out << '\n';
  if (!a.sampled.hidden_eigenvalues.empty()) {
    out << "    hidden modes |z| (not excited by the commands or not seen by x, v, F): ";
    for (std::size_t i = 0; i < a.sampled.hidden_eigenvalues.size(); ++i) {
      out << (i ? ", " : "") << num(std::abs(a.sampled.hidden_eigenvalues[i]), 9);
    }
    out << '\n';
  }
  if (a.sampled.integrator_mode_excluded) {
    out << "    z = 1 of the position x = integral of v excluded (no position feedback: no "
           "input-output map sees it)\n";
  }
  if (a.edges.min_sample_rate) {
    out << "    smallest stable sample rate: " << num(*a.edges.min_sample_rate, 4) << " Hz\n";
  }
  if (a.edges.max_stiffness) {
    out << "    largest stable environment stiffness: " << num(*a.edges.max_stiffness, 4)
        << " N/m (Ke = " << num(*a.edges.stiffness, 4) << " N/m)\n";
  }
  if (!a.edges.note.empty()) out << "    (" << a.edges.note << ")\n";
}

void joint_space_text(std::ostream& out, const JointSpaceAnalysis& j) {
  out << "joint-space controller " << j.controller
      << ": no hybrid impedance ports; analysed from the design alone\n";
  for (const auto& joint : j.joints) {
    out << "\njoint " << joint.joint << '\n';
    for (const auto& l : joint.loops) {
      out << "  " << l.name << ": " << l.equation << ", poles (rad/s) " << roots_text(l.poles)
          << (l.stable ? ": stable" : ": NOT stable") << '\n';
    }
    if (joint.sampled_spectral_radius) {
      out << "  error dynamics sampled at " << num(j.sample_rate)
          << " Hz (torque held): spectral radius " << num(*joint.sampled_spectral_radius, 9)
          << (*joint.sampled_spectral_radius < 1.0 ? " < 1: stable" : " >= 1: NOT stable")
          << '\n';
    }
  }
  if (!j.reaching.empty()) out << '\n' << j.reaching << '\n';
  out << "\nnot analysed (simulate with hic-sim run):\n";
  for (const auto& n : j.not_analysed) out << "  - " << n << '\n';
  out << "\njoint-space verdict: "
      << (j.ok() ? "the analysed loops are stable" : "FAILED: a loop above is not stable")
      << '\n';
}

}  // namespace

std::string format_report_text(const AnalysisReport& r) {
  std::ostringstream out;
  out << "scenario " << r.scenario << " (" << r.plant << " plant), controller "
      << num(r.sample_rate) << " Hz\n";
  out << "sampled-data model: " << r.sampled_model << "\n";
  for (const auto& a : r.axes) {
    out << "\nstage '" << a.stage << "', axis " << a.axis << ": " << to_string(a.mode)
        << " control\n";
    out << "  Ze = " << a.Ze.to_string() << "  [" << a.environment_text << "; "
        << to_string(a.environment_class) << "]\n";
    out << "  Zm = " << a.Zm.to_string() << "  [" << a.manipulator_text << "; "
        << to_string(a.manipulator_class) << "]\n";
    for (const auto& t : a.transfers) transfer_text(out, t);
    sampled_text(out, a);
  }
  out << '\n';
  if (r.joint_space) {
    joint_space_text(out, *r.joint_space);
    return out.str();
  }
  if (r.ok()) {
    int marginal = 0;
    for (const auto& a : r.axes) marginal += a.sampled.verdict == SampledVerdict::Marginal;
    out << "sampled-data verdict: every stage and axis is stable at " << num(r.sample_rate)
        << " Hz";
    if (marginal) {
      out << " (" << marginal << " marginally: a conserved mode that no command excites)";
    }
    out << '\n';
  } else {
    out << "sampled-data verdict: FAILED\n";
    for (const auto& a : r.axes) {
      if (!a.sampled.ok()) {
        out << "  stage '" << a.stage << "', axis " << a.axis << ": " << a.sampled.message << '\n';
      }
    }
  }
  return out.str();
}

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json complex_list(const std::vector<std::complex<double>>& roots) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : roots) list.push_back({r.real(), r.imag()});
  return list;
}

nlohmann::json limit_json(const Limit& l) {
  if (l.is_finite()) return l.value;
  return l.value > 0 ? "inf" : "-inf";
}

// Highest power first, as the impedance DSL writes them and as MATLAB, python-control and
// scipy.signal (tf, np.roots, np.polyval) take them; the JSON names the order beside them.
std::vector<double> highest_first(const Polynomial& p) {
  const auto& c = p.coefficients();
  return {c.rbegin(), c.rend()};
}

nlohmann::json transfer_json(const TransferAnalysis& t) {
  nlohmann::json dominant = nlohmann::json::array();
  for (const auto& d : t.dominant) {
    dominant.push_back({{"pole", {d.pole.real(), d.pole.imag()}},
                        {"natural_frequency", d.natural_frequency},
                        {"damping_ratio", d.damping_ratio}});
  }
  return {{"name", t.tf.name},
          {"equation", t.tf.equation},
          {"unit", t.tf.unit},
          {"transfer_function", t.tf.H.to_string(17)},
          {"coefficient_order", kCoefficientOrder},
          {"numerator", highest_first(t.tf.H.num())},
          {"denominator", highest_first(t.tf.H.den())},
          {"poles", complex_list(t.poles)},
          {"zeros", complex_list(t.zeros)},
          {"dc_gain", limit_json(t.dc_gain)},
          {"dominant_poles", dominant},
          {"bandwidth", t.bandwidth ? nlohmann::json(*t.bandwidth) : nlohmann::json(nullptr)}};
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json sampled_json(const AxisAnalysis& a) {
  return {{"sample_rate", a.sampled.sample_rate},
          {"robot_mass", a.port.robot_mass},
          {"verdict", to_string(a.sampled.verdict)},
          {"stable", a.sampled.ok()},
          {"continuous_stable", a.sampled.continuous_stable},
          {"spectral_radius", number_or_null(a.sampled.spectral_radius)},
          {"eigenvalues", complex_list(a.sampled.eigenvalues)},
          {"hidden_eigenvalues", complex_list(a.sampled.hidden_eigenvalues)},
          {"hidden_spectral_radius", number_or_null(a.sampled.hidden_radius)},
          {"integrator_mode_excluded", a.sampled.integrator_mode_excluded},
          {"message", a.sampled.message},
          {"min_sample_rate", optional_json(a.edges.min_sample_rate)},
          {"stiffness", optional_json(a.edges.stiffness)},
          {"max_stiffness", optional_json(a.edges.max_stiffness)},
          {"edges_note", a.edges.note}};
}

nlohmann::json joint_space_json(const JointSpaceAnalysis& j) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& joint : j.joints) {
    nlohmann::json loops = nlohmann::json::array();
    for (const auto& l : joint.loops) {
      loops.push_back({{"name", l.name},
                       {"characteristic_polynomial", l.equation},
                       {"poles", complex_list(l.poles)},
                       {"stable", l.stable}});
    }
    joints.push_back({{"joint", joint.joint},
                      {"loops", loops},
                      {"sampled_spectral_radius", joint.sampled_spectral_radius
                                                      ? nlohmann::json(*joint.sampled_spectral_radius)
                                                      : nlohmann::json(nullptr)},
                      {"ok", joint.ok()}});
  }
  return {{"controller", j.controller},
          {"joints", joints},
          {"reaching_condition", j.reaching_ok ? nlohmann::json{{"ok", *j.reaching_ok},
                                                                {"message", j.reaching}}
                                               : nlohmann::json(nullptr)},
          {"not_analysed", j.not_analysed},
          {"ok", j.ok()}};
}

}  // namespace

nlohmann::json report_to_json(const AnalysisReport& r) {
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : r.axes) {
    nlohmann::json transfers = nlohmann::json::array();
    for (const auto& t : a.transfers) transfers.push_back(transfer_json(t));
    axes.push_back({{"stage", a.stage},
                    {"axis", a.axis},
                    {"mode", to_string(a.mode)},
                    {"environment",
                     {{"text", a.environment_text},
                      {"reduced", a.Ze.to_string(17)},
                      {"class", to_string(a.environment_class)}}},
                    {"manipulator",
                     {{"text", a.manipulator_text},
                      {"reduced", a.Zm.to_string(17)},
                      {"class", to_string(a.manipulator_class)}}},
                    {"transfer_functions", transfers},
                    {"sampled_data", sampled_json(a)}});
  }
  nlohmann::json out = {{"scenario", r.scenario},           {"plant", r.plant},
                        {"sample_rate", r.sample_rate},     {"sampled_model", r.sampled_model},
                        {"coefficient_order", kCoefficientOrder}, {"ok", r.ok()},
                        {"axes", axes}};
  if (r.joint_space) out["joint_space"] = joint_space_json(*r.joint_space);
  return out;
}

BodeTable bode_table(const AnalysisReport& r, const std::vector<double>& omega, bool sampled) {
  BodeTable table;
  table.omega = omega;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& a : r.axes) {
    const std::string stem = a.stage + "." + std::to_string(a.axis) + ".";
    for (const auto& t : a.transfers) {
      ResponseCurve c{stem + t.tf.name, {}};
      for (double w : omega) c.values.push_back(t.tf.H(std::complex<double>(0.0, w)));
      table.curves.push_back(std::move(c));
    }
    if (!sampled || a.sampled.verdict == SampledVerdict::NotRealizable) continue;
    const SampledLoop loop = build_sampled_loop(a.port);
    const bool position = a.mode == ControlMode::Position;
    ResponseCurve c{stem + (position ? "v/v_m" : "F/F_m") + ".sampled", {}};
    const double nyquist = std::numbers::pi / loop.T;
    for (double w : omega) {
      c.values.push_back(
          w < nyquist
              ? sampled_response(loop, position ? SampledOutput::Velocity : SampledOutput::Force,
                                 a.mode, w)
              : std::complex<double>(nan, nan));
    }
    table.curves.push_back(std::move(c));
  }
  return table;
}

}  // namespace hic::analysis
