#pragma once
// What a run reports at its end (printed by `hic-sim run`, as JSON with --json).
#include <string>
#include <utility>
#include <vector>

#include "control/joint_summary.h"
#include "engine/outcome.h"
#include "engine/solver_stats.h"
#include "engine/stage_metrics.h"
#include "plants/joint_friction.h"
#include "plants/joint_stops.h"

namespace hic::engine {

struct StageEntry {
  std::string name;
  double time = 0.0;  // s, entry time
};

struct ModeEvent {
  double time = 0.0;  // s
  std::string mode;   // contact mode entered ("" for a plant without contact)
  std::vector<plants::StopEvent> stops;  // joint stop sides that changed state at this event
  std::vector<plants::FrictionEvent> friction;  // joints whose friction state changed
};

struct AxisFinal {
  std::string mode;                     // "position" or "force" in the final stage
  double x = 0.0, v = 0.0, F = 0.0;     // m, m/s, N at the last sample
  double xm = 0.0, vm = 0.0, Fm = 0.0;  // commands at the last sample (NaN if not in force)
  // Measured steady-state errors at the last sample: velocity error v - v_m (eq. 7) and
  // position error x - x_m for position control; force error F - F_m (eq. 9) for force.
  double velocity_error = 0.0, position_error = 0.0, force_error = 0.0;
};

struct RunSummary {
  Outcome outcome;
  std::vector<StageEntry> stages;
  std::vector<ModeEvent> mode_events;
  std::vector<AxisFinal> axes;  // HIC only
  std::vector<StageMetrics> stage_metrics;  // HIC only: per stage entry and axis
  // Joint-space controllers (VSMFC, computed torque): "vsmfc" / "computed_torque", and the
  // tracking error and chattering per joint. "hic" and empty for the HIC controller.
  std::string controller = "hic";
  std::vector<control::JointSummary> joints;
  std::vector<std::pair<std::string, double>> plant_values;  // e.g. final peg depth (m)
  std::vector<std::string> warnings;  // counted health warnings (torque limit active, ...)
  SolverStats solver;
  long samples = 0;
  double simulated_time = 0.0;  // s
  double wall_time = 0.0;       // s
  double real_time_factor() const { return wall_time > 0 ? simulated_time / wall_time : 0.0; }
};

}  // namespace hic::engine
