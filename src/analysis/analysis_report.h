#pragma once
// `hic-sim analyze`: for every stage and axis of a scenario, Ze, Zm, the closed loops of the
// port (closed_loop.h) and the sampled-data verdict at the scenario's controller rate
// (sampled_data.h); as text for people, JSON for machines, and frequency responses as CSV.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/closed_loop.h"
#include "analysis/frequency_response.h"
#include "analysis/joint_space_analysis.h"
#include "analysis/sampled_data.h"
#include "scenario/scenario.h"

namespace hic::analysis {

// The order of the polynomial coefficients in report_to_json ("numerator", "denominator"):
// highest power of s first, the convention of the DSL, MATLAB, python-control and scipy.
inline constexpr const char* kCoefficientOrder = "highest power first";

struct AxisAnalysis {
  std::string stage;
  int axis = 1;  // 1-based
  ControlMode mode = ControlMode::Position;
  std::string environment_text, manipulator_text;
  Rational Ze, Zm;  // N s/m, reduced
  ImpedanceClass environment_class = ImpedanceClass::Inertial;
  ImpedanceClass manipulator_class = ImpedanceClass::Inertial;
  std::vector<TransferAnalysis> transfers;
  SampledPort port;  // the one-DOF port the sampled-data analysis used
  SampledDataResult sampled;
  StabilityEdges edges;
};

struct AnalysisReport {
  std::string scenario;       // name
  std::string plant;          // "port" or "revolute_prismatic"
  std::string sampled_model;  // how the sampled-data port was formed (effective masses)
  double sample_rate = 0.0;   // Hz
  std::vector<AxisAnalysis> axes;
  // Joint-space controllers (VSMFC, computed torque): no ports; what the design alone tells.
  std::optional<JointSpaceAnalysis> joint_space;
  // A stop request (common/interrupt.h: the Python module's Ctrl-C) ended the analysis
  // between two axes: `axes` holds those before it. The CLI's analyze installs no handler.
  bool interrupted = false;
  // Every sampled-data verdict passes (stable or marginally stable; continuous instability
  // and unrealisable designs fail), and so does the joint-space analysis, if any.
  bool ok() const;
};

struct AnalyzeOptions {
  bool edges = true;  // search for the smallest stable rate and the largest stable stiffness
};

AnalysisReport analyze_scenario(const engine::Model& model, const AnalyzeOptions& options = {});
// Compiles the scenario first.
AnalysisReport analyze_scenario(const scenario::Scenario& scenario,
                                const AnalyzeOptions& options = {});

std::string format_report_text(const AnalysisReport& report);
nlohmann::json report_to_json(const AnalysisReport& report);

// Every transfer function of every stage and axis on `omega` (continuous), and with
// `sampled` the discrete responses of the command loops (v/v_m, F/F_m) at the controller
// rate, named "<stage>.<axis>.<tf>" and "<stage>.<axis>.<tf>.sampled".
BodeTable bode_table(const AnalysisReport& report, const std::vector<double>& omega,
                     bool sampled = true);

}  // namespace hic::analysis
