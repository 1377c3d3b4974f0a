#include "model/rigid_tool.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "model/orientation_error.h"

namespace hic::model {

void validate(const RigidToolBody& body) {
  if (!(body.mass > 0.0) || !std::isfinite(body.mass)) {
    throw std::invalid_argument("tool mass must be positive and finite");
  }
  if (!body.com.allFinite()) throw std::invalid_argument("tool com must be finite");
  const Eigen::Matrix3d& I = body.inertia;
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * I.norm()) {
    throw std::invalid_argument("tool inertia must be finite and symmetric");
  }
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!(m.minCoeff() > 0.0)) {
    throw std::invalid_argument("tool inertia must have positive principal moments");
  }
  // A rigid body's principal moments: each at most the sum of the other two.
  const double slack = 1e-12 * m.sum();
  if (m(2) > m(0) + m(1) + slack) {
    throw std::invalid_argument("tool inertia's principal moments break the triangle inequality");
  }
}

Wrench wrist_wrench(const WristImpedance& wrist, const RigidBodyState& arm,
                    const RigidBodyState& tool) {
  Wrench w;
  w.force = wrist.stiffness * (arm.p - tool.p) + wrist.damping * (arm.v - tool.v);
  const Eigen::Vector3d phi = rotation_log(tool.R.transpose() * arm.R);  // tool axes
  w.moment =
      wrist.rotational_stiffness * (tool.R * phi) + wrist.rotational_damping * (arm.w - tool.w);
  return w;
}

Eigen::Matrix3d inertia_about_tool_point(const RigidToolBody& body, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d& r = body.com;
  const Eigen::Matrix3d shifted =
      body.inertia +
      body.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return R * shifted * R.transpose();
}

RigidToolAcceleration rigid_tool_acceleration(const RigidToolBody& body, const RigidBodyState& tool,
                                              const Wrench& applied,
                                              const Eigen::Vector3d& gravity) {
  const double m = body.mass;
  const Eigen::Vector3d rho = tool.R * body.com;
  const Eigen::Matrix3d Ip = inertia_about_tool_point(body, tool.R);
  const Eigen::Matrix3d rho_x = hat(rho);
  // The spatial inertia about p: [m I, -m [rho]x; m [rho]x, I_p].
  Eigen::Matrix<double, 6, 6> A;
  A << m * Eigen::Matrix3d::Identity(), -m * rho_x, m * rho_x, Ip;
  Eigen::Matrix<double, 6, 1> b;
  b.head<3>() = applied.force + m * gravity - m * tool.w.cross(tool.w.cross(rho));
  b.tail<3>() = applied.moment + rho.cross(m * gravity) - tool.w.cross(Ip * tool.w);
  const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
  return {x.head<3>(), x.tail<3>()};
}

double kinetic_energy(const RigidToolBody& body, const RigidBodyState& tool) {
  const Eigen::Vector3d rho = tool.R * body.com;
  const Eigen::Vector3d vc = tool.v + tool.w.cross(rho);
  const Eigen::Matrix3d Ic = tool.R * body.inertia * tool.R.transpose();
  return 0.5 * body.mass * vc.squaredNorm() + 0.5 * tool.w.dot(Ic * tool.w);
}

}  // namespace hic::model
