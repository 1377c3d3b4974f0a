// Our recursive dynamics (model/articulated_chain.h) against KDL's solvers, the tested
// reference of tests/model/serial_chain_test.cpp, on random states of the shipped chains:
// D, C qd + g, the tool point x, J qd, J, Jd qd, and the articulated-body qdd with a tool
// force, through the residual D qdd - (tau - C qd - g - B qd + J^T f) and against KDL's
// own D^-1 (...). Tolerance 1e-12 scaled by the reference's magnitude (round-off of a few
// hundred operations on numbers of order 1); qdd against the LDLT solve 1e-12 relative to
// cond(D) (PUMA wrist inertias of 4e-5 kg m^2 against 3 kg m^2 at the shoulder).
#include "model/articulated_chain.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <random>
#include <string>

#include "model/serial_chain.h"

namespace hic::model {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr int kSamples = 100;
constexpr double kTol = 1e-12;

struct ModelCase {
  const char* file;
  const char* base;
  const char* tip;
  Vector3d gravity;
  Vector3d tool_offset;
};

std::unique_ptr<SerialChain> load(const ModelCase& m) {
  const std::string path = std::string(HIC_SOURCE_DIR) + "/models/" + m.file;
  return std::make_unique<SerialChain>(urdf_chain_from_file(path, m.base, m.tip), m.gravity,
                                       m.tool_offset);
}

double scale(const MatrixXd& m) { return std::max(1.0, m.cwiseAbs().maxCoeff()); }

class ArticulatedAgainstKdl : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override { chain = load(GetParam()); }
  VectorXd random(int n, double s) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = std::uniform_real_distribution<>(-s, s)(rng);
    return v;
  }
  std::unique_ptr<SerialChain> chain;
  std::mt19937 rng{20261216u};
};

TEST_P(ArticulatedAgainstKdl, KinematicsAndJacobians) {
  const int n = chain->joints();
  const ArticulatedChain& fast = chain->recursive();
  ASSERT_EQ(fast.joints(), n);
  MatrixXd J_kdl, J;
  for (int k = 0; k < kSamples; ++k) {
    const VectorXd q = random(n, 3.0), qd = random(n, 2.0);
    fast.kinematics(q.data(), qd.data());
    chain->tool_jacobian(q, J_kdl);
    fast.tool_jacobian(J);
    const Vector3d x = chain->tool_position(q);
    EXPECT_LT((fast.tool_position() - x).cwiseAbs().maxCoeff(), kTol * scale(x));
    EXPECT_LT((J - J_kdl).cwiseAbs().maxCoeff(), kTol * scale(J_kdl));
    const Vector3d v = J_kdl * qd;
    EXPECT_LT((fast.tool_velocity() - v).cwiseAbs().maxCoeff(), kTol * scale(v));
    VectorXd h(n);
    fast.bias_torque(h.data());  // also what tool_jacobian_dot_qd needs
    const Vector3d jd = chain->tool_jacobian_dot_qd(q, qd);
    EXPECT_LT((fast.tool_jacobian_dot_qd() - jd).cwiseAbs().maxCoeff(), kTol * scale(jd));
  }
}

TEST_P(ArticulatedAgainstKdl, MassMatrixAndBiasTorque) {
  const int n = chain->joints();
  const ArticulatedChain& fast = chain->recursive();
  MatrixXd D_kdl, D;
  VectorXd c, g, h(n);
  for (int k = 0; k < kSamples; ++k) {
    const VectorXd q = random(n, 3.0), qd = random(n, 2.0);
    fast.kinematics(q.data(), qd.data());
    fast.mass_matrix(D);
    fast.bias_torque(h.data());
    chain->mass_matrix(q, D_kdl);
    chain->coriolis(q, qd, c);
    chain->gravity_torque(q, g);
    EXPECT_LT((D - D_kdl).cwiseAbs().maxCoeff(), kTol * scale(D_kdl));
    const VectorXd h_kdl = c + g;
    EXPECT_LT((h - h_kdl).cwiseAbs().maxCoeff(), kTol * scale(h_kdl));
  }
}

TEST_P(ArticulatedAgainstKdl, ForwardDynamicsWithToolForce) {
  const int n = chain->joints();
  const ArticulatedChain& fast = chain->recursive();
  MatrixXd D, J;
  VectorXd h, b, qdd(n);
  for (int k = 0; k < kSamples; ++k) {
    const VectorXd q = random(n, 3.0), qd = random(n, 2.0), tau = random(n, 20.0);
    const Vector3d f = random(3, 30.0);
    fast.kinematics(q.data(), qd.data());
    fast.forward_dynamics(tau.data(), f, qdd.data());
    chain->mass_matrix(q, D);
    chain->bias_torque(q, qd, h);
    chain->damping_torque(qd, b);
    chain->tool_jacobian(q, J);
    const VectorXd rhs = tau - h - b + J.transpose() * f;  // D qdd = tau - C qd - g - B qd + J^T f
    EXPECT_LT((D * qdd - rhs).cwiseAbs().maxCoeff(), kTol * scale(rhs)) << "sample " << k;
    const VectorXd ref = D.ldlt().solve(rhs);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(D);
    const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    EXPECT_LT((qdd - ref).cwiseAbs().maxCoeff(), kTol * cond * scale(ref)) << "sample " << k;
  }
}

// The RP arm has a prismatic joint, the planar arm a fixed tool link after its last joint
// (merged into link 3), the PUMA a tool offset in the tip frame on top of its tool link.
INSTANTIATE_TEST_SUITE_P(
    ShippedModels, ArticulatedAgainstKdl,
    ::testing::Values(ModelCase{"rp_arm.urdf", "base", "link2", {0.0, -9.81, 0.0}, {0, 0, 0}},
                      ModelCase{"planar_3r.urdf", "base", "tool", {0.0, -9.81, 0.0}, {0, 0, 0}},
                      ModelCase{"puma560.urdf", "base", "tool", {0.0, 0.0, -9.81}, {0, 0, 0}},
                      ModelCase{"puma560.urdf", "base", "tool", {0.3, -1.0, -9.81},
                                {0.02, -0.01, 0.05}}),
    [](const auto& info) {
      const std::string f = info.param.file;
      return f.substr(0, f.find('.')) + "_" + std::to_string(info.index);
    });

}  // namespace
}  // namespace hic::model
