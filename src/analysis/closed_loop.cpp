#include "analysis/closed_loop.h"

#include <algorithm>
#include <cmath>

namespace hic::analysis {

std::vector<TransferFunction> port_transfer_functions(const Rational& Ze, const Rational& Zm,
                                                      ControlMode mode) {
  const Rational sum = Zm + Ze;
  std::vector<TransferFunction> out;
  auto add = [&out](std::string name, std::string eq, std::string unit, const Rational& H) {
    out.push_back({std::move(name), std::move(eq), std::move(unit), H.reduced()});
  };
  if (mode == ControlMode::Position) {
    add("v/v_m", "eqs. 6, 14", "1", Zm / sum);
    add("v/F_e", "eq. 14", "m/(N s)", Rational::constant(1.0) / sum);
  } else {
    add("F/F_m", "eqs. 8, 19", "1", Ze / sum);
    add("F/v_e", "eq. 19, sign corrected", "N s/m", -(Ze * Zm) / sum);
    add("v/v_e", "eq. 13, sign corrected", "1", Ze / sum);
  }
  return out;
}

PoleInfo pole_info(std::complex<double> p) {
  PoleInfo info;
  info.pole = p;
  info.natural_frequency = std::abs(p);
  info.damping_ratio = info.natural_frequency > 0 ? -p.real() / info.natural_frequency : 1.0;
  return info;
}

namespace {

std::vector<PoleInfo> dominant_poles(const std::vector<std::complex<double>>& poles) {
  if (poles.empty()) return {};
  const auto slowest = std::max_element(poles.begin(), poles.end(),
                                        [](auto a, auto b) { return a.real() < b.real(); });
  const double edge = slowest->real();
  std::vector<PoleInfo> out;
  for (const auto& p : poles) {
    if (std::abs(p.real() - edge) <= 1e-9 * std::max(1.0, std::abs(p))) {
      out.push_back(pole_info(p));
    }
  }
  std::sort(out.begin(), out.end(),
            [](const PoleInfo& a, const PoleInfo& b) { return a.pole.imag() > b.pole.imag(); });
  return out;
}

double magnitude(const Rational& H, double omega) {
  return std::abs(H(std::complex<double>(0.0, omega)));
}

// The range of frequencies that matter: from 1e-4 times the smallest non-zero root to 1e4
// times the largest (1 rad/s when there are none).
std::pair<double, double> frequency_span(const Rational& H) {
  double lo = 0.0, hi = 0.0;
  for (const Polynomial* p : {&H.num(), &H.den()}) {
    for (const auto& r : p->roots()) {
      const double a = std::abs(r);
      if (a == 0.0) continue;
      lo = lo == 0.0 ? a : std::min(lo, a);
      hi = std::max(hi, a);
    }
  }
  if (hi == 0.0) lo = hi = 1.0;
  return {lo * 1e-4, hi * 1e4};
}

}  // namespace

std::optional<double> bandwidth(const Rational& H) {
  const Limit dc = H.limit_at_zero();
  if (!dc.is_finite() || dc.value == 0.0) return std::nullopt;
  const double target = std::abs(dc.value) / std::sqrt(2.0);
  const auto [lo, hi] = frequency_span(H);
  constexpr int kPerDecade = 100;  // fine enough not to step over a notch's -3 dB band
  const int points = static_cast<int>(std::ceil(std::log10(hi / lo) * kPerDecade));
  double prev = lo;
  for (int i = 1; i <= points; ++i) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(i) / points);
    if (magnitude(H, w) < target) {
      double a = prev, b = w;  // |H(a)| >= target > |H(b)|
      for (int k = 0; k < 60 && b / a > 1.0 + 1e-12; ++k) {
        const double mid = std::sqrt(a * b);
        (magnitude(H, mid) >= target ? a : b) = mid;
      }
      return std::sqrt(a * b);
    }
    prev = w;
  }
  return std::nullopt;
}

TransferAnalysis analyze_transfer(const TransferFunction& tf) {
  TransferAnalysis a;
  a.tf = tf;
  a.poles = tf.H.den().roots();
  a.zeros = tf.H.num().roots();
  a.dc_gain = tf.H.limit_at_zero();
  a.dominant = dominant_poles(a.poles);
  a.bandwidth = bandwidth(tf.H);
  return a;
}

}  // namespace hic::analysis
