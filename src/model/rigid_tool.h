#pragma once
// The tool as a rigid body on the wrist's six-axis spring-damper (issue 22; docs/serial-chain.md,
// "Rigid tool"): the point-mass tool of the 3-D plant with an orientation, so that contacts
// which make moments (model/contact_geometry/peg_contact.h) turn it and the wrist senses the
// moment. Pure functions: the plant that carries it owns the state and the integrator.
//
// State, base frame: the tool point p (the body's reference point: a peg's tip centre), the
// orientation R (the tool's axes), the tool point's velocity v and the angular velocity w.
// Body: mass m, centre of mass c = p + rho, rho = R r_c, inertia I_c about c in the tool's axes;
// I_p = R (I_c + m (|r_c|^2 I - r_c r_c^T)) R^T about p. Newton-Euler about p, (F, M) the
// applied wrench about p (wrist and contacts), g gravity:
//   m (a + alpha x rho + w x (w x rho)) = F + m g
//   I_p alpha + w x (I_p w) + m rho x a  = M + rho x m g
// solved for (a, alpha) as one 6 x 6 system (symmetric positive definite: the body's spatial
// inertia about p).
//
// Wrist, between the arm's tool frame (p_a, R_a, v_a, w_a) and the tool:
//   F_w = K_t (p_a - p) + B_t (v_a - v)
//   M_w = K_r R phi + B_r (w_a - w),    phi = log(R^T R_a) (model/orientation_error.h)
// M_w = K_r R phi is the exact gradient of the potential K_r |phi|^2 / 2 (J_l^-T phi = phi), so
// the undamped wrist conserves energy at every angle below pi (tested).
#include <Eigen/Core>

#include "model/rigid_body_state.h"
#include "model/wrench.h"

namespace hic::model {

struct RigidToolBody {
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // m, r_c: from p, tool axes
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, I_c: about c, tool axes
};

// Throws std::invalid_argument naming the field: mass positive and finite, the inertia
// symmetric with principal moments positive and obeying the triangle inequality.
void validate(const RigidToolBody& body);

struct WristImpedance {
  double stiffness = 0.0;             // N/m, K_t
  double damping = 0.0;               // N s/m, B_t
  double rotational_stiffness = 0.0;  // N m/rad, K_r
  double rotational_damping = 0.0;    // N m s/rad, B_r
};

// The wrist's wrench on the tool, about p; arm is the arm's tool frame.
Wrench wrist_wrench(const WristImpedance& wrist, const RigidBodyState& arm,
                    const RigidBodyState& tool);

struct RigidToolAcceleration {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();      // m/s^2, of p
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();  // rad/s^2
};

// Newton-Euler above, with the applied wrench about p.
RigidToolAcceleration rigid_tool_acceleration(const RigidToolBody& body, const RigidBodyState& tool,
                                              const Wrench& applied,
                                              const Eigen::Vector3d& gravity);

// The body's kinetic energy, J, and its inertia about p in the base frame, kg m^2.
double kinetic_energy(const RigidToolBody& body, const RigidBodyState& tool);
Eigen::Matrix3d inertia_about_tool_point(const RigidToolBody& body, const Eigen::Matrix3d& R);

}  // namespace hic::model
