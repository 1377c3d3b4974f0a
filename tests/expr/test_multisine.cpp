#include "expr/multisine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "common/error.h"

namespace hic::expr {
namespace {

scenario::NoiseSpec band(double rms, double center, double bandwidth, int components,
                         std::uint64_t seed) {
  scenario::NoiseSpec spec;
  spec.rms = rms;
  spec.center = center;
  spec.bandwidth = bandwidth;
  spec.components = components;
  spec.seed = seed;
  return spec;
}

// Reference values from an independent Python implementation of splitmix64 and
// mt19937_64 (itself checked against the standard's 10000th output 9981545732273789042):
// scenario seed 42, noise seed 7, center 50 rad/s, bandwidth 20 rad/s. Equal to the bit: the
// same IEEE operations on the same integers, on every platform.
TEST(Multisine, ParametersMatchAnIndependentImplementation) {
  EXPECT_EQ(mix_seeds(42, 7), 1587005860896957696ull);
  const Multisine m = make_multisine(band(0.3, 50.0, 20.0, 4, 7), 42);
  const double omega[] = {57.03760079183928, 57.64327098976597, 50.66804763757344,
                          51.993964736306395};
  const double phase[] = {0.16424966092667673, 5.354148693620137, 2.849566340712958,
                          4.538828060134331};
  ASSERT_EQ(m.omega.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(m.omega[k], omega[k]) << k;
    EXPECT_EQ(m.phase[k], phase[k]) << k;
  }
  EXPECT_DOUBLE_EQ(m.amplitude, 0.3 * std::sqrt(0.5));
}

TEST(Multisine, ComponentsLieInTheBand) {
  const Multisine m = make_multisine(band(1.0, 30.0, 8.0, 64, 3), 99);
  ASSERT_EQ(m.omega.size(), 64u);
  for (std::size_t k = 0; k < m.omega.size(); ++k) {
    EXPECT_GE(m.omega[k], 26.0);
    EXPECT_LE(m.omega[k], 34.0);
    EXPECT_GE(m.phase[k], 0.0);
    EXPECT_LE(m.phase[k], 2.0 * std::numbers::pi);
  }
}

// Mean square of the value over [0, T], sampled every dt: frequencies are below 60 rad/s, so
// dt = 0.01 s samples each sine at more than 10 points per period (no aliasing of sin^2).
double window_mean_square(const Multisine& m, double T, double dt) {
  double sum = 0.0;
  const int n = static_cast<int>(T / dt);
  for (int i = 0; i < n; ++i) {
    const double v = m.value(i * dt);
    sum += v * v;
  }
  return sum / n;
}

// Over T = 1000 s the window mean square differs from rms^2 by cross terms of components
// closer than ~1/T rad/s. Across seeds (Python, 200 seeds of this band) its relative standard
// deviation is 1.6 % and the largest RMS error 5.5 %: the mean of 20 seeds must be within
// 1.5 % (4 standard deviations of a 20-seed mean), each seed's RMS within 10 %.
TEST(Multisine, RmsOverALongWindowIsTheSpecifiedRms) {
  constexpr double kRms = 0.25;
  constexpr double kMeanTolerance = 0.015;
  constexpr double kSeedTolerance = 0.10;
  double mean = 0.0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Multisine m = make_multisine(band(kRms, 50.0, 20.0, 16, 0), seed);
    const double ms = window_mean_square(m, 1000.0, 0.01);
    EXPECT_NEAR(std::sqrt(ms) / kRms, 1.0, kSeedTolerance) << "seed " << seed;
    mean += ms / (kRms * kRms) / kSeeds;
  }
  EXPECT_NEAR(mean, 1.0, kMeanTolerance);
}

// |(2/T) int_0^T n(t) exp(-i w t) dt| by the trapezoid rule.
double projection(const Multisine& m, double w, double T, double dt) {
  std::complex<double> sum = 0.0;
  const int n = static_cast<int>(T / dt);
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    const double weight = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += weight * m.value(t) * std::exp(std::complex<double>(0.0, -w * t));
  }
  return std::abs(sum * dt * 2.0 / T);
}

// A component of amplitude A at w_k leaks |X(w)| <= 2 A / (|w - w_k| T) into w: at 5 rad/s
// or more from the band with T = 400 s and 16 components, at most 16 * 2A/2000 = 0.016 A.
TEST(Multisine, SpectrumStaysInsideTheBand) {
  const Multisine m = make_multisine(band(1.0, 50.0, 20.0, 16, 5), 2024);
  constexpr double T = 400.0, dt = 0.005;
  for (double w : {10.0, 25.0, 35.0, 65.0, 75.0, 90.0}) {
    EXPECT_LT(projection(m, w, T, dt), 0.016 * m.amplitude) << "w = " << w;
  }
}

// Each component shows at its own frequency with its amplitude. Four components in 20 rad/s
// are far enough apart (checked) that the others leak at most 3 * 2A / (0.5 rad/s * T).
TEST(Multisine, EachComponentShowsAtItsFrequency) {
  const Multisine m = make_multisine(band(1.0, 50.0, 20.0, 4, 5), 2024);
  constexpr double T = 400.0, dt = 0.005;
  for (std::size_t j = 0; j < m.omega.size(); ++j) {
    for (std::size_t k = j + 1; k < m.omega.size(); ++k) {
      ASSERT_GT(std::abs(m.omega[j] - m.omega[k]), 0.5);
    }
  }
  const double leakage = 3 * 2.0 * m.amplitude / (0.5 * T);
  for (double w : m.omega) EXPECT_NEAR(projection(m, w, T, dt), m.amplitude, leakage) << w;
}

TEST(Multisine, DerivativesMatchFiniteDifferencesOfTheValue) {
  const Multisine m = make_multisine(band(1.0, 50.0, 20.0, 16, 1), 11);
  // 4th-order central differences with h = 1e-4 s. Truncation: h^4 w^5 S / 30 (d1) and
  // h^4 w^6 S / 90 (d2) with w <= 60 rad/s and S = sum |A|; rounding: each value carries
  // about eps (1 + w t) S (the argument w t is rounded), divided by h (d1) or h^2 (d2) times
  // the stencil's 1.5 and 5.3.
  constexpr double h = 1e-4, w = 60.0, eps = 2.2e-16;
  const double S = 16 * m.amplitude;
  for (double t : {0.0, 0.37, 12.5}) {
    const double f[] = {m.value(t - 2 * h), m.value(t - h), m.value(t), m.value(t + h),
                        m.value(t + 2 * h)};
    const double d1 = (f[0] - 8 * f[1] + 8 * f[3] - f[4]) / (12 * h);
    const double d2 = (-f[0] + 16 * f[1] - 30 * f[2] + 16 * f[3] - f[4]) / (12 * h * h);
    const double noise = eps * (1 + w * t) * S;
    EXPECT_NEAR(m.d1(t), d1, std::pow(h * w, 4) * w * S / 30 + 1.5 * noise / h) << t;
    EXPECT_NEAR(m.d2(t), d2, std::pow(h * w, 4) * w * w * S / 90 + 5.3 * noise / (h * h)) << t;
  }
}

TEST(Multisine, IntegralMatchesSimpsonQuadrature) {
  const Multisine m = make_multisine(band(0.5, 20.0, 10.0, 16, 2), 5);
  // Simpson on 20000 intervals of 5e-4 s over 10 s: error T h^4 max|n''''| / 180 with
  // |n''''| <= 16 A 25^4 is 8e-11.
  constexpr double T = 10.0;
  constexpr int n = 20000;
  const double h = T / n;
  double sum = m.value(0.0) + m.value(T);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * m.value(i * h);
  EXPECT_NEAR(m.integral(T), sum * h / 3.0, 1e-9);
  EXPECT_EQ(m.integral(0.0), 0.0);
}

TEST(Multisine, SineIntegralIsStableForSmallFrequencies) {
  // a (cos(phi) - cos(w tau + phi)) / w, evaluated in long double as the reference.
  for (double w : {1.0, 1e-3, 1e-8}) {
    const double a = 2.0, phi = 0.7, tau = 3.0;
    const long double lw = w;
    const long double reference =
        a * (std::cos(static_cast<long double>(phi)) - std::cos(lw * tau + phi)) / lw;
    EXPECT_NEAR(sine_integral(a, w, phi, tau), static_cast<double>(reference), 1e-12 + 1e-18 / w)
        << w;
  }
  EXPECT_DOUBLE_EQ(sine_integral(2.0, 0.0, 0.7, 3.0), 2.0 * 3.0 * std::sin(0.7));
}

TEST(Multisine, SameSeedsSameNoiseDifferentSeedsDifferentNoise) {
  const auto spec = band(1.0, 50.0, 20.0, 16, 3);
  const Multisine a = make_multisine(spec, 10);
  const Multisine b = make_multisine(spec, 10);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_NE(make_multisine(spec, 11).omega, a.omega);
  EXPECT_NE(make_multisine(band(1.0, 50.0, 20.0, 16, 4), 10).omega, a.omega);
}

TEST(Multisine, RejectsInvalidSpecifications) {
  EXPECT_THROW(make_multisine(band(1.0, 50.0, 20.0, 0, 0), 0, "/x"), InputError);
  EXPECT_THROW(make_multisine(band(-1.0, 50.0, 20.0, 4, 0), 0, "/x"), InputError);
  EXPECT_THROW(make_multisine(band(1.0, 50.0, -2.0, 4, 0), 0, "/x"), InputError);
  try {
    make_multisine(band(1.0, 50.0, 20.0, 0, 0), 0, "/stages/0/axes/0/command/F");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().pointer, "/stages/0/axes/0/command/F");
  }
}

}  // namespace
}  // namespace hic::expr
