#include "algebra/polynomial.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hic {

namespace {

// The sum of terms whose magnitudes add up to `scale` is round-off when it is this small.
double cancelled(double sum, double scale) {
  return std::abs(sum) <= Polynomial::kCancellationTolerance * scale ? 0.0 : sum;
}

}  // namespace

Polynomial::Polynomial(std::vector<double> ascending) : c_(std::move(ascending)) {
  strip_top_zeros();
}

Polynomial Polynomial::from_descending(std::vector<double> descending) {
  std::reverse(descending.begin(), descending.end());
  return Polynomial(std::move(descending));
}

Polynomial Polynomial::constant(double c) {
  return Polynomial(std::vector<double>{c});
}

Polynomial Polynomial::s() {
  return Polynomial(std::vector<double>{0.0, 1.0});
}

Polynomial Polynomial::from_roots(const std::vector<std::complex<double>>& roots, double gain) {
  // prod (s - r_i) with complex coefficients, ascending.
  std::vector<std::complex<double>> product{1.0};
  for (const auto& r : roots) {
    std::vector<std::complex<double>> next(product.size() + 1, 0.0);
    for (std::size_t k = 0; k < product.size(); ++k) {
      next[k + 1] += product[k];
      next[k] -= r * product[k];
    }
    product = std::move(next);
  }
  double largest = 0.0;
  for (const auto& c : product) largest = std::max(largest, std::abs(c));
  std::vector<double> real(product.size());
  for (std::size_t k = 0; k < product.size(); ++k) {
    if (std::abs(product[k].imag()) > 1e-9 * largest) {
      throw std::invalid_argument("Polynomial::from_roots: complex roots without conjugates");
    }
    real[k] = gain * product[k].real();
  }
  return Polynomial(std::move(real));
}

void Polynomial::strip_top_zeros() {
  while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
}

double Polynomial::max_abs_coefficient() const {
  double largest = 0.0;
  for (double c : c_) largest = std::max(largest, std::abs(c));
  return largest;
}

bool Polynomial::is_negligible(int k) const {
  return std::abs(coeff(k)) <= kZeroTolerance * max_abs_coefficient();
}

int Polynomial::degree() const {
  const double threshold = kZeroTolerance * max_abs_coefficient();
  for (int k = static_cast<int>(c_.size()) - 1; k >= 0; --k) {
    if (std::abs(c_[k]) > threshold) return k;
  }
  return -1;
}

int Polynomial::lowest_order() const {
  const double threshold = kZeroTolerance * max_abs_coefficient();
  for (int k = 0; k < static_cast<int>(c_.size()); ++k) {
    if (std::abs(c_[k]) > threshold) return k;
  }
  return -1;
}

double Polynomial::coeff(int k) const {
  return (k < 0 || k >= static_cast<int>(c_.size())) ? 0.0 : c_[k];
}

double Polynomial::leading_coefficient() const {
  return coeff(degree());
}

double Polynomial::operator()(double x) const {
  double value = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) value = value * x + *it;
  return value;
}

std::complex<double> Polynomial::operator()(std::complex<double> x) const {
  std::complex<double> value = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) value = value * x + *it;
  return value;
}

Polynomial Polynomial::operator-() const {
  Polynomial out = *this;
  for (double& c : out.c_) c = -c;
  return out;
}

Polynomial& Polynomial::operator+=(const Polynomial& other) {
  if (other.c_.size() > c_.size()) c_.resize(other.c_.size(), 0.0);
  for (std::size_t k = 0; k < other.c_.size(); ++k) {
    const double scale = std::abs(c_[k]) + std::abs(other.c_[k]);
    c_[k] = cancelled(c_[k] + other.c_[k], scale);
  }
  strip_top_zeros();
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other) {
  return *this += -other;
}

Polynomial& Polynomial::operator*=(const Polynomial& other) {
  if (c_.empty() || other.c_.empty()) {
    c_.clear();
    return *this;
  }
  std::vector<double> sum(c_.size() + other.c_.size() - 1, 0.0);
  std::vector<double> scale(sum.size(), 0.0);
  for (std::size_t i = 0; i < c_.size(); ++i) {
    for (std::size_t j = 0; j < other.c_.size(); ++j) {
      sum[i + j] += c_[i] * other.c_[j];
      scale[i + j] += std::abs(c_[i] * other.c_[j]);
    }
  }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = cancelled(sum[k], scale[k]);
  c_ = std::move(sum);
  strip_top_zeros();
  return *this;
}

Polynomial& Polynomial::operator*=(double factor) {
  for (double& c : c_) c *= factor;
  strip_top_zeros();
  return *this;
}

Polynomial Polynomial::pow(int n) const {
  if (n < 0) throw std::invalid_argument("Polynomial::pow: negative exponent");
  Polynomial result = constant(1.0);
  Polynomial base = *this;
  // Square-and-multiply.
  while (n > 0) {
    if (n & 1) result *= base;
    n >>= 1;
    if (n > 0) base *= base;
  }
  return result;
}

Polynomial Polynomial::derivative() const {
  std::vector<double> d;
  for (std::size_t k = 1; k < c_.size(); ++k) d.push_back(static_cast<double>(k) * c_[k]);
  return Polynomial(std::move(d));
}

Polynomial Polynomial::trimmed(double tol) const {
  const double threshold = tol * max_abs_coefficient();
  std::vector<double> out = c_;
  for (double& c : out) {
    if (std::abs(c) <= threshold) c = 0.0;
  }
  return Polynomial(std::move(out));
}

Polynomial Polynomial::shifted_down(int k) const {
  if (k <= 0) return *this;
  if (k >= static_cast<int>(c_.size())) return Polynomial();
  return Polynomial(std::vector<double>(c_.begin() + k, c_.end()));
}

std::vector<std::complex<double>> Polynomial::roots() const {
  const int top = degree();
  const int low = lowest_order();
  std::vector<std::complex<double>> out(std::max(low, 0), 0.0);  // exact zero roots
  const int n = top - low;
  if (top <= 0 || n == 0) return out;
  const Polynomial core(std::vector<double>(c_.begin() + low, c_.begin() + top + 1));
  if (n == 1) {
    out.emplace_back(-core.coeff(0) / core.coeff(1), 0.0);
    return out;
  }
  // s = sigma t balances |c_0| against |c_n|; monic q(t) = p(sigma t) / (c_n sigma^n).
  const double sigma = std::pow(std::abs(core.coeff(0) / core.coeff(n)), 1.0 / n);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    const double qk = core.coeff(k) * std::pow(sigma, k - n) / core.coeff(n);
    companion(0, n - 1 - k) = -qk;
  }
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  for (int i = 0; i < n; ++i) out.push_back(sigma * solver.eigenvalues()(i));
  return out;
}

std::string format_number(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string Polynomial::to_string(std::string_view var, int digits) const {
  const Polynomial shown = trimmed();
  if (shown.is_zero()) return "0";
  std::string out;
  for (int k = static_cast<int>(shown.c_.size()) - 1; k >= 0; --k) {
    const double c = shown.c_[k];
    if (c == 0.0) continue;
    if (out.empty()) {
      out += c < 0 ? "-" : "";
    } else {
      out += c < 0 ? " - " : " + ";
    }
    const double magnitude = std::abs(c);
    const std::string power =
        k == 0 ? "" : (k == 1 ? std::string(var) : std::string(var) + "^" + std::to_string(k));
    if (k == 0) {
      out += format_number(magnitude, digits);
    } else if (magnitude == 1.0) {
      out += power;
    } else {
      out += format_number(magnitude, digits) + "*" + power;
    }
  }
  return out;
}

Polynomial operator+(Polynomial a, const Polynomial& b) {
  return a += b;
}
Polynomial operator-(Polynomial a, const Polynomial& b) {
  return a -= b;
}
Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial out = a;
  return out *= b;
}
Polynomial operator+(Polynomial a, double b) {
  return a += Polynomial::constant(b);
}
Polynomial operator+(double a, Polynomial b) {
  return b += Polynomial::constant(a);
}
Polynomial operator-(Polynomial a, double b) {
  return a -= Polynomial::constant(b);
}
Polynomial operator-(double a, const Polynomial& b) {
  return Polynomial::constant(a) - b;
}
Polynomial operator*(Polynomial a, double b) {
  return a *= b;
}
Polynomial operator*(double a, Polynomial b) {
  return b *= a;
}

PolynomialDivision divmod(const Polynomial& a, const Polynomial& b) {
  const int nb = b.degree();
  if (nb < 0) throw std::invalid_argument("divmod: division by the zero polynomial");
  const double lead = b.coeff(nb);
  std::vector<double> rem = a.coefficients();
  const int na = static_cast<int>(rem.size()) - 1;
  if (na < nb) return {Polynomial(), a};
  std::vector<double> quot(na - nb + 1, 0.0);
  for (int k = na - nb; k >= 0; --k) {
    const double q = rem[k + nb] / lead;
    quot[k] = q;
    for (int j = 0; j <= nb; ++j) rem[k + j] -= q * b.coeff(j);
    rem[k + nb] = 0.0;  // eliminated exactly by construction
  }
  rem.resize(nb);
  return {Polynomial(std::move(quot)), Polynomial(std::move(rem))};
}

}  // namespace hic
