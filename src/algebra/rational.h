#pragma once
// Rational functions num(s)/den(s): impedances Z(s) = F(s)/v(s) and transfer functions.
//
// Arithmetic is exact polynomial arithmetic on the coefficients (up to the cancellation
// rule of Polynomial); common factors are removed only by reduced().
#include <complex>
#include <string>

#include "algebra/polynomial.h"

namespace hic {

// The limit of a rational function at s -> 0+ or s -> +inf along the real axis.
struct Limit {
  enum Kind { Finite, Infinite };
  Kind kind = Finite;
  double value = 0.0;  // Finite: the limit; Infinite: +1 or -1, the sign of the divergence
  bool is_finite() const { return kind == Finite; }
};

class Rational {
 public:
  // Relative distance within which a root of num and a root of den are one common factor
  // in reduced(): |z - p| <= kCancelTolerance * max(|z|, |p|). A pole and a zero this close
  // are indistinguishable in any frequency response.
  static constexpr double kCancelTolerance = 1e-6;

  Rational();  // 0/1
  // Throws InputError("denominator is identically zero") when den is the zero polynomial.
  Rational(Polynomial num, Polynomial den);
  explicit Rational(Polynomial num);
  static Rational constant(double c);
  static Rational s();

  const Polynomial& num() const { return num_; }
  const Polynomial& den() const { return den_; }
  bool is_zero() const { return num_.is_zero(); }

  Rational operator-() const;
  Rational& operator+=(const Rational& other);
  Rational& operator-=(const Rational& other);
  Rational& operator*=(const Rational& other);
  Rational& operator/=(const Rational& other);  // throws InputError when other is zero

  // Z^n; a negative n is the reciprocal power (throws InputError when Z is zero).
  Rational pow(int n) const;
  Rational reciprocal() const;  // throws InputError when Z is zero

  std::complex<double> operator()(std::complex<double> s) const;

  // deg den - deg num (degrees with Polynomial::kZeroTolerance). The zero function counts as
  // strictly proper: deg den + 1.
  int relative_degree() const;
  bool is_proper() const { return relative_degree() >= 0; }
  bool is_strictly_proper() const { return relative_degree() > 0; }

  // Common factors cancelled and den made monic. Method: negligible coefficients trimmed
  // (Polynomial::kZeroTolerance); the common power s^k removed exactly (k = min of the lowest
  // orders); the other roots of num and of den grouped into clusters (roots within 1e-3
  // relative of each other are one multiple root, placed at the cluster mean, which is
  // accurate where the single roots of a multiple root are not); clusters of num and den
  // paired nearest first within kCancelTolerance; each side divided by (s - its center)^m,
  // m the smaller multiplicity (deflation; the round-off remainder is dropped). Unpaired
  // factors keep their original coefficients. Close but distinct roots of one side
  // (within 1e-3) that meet only one matching root on the other side are not cancelled:
  // reduced() may leave a common factor, never invent one beyond kCancelTolerance.
  Rational reduced() const;

  // From the lowest-order non-negligible coefficients: num ~ a s^i, den ~ b s^j as s -> 0,
  // so Z ~ (a/b) s^(i-j). Common factors need not be cancelled first.
  Limit limit_at_zero() const;
  // From the leading coefficients: Z ~ (a/b) s^(deg num - deg den) as s -> inf.
  Limit limit_at_infinity() const;

  // "(s + 2)/(s^2 + 3*s + 1)"; a denominator of exactly 1 is omitted.
  std::string to_string(int digits = 6) const;

 private:
  Polynomial num_;
  Polynomial den_;
};

Rational operator+(Rational a, const Rational& b);
Rational operator-(Rational a, const Rational& b);
Rational operator*(Rational a, const Rational& b);
Rational operator/(Rational a, const Rational& b);
Rational operator+(Rational a, double b);
Rational operator+(double a, Rational b);
Rational operator-(Rational a, double b);
Rational operator-(double a, const Rational& b);
Rational operator*(Rational a, double b);
Rational operator*(double a, Rational b);
Rational operator/(Rational a, double b);
Rational operator/(double a, const Rational& b);

}  // namespace hic
