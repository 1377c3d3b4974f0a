#include "algebra/duality.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace hic {
namespace {

const Rational s = Rational::s();
// Manipulator: M = 1 kg, B = 20 N s/m, K = 100 N/m. Environment: Be = 10 N s/m,
// Ke = 300 N/m, Me = 2 kg; the mass-spring of Fig. 2a with m = 0.5 kg, k = 1e3 N/m.
constexpr double M = 1.0, B = 20.0, K = 100.0, Be = 10.0, Ke = 300.0, Me = 2.0;
constexpr double m = 0.5, k = 1e3;
// The limits are ratios of exact coefficients: round-off only.
constexpr double kErrorTol = 1e-12;

void expect_passes(const DualityResult& r) {
  EXPECT_TRUE(r.dual);
  EXPECT_TRUE(r.realizable) << r.realizability_reason;
  EXPECT_TRUE(r.closed_loop_stable);
  ASSERT_TRUE(r.steady_state_error.has_value());
  EXPECT_EQ(*r.steady_state_error, 0.0);
  EXPECT_EQ(r.reason, "");
  EXPECT_TRUE(r.ok());
}

TEST(Duality, CapacitiveEnvironmentForceControl) {
  // Fig. 6: Ze = Be + Ke/s, Zm = M s + B. e = -Zm/(Zm+Ze) -> -B/inf = 0 (eq. 9).
  const DualityResult r = check_duality(Be + Ke / s, M * s + B, ControlMode::Force);
  EXPECT_EQ(r.environment_class, ImpedanceClass::Capacitive);
  EXPECT_EQ(r.manipulator_class, ImpedanceClass::Resistive);
  expect_passes(r);
  // Poles: roots of M s^2 + (B + Be) s + Ke = s^2 + 30 s + 300.
  ASSERT_EQ(r.closed_loop_poles.size(), 2u);
  EXPECT_NEAR(r.closed_loop_poles[0].real(), -15.0, 1e-9);
}

TEST(Duality, InertialEnvironmentPositionControl) {
  // Fig. 2a: Ze = m k s/(m s + k), Zm = M s + B. e = -Ze/(Zm+Ze) -> -0/B = 0 (eq. 7).
  expect_passes(check_duality(m * k * s / (m * s + k), M * s + B, ControlMode::Position));
}

TEST(Duality, ResistiveEnvironmentPositionControl) {
  // Fig. 5: Ze = Me s + Be, Zm = M s + B + K/s. e = -Ze/(Zm+Ze) -> -Be/inf = 0.
  const DualityResult r = check_duality(Me * s + Be, M * s + B + K / s, ControlMode::Position);
  EXPECT_EQ(r.environment_class, ImpedanceClass::Resistive);
  EXPECT_EQ(r.manipulator_class, ImpedanceClass::Capacitive);
  expect_passes(r);
}

TEST(Duality, ResistiveEnvironmentForceControl) {
  // Fig. 2b: Ze = Be + m k s/(m s + k), Zm = M s. e = -Zm/(Zm+Ze) -> -0/Be = 0.
  expect_passes(check_duality(Be + m * k * s / (m * s + k), M * s, ControlMode::Force));
}

TEST(Duality, PositionControlAgainstAWall) {
  // Ze = Be + Ke/s, Zm = M s + B: e = -Ze/(Zm+Ze) -> -(Ke/s)/(Ke/s) = -1.
  const DualityResult r = check_duality(Be + Ke / s, M * s + B, ControlMode::Position);
  EXPECT_FALSE(r.dual);
  EXPECT_FALSE(r.ok());
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -1.0, kErrorTol);
  EXPECT_EQ(r.reason,
            "capacitive environment requires force control, but the axis is "
            "position-controlled, so the step error is -1");
}

TEST(Duality, BothCapacitivePositionControl) {
  // Zm = M s + B + K/s, Ze = Be + Ke/s, both infinite at 0:
  // -Ze/(Zm+Ze) = -(Be s + Ke)/(M s^2 + (B+Be) s + K + Ke) -> -Ke/(K+Ke) = -0.75.
  const DualityResult r = check_duality(Be + Ke / s, M * s + B + K / s, ControlMode::Position);
  EXPECT_FALSE(r.dual);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -Ke / (K + Ke), kErrorTol);
}

TEST(Duality, BothCapacitiveForceControl) {
  // -Zm/(Zm+Ze) = -(M s^2 + B s + K)/(M s^2 + (B+Be) s + K + Ke) -> -K/(K+Ke) = -0.25.
  const DualityResult r = check_duality(Be + Ke / s, M * s + B + K / s, ControlMode::Force);
  EXPECT_FALSE(r.dual);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -K / (K + Ke), kErrorTol);
  EXPECT_EQ(r.reason,
            "capacitive environment under force control requires a non-capacitive manipulator "
            "impedance (Zm(0) finite); Zm is capacitive, so the step error is -0.25");
}

TEST(Duality, ResistiveEnvironmentResistiveManipulatorPosition) {
  // Ze = Be, Zm = M s + B: -Ze/(Zm+Ze) -> -Be/(B+Be) = -10/30.
  const DualityResult r = check_duality(Rational::constant(Be), M * s + B, ControlMode::Position);
  EXPECT_FALSE(r.dual);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -1.0 / 3.0, kErrorTol);
  EXPECT_EQ(r.reason,
            "resistive environment under position control requires a capacitive manipulator "
            "impedance (Zm(0) infinite); Zm is resistive, so the step error is -0.333");
}

TEST(Duality, ResistiveEnvironmentResistiveManipulatorForce) {
  // -Zm/(Zm+Ze) -> -B/(B+Be) = -20/30.
  const DualityResult r = check_duality(Rational::constant(Be), M * s + B, ControlMode::Force);
  EXPECT_FALSE(r.dual);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -2.0 / 3.0, kErrorTol);
  EXPECT_EQ(r.reason,
            "resistive environment under force control requires an inertial manipulator "
            "impedance (Zm(0) = 0); Zm is resistive, so the step error is -0.667");
}

TEST(Duality, InertialEnvironmentForceControl) {
  // Ze = m k s/(m s + k), Zm = M s + B: -Zm/(Zm+Ze) -> -B/B = -1.
  const DualityResult r = check_duality(m * k * s / (m * s + k), M * s + B, ControlMode::Force);
  EXPECT_FALSE(r.dual);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_NEAR(*r.steady_state_error, -1.0, kErrorTol);
  EXPECT_EQ(r.reason,
            "inertial environment requires position control, but the axis is force-controlled, "
            "so the step error is -1");
}

TEST(Duality, InertialPairIsOnlyMarginallyStable) {
  // Ze = m k s/(m s + k), Zm = M s: Zm + Ze = s (M m s + (M + m) k)/(m s + k) has a pole at 0,
  // so there is no steady state.
  const DualityResult r = check_duality(m * k * s / (m * s + k), M * s, ControlMode::Position);
  EXPECT_FALSE(r.dual);
  EXPECT_FALSE(r.closed_loop_stable);
  EXPECT_FALSE(r.steady_state_error);
  EXPECT_EQ(r.reason,
            "inertial environment under position control requires a non-inertial manipulator "
            "impedance (Zm(0) non-zero); Zm is inertial; closed loop is only marginally stable: "
            "pole at 0");
}

TEST(Duality, UnstableDesignIsFlagged) {
  // Ze = Be + Ke/s with Be = 1, Ke = 4.25; Zm = s - 2: numerator s^2 - s + 4.25, poles 0.5 +- 2j.
  const DualityResult r = check_duality(1.0 + 4.25 / s, s - 2.0, ControlMode::Force);
  EXPECT_TRUE(r.dual);
  EXPECT_TRUE(r.realizable);
  EXPECT_FALSE(r.closed_loop_stable);
  EXPECT_FALSE(r.steady_state_error);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("closed loop is unstable: poles at "), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("0.5+2j"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("0.5-2j"), std::string::npos) << r.reason;
}

TEST(Duality, UnrealizableDualDesign) {
  // Ze = Be (resistive), Zm = B + K/s (capacitive, dual under position control) has no M s.
  const DualityResult r = check_duality(Rational::constant(Be), B + K / s, ControlMode::Position);
  EXPECT_TRUE(r.dual);
  EXPECT_FALSE(r.realizable);
  EXPECT_TRUE(r.closed_loop_stable);
  ASSERT_TRUE(r.steady_state_error);
  EXPECT_EQ(*r.steady_state_error, 0.0);
  EXPECT_EQ(r.reason, "Zm has no inertia term M*s; the outer loop (eq. 16) needs M > 0");
  EXPECT_EQ(r.reason, r.realizability_reason);
  EXPECT_FALSE(r.ok());
}

TEST(Duality, FreeSpaceUnderPositionControl) {
  // Ze = 0: inertial; Zm = M s + B + K/s gives v = v_m exactly, e = 0.
  expect_passes(check_duality(Rational(), M * s + B + K / s, ControlMode::Position));
}

TEST(Duality, ControlModeNames) {
  EXPECT_EQ(to_string(ControlMode::Position), "position");
  EXPECT_EQ(to_string(ControlMode::Force), "force");
  EXPECT_EQ(parse_control_mode("force"), ControlMode::Force);
  EXPECT_EQ(parse_control_mode("position"), ControlMode::Position);
  try {
    parse_control_mode("forc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "unknown control mode 'forc' (did you mean 'force'?); expected 'position' or "
              "'force'");
  }
}

}  // namespace
}  // namespace hic
