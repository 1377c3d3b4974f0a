#include "algebra/realization.h"

namespace hic {

SplitResult split_inertia(const Rational& Zm) {
  const Rational z = Zm.reduced();
  const int relative_degree = z.relative_degree();
  if (relative_degree >= 0) {
    return {std::nullopt, "Zm has no inertia term M*s; the outer loop (eq. 16) needs M > 0"};
  }
  if (relative_degree < -1) {
    return {std::nullopt, "Zm = " + z.to_string() + " is improper by " +
                              std::to_string(-relative_degree) +
                              " powers of s; Zrem would need differentiators (eq. 16)"};
  }
  // num = q den + r with q = M s + q0 (eq. 16: Zm = M s + Zrem, Zrem = q0 + r/den).
  const PolynomialDivision division = divmod(z.num(), z.den());
  const double M = division.quotient.coeff(1);
  if (!(M > 0.0)) {
    return {std::nullopt, "inertia M = " + format_number(M) + " must be positive"};
  }
  const Polynomial q0 = Polynomial::constant(division.quotient.coeff(0));
  const Rational Zrem = Rational(q0 * z.den() + division.remainder, z.den()).reduced();
  return {ImpedanceSplit{M, Zrem}, ""};
}

}  // namespace hic
