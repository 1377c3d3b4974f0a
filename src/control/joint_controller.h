#pragma once
// A joint-space tracking controller of the revolute-prismatic arm (VSMFC, computed torque):
// at each sample it reads the joint state and the wrist force and returns the joint torque
// to hold until the next sample. It replaces the HIC outer loop and inner loop (eq. 3);
// the stages then only name phases, time them out and end the run.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "expr/symbol_table.h"
#include "scenario/scenario.h"
#include "control/joint_summary.h"

namespace hic::sim {

// The reference and the tracking error at one sample, per joint (rad for joint 1, m for
// joint 2; their derivatives per s, per s^2).
struct JointReference {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();   // reference input
  Eigen::Vector2d qr = Eigen::Vector2d::Zero();  // reference model state (3a)
  Eigen::Vector2d qrd = Eigen::Vector2d::Zero();
  Eigen::Vector2d qrdd = Eigen::Vector2d::Zero();
  Eigen::Vector2d e = Eigen::Vector2d::Zero();  // e = qr - q (eq. 5)
  Eigen::Vector2d ed = Eigen::Vector2d::Zero();
};

class JointController {
 public:
  virtual ~JointController() = default;
  // Called once per sample, in time order: the torque (N m, N) to hold. q rad, m; qd per s;
  // F N, the wrist force on the tool.
  virtual Eigen::Vector2d torque(double t, const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                 const Eigen::Vector2d& F) = 0;
  // The reference of the last sample.
  virtual const JointReference& reference() const = 0;
  // Trace columns after the plant's (docs/trace-format.md) and their values at the last sample.
  virtual std::vector<std::string> columns() const = 0;
  virtual void values(double* out) const = 0;
  virtual std::vector<JointSummary> summary(double simulated_time) const = 0;
  virtual std::vector<std::string> warnings() const { return {}; }
};

// The controller of a joint-space scenario (controller kind Vsmfc or ComputedTorque), with
// its reference inputs compiled against `symbols`. q0 (rad, m) is the arm's initial joint
// position. Throws InputError for bounds that cannot satisfy the reaching condition.
std::unique_ptr<JointController> make_joint_controller(const scenario::Scenario& scenario,
                                                       expr::SymbolTable& symbols,
                                                       const Eigen::Vector2d& q0);

}  // namespace hic::sim
