#pragma once
// Real polynomials in the Laplace variable s, the building block of impedances.
//
// Coefficients are stored ascending: c[k] multiplies s^k. Two tolerances keep round-off from
// inventing structure:
//  - kCancellationTolerance: a coefficient produced by +, - or * whose magnitude is at most
//    this fraction of the sum of the magnitudes of the terms that formed it is a cancellation
//    and is stored as an exact 0 (so (s + 0.1*3) - (s + 0.3) is exactly zero).
//  - kZeroTolerance: when deciding degree(), lowest_order(), roots() and the class of an
//    impedance, a coefficient with |c_k| <= kZeroTolerance * max_j |c_j| counts as zero
//    (a 1e-17 leading coefficient from another tool does not raise the degree). The stored
//    coefficients are not changed; trimmed() drops them explicitly.
// The zero polynomial has degree -1 and lowest_order -1.
#include <complex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hic {

class Polynomial {
 public:
  // Relative tolerance for negligible coefficients: 1e-13 leaves 13 decades of dynamic range
  // between coefficients (e.g. (s + 1000)^4 spans 1e12) and is ~500 times double round-off.
  static constexpr double kZeroTolerance = 1e-13;
  // A sum whose magnitude is below 64 ulp of its terms is a cancellation, stored as 0.
  static constexpr double kCancellationTolerance = 64 * 2.220446049250313e-16;

  Polynomial() = default;  // the zero polynomial
  explicit Polynomial(std::vector<double> ascending);
  // Highest power first, as MATLAB and python-control write it: {1, 3, 2} is s^2 + 3 s + 2.
  static Polynomial from_descending(std::vector<double> descending);
  static Polynomial constant(double c);
  static Polynomial s();
  // gain * prod (s - r_i). Complex roots must come in conjugate pairs (checked to a relative
  // 1e-9 on the imaginary parts of the product); throws std::invalid_argument otherwise.
  static Polynomial from_roots(const std::vector<std::complex<double>>& roots, double gain = 1.0);

  // Highest k with a non-negligible c_k (kZeroTolerance), -1 for the zero polynomial.
  int degree() const;
  // Lowest k with a non-negligible c_k, -1 for the zero polynomial.
  int lowest_order() const;
  // c_k as stored, 0 for k outside the stored range.
  double coeff(int k) const;
  const std::vector<double>& coefficients() const { return c_; }
  // True when every stored coefficient is exactly 0.
  bool is_zero() const { return c_.empty(); }
  double max_abs_coefficient() const;
  // c_degree() (0 for the zero polynomial).
  double leading_coefficient() const;
  // True when |c_k| is negligible in the sense of kZeroTolerance.
  bool is_negligible(int k) const;

  double operator()(double x) const;
  std::complex<double> operator()(std::complex<double> x) const;

  Polynomial operator-() const;
  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  Polynomial& operator*=(const Polynomial& other);
  Polynomial& operator*=(double factor);

  Polynomial pow(int n) const;  // n >= 0; throws std::invalid_argument for n < 0
  Polynomial derivative() const;
  // Negligible coefficients (|c_k| <= tol * max|c|) set to exactly 0, top zeros removed.
  Polynomial trimmed(double tol = kZeroTolerance) const;
  // Polynomial divided by s^k (k <= lowest stored non-zero index): drops the k lowest entries.
  Polynomial shifted_down(int k) const;

  // Roots with multiplicity: zero roots (negligible lowest coefficients) exactly 0, the rest
  // as eigenvalues of the companion matrix of the frequency-scaled polynomial. Negligible
  // leading coefficients are ignored. Empty for constants and the zero polynomial.
  std::vector<std::complex<double>> roots() const;

  // "2*s^2 + 3*s + 1"; negligible terms are omitted; numbers printed with `digits`
  // significant digits.
  std::string to_string(std::string_view var = "s", int digits = 6) const;

 private:
  void strip_top_zeros();
  std::vector<double> c_;  // ascending; no exact zeros at the top
};

Polynomial operator+(Polynomial a, const Polynomial& b);
Polynomial operator-(Polynomial a, const Polynomial& b);
Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator+(Polynomial a, double b);
Polynomial operator+(double a, Polynomial b);
Polynomial operator-(Polynomial a, double b);
Polynomial operator-(double a, const Polynomial& b);
Polynomial operator*(Polynomial a, double b);
Polynomial operator*(double a, Polynomial b);

struct PolynomialDivision {
  Polynomial quotient;
  Polynomial remainder;  // degree < degree(divisor)
};
// a = quotient * b + remainder. The divisor's degree and leading coefficient are taken with
// kZeroTolerance. Throws std::invalid_argument when b is the zero polynomial.
PolynomialDivision divmod(const Polynomial& a, const Polynomial& b);

// Significant-digit formatting shared by the algebra's to_string functions ("-0.333", "1e+06").
std::string format_number(double value, int digits = 6);

}  // namespace hic
