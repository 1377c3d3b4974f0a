#pragma once
// What the joint-space controllers share: the per-joint reference models (3a) driven by
// r(t), the tracking error e = qr - q (5) at each sample, and the run's tracking and
// chattering statistics (RMS and max error, control total variation, sign changes of s).
#include <array>
#include <memory>
#include <vector>

#include "expr/signal.h"
#include "control/joint_controller.h"
#include "control/reference_model.h"

namespace hic::sim {

class JointTracker {
 public:
  JointTracker(const scenario::Scenario& scenario, expr::SymbolTable& symbols,
               const Eigen::Vector2d& q0);

  // The reference at sample time t and the error of (q, qd) against it.
  const JointReference& sample(double t, const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
  // Steps the reference models to the next sample with the r of the last sample held.
  void advance();
  const JointReference& reference() const { return ref_; }
  double period() const { return T_; }

  // Adds the last sample to the statistics: the torque u, and for VSMFC the switching
  // functions s, the predicted band and the boundary-layer widths phi (all per joint).
  void record(const Eigen::Vector2d& u);
  void record_switching(const Eigen::Vector2d& s, const Eigen::Vector2d& band,
                        const Eigen::Vector2d& phi);
  std::vector<JointSummary> summary(double simulated_time) const;

 private:
  double T_;
  std::vector<ReferenceModel> models_;
  std::array<std::unique_ptr<expr::SignalFunction>, 2> r_;
  JointReference ref_;

  long samples_ = 0;
  Eigen::Vector2d sum_e2_ = Eigen::Vector2d::Zero(), max_e_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d u_prev_ = Eigen::Vector2d::Zero(), total_variation_ = Eigen::Vector2d::Zero();
  bool switching_ = false;
  long switch_samples_ = 0;
  std::array<long, 2> sign_changes_{0, 0};
  std::array<double, 2> s_first_{0.0, 0.0}, s_prev_{0.0, 0.0};
  std::array<bool, 2> reached_{false, false};
  std::array<double, 2> reaching_time_{0.0, 0.0};
  Eigen::Vector2d max_s_after_ = Eigen::Vector2d::Zero(), band_max_ = Eigen::Vector2d::Zero();
};

}  // namespace hic::sim
