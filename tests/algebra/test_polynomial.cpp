#include "algebra/polynomial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace hic {
namespace {

using C = std::complex<double>;

// Products and sums of O(1) coefficients: a few ulp of error.
constexpr double kArithmeticTol = 1e-12;
// Simple, well-separated roots from the companion matrix plus Newton polish.
constexpr double kSimpleRootTol = 1e-12;

std::vector<C> sorted(std::vector<C> roots) {
  std::sort(roots.begin(), roots.end(), [](C a, C b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return roots;
}

Polynomial random_polynomial(std::mt19937& rng, int degree) {
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  std::vector<double> c(degree + 1);
  for (double& x : c) x = coefficient(rng);
  c.back() = 1.5;  // keep the degree
  return Polynomial(c);
}

TEST(Polynomial, AscendingAndDescendingAgree) {
  const Polynomial a({1.0, 3.0, 2.0});
  const Polynomial d = Polynomial::from_descending({2.0, 3.0, 1.0});
  EXPECT_EQ(a.coefficients(), d.coefficients());
  EXPECT_EQ(a.degree(), 2);
  EXPECT_EQ(a.coeff(2), 2.0);
  EXPECT_EQ(a.coeff(5), 0.0);
  EXPECT_EQ(a.coeff(-1), 0.0);
}

TEST(Polynomial, ZeroPolynomial) {
  const Polynomial zero;
  EXPECT_TRUE(zero.is_zero());
  EXPECT_EQ(zero.degree(), -1);
  EXPECT_EQ(zero.lowest_order(), -1);
  EXPECT_TRUE(Polynomial({0.0, 0.0}).is_zero());
  EXPECT_EQ(Polynomial::constant(0.0).degree(), -1);
  EXPECT_EQ(Polynomial::constant(4.0).degree(), 0);
  EXPECT_TRUE(zero.roots().empty());
}

TEST(Polynomial, EvaluationMatchesClosedForm) {
  const Polynomial p({1.0, 3.0, 2.0});  // 2 s^2 + 3 s + 1 = (2 s + 1)(s + 1)
  EXPECT_DOUBLE_EQ(p(2.0), 15.0);
  EXPECT_DOUBLE_EQ(p(-1.0), 0.0);
  const C j(0.0, 1.0);
  EXPECT_NEAR(std::abs(p(j) - C(-1.0, 3.0)), 0.0, kArithmeticTol);
  const C z(0.4, -1.3);
  EXPECT_NEAR(std::abs(p(z) - (2.0 * z + 1.0) * (z + 1.0)), 0.0, kArithmeticTol);
}

TEST(Polynomial, ArithmeticIdentitiesAtPoints) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Polynomial a = random_polynomial(rng, 3), b = random_polynomial(rng, 2);
    for (const C z : {C(0.3, 0.2), C(-1.1, 0.9), C(2.0, 0.0)}) {
      EXPECT_NEAR(std::abs((a + b)(z) - (a(z) + b(z))), 0.0, kArithmeticTol);
      EXPECT_NEAR(std::abs((a - b)(z) - (a(z) - b(z))), 0.0, kArithmeticTol);
      EXPECT_NEAR(std::abs((a * b)(z)-a(z) * b(z)), 0.0, 10 * kArithmeticTol);
      EXPECT_NEAR(std::abs((-a)(z) + a(z)), 0.0, kArithmeticTol);
      EXPECT_NEAR(std::abs((2.5 * a - 1.0)(z) - (2.5 * a(z) - 1.0)), 0.0, kArithmeticTol);
      EXPECT_NEAR(std::abs(a.pow(3)(z) - a(z) * a(z) * a(z)), 0.0, 100 * kArithmeticTol);
    }
    EXPECT_EQ((a * b).degree(), 5);
  }
  EXPECT_EQ(Polynomial::s().pow(0).coefficients(), std::vector<double>{1.0});
}

TEST(Polynomial, CancellationIsExactZero) {
  // 0.1*3 = 0.30000000000000004 != 0.3: the difference is round-off and must vanish.
  const Polynomial a = Polynomial::s() + 0.1 * 3.0;
  const Polynomial b = Polynomial::s() + 0.3;
  EXPECT_TRUE((a - b).is_zero());
  EXPECT_EQ((a - Polynomial::s()).degree(), 0);
}

TEST(Polynomial, DivmodIdentity) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Polynomial a = random_polynomial(rng, 5), b = random_polynomial(rng, 2);
    const auto [q, r] = divmod(a, b);
    EXPECT_EQ(q.degree(), 3);
    EXPECT_LT(r.degree(), 2);
    const Polynomial back = q * b + r;
    for (int k = 0; k <= 5; ++k) EXPECT_NEAR(back.coeff(k), a.coeff(k), kArithmeticTol);
  }
  // (s^2 + 3 s + 2) / (s + 1) = s + 2 exactly.
  const auto [q, r] = divmod(Polynomial({2.0, 3.0, 1.0}), Polynomial({1.0, 1.0}));
  EXPECT_EQ(q.coefficients(), (std::vector<double>{2.0, 1.0}));
  EXPECT_TRUE(r.is_zero());
  EXPECT_THROW(divmod(q, Polynomial()), std::invalid_argument);
}

TEST(Polynomial, Derivative) {
  const Polynomial p({5.0, 1.0, -2.0, 4.0});  // 4 s^3 - 2 s^2 + s + 5
  EXPECT_EQ(p.derivative().coefficients(), (std::vector<double>{1.0, -4.0, 12.0}));
  EXPECT_TRUE(Polynomial::constant(3.0).derivative().is_zero());
}

TEST(Polynomial, RootsFromRootsRoundTrip) {
  const std::vector<C> roots{{-1.0, 0.0}, {-2.0, 0.0}, {-3.0, 4.0}, {-3.0, -4.0}, {0.5, 0.0}};
  const Polynomial p = Polynomial::from_roots(roots, 2.0);
  EXPECT_EQ(p.degree(), 5);
  EXPECT_DOUBLE_EQ(p.leading_coefficient(), 2.0);
  const auto expected = sorted(roots);
  const auto found = sorted(p.roots());
  ASSERT_EQ(found.size(), expected.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_NEAR(std::abs(found[i] - expected[i]), 0.0, kSimpleRootTol * 5.0) << i;
  }
  // Conjugate pairs give real coefficients: (s + 3)^2 + 16 = s^2 + 6 s + 25.
  const Polynomial q = Polynomial::from_roots({{-3.0, 4.0}, {-3.0, -4.0}});
  EXPECT_NEAR(q.coeff(0), 25.0, kArithmeticTol);
  EXPECT_NEAR(q.coeff(1), 6.0, kArithmeticTol);
  EXPECT_THROW(Polynomial::from_roots({{1.0, 1.0}}), std::invalid_argument);
}

TEST(Polynomial, ZeroRootsAreExact) {
  // s^2 (s + 1) = s^3 + s^2
  const auto roots = sorted(Polynomial({0.0, 0.0, 1.0, 1.0}).roots());
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_EQ(roots[0], C(-1.0, 0.0));
  EXPECT_EQ(roots[1], C(0.0, 0.0));
  EXPECT_EQ(roots[2], C(0.0, 0.0));
}

TEST(Polynomial, NegligibleCoefficientsIgnored) {
  // 1e-17 s^2 + s + 1: the s^2 term is 1e-17 of the largest coefficient, below kZeroTolerance.
  const Polynomial p({1.0, 1.0, 1e-17});
  EXPECT_EQ(p.degree(), 1);
  EXPECT_TRUE(p.is_negligible(2));
  ASSERT_EQ(p.roots().size(), 1u);
  EXPECT_NEAR(p.roots()[0].real(), -1.0, kSimpleRootTol);
  EXPECT_EQ(p.trimmed().coefficients(), (std::vector<double>{1.0, 1.0}));
  // A round-off constant term does not hide the factor s.
  const Polynomial q({1e-20, 2.0, 1.0});
  EXPECT_EQ(q.lowest_order(), 1);
  EXPECT_EQ(q.to_string(), "s^2 + 2*s");
  // A small but genuine coefficient (1e-6 of the largest) counts.
  EXPECT_EQ(Polynomial({1.0, 1.0, 1e-6}).degree(), 2);
}

TEST(Polynomial, WideCoefficientRange) {
  // (s + 1000)^4 spans 1e12 between coefficients and keeps its degree; the quadruple root is
  // ill-conditioned (error ~ eps^(1/4) relative) but the rebuilt polynomial is close.
  const Polynomial p = Polynomial({1000.0, 1.0}).pow(4);
  EXPECT_EQ(p.degree(), 4);
  const Polynomial back = Polynomial::from_roots(p.roots());
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(back.coeff(k) / p.coeff(k), 1.0, 1e-8) << k;
}

TEST(Polynomial, ToString) {
  EXPECT_EQ(Polynomial({1.0, 3.0, 2.0}).to_string(), "2*s^2 + 3*s + 1");
  EXPECT_EQ(Polynomial({-1.0, -3.0, 1.0}).to_string(), "s^2 - 3*s - 1");
  EXPECT_EQ(Polynomial({0.0, -1.0}).to_string(), "-s");
  EXPECT_EQ(Polynomial({-2.5}).to_string(), "-2.5");
  EXPECT_EQ(Polynomial().to_string(), "0");
  EXPECT_EQ(Polynomial({0.0, 0.0, 4.0}).to_string("z"), "4*z^2");
}

}  // namespace
}  // namespace hic
