// Any orthonormal joint frame, as CAD exports write them, through our recursive dynamics
// (model/articulated_chain.h), and a seeded property test over random URDFs.
//
// Regression (issue 21): a revolute joint whose axis in the parent frame is almost but not
// exactly -z (rpy="3.141592654 0 0", rpy="0 3.14159 0", axis="0 1e-7 -1") was refused with
// "has a form the recursive dynamics does not handle": the constant frame that turns the axis
// onto z came from Eigen's FromTwoVectors, which near -z rotates by pi about a fixed axis and
// misses the joint axis by up to 1e-6 rad.
//
// Property test: random chains of 1..7 moving joints (revolute, continuous, prismatic) with
// fixed joints between them, random origins and rpy (uniform, and near 0, +-pi/2, +-pi),
// random axes (uniform, and near +-x, +-y, +-z), random masses, centres and rotated inertias.
// Per seed and state: D symmetric positive definite; qd^T (Dd - 2C) qd = 0 (Dd by central
// differences of D along qd, step 1e-5: truncation ~1e-10 |D''|); x, J, Jd qd, D and C qd + g
// against KDL (1e-12 relative, as tests/model/articulated_chain_test.cpp); the articulated-body
// qdd through the residual against KDL's D and h; and energy conservation of the unforced,
// undamped chain under RK4 with our forward dynamics (drift < 1e-7 J at dt 1e-3 s, 0.2 s).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "model/articulated_chain.h"
#include "model/serial_chain.h"

namespace hic::model {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

// base -joint1-> link1 -joint2-> link2, joint1 written as given.
std::string two_joint_robot(const std::string& joint1_origin, const std::string& joint1_axis) {
  return R"(<?xml version="1.0"?>
<robot name="cad">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.3" )" + joint1_origin + R"(/><axis xyz=")" + joint1_axis + R"("/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="link1"><inertial><origin xyz="0.1 0.02 -0.05"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.01"/></inertial></link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0.4 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <link name="link2"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
</robot>)";
}

double scale(const MatrixXd& m) { return std::max(1.0, m.cwiseAbs().maxCoeff()); }

VectorXd random_vector(std::mt19937& rng, int n, double s) {
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = std::uniform_real_distribution<>(-s, s)(rng);
  return v;
}

// Our recursive dynamics against KDL at `samples` random states.
void expect_matches_kdl(const SerialChain& chain, std::mt19937& rng, int samples,
                        const std::string& what) {
  const int n = chain.joints();
  const ArticulatedChain& fast = chain.recursive();
  ASSERT_EQ(fast.joints(), n) << what;
  auto random = [&](int k, double s) { return random_vector(rng, k, s); };
  MatrixXd D, D_kdl, J, J_kdl;
  VectorXd h(n), h_kdl, b, qdd(n);
  for (int k = 0; k < samples; ++k) {
    const VectorXd q = random(n, 3.0), qd = random(n, 2.0), tau = random(n, 20.0);
    const Vector3d f = random(3, 30.0);
    fast.kinematics(q.data(), qd.data());
    const Vector3d x = chain.tool_position(q);
    EXPECT_LT((fast.tool_position() - x).cwiseAbs().maxCoeff(), 1e-12 * scale(x)) << what;
    fast.tool_jacobian(J);
    chain.tool_jacobian(q, J_kdl);
    EXPECT_LT((J - J_kdl).cwiseAbs().maxCoeff(), 1e-12 * scale(J_kdl)) << what;
    fast.mass_matrix(D);
    chain.mass_matrix(q, D_kdl);
    EXPECT_LT((D - D_kdl).cwiseAbs().maxCoeff(), 1e-12 * scale(D_kdl)) << what;
    fast.bias_torque(h.data());
    chain.bias_torque(q, qd, h_kdl);
    EXPECT_LT((h - h_kdl).cwiseAbs().maxCoeff(), 1e-12 * scale(h_kdl)) << what;
    const Vector3d jd = chain.tool_jacobian_dot_qd(q, qd);
    EXPECT_LT((fast.tool_jacobian_dot_qd() - jd).cwiseAbs().maxCoeff(), 1e-12 * scale(jd))
        << what;
    fast.forward_dynamics(tau.data(), f, qdd.data());
    chain.damping_torque(qd, b);
    const VectorXd rhs = tau - h_kdl - b + J_kdl.transpose() * f;
    EXPECT_LT((D_kdl * qdd - rhs).cwiseAbs().maxCoeff(), 1e-11 * scale(rhs)) << what;
  }
}

struct CadForm {
  const char* name;
  const char* origin;
  const char* axis;
};

class NearlyMinusZ : public ::testing::TestWithParam<CadForm> {};

TEST_P(NearlyMinusZ, LoadsAndMatchesKdl) {
  const CadForm c = GetParam();
  UrdfChain d = urdf_chain_from_text(two_joint_robot(c.origin, c.axis), "base", "link2", "cad.urdf");
  std::unique_ptr<SerialChain> chain;
  ASSERT_NO_THROW(chain = std::make_unique<SerialChain>(d, Vector3d(0, 0, -9.81),
                                                        Vector3d(0.05, 0, 0)))
      << c.name;
  std::mt19937 rng(21u);
  expect_matches_kdl(*chain, rng, 50, c.name);
}

INSTANTIATE_TEST_SUITE_P(
    CadExports, NearlyMinusZ,
    ::testing::Values(CadForm{"rpy_pi_rounded_up", R"(rpy="3.141592654 0 0")", "0 0 1"},
                      CadForm{"rpy_pi_rounded_down", R"(rpy="0 3.14159 0")", "0 0 1"},
                      CadForm{"axis_off_minus_z", R"(rpy="0 0 0")", "0 1e-7 -1"},
                      CadForm{"rpy_exactly_pi", R"(rpy="3.14159265358979323846 0 0")", "0 0 1"},
                      CadForm{"axis_minus_z", R"(rpy="0 0 0")", "0 0 -1"},
                      CadForm{"axis_near_plus_z", R"(rpy="1e-9 0 0")", "1e-8 0 1"},
                      CadForm{"axis_skew_unnormalised", R"(rpy="0.3 -2.9 1.1")", "1 2 -3"}),
    [](const auto& info) { return std::string(info.param.name); });

// --- random URDFs -----------------------------------------------------------------------

class RandomRobot {
 public:
  explicit RandomRobot(unsigned seed) : rng_(seed) {}

  // The URDF text; base "base", tip "tip".
  std::string urdf() {
    std::ostringstream o;
    o.precision(17);
    o << "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n<link name=\"base\"/>\n";
    const int moving = 1 + static_cast<int>(uniform(0.0, 7.0 - 1e-9));
    std::string parent = "base";
    int link = 0;
    for (int j = 0; j < moving; ++j) {
      if (uniform(0, 1) < 0.25) add_joint(o, parent, link, "fixed");  // a fixed one before
      const double r = uniform(0, 1);
      add_joint(o, parent, link, r < 0.55 ? "revolute" : r < 0.75 ? "continuous" : "prismatic");
    }
    if (uniform(0, 1) < 0.5) add_joint(o, parent, link, "fixed");
    o << "<joint name=\"tool\" type=\"fixed\"><parent link=\"" << parent
      << "\"/><child link=\"tip\"/>" << origin() << "</joint>\n<link name=\"tip\"/>\n</robot>\n";
    return o.str();
  }
  Vector3d gravity() { return unit() * 9.81; }
  std::mt19937& rng() { return rng_; }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<>(a, b)(rng_); }
  Vector3d unit() {
    Vector3d v;
    do {
      v = Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    } while (v.norm() < 0.1 || v.norm() > 1.0);
    return v.normalized();
  }
  // An angle: uniform, or a multiple of pi/2 off by round-off as CAD writes them.
  double angle() {
    if (uniform(0, 1) < 0.5) return uniform(-kPi, kPi);
    const double base = kPi / 2 * std::floor(uniform(-2, 3));
    const double off[] = {0.0, 1e-9, -1e-9, 2.7e-6, -4.1e-10, 3.5e-7};
    return base + off[static_cast<int>(uniform(0, 6 - 1e-9))];
  }
  std::string axis() {
    Vector3d a;
    if (uniform(0, 1) < 0.4) {
      a = unit();
    } else {
      a.setZero();
      a(static_cast<int>(uniform(0, 3 - 1e-9))) = uniform(0, 1) < 0.5 ? -1.0 : 1.0;
      if (uniform(0, 1) < 0.5) a += 1e-7 * unit();
    }
    std::ostringstream o;
    o.precision(17);
    o << "<axis xyz=\"" << a.x() << " " << a.y() << " " << a.z() << "\"/>";
    return o.str();
  }
  std::string origin() {
    std::ostringstream o;
    o.precision(17);
    o << "<origin xyz=\"" << uniform(-0.4, 0.4) << " " << uniform(-0.4, 0.4) << " "
      << uniform(-0.4, 0.4) << "\" rpy=\"" << angle() << " " << angle() << " " << angle() << "\"/>";
    return o.str();
  }
  // A physical rotational inertia: a box's principal moments (triangle inequality), rotated.
  std::string inertial() {
    const double m = uniform(0.2, 5.0);
    const double a = uniform(0.05, 0.5), b = uniform(0.05, 0.5), c = uniform(0.05, 0.5);
    const Vector3d principal = m / 12.0 * Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
            .normalized()
            .toRotationMatrix();
    const Eigen::Matrix3d I = R * principal.asDiagonal() * R.transpose();
    std::ostringstream o;
    o.precision(17);
    o << "<inertial>" << origin() << "<mass value=\"" << m << "\"/><inertia ixx=\"" << I(0, 0)
      << "\" ixy=\"" << I(0, 1) << "\" ixz=\"" << I(0, 2) << "\" iyy=\"" << I(1, 1)
      << "\" iyz=\"" << I(1, 2) << "\" izz=\"" << I(2, 2) << "\"/></inertial>";
    return o.str();
  }
  void add_joint(std::ostringstream& o, std::string& parent, int& link, const char* type) {
    const std::string child = "l" + std::to_string(++link);
    o << "<joint name=\"j" << link << "\" type=\"" << type << "\"><parent link=\"" << parent
      << "\"/><child link=\"" << child << "\"/>" << origin();
    if (std::string(type) != "fixed") o << axis();
    if (std::string(type) == "revolute" || std::string(type) == "prismatic") {
      o << "<limit lower=\"-2\" upper=\"2\" effort=\"50\" velocity=\"2\"/>";
    }
    o << "</joint>\n<link name=\"" << child << "\">" << inertial() << "</link>\n";
    parent = child;
  }
  std::mt19937 rng_;
};

constexpr unsigned kSeeds = 200;

// f(chain, rng) on the random chains of seeds 1..seeds, each failure traced to its URDF.
template <class F>
void for_each_random_chain(unsigned seeds, F f) {
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    RandomRobot r(seed);
    const std::string text = r.urdf();
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + text);
    const SerialChain chain(urdf_chain_from_text(text, "base", "tip", "random.urdf"), r.gravity());
    f(chain, r.rng());
  }
}

TEST(RandomUrdf, DynamicsMatchKdl) {
  for_each_random_chain(kSeeds, [](const SerialChain& chain, std::mt19937& rng) {
    expect_matches_kdl(chain, rng, 10, "random chain");
  });
}

TEST(RandomUrdf, MassMatrixSpdAndDdMinus2CSkew) {
  for_each_random_chain(kSeeds, [](const SerialChain& chain, std::mt19937& rng) {
    const ArticulatedChain& fast = chain.recursive();
    const int n = chain.joints();
    auto D_at = [&](const VectorXd& q) {
      MatrixXd D;
      const VectorXd zero = VectorXd::Zero(n);
      fast.kinematics(q.data(), zero.data());
      fast.mass_matrix(D);
      return D;
    };
    for (int k = 0; k < 10; ++k) {
      const VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0);
      const MatrixXd D = D_at(q);
      EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-15 * scale(D));
      const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(D);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << D;
      // C qd = h(q, qd) - h(q, 0)
      VectorXd h(n), g(n);
      const VectorXd zero = VectorXd::Zero(n);
      fast.kinematics(q.data(), qd.data());
      fast.bias_torque(h.data());
      fast.kinematics(q.data(), zero.data());
      fast.bias_torque(g.data());
      const double step = 1e-5;
      const MatrixXd Dd = (D_at(q + step * qd) - D_at(q - step * qd)) / (2 * step);
      const double lhs = qd.dot(Dd * qd);
      EXPECT_NEAR(lhs, 2.0 * qd.dot(h - g), 1e-7 * std::max(1.0, std::abs(lhs)));
    }
  });
}

// Largest |E(t) - E(0)| of the unforced, undamped chain under RK4 with our forward dynamics.
double energy_drift(const SerialChain& chain, VectorXd q, VectorXd qd, double dt, int steps) {
  const ArticulatedChain& fast = chain.recursive();
  const int n = chain.joints();
  const VectorXd tau = VectorXd::Zero(n);
  auto acc = [&](const VectorXd& a, const VectorXd& b) {
    VectorXd out(n);
    fast.kinematics(a.data(), b.data());
    fast.forward_dynamics(tau.data(), Vector3d::Zero(), out.data());
    return out;
  };
  auto energy = [&](const VectorXd& a, const VectorXd& b) {
    return chain.kinetic_energy(a, b) + chain.potential_energy(a);
  };
  const double E0 = energy(q, qd);
  double drift = 0.0;
  for (int k = 0; k < steps; ++k) {
    const VectorXd k1v = acc(q, qd);
    const VectorXd k2q = qd + 0.5 * dt * k1v;
    const VectorXd k2v = acc(q + 0.5 * dt * qd, k2q);
    const VectorXd k3q = qd + 0.5 * dt * k2v;
    const VectorXd k3v = acc(q + 0.5 * dt * k2q, k3q);
    const VectorXd k4q = qd + dt * k3v;
    const VectorXd k4v = acc(q + dt * k3q, k4q);
    q += dt / 6.0 * (qd + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    drift = std::max(drift, std::abs(energy(q, qd) - E0));
  }
  return drift;
}

TEST(RandomUrdf, UnforcedUndampedChainConservesEnergy) {
  for_each_random_chain(kSeeds / 4, [](const SerialChain& chain, std::mt19937& rng) {
    const int n = chain.joints();
    const VectorXd q0 = random_vector(rng, n, 1.0), qd0 = random_vector(rng, n, 0.5);
    const double E =
        std::max(1.0, chain.kinetic_energy(q0, qd0) + std::abs(chain.potential_energy(q0)));
    EXPECT_LT(energy_drift(chain, q0, qd0, 1e-3, 200), 1e-7 * E);
  });
}

}  // namespace
}  // namespace hic::model
