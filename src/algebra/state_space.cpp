#include "algebra/state_space.h"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/error.h"

namespace hic {

namespace {

void require_positive_period(double T) {
  if (!(T > 0.0) || !std::isfinite(T)) {
    throw InputError("sample period T = " + format_number(T) + " s must be positive and finite");
  }
}

}  // namespace

StateSpace to_state_space(const Rational& proper) {
  const Rational z = proper.reduced();  // den monic
  if (!z.is_proper()) {
    throw InputError(z.to_string() +
                     " is improper; a state-space realisation needs a proper "
                     "transfer function");
  }
  const int n = z.den().degree();
  const double d = z.num().coeff(n);
  // num - D den has degree < n: its coefficients are C.
  const Polynomial rest = z.num() - d * z.den();
  StateSpace ss{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, d)};
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1.0;
  for (int k = 0; k < n; ++k) {
    ss.A(n - 1, k) = -z.den().coeff(k);
    ss.C(0, k) = rest.coeff(k);
  }
  if (n > 0) ss.B(n - 1, 0) = 1.0;
  return ss;
}

StateSpace discretize_zoh(const StateSpace& continuous, double T) {
  require_positive_period(T);
  const int n = continuous.order();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = continuous.A * T;
  augmented.topRightCorner(n, 1) = continuous.B * T;
  const Eigen::MatrixXd e = augmented.exp();
  return {e.topLeftCorner(n, n), e.topRightCorner(n, 1), continuous.C, continuous.D};
}

StateSpace discretize_tustin(const StateSpace& continuous, double T,
                             std::optional<double> prewarp_rad_s) {
  require_positive_period(T);
  // With prewarping, the bilinear map with period T' = 2 tan(w T/2)/w has k = 2/T'.
  double period = T;
  if (prewarp_rad_s) {
    const double w = *prewarp_rad_s;
    if (!(w > 0.0) || !(w * T < std::numbers::pi)) {
      throw InputError("prewarp frequency " + format_number(w) +
                       " rad/s must lie in (0, pi/T) = (0, " + format_number(std::numbers::pi / T) +
                       ")");
    }
    period = 2.0 * std::tan(w * T / 2.0) / w;
  }
  const int n = continuous.order();
  // I - A T'/2 (scipy.signal.cont2discrete 'bilinear' convention for B, C, D).
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(identity - continuous.A * (period / 2.0));
  StateSpace out;
  out.A = lu.solve(identity + continuous.A * (period / 2.0));
  out.B = lu.solve(continuous.B * period);
  out.C = (identity - continuous.A * (period / 2.0))
              .transpose()
              .partialPivLu()
              .solve(continuous.C.transpose())
              .transpose();
  out.D = continuous.D + 0.5 * continuous.C * out.B;
  return out;
}

std::complex<double> frequency_response(const StateSpace& system, std::complex<double> s) {
  const int n = system.order();
  if (n == 0) return system.D(0, 0);
  const Eigen::MatrixXcd resolvent =
      s * Eigen::MatrixXcd::Identity(n, n) - system.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = resolvent.partialPivLu().solve(system.B.cast<std::complex<double>>());
  return (system.C.cast<std::complex<double>>() * x)(0, 0) + system.D(0, 0);
}

}  // namespace hic
