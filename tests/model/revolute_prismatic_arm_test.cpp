// The revolute-prismatic arm against independent references: the printed eq. (28), the
// closed-form task bias of docs/paper-errata.md, finite differences of the kinematics and of a
// Lagrangian written in Cartesian terms, identities (C(q, 0) = 0, dM/dt - 2C skew), energy
// conservation under RK4, and the inner loop giving xdd = a.
#include "model/revolute_prismatic_arm.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

#include "common/error.h"

namespace hic::model {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;

constexpr int kSamples = 200;
constexpr unsigned kSeed = 20240611u;
// Round-off: a few dozen operations on O(1..100) numbers, conditioning of D up to ~1e3.
constexpr double kRoundOff = 1e-10;

const ArmParameters kArm{0.35, 2.5, 9.81};

struct Sampler {
  std::mt19937 rng{kSeed};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }
  Vector2d q() { return {uniform(-M_PI, M_PI), uniform(0.2, 1.5)}; }
  Vector2d qd() { return {uniform(-2.0, 2.0), uniform(-1.0, 1.0)}; }
  Vector2d any(double scale) { return {uniform(-scale, scale), uniform(-scale, scale)}; }
};

double rel_err(const Matrix2d& a, const Matrix2d& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}
double rel_err(const Vector2d& a, const Vector2d& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST(RevolutePrismaticArm, TaskInertiaEqualsPrintedEq28) {
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q();
    const double c = std::cos(q(0)), sn = std::sin(q(0)), q22 = q(1) * q(1);
    Matrix2d printed;
    printed << kArm.m2 + sn * sn / q22 * kArm.I1, -kArm.I1 * sn * c / q22,  //
        -kArm.I1 * sn * c / q22, kArm.m2 + c * c / q22 * kArm.I1;
    EXPECT_LT(rel_err(task_inertia(kArm, q), printed), kRoundOff) << "q = " << q.transpose();
  }
}

TEST(RevolutePrismaticArm, TaskBiasEqualsClosedForm) {
  // h = (2 I1 q1d q2d sin q1 / q2^2, -2 I1 q1d q2d cos q1 / q2^2 + m2 g)   (docs/paper-errata.md)
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd();
    const double k = 2.0 * kArm.I1 * qd(0) * qd(1) / (q(1) * q(1));
    const Vector2d closed{k * std::sin(q(0)), -k * std::cos(q(0)) + kArm.m2 * kArm.g};
    EXPECT_LT(rel_err(task_bias(kArm, q, qd), closed), kRoundOff);
  }
}

TEST(RevolutePrismaticArm, TaskDynamicsMatchJointDynamics) {
  // xdd from M qdd + C + G = tau - J^T F, xdd = J qdd + Jd qd, must equal
  // D^-1 (J^-T tau - h - F).
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd(), tau = s.any(20.0), F = s.any(30.0);
    const Matrix2d J = jacobian(q);
    const Vector2d qdd = joint_acceleration(kArm, q, qd, tau - J.transpose() * F);
    const Vector2d xdd_joint = J * qdd + jacobian_dot(q, qd) * qd;
    const Vector2d xdd_task = task_inertia(kArm, q).inverse() *
                              (J.transpose().inverse() * tau - task_bias(kArm, q, qd) - F);
    EXPECT_LT(rel_err(xdd_joint, xdd_task), kRoundOff);
  }
}

// L = 1/2 I1 q1d^2 + 1/2 m2 |xdot|^2 - m2 g x2, with x = (q2 cos q1, q2 sin q1) written out here.
double lagrangian(const Vector2d& q, const Vector2d& qd) {
  const double c = std::cos(q(0)), s = std::sin(q(0));
  const double xd1 = qd(1) * c - q(1) * s * qd(0), xd2 = qd(1) * s + q(1) * c * qd(0);
  return 0.5 * kArm.I1 * qd(0) * qd(0) + 0.5 * kArm.m2 * (xd1 * xd1 + xd2 * xd2) -
         kArm.m2 * kArm.g * q(1) * s;
}

Vector2d momentum(const Vector2d& q, const Vector2d& qd) {
  // dL/dqd by central differences: exact up to round-off since L is quadratic in qd.
  constexpr double e = 1e-3;
  Vector2d p;
  for (int j = 0; j < 2; ++j) {
    Vector2d dp = Vector2d::Zero();
    dp(j) = e;
    p(j) = (lagrangian(q, qd + dp) - lagrangian(q, qd - dp)) / (2 * e);
  }
  return p;
}

TEST(RevolutePrismaticArm, JointDynamicsSatisfyEulerLagrange) {
  // d/dt dL/dqd - dL/dq = tau, derivatives by central differences. Outer step 1e-4:
  // truncation ~1e-8 of the third derivatives (O(10)), round-off ~1e-12 / 1e-4.
  constexpr double e_time = 1e-4, e_q = 1e-5, kFdTol = 1e-6;
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd(), tau = s.any(20.0);
    const Vector2d qdd = joint_acceleration(kArm, q, qd, tau);
    const Vector2d dpdt = (momentum(q + e_time * qd, qd + e_time * qdd) -
                           momentum(q - e_time * qd, qd - e_time * qdd)) /
                          (2 * e_time);
    Vector2d dLdq;
    for (int j = 0; j < 2; ++j) {
      Vector2d dq = Vector2d::Zero();
      dq(j) = e_q;
      dLdq(j) = (lagrangian(q + dq, qd) - lagrangian(q - dq, qd)) / (2 * e_q);
    }
    EXPECT_LT(rel_err(Vector2d(dpdt - dLdq), tau), kFdTol) << "q = " << q.transpose();
  }
}

TEST(RevolutePrismaticArm, JacobianAndDerivativeMatchFiniteDifferences) {
  // Central differences, step 1e-6: truncation ~h^2 |x'''| ~ 1e-12, round-off ~eps/h ~ 1e-10.
  constexpr double h = 1e-6, kFdTol = 1e-8;
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd();
    Matrix2d J_fd;
    for (int j = 0; j < 2; ++j) {
      Vector2d dq = Vector2d::Zero();
      dq(j) = h;
      J_fd.col(j) = (forward_kinematics(q + dq) - forward_kinematics(q - dq)) / (2 * h);
    }
    EXPECT_LT(rel_err(jacobian(q), J_fd), kFdTol);
    const Matrix2d Jd_fd = (jacobian(q + h * qd) - jacobian(q - h * qd)) / (2 * h);
    EXPECT_LT(rel_err(jacobian_dot(q, qd), Jd_fd), kFdTol);
    EXPECT_LT(rel_err(task_velocity(q, qd), Vector2d(J_fd * qd)), kFdTol);
    EXPECT_LT(rel_err(joint_velocity(q, task_velocity(q, qd)), qd), kRoundOff);
  }
}

TEST(RevolutePrismaticArm, InverseKinematicsInvertsForwardKinematics) {
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q();
    EXPECT_LT(rel_err(inverse_kinematics(forward_kinematics(q)), q), kRoundOff);
  }
  // The q2 < 0 configuration maps to the q2 > 0 branch: same point, q1 turned by pi.
  const Vector2d q_neg{0.3, -0.8};
  const Vector2d q_pos = inverse_kinematics(forward_kinematics(q_neg));
  EXPECT_NEAR(q_pos(1), 0.8, kRoundOff);
  EXPECT_NEAR(std::remainder(q_pos(0) - (0.3 + M_PI), 2 * M_PI), 0.0, kRoundOff);
}

TEST(RevolutePrismaticArm, BiasAtRestIsGravityGradient) {
  // C(q, 0) = 0, and G = dV/dq by central differences (step 1e-6, tolerance as for J).
  constexpr double h = 1e-6, kFdTol = 1e-8;
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q();
    EXPECT_EQ(bias(kArm, q, Vector2d::Zero()), gravity(kArm, q));
    EXPECT_EQ(coriolis_matrix(kArm, q, Vector2d::Zero()), Matrix2d::Zero());
    Vector2d dV;
    for (int j = 0; j < 2; ++j) {
      Vector2d dq = Vector2d::Zero();
      dq(j) = h;
      dV(j) = (potential_energy(kArm, q + dq) - potential_energy(kArm, q - dq)) / (2 * h);
    }
    EXPECT_LT(rel_err(gravity(kArm, q), dV), kFdTol);
    EXPECT_NEAR(potential_energy(kArm, q), kArm.m2 * kArm.g * forward_kinematics(q)(1), kRoundOff);
  }
}

TEST(RevolutePrismaticArm, CoriolisMatrixGivesBiasAndSkewSymmetry) {
  // N = dM/dt - 2 C_matrix must be skew-symmetric; dM/dt by central differences along qd
  // (M is quadratic in q, so the difference is exact up to round-off).
  constexpr double h = 1e-4;
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd();
    const Matrix2d Cm = coriolis_matrix(kArm, q, qd);
    EXPECT_LT(rel_err(Vector2d(Cm * qd), Vector2d(bias(kArm, q, qd) - gravity(kArm, q))),
              kRoundOff);
    const Matrix2d Md = (mass_matrix(kArm, q + h * qd) - mass_matrix(kArm, q - h * qd)) / (2 * h);
    const Matrix2d N = Md - 2.0 * Cm;
    EXPECT_LT((N + N.transpose()).norm(), 1e-9);
  }
}

// Energy drift of a free swing (u = 0) under classical RK4 with step dt over 1 s.
double energy_drift(double dt) {
  Vector2d q{-0.4, 0.9}, qd{1.2, 0.3};
  auto f = [](const Vector2d& qq, const Vector2d& vv) {
    return joint_acceleration(kArm, qq, vv, Vector2d::Zero());
  };
  auto energy = [](const Vector2d& qq, const Vector2d& vv) {
    return kinetic_energy(kArm, qq, vv) + potential_energy(kArm, qq);
  };
  const double e0 = energy(q, qd);
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  double min_reach = q(1);
  for (int n = 0; n < steps; ++n) {
    const Vector2d k1q = qd, k1v = f(q, qd);
    const Vector2d k2q = qd + 0.5 * dt * k1v, k2v = f(q + 0.5 * dt * k1q, qd + 0.5 * dt * k1v);
    const Vector2d k3q = qd + 0.5 * dt * k2v, k3v = f(q + 0.5 * dt * k2q, qd + 0.5 * dt * k2v);
    const Vector2d k4q = qd + dt * k3v, k4v = f(q + dt * k3q, qd + dt * k3v);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    min_reach = std::min(min_reach, q(1));
  }
  EXPECT_GT(min_reach, 0.2) << "the swing must stay away from the singular q2 = 0";
  return std::abs(energy(q, qd) - e0);
}

TEST(RevolutePrismaticArm, FreeSwingConservesEnergyToFourthOrder) {
  // RK4's energy error is O(dt^4): halving the step divides it by ~16. At dt = 1e-3 the
  // error is ~1e-12 J of ~25 J; bound it at 1e-9 J (1000x margin above the dt^4 estimate).
  const double coarse = energy_drift(0.02), fine = energy_drift(0.01);
  EXPECT_GT(coarse / fine, 12.0) << coarse << " " << fine;
  EXPECT_LT(coarse / fine, 20.0) << coarse << " " << fine;
  EXPECT_LT(energy_drift(1e-3), 1e-9);
}

TEST(RevolutePrismaticArm, InnerLoopWithExactModelGivesCommandedAcceleration) {
  Sampler s;
  for (int i = 0; i < kSamples; ++i) {
    const Vector2d q = s.q(), qd = s.qd(), a = s.any(5.0), F = s.any(30.0);
    const Vector2d u = inner_loop_torque(q, qd, a, F, kArm);
    const Matrix2d J = jacobian(q);
    // the plant: M qdd + C + G = u - J^T F
    const Vector2d qdd = joint_acceleration(kArm, q, qd, u - J.transpose() * F);
    const Vector2d xdd = J * qdd + jacobian_dot(q, qd) * qd;
    EXPECT_LT(rel_err(xdd, a), kRoundOff) << "q = " << q.transpose();
  }
}

TEST(RevolutePrismaticArm, InnerLoopUsesTheControllerModel) {
  // With the controller's m2 10 % low and a = 0 at rest, gravity is under-cancelled:
  // J^-T G = (0, m2 g) for any I1, so D xdd = (0, -(m2 - m2c) g) with D from eq. (28).
  ArmParameters wrong = kArm;
  wrong.m2 *= 0.9;
  const Vector2d q{0.7, 1.1}, zero = Vector2d::Zero();
  const Vector2d u = inner_loop_torque(q, zero, zero, zero, wrong);
  const Vector2d xdd = jacobian(q) * joint_acceleration(kArm, q, zero, u);
  const double c = std::cos(q(0)), sn = std::sin(q(0)), q22 = q(1) * q(1);
  Matrix2d D28;
  D28 << kArm.m2 + sn * sn / q22 * kArm.I1, -kArm.I1 * sn * c / q22,  //
      -kArm.I1 * sn * c / q22, kArm.m2 + c * c / q22 * kArm.I1;
  const Vector2d expected = D28.inverse() * Vector2d(0.0, -0.1 * kArm.m2 * kArm.g);
  EXPECT_LT(rel_err(xdd, expected), kRoundOff);
  EXPECT_GT(xdd.norm(), 0.1);
}

TEST(RevolutePrismaticArm, SingularConfigurationIsRefused) {
  const Vector2d q{0.4, 0.0}, qd{1.0, 1.0};
  EXPECT_TRUE(is_singular(q));
  EXPECT_FALSE(is_singular(Vector2d{0.4, -0.5}));
  EXPECT_THROW(jacobian_inverse(q), SingularConfiguration);
  EXPECT_THROW(task_inertia(kArm, q), SingularConfiguration);
  EXPECT_THROW(task_bias(kArm, q, qd), SingularConfiguration);
  EXPECT_THROW(joint_velocity(q, qd), SingularConfiguration);
  EXPECT_THROW(inner_loop_torque(q, qd, qd, qd, kArm), SingularConfiguration);
  EXPECT_THROW(inverse_kinematics(Vector2d::Zero()), InputError);
  // The joint-space model is regular there: M is invertible for m2 > 0.
  EXPECT_NO_THROW(joint_acceleration(kArm, q, qd, qd));
}

TEST(RevolutePrismaticArm, ValidateNamesTheField) {
  EXPECT_NO_THROW(validate(kArm));
  try {
    validate(ArmParameters{0.3, 0.0, 9.81});
    FAIL() << "m2 = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate(ArmParameters{-1.0, 1.0, 9.81}), InputError);
  EXPECT_THROW(validate(ArmParameters{1.0, 1.0, NAN}), InputError);
}

}  // namespace
}  // namespace hic::model
