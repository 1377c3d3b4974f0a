// Coulomb joint friction (plants/joint_friction.h) on chains read from URDF, integrated by the
// engine's schemes with their event location, against closed forms and an independent
// reduced-dynamics integration with KDL's D, C and g:
//   a prismatic joint on a slope holds exactly while m g sin(theta) <= f, else slides down at
//   the constant (f - m g sin(theta)) / m;
//   a joint spinning about the vertical stops at t = w0 I / f, q = w0^2 I / (2 f), and stays;
//   a two-link chain in a vertical plane with its shoulder stuck while the elbow swings, and
//   the shoulder's release when the torque that holds it reaches its friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/integrators/integrator_factory.h"
#include "model/serial_chain.h"
#include "model/urdf_chain.h"
#include "plants/controlled_plant.h"
#include "plants/joint_friction.h"

namespace hic::plants::test {
namespace {

constexpr double kG = 9.81;

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// A chain under a constant joint torque, nothing at the tool: the serial-chain plant's
// joint dynamics with friction (SerialChainPlant::derivative, roots, on_roots) alone.
class FrictionChain final : public ControlledPlant {
 public:
  FrictionChain(const std::string& urdf, const std::string& tip, Eigen::VectorXd tau,
                Eigen::VectorXd q0, Eigen::VectorXd qd0)
      : chain_(model::urdf_chain_from_text(urdf, "base", tip, "test.urdf"),
               Eigen::Vector3d(0.0, 0.0, -kG)),
        n_(chain_.joints()), tau_(std::move(tau)), q0_(std::move(q0)), qd0_(std::move(qd0)),
        friction_(coulomb(chain_)) {
    load(q0_.data(), qd0_.data());
    friction_.initialise(qd0_.data(), D_, r0_);
  }
  const model::SerialChain& chain() const { return chain_; }
  const JointFriction& friction() const { return friction_; }

  int state_size() const override { return 2 * n_; }
  bool derivative(double, const double* y, double* ydot) const override {
    Eigen::VectorXd qdd(n_);
    if (friction_.any_stuck()) {
      load(y, y + n_);
      friction_.accelerations(D_, r0_, qdd.data());
    } else {
      Eigen::VectorXd tau = tau_;
      friction_.add_slip_torque(tau.data());
      chain_.recursive().kinematics(y, y + n_);
      chain_.recursive().forward_dynamics(tau.data(), Eigen::Vector3d::Zero(), qdd.data());
    }
    for (int j = 0; j < n_; ++j) {
      ydot[j] = friction_.stuck(j) ? 0.0 : y[n_ + j];
      ydot[n_ + j] = qdd(j);
    }
    return true;
  }
  int root_count() const override { return friction_.root_count(); }
  void roots(double, const double* y, double* g) const override {
    if (friction_.any_stuck()) load(y, y + n_);
    friction_.roots(y + n_, D_, r0_, g);
  }
  bool on_roots(double, double* y, const int* directions) override {
    load(y, y + n_);
    return friction_.on_roots(y + n_, directions, D_, r0_);
  }
  int axes() const override { return 0; }
  void initial_state(double* y) const override {
    std::copy(q0_.data(), q0_.data() + n_, y);
    std::copy(qd0_.data(), qd0_.data() + n_, y + n_);
  }
  void measure(double, const double*, Sensors&) const override {}
  void actuate(double, const double*, const double*, const Sensors&) override {}

 private:
  static std::vector<double> coulomb(const model::SerialChain& c) {
    std::vector<double> f;
    for (const auto& j : c.joint_info()) f.push_back(j.friction);
    return f;
  }
  // D and r0 = D qdd0 = tau - C qd - g - B qd, as SerialChainPlant::friction_load
  void load(const double* q, const double* qd) const {
    const model::ArticulatedChain& dyn = chain_.recursive();
    dyn.kinematics(q, qd);
    Eigen::VectorXd qdd0(n_);
    dyn.forward_dynamics(tau_.data(), Eigen::Vector3d::Zero(), qdd0.data());
    dyn.mass_matrix(D_);
    r0_ = D_ * qdd0;
  }

  model::SerialChain chain_;
  int n_;
  Eigen::VectorXd tau_, q0_, qd0_;
  JointFriction friction_;
  mutable Eigen::MatrixXd D_;
  mutable Eigen::VectorXd r0_;
};

struct Event {
  double t;
  std::vector<FrictionEvent> joints;
};

struct Trajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> y;  // at each sample
  std::vector<Event> events;
};

// The engine's sample loop without a controller: samples every T, events restart the scheme.
Trajectory integrate(FrictionChain& plant, const char* method, double duration, double T = 1e-3) {
  scenario::SolverSpec spec;
  for (int m = 0; m < 8; ++m) {
    if (std::string(scenario::kSolverMethodNames[m]) == method) {
      spec.method = static_cast<scenario::SolverSpec::Method>(m);
    }
  }
  spec.rtol = 1e-11;
  spec.atol = 1e-13;
  spec.substeps = 20;
  const int size = plant.state_size();
  Eigen::VectorXd y0(size);
  plant.initial_state(y0.data());
  std::unique_ptr<engine::Integrator> solver = engine::make_integrator(plant, spec, 0.0, y0.data());
  Trajectory run;
  const long samples = std::lround(duration / T);
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * T;
    run.t.push_back(t);
    run.y.push_back(Eigen::Map<const Eigen::VectorXd>(solver->state(), size));
    if (k == samples) break;
    if (k > 0) solver->sample(t);
    while (true) {
      const engine::Integrator::Reached r = solver->advance(t + T);
      if (!r.at_root) break;
      if (plant.on_roots(r.t, solver->state(), solver->root_directions())) {
        run.events.push_back({r.t, plant.friction().last_events({"j1", "j2"})});
      }
      solver->restart(r.t, solver->state());
    }
  }
  return run;
}

// base -slide(prismatic, axis up a slope at theta)-> block of mass m
std::string slope(double theta, double m, double friction) {
  return R"(<robot name="slope"><link name="base"/>
  <joint name="j1" type="prismatic"><parent link="base"/><child link="block"/>
    <axis xyz=")" + num(std::cos(theta)) + " 0 " + num(std::sin(theta)) + R"("/>
    <limit lower="-10" upper="10" effort="0" velocity="0"/>
    <dynamics friction=")" + num(friction) + R"("/></joint>
  <link name="block"><inertial><mass value=")" + num(m) + R"("/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
</robot>)";
}

const char* const kMethods[] = {"adams", "erk", "rk4"};

// The schemes' global error on these runs at rtol 1e-11: adams restarts at order 1 at every
// sample (the engine's restart when the held torque jumps), and its first steps' local error
// ~ h^2 |qddd| adds up to ~1e-7 over seconds; erk (order 5) and rk4 (20 steps per 1 ms) ~1e-10.
double accuracy(const std::string& method) { return method == "adams" ? 5e-7 : 1e-9; }

TEST(JointFriction, ABlockOnASlopeHoldsExactlyWhileItsWeightIsWithinTheFriction) {
  const double theta = 0.5, m = 2.0, pull = m * kG * std::sin(theta);  // 9.41 N down the slope
  for (const char* method : kMethods) {
    FrictionChain plant(slope(theta, m, 1.01 * pull), "block", Eigen::VectorXd::Zero(1),
                        Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1));
    ASSERT_TRUE(plant.friction().stuck(0));
    const Trajectory run = integrate(plant, method, 1.0);
    EXPECT_TRUE(run.events.empty()) << method;
    for (const auto& y : run.y) {
      ASSERT_EQ(y(0), 0.3) << method;  // exactly: the stuck joint is a constraint, not a spring
      ASSERT_EQ(y(1), 0.0) << method;
    }
  }
}

TEST(JointFriction, ABlockOnASlopeSlidesAtTheClosedFormAcceleration) {
  const double theta = 0.5, m = 2.0, f = 4.0;
  const double a = -(m * kG * std::sin(theta) - f) / m;  // m/s^2, down the slope
  for (const char* method : kMethods) {
    FrictionChain plant(slope(theta, m, f), "block", Eigen::VectorXd::Zero(1),
                        Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1));
    ASSERT_FALSE(plant.friction().stuck(0));  // from rest: the weight overcomes f at once
    const Trajectory run = integrate(plant, method, 1.0);
    EXPECT_TRUE(run.events.empty()) << method;
    double worst = 0.0;
    for (std::size_t i = 0; i < run.t.size(); ++i) {
      const double t = run.t[i];
      worst = std::max({worst, std::abs(run.y[i](0) - (0.3 + 0.5 * a * t * t)),
                        std::abs(run.y[i](1) - a * t)});
    }
    EXPECT_LT(worst, accuracy(method)) << method;
  }
}

// base -j1(continuous, about the vertical z)-> wheel, izz = I about the axis: no gravity torque
std::string wheel(double I, double friction) {
  return R"(<robot name="wheel"><link name="base"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="wheel"/>
    <axis xyz="0 0 1"/><dynamics friction=")" + num(friction) + R"("/></joint>
  <link name="wheel"><inertial><mass value="1"/>
    <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz=")" + num(I) + R"("/></inertial></link>
</robot>)";
}

TEST(JointFriction, ASpinningJointStopsAtTheClosedFormTimeAndStays) {
  const double I = 0.5, f = 0.6, w0 = 3.0;
  const double t_stop = w0 * I / f, q_stop = w0 * w0 * I / (2.0 * f);  // 2.5 s, 3.75 rad
  for (const char* method : kMethods) {
    FrictionChain plant(wheel(I, f), "wheel", Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                        Eigen::VectorXd::Constant(1, w0));
    const Trajectory run = integrate(plant, method, 3.0);
    ASSERT_EQ(run.events.size(), 1u) << method;
    const Event& e = run.events[0];
    ASSERT_EQ(e.joints.size(), 1u);
    EXPECT_EQ(e.joints[0].joint, "j1");
    EXPECT_EQ(e.joints[0].state, "stick");
    // located where qd = w0 - f t / I crosses 0: to the root search's width on a linear qd
    EXPECT_NEAR(e.t, t_stop, 1e-9) << method;
    for (std::size_t i = 0; i < run.t.size(); ++i) {
      if (run.t[i] <= e.t) continue;
      EXPECT_NEAR(run.y[i](0), q_stop, accuracy(method)) << method;
      EXPECT_EQ(run.y[i](0), run.y.back()(0)) << method;  // still, exactly
      EXPECT_EQ(run.y[i](1), 0.0) << method;
    }
  }
}

// base -j1(revolute about y)-> l1 (1 m, 2 kg) -j2(revolute about y)-> l2 (0.8 m, 1 kg), a
// double pendulum in the vertical x-z plane.
std::string double_pendulum(double f1, double f2) {
  return R"(<robot name="pendulum"><link name="base"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 1 0"/><limit lower="-10" upper="10" effort="0" velocity="0"/>
    <dynamics friction=")" + num(f1) + R"("/></joint>
  <link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.17" iyz="0" izz="0.17"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-10" upper="10" effort="0" velocity="0"/>
    <dynamics friction=")" + num(f2) + R"("/></joint>
  <link name="l2"><inertial><origin xyz="0.4 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/></inertial></link>
</robot>)";
}

// The reference: the shoulder held at q1, the elbow's reduced dynamics with KDL's D, C qd, g
// (model::SerialChain's KDL solvers, not the recursive code under test)
//   D22 qdd2 = -(C qd)_2 - g_2 - f2 sign(qd2),   lambda1 = D12 qdd2 + (C qd)_1 + g_1,
// by classical RK4 at h = 1e-5 s; sampled every 1e-3 s.
struct Reference {
  std::vector<double> q2, qd2, lambda1;
};
Reference reference(const model::SerialChain& kdl, double q1, double q20, double qd20, double f2,
                    double duration) {
  const auto accel = [&](double q2, double qd2, double* lambda) {
    Eigen::VectorXd q(2), qd(2), c, g;
    Eigen::MatrixXd D;
    q << q1, q2;
    qd << 0.0, qd2;
    kdl.mass_matrix(q, D);
    kdl.coriolis(q, qd, c);
    kdl.gravity_torque(q, g);
    const double qdd2 = (-c(1) - g(1) - f2 * (qd2 > 0 ? 1.0 : -1.0)) / D(1, 1);
    if (lambda) *lambda = D(0, 1) * qdd2 + c(0) + g(0);
    return qdd2;
  };
  Reference r;
  const double h = 1e-5;
  const int per_sample = 100;
  double q2 = q20, qd2 = qd20;
  const long samples = std::lround(duration / 1e-3);
  for (long k = 0; k <= samples; ++k) {
    double lambda = 0.0;
    accel(q2, qd2, &lambda);
    r.q2.push_back(q2);
    r.qd2.push_back(qd2);
    r.lambda1.push_back(lambda);
    for (int s = 0; s < per_sample; ++s) {
      const double k1q = qd2, k1v = accel(q2, qd2, nullptr);
      const double k2q = qd2 + 0.5 * h * k1v, k2v = accel(q2 + 0.5 * h * k1q, k2q, nullptr);
      const double k3q = qd2 + 0.5 * h * k2v, k3v = accel(q2 + 0.5 * h * k2q, k3q, nullptr);
      const double k4q = qd2 + h * k3v, k4v = accel(q2 + h * k3q, k4q, nullptr);
      q2 += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      qd2 += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return r;
}

constexpr double kQ1 = 0.4, kQ20 = 0.3, kQd20 = 3.0, kF2 = 0.2;  // rad, rad/s, N m

TEST(JointFriction, AStuckShoulderUnderASwingingElbowMatchesTheReducedDynamicsOfKdl) {
  // The shoulder's friction far above what holding it takes (computed from the reference)
  const model::SerialChain kdl(model::urdf_chain_from_text(double_pendulum(0, 0), "base", "l2", "r"),
                               Eigen::Vector3d(0.0, 0.0, -kG));
  const double duration = 0.6;
  const Reference ref = reference(kdl, kQ1, kQ20, kQd20, kF2, duration);
  for (std::size_t i = 0; i < ref.qd2.size(); ++i) ASSERT_GT(ref.qd2[i], 0.0);  // no elbow stop
  const double hold = *std::max_element(ref.lambda1.begin(), ref.lambda1.end(),
                                        [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (const char* method : kMethods) {
    FrictionChain plant(double_pendulum(2.0 * std::abs(hold), kF2), "l2", Eigen::VectorXd::Zero(2),
                        Eigen::Vector2d(kQ1, kQ20), Eigen::Vector2d(0.0, kQd20));
    ASSERT_TRUE(plant.friction().stuck(0));
    ASSERT_FALSE(plant.friction().stuck(1));
    const Trajectory run = integrate(plant, method, duration);
    EXPECT_TRUE(run.events.empty()) << method;
    double worst = 0.0;
    for (std::size_t i = 0; i < run.t.size(); ++i) {
      ASSERT_EQ(run.y[i](0), kQ1) << method;
      ASSERT_EQ(run.y[i](2), 0.0) << method;
      worst = std::max({worst, std::abs(run.y[i](1) - ref.q2[i]), std::abs(run.y[i](3) - ref.qd2[i])});
    }
    // the recursive dynamics equal KDL's to 1e-12 (tests/model); the reference's RK4 at
    // h = 1e-5 s is good to ~1e-13
    EXPECT_LT(worst, accuracy(method)) << method;
  }
}

TEST(JointFriction, TheShoulderSlipsWhenTheTorqueHoldingItReachesItsFriction) {
  const model::SerialChain kdl(model::urdf_chain_from_text(double_pendulum(0, 0), "base", "l2", "r"),
                               Eigen::Vector3d(0.0, 0.0, -kG));
  const double duration = 0.6;
  const Reference ref = reference(kdl, kQ1, kQ20, kQd20, kF2, duration);
  // a friction between the holding torque at the start and its largest: the reference's
  // first sample past it brackets the slip
  double largest = 0.0;
  for (double l : ref.lambda1) largest = std::max(largest, std::abs(l));
  const double f1 = 0.5 * (std::abs(ref.lambda1[0]) + largest);
  std::size_t past = 0;
  while (std::abs(ref.lambda1[past]) < f1) ++past;
  ASSERT_GT(past, 10u);
  // linear interpolation between the bracketing samples: the crossing to ~1e-7 s
  const double l0 = std::abs(ref.lambda1[past - 1]), l1 = std::abs(ref.lambda1[past]);
  const double t_slip = 1e-3 * (static_cast<double>(past - 1) + (f1 - l0) / (l1 - l0));
  const double sign = ref.lambda1[past] > 0 ? 1.0 : -1.0;
  for (const char* method : kMethods) {
    FrictionChain plant(double_pendulum(f1, kF2), "l2", Eigen::VectorXd::Zero(2),
                        Eigen::Vector2d(kQ1, kQ20), Eigen::Vector2d(0.0, kQd20));
    const Trajectory run = integrate(plant, method, duration);
    ASSERT_FALSE(run.events.empty()) << method;
    const Event& e = run.events[0];
    ASSERT_EQ(e.joints.size(), 1u) << method;
    EXPECT_EQ(e.joints[0].joint, "j1");  // the harness's names, by q index
    // it slips against the torque that held it
    EXPECT_EQ(e.joints[0].state, sign > 0 ? "slip_negative" : "slip_positive") << method;
    EXPECT_NEAR(e.t, t_slip, 1e-6) << method;
    for (std::size_t i = 0; i < run.t.size() && run.t[i] < e.t; ++i) {
      ASSERT_EQ(run.y[i](0), kQ1) << method;
      EXPECT_NEAR(run.y[i](1), ref.q2[i], accuracy(method)) << method;
    }
    // after: the shoulder moves in the slip direction
    const std::size_t after = past + 20;
    EXPECT_GT(-sign * (run.y[after](0) - kQ1), 0.0) << method;
  }
}

TEST(JointFriction, SeveralJointsStuckAtOnceHoldWhileEachTorqueIsWithinItsFriction) {
  // At rest at (0.4, 0.3) the holding torques are those of gravity: g(q) (KDL)
  const model::SerialChain kdl(model::urdf_chain_from_text(double_pendulum(0, 0), "base", "l2", "r"),
                               Eigen::Vector3d(0.0, 0.0, -kG));
  Eigen::VectorXd g;
  kdl.gravity_torque(Eigen::Vector2d(kQ1, kQ20), g);
  {
    FrictionChain plant(double_pendulum(1.01 * std::abs(g(0)), 1.01 * std::abs(g(1))), "l2",
                        Eigen::VectorXd::Zero(2), Eigen::Vector2d(kQ1, kQ20), Eigen::VectorXd::Zero(2));
    ASSERT_TRUE(plant.friction().stuck(0) && plant.friction().stuck(1));
    const Trajectory run = integrate(plant, "erk", 0.5);
    EXPECT_TRUE(run.events.empty());
    EXPECT_EQ(run.y.back(), Eigen::Vector4d(kQ1, kQ20, 0.0, 0.0));
  }
  {
    // the elbow's friction just short of its gravity torque: the elbow slides, the shoulder
    // (far from its limit) holds
    FrictionChain plant(double_pendulum(10.0 * std::abs(g(0)), 0.99 * std::abs(g(1))), "l2",
                        Eigen::VectorXd::Zero(2), Eigen::Vector2d(kQ1, kQ20), Eigen::VectorXd::Zero(2));
    EXPECT_TRUE(plant.friction().stuck(0));
    EXPECT_FALSE(plant.friction().stuck(1));
  }
}

}  // namespace
}  // namespace hic::plants::test
