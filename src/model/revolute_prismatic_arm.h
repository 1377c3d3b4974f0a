#pragma once
// The two-link revolute-prismatic arm of the HIC paper, section IV-A (Fig. 11), as pure
// functions of its parameters and state. Nothing here integrates or allocates.
//
//   joints      q = (q1 [rad], q2 [m]): rotation of link 1 about joint 1, extension of link 2
//   task space  x = (q2 cos q1, q2 sin q1) [m], the point mass m2 at the end of link 2
//   joint space M(q) qdd + C(q, qd) + G(q) = tau                       (eq. 27, corrected)
//   task space  D(x) xdd + h(x, v) + F = J^-T u                         (eqs. 1, 28, 29)
// with F the force the manipulator exerts on the environment (the wrist sensor reading), so
// the plant is driven by tau = u - J^T F. Derivation and the printed errors: docs/arm-model.md.
//
// The Jacobian is singular at q2 = 0 (the mass on the axis of joint 1). Every function that
// needs J^-1 throws SingularConfiguration when |q2| < kSingularReach; the caller (the
// simulation) turns that into a run outcome. Exceptions must not cross a C callback (CVODE's
// right-hand side): test is_singular() there, or catch and return a recoverable flag.
#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace hic::model {

struct ArmParameters {
  double I1 = 0.0;  // kg m^2, inertia of link 1 about joint 1 (link 2's own mass excluded)
  double m2 = 0.0;  // kg, point mass at the end of the prismatic link
  double g = 0.0;   // m/s^2, gravitational acceleration, acting along -x2
};

// Throws hic::InputError naming the field, the value and the rule
// (I1 >= 0, m2 > 0, g finite; all finite).
void validate(const ArmParameters& arm);

// |q2| below this (m) is treated as the singular configuration: J^-1 has entries 1/q2 and D
// has entries I1/q2^2, so near it the task-space model is ill-conditioned beyond use.
inline constexpr double kSingularReach = 1e-9;

class SingularConfiguration : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool is_singular(const Eigen::Vector2d& q);

// x = (q2 cos q1, q2 sin q1)
Eigen::Vector2d forward_kinematics(const Eigen::Vector2d& q);
// J = dx/dq = [-q2 sin q1, cos q1; q2 cos q1, sin q1]; det J = -q2
Eigen::Matrix2d jacobian(const Eigen::Vector2d& q);
// dJ/dt along qd
Eigen::Matrix2d jacobian_dot(const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
// J^-1 = [-sin q1 / q2, cos q1 / q2; cos q1, sin q1]; throws SingularConfiguration
Eigen::Matrix2d jacobian_inverse(const Eigen::Vector2d& q);
// The q2 > 0 branch: q = (atan2(x2, x1), |x|). Throws hic::InputError when |x| < kSingularReach.
Eigen::Vector2d inverse_kinematics(const Eigen::Vector2d& x);
// v = J qd
Eigen::Vector2d task_velocity(const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
// qd = J^-1 v; throws SingularConfiguration
Eigen::Vector2d joint_velocity(const Eigen::Vector2d& q, const Eigen::Vector2d& v);

// M = diag(I1 + m2 q2^2, m2)                                 [kg m^2, kg]
Eigen::Matrix2d mass_matrix(const ArmParameters& arm, const Eigen::Vector2d& q);
// The Christoffel-symbol matrix with C(q, qd) = coriolis_matrix * qd and dM/dt - 2 coriolis_matrix
// skew-symmetric: [m2 q2 q2d, m2 q2 q1d; -m2 q2 q1d, 0]
Eigen::Matrix2d coriolis_matrix(const ArmParameters& arm, const Eigen::Vector2d& q,
                                const Eigen::Vector2d& qd);
// G = dV/dq = (m2 g q2 cos q1, m2 g sin q1)                 [N m, N]
Eigen::Vector2d gravity(const ArmParameters& arm, const Eigen::Vector2d& q);
// C(q, qd) + G(q) = (2 m2 q2 q1d q2d + m2 g q2 cos q1, -m2 q2 q1d^2 + m2 g sin q1)
Eigen::Vector2d bias(const ArmParameters& arm, const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
// qdd = M^-1 (tau - C - G); tau [N m, N] is the total generalised force (u - J^T F).
Eigen::Vector2d joint_acceleration(const ArmParameters& arm, const Eigen::Vector2d& q,
                                   const Eigen::Vector2d& qd, const Eigen::Vector2d& tau);

// D = J^-T M J^-1 (equals the printed eq. 28)                [kg]; throws SingularConfiguration
Eigen::Matrix2d task_inertia(const ArmParameters& arm, const Eigen::Vector2d& q);
// h = J^-T (C + G) - D Jd qd                                  [N]; throws SingularConfiguration
//   = (2 I1 q1d q2d sin q1 / q2^2, -2 I1 q1d q2d cos q1 / q2^2 + m2 g)   (not the printed eq. 29)
Eigen::Vector2d task_bias(const ArmParameters& arm, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& qd);

// Inverse-dynamics inner loop, eq. (3) with force cancellation: u = J^T (D a + h + F),
// with D and h from the controller's model (it may differ from the plant: inexact cancellation).
// a [m/s^2] the commanded task acceleration, F_measured [N] the force on the environment.
// Returns u [N m, N]; throws SingularConfiguration.
Eigen::Vector2d inner_loop_torque(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                  const Eigen::Vector2d& a, const Eigen::Vector2d& F_measured,
                                  const ArmParameters& controller_model);

// T = 1/2 qd^T M qd                                           [J]
double kinetic_energy(const ArmParameters& arm, const Eigen::Vector2d& q,
                      const Eigen::Vector2d& qd);
// V = m2 g x2 = m2 g q2 sin q1                                [J]
double potential_energy(const ArmParameters& arm, const Eigen::Vector2d& q);

}  // namespace hic::model
