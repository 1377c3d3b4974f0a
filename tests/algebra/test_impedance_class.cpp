#include "algebra/impedance_class.h"

#include <gtest/gtest.h>

namespace hic {
namespace {

const Rational s = Rational::s();
// Fig. 2 environments with m = 2 kg, k = 100 N/m, b = 5 N s/m.
constexpr double m = 2.0, k = 100.0, b = 5.0;

TEST(ImpedanceClass, Figure2Environments) {
  // (a) mass on a spring, m k s/(m s + k): Z(0) = 0.
  EXPECT_EQ(classify(m * k * s / (m * s + k)), ImpedanceClass::Inertial);
  // (b) compliant mass sliding on a viscous surface, b + m k s/(m s + k): Z(0) = b.
  EXPECT_EQ(classify(b + m * k * s / (m * s + k)), ImpedanceClass::Resistive);
  // (c) damped compliant surface, m s + b + k/s: Z(0) = inf.
  EXPECT_EQ(classify(m * s + b + k / s), ImpedanceClass::Capacitive);
}

TEST(ImpedanceClass, ElementaryImpedances) {
  EXPECT_EQ(classify(Rational()), ImpedanceClass::Inertial);  // free space
  EXPECT_EQ(classify(m * s), ImpedanceClass::Inertial);
  EXPECT_EQ(classify(Rational::constant(b)), ImpedanceClass::Resistive);
  EXPECT_EQ(classify(Rational::constant(-b)), ImpedanceClass::Resistive);  // |Z(0)| = b
  EXPECT_EQ(classify(k / s), ImpedanceClass::Capacitive);
  EXPECT_EQ(classify(k / (s * s)), ImpedanceClass::Capacitive);
}

TEST(ImpedanceClass, CommonFactorsAndRoundOff) {
  // s(s+1)/(s(s+2)) unreduced is resistive with Z(0) = 1/2.
  EXPECT_EQ(classify(Rational(Polynomial({0, 1, 1}), Polynomial({0, 2, 1}))),
            ImpedanceClass::Resistive);
  // A 1e-18 constant in s + 1e-18 is round-off (kZeroTolerance): still inertial.
  EXPECT_EQ(classify(Rational(Polynomial({1e-18, 1.0}))), ImpedanceClass::Inertial);
  // The free-space spring-loaded tool of the peg task, m Ke s/(m s^2 + Ke): inertial.
  EXPECT_EQ(classify(m * 1e4 * s / (m * s * s + 1e4)), ImpedanceClass::Inertial);
}

TEST(ImpedanceClass, Names) {
  EXPECT_EQ(to_string(ImpedanceClass::Inertial), "inertial");
  EXPECT_EQ(to_string(ImpedanceClass::Resistive), "resistive");
  EXPECT_EQ(to_string(ImpedanceClass::Capacitive), "capacitive");
}

}  // namespace
}  // namespace hic
