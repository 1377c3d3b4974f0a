#include "model/revolute_prismatic_arm.h"

#include <cmath>
#include <sstream>

#include "common/error.h"

namespace hic::model {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream out;
  out << "arm parameter " << field << " = " << value << " " << rule;
  throw InputError(out.str());
}

void require_regular(const Eigen::Vector2d& q) {
  if (!is_singular(q)) return;
  std::ostringstream out;
  out << "arm singular: prismatic extension q2 = " << q(1) << " m is within " << kSingularReach
      << " m of the joint-1 axis, where the Jacobian is not invertible";
  throw SingularConfiguration(out.str());
}

}  // namespace

void validate(const ArmParameters& arm) {
  require(std::isfinite(arm.I1) && arm.I1 >= 0.0, "I1", arm.I1, "kg m^2 must be finite and >= 0");
  require(std::isfinite(arm.m2) && arm.m2 > 0.0, "m2", arm.m2, "kg must be finite and > 0");
  require(std::isfinite(arm.g), "g", arm.g, "m/s^2 must be finite");
}

bool is_singular(const Eigen::Vector2d& q) {
  return !(std::abs(q(1)) >= kSingularReach);
}

Eigen::Vector2d forward_kinematics(const Eigen::Vector2d& q) {
  return {q(1) * std::cos(q(0)), q(1) * std::sin(q(0))};
}

Eigen::Matrix2d jacobian(const Eigen::Vector2d& q) {
  const double c = std::cos(q(0)), s = std::sin(q(0));
  Eigen::Matrix2d J;
  J << -q(1) * s, c,  //
      q(1) * c, s;
  return J;
}

Eigen::Matrix2d jacobian_dot(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double c = std::cos(q(0)), s = std::sin(q(0));
  Eigen::Matrix2d Jd;
  Jd << -qd(1) * s - q(1) * c * qd(0), -s * qd(0),  //
      qd(1) * c - q(1) * s * qd(0), c * qd(0);
  return Jd;
}

Eigen::Matrix2d jacobian_inverse(const Eigen::Vector2d& q) {
  require_regular(q);
  const double c = std::cos(q(0)), s = std::sin(q(0));
  Eigen::Matrix2d Ji;
  Ji << -s / q(1), c / q(1),  //
      c, s;
  return Ji;
}

Eigen::Vector2d inverse_kinematics(const Eigen::Vector2d& x) {
  const double r = x.norm();
  if (!(r >= kSingularReach)) {
    std::ostringstream out;
    out << "position (" << x(0) << ", " << x(1) << ") m is within " << kSingularReach
        << " m of the joint-1 axis: the revolute-prismatic arm is singular there";
    throw InputError(out.str());
  }
  return {std::atan2(x(1), x(0)), r};
}

Eigen::Vector2d task_velocity(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  return jacobian(q) * qd;
}

Eigen::Vector2d joint_velocity(const Eigen::Vector2d& q, const Eigen::Vector2d& v) {
  return jacobian_inverse(q) * v;
}

Eigen::Matrix2d mass_matrix(const ArmParameters& arm, const Eigen::Vector2d& q) {
  Eigen::Matrix2d M;
  M << arm.I1 + arm.m2 * q(1) * q(1), 0.0,  //
      0.0, arm.m2;
  return M;
}

Eigen::Matrix2d coriolis_matrix(const ArmParameters& arm, const Eigen::Vector2d& q,
                                const Eigen::Vector2d& qd) {
  // c_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k; only dM11/dq2 = 2 m2 q2 != 0
  const double w = arm.m2 * q(1);
  Eigen::Matrix2d Cm;
  Cm << w * qd(1), w * qd(0),  //
      -w * qd(0), 0.0;
  return Cm;
}

Eigen::Vector2d gravity(const ArmParameters& arm, const Eigen::Vector2d& q) {
  // G = dV/dq with V = m2 g q2 sin q1
  return {arm.m2 * arm.g * q(1) * std::cos(q(0)), arm.m2 * arm.g * std::sin(q(0))};
}

Eigen::Vector2d bias(const ArmParameters& arm, const Eigen::Vector2d& q,
                     const Eigen::Vector2d& qd) {
  // C = (2 m2 q2 q1d q2d, -m2 q2 q1d^2)   (eq. 27, corrected)
  const Eigen::Vector2d C{2.0 * arm.m2 * q(1) * qd(0) * qd(1), -arm.m2 * q(1) * qd(0) * qd(0)};
  return C + gravity(arm, q);
}

Eigen::Vector2d joint_acceleration(const ArmParameters& arm, const Eigen::Vector2d& q,
                                   const Eigen::Vector2d& qd, const Eigen::Vector2d& tau) {
  // qdd = M^-1 (tau - C - G); M is diagonal
  const Eigen::Vector2d rhs = tau - bias(arm, q, qd);
  return {rhs(0) / (arm.I1 + arm.m2 * q(1) * q(1)), rhs(1) / arm.m2};
}

Eigen::Matrix2d task_inertia(const ArmParameters& arm, const Eigen::Vector2d& q) {
  const Eigen::Matrix2d Ji = jacobian_inverse(q);
  return Ji.transpose() * mass_matrix(arm, q) * Ji;  // D = J^-T M J^-1
}

Eigen::Vector2d task_bias(const ArmParameters& arm, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& qd) {
  const Eigen::Matrix2d Ji = jacobian_inverse(q);
  const Eigen::Matrix2d D = Ji.transpose() * mass_matrix(arm, q) * Ji;
  // h = J^-T (C + G) - D Jd qd
  return Ji.transpose() * bias(arm, q, qd) - D * (jacobian_dot(q, qd) * qd);
}

Eigen::Vector2d inner_loop_torque(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                  const Eigen::Vector2d& a, const Eigen::Vector2d& F_measured,
                                  const ArmParameters& controller_model) {
  const Eigen::Matrix2d D = task_inertia(controller_model, q);
  const Eigen::Vector2d h = task_bias(controller_model, q, qd);
  return jacobian(q).transpose() * (D * a + h + F_measured);  // u = J^T (D a + h + F)  (eq. 3)
}

double kinetic_energy(const ArmParameters& arm, const Eigen::Vector2d& q,
                      const Eigen::Vector2d& qd) {
  return 0.5 * qd.dot(mass_matrix(arm, q) * qd);
}

double potential_energy(const ArmParameters& arm, const Eigen::Vector2d& q) {
  return arm.m2 * arm.g * q(1) * std::sin(q(0));
}

}  // namespace hic::model
