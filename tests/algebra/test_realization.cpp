#include "algebra/realization.h"

#include <gtest/gtest.h>

#include "function_match.h"

namespace hic {
namespace {

using test::same_function;
const Rational s = Rational::s();
// M from polynomial division of O(1..100) coefficients.
constexpr double kInertiaTol = 1e-12;

TEST(Realization, HoganImpedance) {
  // Zm = M s + B + K/s (eq. 18): M = 2, Zrem = B + K/s.
  const SplitResult r = split_inertia(2.0 * s + 30.0 + 400.0 / s);
  ASSERT_TRUE(r.split) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_NEAR(r.split->M, 2.0, kInertiaTol);
  EXPECT_TRUE(same_function(r.split->Zrem, 30.0 + 400.0 / s));
  EXPECT_TRUE(r.split->Zrem.is_proper());
}

TEST(Realization, NotchImpedanceOfEquation11) {
  // Zm = M s + B (s + w)^2/(s^2 + w^2): Zrem = B (s + w)^2/(s^2 + w^2).
  const double M = 1.5, B = 40.0, w = 60.0;
  const Rational zrem = B * (s + w).pow(2) / (s * s + w * w);
  const SplitResult r = split_inertia(M * s + zrem);
  ASSERT_TRUE(r.split) << r.reason;
  EXPECT_NEAR(r.split->M, M, kInertiaTol * 100);
  EXPECT_TRUE(same_function(r.split->Zrem, zrem, 1e-10));
}

TEST(Realization, ImproperByOneGeneralFunction) {
  // (3 s^2 + 2 s + 7)/(s + 4) = 3 s - 10 + 47/(s + 4).
  const Rational zm = (3.0 * s * s + 2.0 * s + 7.0) / (s + 4.0);
  const SplitResult r = split_inertia(zm);
  ASSERT_TRUE(r.split) << r.reason;
  EXPECT_NEAR(r.split->M, 3.0, kInertiaTol);
  EXPECT_TRUE(same_function(r.split->Zrem, -10.0 + 47.0 / (s + 4.0)));
  EXPECT_TRUE(same_function(r.split->Zrem, zm - 3.0 * s));
}

TEST(Realization, CommonFactorsCancelFirst) {
  // s^2 (s + 1)/(s (s + 1)) = s: M = 1, Zrem = 0.
  const SplitResult r = split_inertia(s * s * (s + 1.0) / (s * (s + 1.0)));
  ASSERT_TRUE(r.split) << r.reason;
  EXPECT_NEAR(r.split->M, 1.0, 1e-9);
  EXPECT_TRUE(r.split->Zrem.is_zero() ||
              std::abs(r.split->Zrem(std::complex<double>(1.0, 1.0))) < 1e-9);
}

TEST(Realization, RefusesProperZm) {
  const SplitResult r = split_inertia(30.0 + 400.0 / s);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(r.reason, "Zm has no inertia term M*s; the outer loop (eq. 16) needs M > 0");
}

TEST(Realization, RefusesNegativeInertia) {
  const SplitResult r = split_inertia(-1.0 * s + 5.0);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(r.reason, "inertia M = -1 must be positive");
}

TEST(Realization, RefusesDoublyImproper) {
  // Relative degree -2 and -3: Zrem = Zm - M s would still be improper.
  SplitResult r = split_inertia(s * s + s);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(r.reason,
            "Zm = s^2 + s is improper by 2 powers of s; Zrem would need differentiators (eq. 16)");
  r = split_inertia((s * s * s + s) / (s + 2.0));
  EXPECT_FALSE(r.split);
  EXPECT_EQ(r.reason,
            "Zm = (s^3 + s)/(s + 2) is improper by 2 powers of s; Zrem would need "
            "differentiators (eq. 16)");
  r = split_inertia(s * s * s + s);
  EXPECT_EQ(r.reason,
            "Zm = s^3 + s is improper by 3 powers of s; Zrem would need differentiators (eq. 16)");
}

}  // namespace
}  // namespace hic
