// The rigid tool on the six-axis wrist (model/rigid_tool.h) against independent references:
// energy conservation of the undamped, gravity-loaded, offset body (translation and rotation
// coupled through the wrist and the offset centre of mass), the one-axis torsional
// spring-damper's closed form, the torque-free precession of an axisymmetric body (Euler's
// equations), and static balance. Integrated here by RK4 on (p, q, v, w), q a unit quaternion.
#include <cmath>
#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "model/orientation_error.h"
#include "model/rigid_tool.h"

namespace hic::model {
namespace {

struct Motion {
  Eigen::Vector3d p, v, w;
  Eigen::Quaterniond q;
  RigidBodyState state() const { return {p, q.normalized().toRotationMatrix(), v, w}; }
};

using Load = std::function<Wrench(const RigidBodyState&)>;

Motion rate(const RigidToolBody& body, const Motion& m, const Load& load,
            const Eigen::Vector3d& g) {
  const RigidBodyState s = m.state();
  const RigidToolAcceleration acc = rigid_tool_acceleration(body, s, load(s), g);
  Motion d;
  d.p = m.v;
  d.v = acc.a;
  d.w = acc.alpha;
  // q' = (0, w) q / 2, w in the base frame
  const Eigen::Quaterniond wq(0.0, m.w.x(), m.w.y(), m.w.z());
  d.q.coeffs() = 0.5 * (wq * m.q).coeffs();
  return d;
}

Motion plus(const Motion& m, const Motion& d, double h) {
  Motion out;
  out.p = m.p + h * d.p;
  out.v = m.v + h * d.v;
  out.w = m.w + h * d.w;
  out.q.coeffs() = m.q.coeffs() + h * d.q.coeffs();
  return out;
}

Motion rk4(const RigidToolBody& body, Motion m, const Load& load, const Eigen::Vector3d& g,
           double dt, int steps) {
  for (int k = 0; k < steps; ++k) {
    const Motion k1 = rate(body, m, load, g);
    const Motion k2 = rate(body, plus(m, k1, dt / 2), load, g);
    const Motion k3 = rate(body, plus(m, k2, dt / 2), load, g);
    const Motion k4 = rate(body, plus(m, k3, dt), load, g);
    m.p += dt / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
    m.v += dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    m.w += dt / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
    m.q.coeffs() +=
        dt / 6 * (k1.q.coeffs() + 2 * k2.q.coeffs() + 2 * k3.q.coeffs() + k4.q.coeffs());
    m.q.normalize();
  }
  return m;
}

RigidToolBody offset_body() {
  RigidToolBody b;
  b.mass = 0.5;
  b.com = {0.01, -0.005, 0.05};
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, -1.0).normalized()).toRotationMatrix();
  b.inertia = Q * Eigen::Vector3d(2e-4, 2.5e-4, 1e-4).asDiagonal() * Q.transpose();
  return b;
}

TEST(RigidTool, UndampedWristConservesEnergyWithGravityAndAnOffsetCentreOfMass) {
  const RigidToolBody body = offset_body();
  const WristImpedance wrist{2000.0, 0.0, 5.0, 0.0};
  // The arm's frame fixed, turned: with identity axes the moment's frame would not be tested
  // (R phi = phi when phi is R's own axis).
  RigidBodyState arm;
  arm.p = {0.001, 0.0, -0.002};
  arm.R = Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const Load load = [&](const RigidBodyState& s) { return wrist_wrench(wrist, arm, s); };
  const auto energy = [&](const Motion& m) {
    const RigidBodyState s = m.state();
    const Eigen::Vector3d phi = rotation_log(s.R.transpose() * arm.R);
    const Eigen::Vector3d c = s.p + s.R * body.com;
    return kinetic_energy(body, s) + 0.5 * wrist.stiffness * (arm.p - s.p).squaredNorm() +
           0.5 * wrist.rotational_stiffness * phi.squaredNorm() - body.mass * g.dot(c);
  };
  Motion m{
      {0.002, -0.001, 0.001},
      {0.01, 0.0, -0.02},
      {0.5, -0.2, 1.0},
      Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, -1.0, 0.5).normalized()))};
  const double e0 = energy(m);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {  // 0.2 s in 20 legs of 10 ms, about two periods
    m = rk4(body, m, load, g, 2e-5, 500);
    worst = std::max(worst, std::abs(energy(m) - e0));
  }
  EXPECT_LT(worst, 1e-10 * std::abs(e0));
  EXPECT_GT(m.w.norm(), 0.1);  // it did move
}

TEST(RigidTool, OneAxisTorsionalSpringDamperFollowsItsClosedForm) {
  RigidToolBody body;
  body.mass = 1.0;
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(-1.0, 0.5, 2.0).normalized()).toRotationMatrix();
  body.inertia = Q * Eigen::Vector3d(1e-3, 2e-3, 2.5e-3).asDiagonal() * Q.transpose();
  const Eigen::Vector3d u = Q.col(2);  // a principal axis, I_u = 2.5e-3 kg m^2
  const double I = 2.5e-3, K = 5.0, B = 0.05, theta0 = 0.5;
  const WristImpedance wrist{0.0, 0.0, K, B};
  const RigidBodyState arm;
  const Load load = [&](const RigidBodyState& s) { return wrist_wrench(wrist, arm, s); };
  Motion m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
           Eigen::Quaterniond(Eigen::AngleAxisd(theta0, u))};
  const double T = 0.5;
  m = rk4(body, m, load, Eigen::Vector3d::Zero(), 5e-5, 10000);
  // I th'' + B th' + K th = 0, th(0) = theta0, th'(0) = 0: wn = 44.7 rad/s, zeta = 0.224.
  const double wn = std::sqrt(K / I), zeta = B / (2.0 * std::sqrt(K * I));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double theta = std::exp(-zeta * wn * T) *
                       (theta0 * std::cos(wd * T) + zeta * wn * theta0 / wd * std::sin(wd * T));
  const Eigen::Vector3d phi = rotation_log(m.state().R);
  EXPECT_NEAR((phi - theta * u).norm(), 0.0, 1e-9);
}

TEST(RigidTool, TorqueFreeAxisymmetricBodyPrecessesAsEulerSays) {
  RigidToolBody body;
  body.mass = 1.0;
  body.inertia = Eigen::Vector3d(2e-3, 2e-3, 1e-3).asDiagonal();
  const Load none = [](const RigidBodyState&) { return Wrench{}; };
  const double w3 = 2.0, wt = 0.3, T = 1.0;
  Motion m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d(wt, 0.0, w3),
           Eigen::Quaterniond::Identity()};
  const Eigen::Vector3d h0 = inertia_about_tool_point(body, Eigen::Matrix3d::Identity()) * m.w;
  m = rk4(body, m, none, Eigen::Vector3d::Zero(), 2e-4, 5000);
  // Body axes: w1 = wt cos(Omega t), w2 = wt sin(Omega t), w3 constant,
  // Omega = (I3 - I1) w3 / I1 = -1 rad/s.
  const double Omega = (1e-3 - 2e-3) * w3 / 2e-3;
  const Eigen::Matrix3d R = m.state().R;
  const Eigen::Vector3d body_w = R.transpose() * m.w;
  EXPECT_NEAR(
      (body_w - Eigen::Vector3d(wt * std::cos(Omega * T), wt * std::sin(Omega * T), w3)).norm(),
      0.0, 1e-10);
  EXPECT_NEAR((inertia_about_tool_point(body, R) * m.w - h0).norm(), 0.0, 1e-13);
}

TEST(RigidTool, WeightBalancedAtTheToolPointGivesNoAcceleration) {
  const RigidToolBody body = offset_body();
  RigidBodyState s;
  s.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const Eigen::Vector3d rho = s.R * body.com;
  const Wrench hold{-body.mass * g, -rho.cross(body.mass * g)};
  const RigidToolAcceleration acc = rigid_tool_acceleration(body, s, hold, g);
  EXPECT_NEAR(acc.a.norm(), 0.0, 1e-12);
  EXPECT_NEAR(acc.alpha.norm(), 0.0, 1e-12);
}

TEST(RigidTool, ValidateRefusesWhatNoRigidBodyHas) {
  RigidToolBody b = offset_body();
  EXPECT_NO_THROW(validate(b));
  b.mass = 0.0;
  EXPECT_THROW(validate(b), std::invalid_argument);
  b = offset_body();
  b.inertia(0, 1) += 1e-5;  // not symmetric
  EXPECT_THROW(validate(b), std::invalid_argument);
  b = offset_body();
  b.inertia = Eigen::Vector3d(1e-4, 1e-4, 3e-4).asDiagonal();  // 3 > 1 + 1
  EXPECT_THROW(validate(b), std::invalid_argument);
  b.inertia = Eigen::Vector3d(1e-4, -1e-4, 1e-4).asDiagonal();
  EXPECT_THROW(validate(b), std::invalid_argument);
}

}  // namespace
}  // namespace hic::model
