#pragma once
// `hic-sim analyze` on a joint-space tracking controller (VSMFC, computed torque;
// docs/vsmfc.md), which has no ports to analyse: what can be decided from the design alone.
//  - every joint: the reference model (3a) qr_dd = Ar1 qr + Ar2 qr_d + Br2 r, poles of
//    s^2 - Ar2 s - Ar1;
//  - VSMFC: the sliding dynamics on s = 0, e_d = -c e (pole -c), and the reaching condition
//    s_i ds_i/dt <= -eta_i |s_i| over the bounds (control/reaching_condition.h: solvable when
//    A = [p_1, -pi_12; -pi_21, p_2] is a non-singular M-matrix);
//  - computed torque: the error dynamics e_dd + Kd e_d + Kp e = 0 (exact with an exact model,
//    the linearisation otherwise), continuous poles and, sampled with the torque held over
//    each period, the spectral radius of Phi = [[1, T], [0, 1]] - [T^2/2; T] [Kp, Kd].
// What it cannot decide is said in `not_analysed` (the nonlinear coupling under a model
// mismatch, chattering of pure switching at the sample rate): simulate with `run`.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.h"
#include "scenario/scenario.h"

namespace hic::analysis {

struct LoopPoles {
  std::string name;      // "reference model", "sliding dynamics", "error dynamics"
  std::string equation;  // "s^2 + 20 s + 100"
  std::vector<std::complex<double>> poles;  // rad/s
  bool stable = false;                      // every pole in the open left half-plane
};

struct JointAnalysis {
  int joint = 1;  // 1-based
  std::vector<LoopPoles> loops;
  // computed torque: the error loop sampled at the controller rate
  std::optional<double> sampled_spectral_radius;
  bool ok() const;
};

struct JointSpaceAnalysis {
  std::string controller;  // "vsmfc" or "computed_torque"
  double sample_rate = 0.0;  // Hz
  std::vector<JointAnalysis> joints;
  std::optional<bool> reaching_ok;  // VSMFC
  std::string reaching;             // what the reaching-condition check found
  std::vector<std::string> not_analysed;
  bool ok() const;
};

JointSpaceAnalysis analyze_joint_space(const engine::Model& model);

}  // namespace hic::analysis
