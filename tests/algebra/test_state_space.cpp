#include "algebra/state_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "function_match.h"

namespace hic {
namespace {

const Rational s = Rational::s();
// Matrix exponential (Pade, scaling and squaring) and 2x2 solves: ~1e-15 relative.
constexpr double kDiscreteTol = 1e-12;

// H = (s + 3)/(s^2 + 2 s + 5), T = 0.1 s: the reference system of these tests.
const Rational kH = (s + 3.0) / (s * s + 2.0 * s + 5.0);
constexpr double kT = 0.1;

// Closed-form unit-step response of kH: 3/5 - 3/5 e^-t cos 2t + 1/5 e^-t sin 2t
// (partial fractions of (s + 3)/(s (s^2 + 2 s + 5))).
double step_response(double t) {
  return 0.6 - 0.6 * std::exp(-t) * std::cos(2 * t) + 0.2 * std::exp(-t) * std::sin(2 * t);
}

TEST(StateSpace, RealisationHasTheTransferFunction) {
  for (const Rational& h : {kH, (2.0 * s * s + 1.0) / (s * s + s + 1.0), 7.0 / (s + 0.5),
                            (s + 1.0) * (s + 2.0) / ((s + 1.0) * (s * s + 4.0))}) {
    const StateSpace ss = to_state_space(h);
    for (const auto& z : test::kSamplePoints) {
      EXPECT_NEAR(std::abs(frequency_response(ss, z) - h(z)), 0.0, 1e-12 * std::abs(h(z)))
          << h.to_string();
    }
  }
  EXPECT_EQ(to_state_space((s + 1.0) * (s + 2.0) / ((s + 1.0) * (s * s + 4.0))).order(), 2);
}

TEST(StateSpace, ConstantHasNoStates) {
  const StateSpace ss = to_state_space(Rational::constant(5.0));
  EXPECT_EQ(ss.order(), 0);
  EXPECT_EQ(ss.D(0, 0), 5.0);
  const StateSpace d = discretize_zoh(ss, kT);
  EXPECT_EQ(d.order(), 0);
  EXPECT_EQ(d.D(0, 0), 5.0);
}

TEST(StateSpace, ImproperThrows) {
  EXPECT_THROW(to_state_space(s * s / (s + 1.0)), InputError);
}

TEST(StateSpace, ZohFirstOrderClosedForm) {
  // a/(s + a): Ad = e^{-aT}, Cd Bd = 1 - e^{-aT}, and the DC gain 1 is preserved.
  const double a = 3.0;
  const StateSpace d = discretize_zoh(to_state_space(a / (s + a)), kT);
  ASSERT_EQ(d.order(), 1);
  EXPECT_NEAR(d.A(0, 0), std::exp(-a * kT), kDiscreteTol);
  EXPECT_NEAR(d.C(0, 0) * d.B(0, 0), 1.0 - std::exp(-a * kT), kDiscreteTol);
  EXPECT_NEAR(std::abs(frequency_response(d, 1.0) - 1.0), 0.0, kDiscreteTol);
}

TEST(StateSpace, ZohStepResponseIsExactAtSamples) {
  // A step is constant between samples, so ZOH reproduces the continuous step response.
  const StateSpace d = discretize_zoh(to_state_space(kH), kT);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  for (int k = 0; k <= 30; ++k) {
    const double y = (d.C * x)(0, 0) + d.D(0, 0);
    EXPECT_NEAR(y, step_response(k * kT), kDiscreteTol) << "sample " << k;
    x = d.A * x + d.B;
  }
  // scipy.signal.cont2discrete(([1, 3], [1, 2, 5]), 0.1, 'zoh') denominator
  // [1, -1.773601823594416, 0.8187307530779822]: trace and determinant of Ad.
  EXPECT_NEAR(d.A.trace(), 1.773601823594416, kDiscreteTol);
  EXPECT_NEAR(d.A.determinant(), 0.8187307530779822, kDiscreteTol);
  EXPECT_NEAR(d.A.determinant(), std::exp(-2.0 * kT), kDiscreteTol);  // det e^{AT} = e^{tr A T}
}

TEST(StateSpace, TustinIsTheBilinearMap) {
  const StateSpace d = discretize_tustin(to_state_space(kH), kT);
  for (double wT : {0.1, 0.7, 2.0}) {
    const std::complex<double> z = std::polar(1.0, wT);
    const std::complex<double> mapped = (2.0 / kT) * (z - 1.0) / (z + 1.0);
    EXPECT_NEAR(std::abs(frequency_response(d, z) - kH(mapped)), 0.0, kDiscreteTol);
  }
  // scipy.signal.cont2discrete(..., 0.1, 'bilinear'): num [0.05168539325842691,
  // 0.01348314606741563, -0.03820224719101106], den [1, -1.7752808988764044, 0.8202247191011235].
  EXPECT_NEAR(d.A.trace(), 1.7752808988764044, kDiscreteTol);
  EXPECT_NEAR(d.A.determinant(), 0.8202247191011235, kDiscreteTol);
  EXPECT_NEAR(d.D(0, 0), 0.05168539325842691, kDiscreteTol);
  EXPECT_NEAR(std::abs(frequency_response(d, 1.0) - kH(0.0)), 0.0, kDiscreteTol);
}

TEST(StateSpace, TustinPrewarpMatchesAtTheFrequency) {
  const double w0 = 20.0;  // rad/s, below pi/T = 31.4
  const StateSpace d = discretize_tustin(to_state_space(kH), kT, w0);
  const std::complex<double> z = std::polar(1.0, w0 * kT);
  EXPECT_NEAR(std::abs(frequency_response(d, z) - kH({0.0, w0})), 0.0, kDiscreteTol);
  EXPECT_THROW(discretize_tustin(to_state_space(kH), kT, 40.0), InputError);
}

TEST(StateSpace, BadPeriodThrows) {
  EXPECT_THROW(discretize_zoh(to_state_space(kH), 0.0), InputError);
  EXPECT_THROW(discretize_tustin(to_state_space(kH), -1.0), InputError);
}

}  // namespace
}  // namespace hic
