#include "algebra/rational.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/error.h"
#include "function_match.h"

namespace hic {
namespace {

using test::same_function;
using P = Polynomial;

// Coefficients after cancellation by deflation: a few ulp of the O(1) inputs.
constexpr double kCoefficientTol = 1e-10;

Rational ratio(std::vector<double> num_ascending, std::vector<double> den_ascending) {
  return Rational(P(std::move(num_ascending)), P(std::move(den_ascending)));
}

void expect_coefficients(const Polynomial& p, const std::vector<double>& expected) {
  ASSERT_EQ(p.degree(), static_cast<int>(expected.size()) - 1) << p.to_string();
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(p.coeff(static_cast<int>(k)), expected[k], kCoefficientTol) << p.to_string();
  }
}

TEST(Rational, ZeroDenominatorThrows) {
  try {
    Rational(P({1.0}), P());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "denominator is identically zero");
  }
  EXPECT_THROW(Rational::s() / Rational(), InputError);
  EXPECT_THROW(Rational::s() / 0.0, InputError);
}

TEST(Rational, ArithmeticMatchesPointwise) {
  const Rational a = ratio({1.0, 2.0}, {3.0, 1.0, 1.0});  // (2 s + 1)/(s^2 + s + 3)
  const Rational b = ratio({0.0, 1.0}, {2.0, 1.0});       // s/(s + 2)
  for (const auto& s : test::kSamplePoints) {
    const auto va = a(s), vb = b(s);
    EXPECT_NEAR(std::abs((a + b)(s) - (va + vb)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs((a - b)(s) - (va - vb)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs((a * b)(s)-va * vb), 0.0, 1e-12);
    EXPECT_NEAR(std::abs((a / b)(s)-va / vb), 0.0, 1e-12 * std::abs(va / vb));
    EXPECT_NEAR(std::abs((2.0 + a * 3.0 - 1.0 / b)(s) - (2.0 + 3.0 * va - 1.0 / vb)), 0.0, 1e-11);
    EXPECT_NEAR(std::abs(a.pow(-2)(s) - 1.0 / (va * va)), 0.0, 1e-11 * std::abs(1.0 / (va * va)));
  }
  EXPECT_TRUE(same_function(a.pow(0), Rational::constant(1.0)));
  EXPECT_THROW(Rational().pow(-1), InputError);
}

TEST(Rational, ProperAndRelativeDegree) {
  EXPECT_EQ(ratio({1.0}, {0.0, 1.0}).relative_degree(), 1);
  EXPECT_TRUE(ratio({1.0}, {0.0, 1.0}).is_strictly_proper());
  EXPECT_TRUE(ratio({1.0, 1.0}, {2.0, 1.0}).is_proper());
  EXPECT_FALSE(ratio({1.0, 1.0}, {2.0, 1.0}).is_strictly_proper());
  EXPECT_FALSE(ratio({0.0, 0.0, 1.0}, {1.0, 1.0}).is_proper());
  EXPECT_TRUE(Rational().is_strictly_proper());  // Z = 0
}

TEST(Rational, ReducedCancelsCommonFactor) {
  // (s+1)(s+2)/((s+1)(s+3)) -> (s+2)/(s+3)
  const Rational z = ratio({2.0, 3.0, 1.0}, {3.0, 4.0, 1.0}).reduced();
  expect_coefficients(z.num(), {2.0, 1.0});
  expect_coefficients(z.den(), {3.0, 1.0});
}

TEST(Rational, ReducedCancelsNearCommonFactor) {
  // A pole 1e-9 from the zero at -1 (relative distance 1e-9 < kCancelTolerance) cancels.
  const Polynomial den = P({1.0 + 1e-9, 1.0}) * P({3.0, 1.0});
  const Rational z = Rational(P({2.0, 3.0, 1.0}), den).reduced();
  EXPECT_EQ(z.num().degree(), 1);
  EXPECT_EQ(z.den().degree(), 1);
  EXPECT_TRUE(same_function(z, ratio({2.0, 1.0}, {3.0, 1.0}), 1e-8));
  // 1e-2 apart is a genuine pole-zero pair and stays.
  const Rational kept = ratio({1.0, 1.0}, {1.01, 1.0}).reduced();
  EXPECT_EQ(kept.num().degree(), 1);
  EXPECT_EQ(kept.den().degree(), 1);
}

TEST(Rational, ReducedCancelsComplexPairsAndRepeatedRoots) {
  const P quadratic({5.0, 2.0, 1.0});  // roots -1 +- 2j
  const Rational z = Rational(quadratic * P({4.0, 1.0}), quadratic * P({7.0, 1.0})).reduced();
  expect_coefficients(z.num(), {4.0, 1.0});
  expect_coefficients(z.den(), {7.0, 1.0});
  // (s+1)^3/(s+1)^2 = s + 1: the double root comes out of the eigen solver as -1 +- ~1e-8j.
  const Rational w = Rational(P({1.0, 1.0}).pow(3), P({1.0, 1.0}).pow(2)).reduced();
  EXPECT_EQ(w.num().degree(), 1);
  EXPECT_EQ(w.den().degree(), 0);
  EXPECT_TRUE(same_function(w, ratio({1.0, 1.0}, {1.0}), 1e-6));
}

TEST(Rational, ReducedRandomCommonFactors) {
  // Seeded property test: num = g a, den = g b with g, a, b built from well-separated random
  // roots (a real root or a conjugate pair each); reduced() removes exactly deg g.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> part(0.5, 5.0);
  std::uniform_int_distribution<int> coin(0, 1);
  std::vector<std::complex<double>> used;
  const auto fresh_factor = [&](std::vector<std::complex<double>>& roots) {
    for (;;) {
      const std::complex<double> r(-part(rng), coin(rng) ? part(rng) : 0.0);
      const bool near = std::any_of(used.begin(), used.end(), [&](auto u) {
        return std::abs(u - r) < 0.2 || std::abs(std::conj(u) - r) < 0.2;
      });
      if (near) continue;
      used.push_back(r);
      roots.push_back(r);
      if (r.imag() != 0.0) roots.push_back(std::conj(r));
      return;
    }
  };
  for (int trial = 0; trial < 50; ++trial) {
    used.clear();
    std::vector<std::complex<double>> g, a, b;
    for (int i = 0; i < 2; ++i) fresh_factor(g);
    fresh_factor(a);
    fresh_factor(b);
    fresh_factor(b);
    const Rational full(P::from_roots(g) * P::from_roots(a, 3.0),
                        P::from_roots(g) * P::from_roots(b));
    const Rational z = full.reduced();
    EXPECT_EQ(z.num().degree(), static_cast<int>(a.size())) << "trial " << trial;
    EXPECT_EQ(z.den().degree(), static_cast<int>(b.size())) << "trial " << trial;
    EXPECT_TRUE(same_function(z, full, 1e-9)) << "trial " << trial;
  }
}

TEST(Rational, ReducedRemovesCommonPowerOfSAndNormalises) {
  // s(s+1)/(s(s+2)) -> (s+1)/(s+2), Z(0) = 1/2
  const Rational z = ratio({0.0, 1.0, 1.0}, {0.0, 2.0, 1.0}).reduced();
  EXPECT_EQ(z.num().coefficients(), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(z.den().coefficients(), (std::vector<double>{2.0, 1.0}));
  // (2 s + 2)/(4 s + 8): monic denominator -> (0.5 s + 0.5)/(s + 2)
  const Rational m = ratio({2.0, 2.0}, {8.0, 4.0}).reduced();
  expect_coefficients(m.num(), {0.5, 0.5});
  expect_coefficients(m.den(), {2.0, 1.0});
  EXPECT_TRUE(Rational(P(), P({1.0, 1.0})).reduced().den().coefficients() ==
              std::vector<double>{1.0});
}

TEST(Rational, LimitAtZeroFromLowestOrders) {
  // s(s+1)/(s(s+2)) unreduced: lowest orders 1 and 1, ratio 1/2.
  Limit l = ratio({0.0, 1.0, 1.0}, {0.0, 2.0, 1.0}).limit_at_zero();
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_DOUBLE_EQ(l.value, 0.5);
  l = ratio({0.0, 0.0, 1.0}, {0.0, 1.0}).limit_at_zero();  // s^2/s
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_EQ(l.value, 0.0);
  l = ratio({1.0}, {0.0, 1.0}).limit_at_zero();  // 1/s diverges to +inf as s -> 0+
  EXPECT_EQ(l.kind, Limit::Infinite);
  EXPECT_EQ(l.value, 1.0);
  l = ratio({-3.0}, {0.0, 1.0}).limit_at_zero();
  EXPECT_EQ(l.kind, Limit::Infinite);
  EXPECT_EQ(l.value, -1.0);
  l = Rational().limit_at_zero();  // free space Z = 0
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_EQ(l.value, 0.0);
}

TEST(Rational, LimitOfTwoInfiniteImpedancesIsFinite) {
  // Zm = M s + B + K/s, Ze = Be + Ke/s: both infinite at 0, yet
  // -Ze/(Zm + Ze) = -(Be s + Ke)/(M s^2 + (B + Be) s + K + Ke) -> -Ke/(K + Ke) = -300/400.
  const double M = 1.0, B = 20.0, K = 100.0, Be = 5.0, Ke = 300.0;
  const Rational Zm = Rational::s() * M + B + K / Rational::s();
  const Rational Ze = Be + Ke / Rational::s();
  const Limit l = (-Ze / (Zm + Ze)).limit_at_zero();
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_DOUBLE_EQ(l.value, -0.75);
}

TEST(Rational, LimitAtInfinity) {
  Limit l = ratio({1.0, 0.0, 2.0}, {0.0, 0.0, 1.0}).limit_at_infinity();  // (2 s^2 + 1)/s^2
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_DOUBLE_EQ(l.value, 2.0);
  l = ratio({0.0, 0.0, -1.0}, {1.0, 1.0}).limit_at_infinity();  // -s^2/(s + 1)
  EXPECT_EQ(l.kind, Limit::Infinite);
  EXPECT_EQ(l.value, -1.0);
  l = ratio({1.0}, {0.0, 1.0}).limit_at_infinity();
  EXPECT_EQ(l.kind, Limit::Finite);
  EXPECT_EQ(l.value, 0.0);
}

TEST(Rational, ToString) {
  EXPECT_EQ(ratio({2.0, 1.0}, {3.0, 1.0}).to_string(), "(s + 2)/(s + 3)");
  EXPECT_EQ(ratio({5.0}, {2.0, 1.0}).to_string(), "5/(s + 2)");
  EXPECT_EQ(ratio({1.0, 0.0, 1.0}, {1.0}).to_string(), "s^2 + 1");
  EXPECT_EQ(ratio({1.0, 1.0}, {0.0, 1.0}).to_string(), "(s + 1)/s");
}

}  // namespace
}  // namespace hic
