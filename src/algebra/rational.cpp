#include "algebra/rational.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "common/error.h"

namespace hic {

namespace {

using Roots = std::vector<std::complex<double>>;

// A multiple root comes out of the eigenvalue solver as a cluster of radius ~eps^(1/m)
// (1e-5 for a triple root), but the cluster's mean is accurate: roots of one polynomial within
// kClusterTolerance (relative) of each other are one root of that multiplicity.
constexpr double kClusterTolerance = 1e-3;

struct RootCluster {
  std::complex<double> center;
  int multiplicity = 0;
};

double relative_distance(std::complex<double> a, std::complex<double> b) {
  const double size = std::max(std::abs(a), std::abs(b));
  return size == 0.0 ? 0.0 : std::abs(a - b) / size;
}

// Single-linkage clusters; a cluster holding conjugates has a real center.
std::vector<RootCluster> cluster_roots(const Roots& roots) {
  std::vector<int> label(roots.size(), -1);
  int clusters = 0;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (label[i] >= 0) continue;
    label[i] = clusters;
    std::vector<std::size_t> frontier{i};
    while (!frontier.empty()) {
      const std::size_t a = frontier.back();
      frontier.pop_back();
      for (std::size_t b = 0; b < roots.size(); ++b) {
        if (label[b] < 0 && relative_distance(roots[a], roots[b]) <= kClusterTolerance) {
          label[b] = clusters;
          frontier.push_back(b);
        }
      }
    }
    ++clusters;
  }
  std::vector<RootCluster> out(clusters);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    out[label[i]].center += roots[i];
    ++out[label[i]].multiplicity;
  }
  for (auto& c : out) {
    c.center /= static_cast<double>(c.multiplicity);
    if (std::abs(c.center.imag()) <= kClusterTolerance * std::abs(c.center)) {
      c.center.imag(0.0);
    }
  }
  return out;
}

// Greedy nearest-first pairing of clusters within kCancelTolerance; appends the cancelled
// roots (each side its own center, min of the multiplicities) to zeros_out and poles_out.
void pair_clusters(const std::vector<RootCluster>& zeros, const std::vector<RootCluster>& poles,
                   Roots& zeros_out, Roots& poles_out) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t i = 0; i < zeros.size(); ++i) {
    for (std::size_t j = 0; j < poles.size(); ++j) {
      const double d = relative_distance(zeros[i].center, poles[j].center);
      if (d <= Rational::kCancelTolerance) candidates.emplace_back(d, i, j);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> zero_used(zeros.size(), false), pole_used(poles.size(), false);
  for (const auto& [d, i, j] : candidates) {
    if (zero_used[i] || pole_used[j]) continue;
    zero_used[i] = pole_used[j] = true;
    const int count = std::min(zeros[i].multiplicity, poles[j].multiplicity);
    zeros_out.insert(zeros_out.end(), count, zeros[i].center);
    poles_out.insert(poles_out.end(), count, poles[j].center);
  }
}

Polynomial deflate(const Polynomial& p, const Roots& factor_roots) {
  if (factor_roots.empty()) return p;
  return divmod(p, Polynomial::from_roots(factor_roots)).quotient;
}

}  // namespace

Rational::Rational() : num_(), den_(Polynomial::constant(1.0)) {}

Rational::Rational(Polynomial num, Polynomial den) : num_(std::move(num)), den_(std::move(den)) {
  if (den_.is_zero()) throw InputError("denominator is identically zero");
}

Rational::Rational(Polynomial num) : Rational(std::move(num), Polynomial::constant(1.0)) {}

Rational Rational::constant(double c) {
  return Rational(Polynomial::constant(c));
}

Rational Rational::s() {
  return Rational(Polynomial::s());
}

Rational Rational::operator-() const {
  return Rational(-num_, den_);
}

Rational& Rational::operator+=(const Rational& other) {
  // A shared denominator keeps sums such as M s + B + K/s free of spurious factors.
  if (den_.coefficients() == other.den_.coefficients()) {
    num_ += other.num_;
  } else {
    num_ = num_ * other.den_ + other.num_ * den_;
    den_ *= other.den_;
  }
  return *this;
}

Rational& Rational::operator-=(const Rational& other) {
  return *this += -other;
}

Rational& Rational::operator*=(const Rational& other) {
  num_ *= other.num_;
  den_ *= other.den_;
  return *this;
}

Rational& Rational::operator/=(const Rational& other) {
  return *this *= other.reciprocal();
}

Rational Rational::reciprocal() const {
  if (is_zero()) throw InputError("reciprocal of an identically zero rational function");
  return Rational(den_, num_);
}

Rational Rational::pow(int n) const {
  if (n < 0) return reciprocal().pow(-n);
  return Rational(num_.pow(n), den_.pow(n));
}

std::complex<double> Rational::operator()(std::complex<double> s) const {
  return num_(s) / den_(s);
}

int Rational::relative_degree() const {
  if (is_zero()) return den_.degree() + 1;
  return den_.degree() - num_.degree();
}

Rational Rational::reduced() const {
  Polynomial n = num_.trimmed();
  Polynomial d = den_.trimmed();
  if (n.is_zero()) return Rational();
  const int common_power = std::min(n.lowest_order(), d.lowest_order());
  n = n.shifted_down(common_power);
  d = d.shifted_down(common_power);

  Roots zeros_cancelled, poles_cancelled;
  pair_clusters(cluster_roots(n.roots()), cluster_roots(d.roots()), zeros_cancelled,
                poles_cancelled);
  try {
    const Polynomial n_deflated = deflate(n, zeros_cancelled);
    d = deflate(d, poles_cancelled);
    n = n_deflated;
  } catch (const std::invalid_argument&) {
    // At high degree (33 and up) the eigenvalue roots of a factor can pair a complex root
    // without its conjugate, so a cancelled factor would not be real: cancel nothing then
    // (the unreduced ratio is the same function). Found by fuzz_impedance.
  }

  const double lead = d.leading_coefficient();
  return Rational((n * (1.0 / lead)).trimmed(), (d * (1.0 / lead)).trimmed());
}

Limit Rational::limit_at_zero() const {
  if (is_zero()) return {Limit::Finite, 0.0};
  const int i = num_.lowest_order();
  const int j = den_.lowest_order();
  const double ratio = num_.coeff(i) / den_.coeff(j);
  if (i > j) return {Limit::Finite, 0.0};
  if (i == j) return {Limit::Finite, ratio};
  return {Limit::Infinite, ratio > 0 ? 1.0 : -1.0};
}

Limit Rational::limit_at_infinity() const {
  if (is_zero()) return {Limit::Finite, 0.0};
  const int i = num_.degree();
  const int j = den_.degree();
  const double ratio = num_.coeff(i) / den_.coeff(j);
  if (i < j) return {Limit::Finite, 0.0};
  if (i == j) return {Limit::Finite, ratio};
  return {Limit::Infinite, ratio > 0 ? 1.0 : -1.0};
}

namespace {

std::string parenthesised(const Polynomial& p, int digits) {
  const Polynomial shown = p.trimmed();
  const auto& c = shown.coefficients();
  const auto terms = std::count_if(c.begin(), c.end(), [](double x) { return x != 0.0; });
  const std::string text = shown.to_string("s", digits);
  return terms > 1 ? "(" + text + ")" : text;
}

}  // namespace

std::string Rational::to_string(int digits) const {
  if (den_.coefficients() == std::vector<double>{1.0}) return num_.to_string("s", digits);
  return parenthesised(num_, digits) + "/" + parenthesised(den_, digits);
}

Rational operator+(Rational a, const Rational& b) {
  return a += b;
}
Rational operator-(Rational a, const Rational& b) {
  return a -= b;
}
Rational operator*(Rational a, const Rational& b) {
  return a *= b;
}
Rational operator/(Rational a, const Rational& b) {
  return a /= b;
}
Rational operator+(Rational a, double b) {
  return a += Rational::constant(b);
}
Rational operator+(double a, Rational b) {
  return b += Rational::constant(a);
}
Rational operator-(Rational a, double b) {
  return a -= Rational::constant(b);
}
Rational operator-(double a, const Rational& b) {
  return Rational::constant(a) - b;
}
Rational operator*(Rational a, double b) {
  return a *= Rational::constant(b);
}
Rational operator*(double a, Rational b) {
  return b *= Rational::constant(a);
}
Rational operator/(Rational a, double b) {
  return a /= Rational::constant(b);
}
Rational operator/(double a, const Rational& b) {
  return Rational::constant(a) / b;
}

}  // namespace hic
