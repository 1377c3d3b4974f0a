// Closed loops of a port against closed forms (eqs. 6, 10, 13, 14, 19; docs/paper-errata.md).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "algebra/impedance_parser.h"
#include "analysis/closed_loop.h"
#include "analysis/frequency_response.h"
#include "common/error.h"

namespace hic::analysis {
namespace {

using C = std::complex<double>;
// Rational arithmetic and reduction leave relative errors of a few 1e-15 on these small,
// well-scaled polynomials; 1e-10 leaves room for root finding and still catches any wrong term.
constexpr double kRel = 1e-10;

Rational parse(const char* text) {
  return parse_impedance(text, {{"M", 1.0},
                                {"B", 30.0},
                                {"K", 300.0},
                                {"Me", 2.0},
                                {"Be", 5.0},
                                {"Ke", 2000.0},
                                {"w", 60.0},
                                {"Bn", 50.0},
                                {"Bp", 20.0}});
}

const TransferFunction& find(const std::vector<TransferFunction>& tfs, const std::string& name) {
  for (const auto& tf : tfs) {
    if (tf.name == name) return tf;
  }
  throw std::runtime_error("no " + name);
}

TEST(ClosedLoop, Fig5PositionLoopMatchesCorrectedEq10) {
  const auto tfs =
      port_transfer_functions(parse("Me*s + Be"), parse("M*s + B + K/s"), ControlMode::Position);
  ASSERT_EQ(tfs.size(), 2u);
  const auto& H = find(tfs, "v/v_m").H;
  for (double w : {0.1, 1.0, 7.0, 10.0, 100.0}) {
    const C s(0.0, w);
    // v/v_m = (M s^2 + B s + K)/((M + Me) s^2 + (B + Be) s + K)
    const C expected = (s * s + 30.0 * s + 300.0) / (3.0 * s * s + 35.0 * s + 300.0);
    EXPECT_LT(std::abs(H(s) - expected), kRel * std::abs(expected)) << w;
    const C expected_fe = s / (3.0 * s * s + 35.0 * s + 300.0);  // v/F_e = 1/(Zm + Ze)
    EXPECT_LT(std::abs(find(tfs, "v/F_e").H(s) - expected_fe), kRel * std::abs(expected_fe));
  }
  const TransferAnalysis a = analyze_transfer(find(tfs, "v/v_m"));
  ASSERT_TRUE(a.dc_gain.is_finite());
  EXPECT_NEAR(a.dc_gain.value, 1.0, kRel);
  // poles of 3 s^2 + 35 s + 300: wn = 10 rad/s, zeta = 35/(2 sqrt(900)) = 35/60
  ASSERT_EQ(a.poles.size(), 2u);
  ASSERT_EQ(a.dominant.size(), 2u);
  EXPECT_NEAR(a.dominant[0].natural_frequency, 10.0, 10.0 * kRel);
  EXPECT_NEAR(a.dominant[0].damping_ratio, 35.0 / 60.0, kRel);
  EXPECT_NEAR(a.dominant[0].pole.real(), -35.0 / 6.0, kRel * 10);
  EXPECT_NEAR(std::abs(a.dominant[0].pole.imag()), std::sqrt(3600.0 - 35.0 * 35.0) / 6.0,
              kRel * 10);
  // v/F_e has DC gain 0 (Zm capacitive): no bandwidth
  EXPECT_FALSE(analyze_transfer(find(tfs, "v/F_e")).bandwidth.has_value());
}

TEST(ClosedLoop, Fig6NotchAtOmegaInVelocityResponse) {
  const Rational Ze = parse("Bp + Ke/s");
  const Rational Zm = parse("M*s + Bn*(s + w)^2/(s^2 + w^2)");
  const auto tfs = port_transfer_functions(Ze, Zm, ControlMode::Force);
  ASSERT_EQ(tfs.size(), 3u);
  const auto& H = find(tfs, "v/v_e").H;
  // v/v_e = (Be s + Ke)(s^2 + w^2)/((M s^2 + Be s + Ke)(s^2 + w^2) + B s (s + w)^2)
  auto closed = [](C s) {
    const C n = (20.0 * s + 2000.0) * (s * s + 3600.0);
    return n /
           ((s * s + 20.0 * s + 2000.0) * (s * s + 3600.0) + 50.0 * s * (s + 60.0) * (s + 60.0));
  };
  for (double w : {1.0, 30.0, 59.0, 61.0, 300.0}) {
    const C s(0.0, w);
    EXPECT_LT(std::abs(H(s) - closed(s)), kRel * std::abs(closed(s))) << w;
  }
  // The notch: zero at s = j w exactly in the closed form; numerically below 1e-9 of the DC gain
  EXPECT_LT(std::abs(H(C(0.0, 60.0))), 1e-9);
  EXPECT_GT(std::abs(H(C(0.0, 30.0))), 0.1);
  const auto mags = magnitude_db({H(C(0.0, 60.0))});
  EXPECT_LT(mags[0], -180.0);
}

TEST(ClosedLoop, ForceLoopSignsFollowTheTheveninPort) {
  // F = F_m - Zm v (manipulator) and F = Ze (v - v_e) (environment) solved with complex
  // numbers at s: F = Ze/(Zm+Ze) F_m - Ze Zm/(Zm+Ze) v_e, v = Ze/(Zm+Ze) v_e for F_m = 0.
  const Rational Ze = parse("Bp + Ke/s");
  const Rational Zm = parse("M*s + B");
  const auto tfs = port_transfer_functions(Ze, Zm, ControlMode::Force);
  for (double w : {0.5, 5.0, 50.0}) {
    const C s(0.0, w), ze = Ze(s), zm = Zm(s);
    // F_m = 0, v_e = 1: v = (F_m - F)/Zm and F = ze (v - 1) => F = -ze (F/zm + 1)
    const C F = -ze / (1.0 + ze / zm);
    const C v = -F / zm;
    EXPECT_LT(std::abs(find(tfs, "F/v_e").H(s) - F), kRel * std::abs(F));
    EXPECT_LT(std::abs(find(tfs, "v/v_e").H(s) - v), kRel * std::abs(v));
    const C Ffm = ze / (ze + zm);  // v_e = 0, F_m = 1
    EXPECT_LT(std::abs(find(tfs, "F/F_m").H(s) - Ffm), kRel * std::abs(Ffm));
  }
}

TEST(ClosedLoop, BandwidthOfSecondOrderMatchesClosedForm) {
  // F/F_m = Ke/(M s^2 + B s + Ke): wb = wn sqrt(1 - 2 z^2 + sqrt((1 - 2 z^2)^2 + 1))
  const Rational Ze = parse("Ke/s");
  const Rational Zm = parse("M*s + B");
  const auto a = analyze_transfer(port_transfer_functions(Ze, Zm, ControlMode::Force)[0]);
  const double wn = std::sqrt(2000.0), zeta = 30.0 / (2.0 * wn);
  const double k = 1.0 - 2.0 * zeta * zeta;
  const double expected = wn * std::sqrt(k + std::sqrt(k * k + 1.0));
  ASSERT_TRUE(a.bandwidth.has_value());
  EXPECT_NEAR(*a.bandwidth, expected, 1e-9 * expected);  // bisection to 1e-12 relative
}

TEST(FrequencyResponse, LogGridAndUnwrappedPhase) {
  const auto g = log_grid(0.1, 1000.0, 5);
  ASSERT_EQ(g.size(), 5u);
  EXPECT_DOUBLE_EQ(g[0], 0.1);
  EXPECT_NEAR(g[2], 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(g[4], 1000.0);
  EXPECT_THROW(log_grid(0.0, 1.0, 10), InputError);
  EXPECT_THROW(log_grid(2.0, 1.0, 10), InputError);
  EXPECT_THROW(log_grid(1.0, 2.0, 1), InputError);
  // 1/(s+1)^3: phase falls continuously from 0 to -270 deg, past the -180 deg wrap
  std::vector<C> h;
  const auto grid = log_grid(0.01, 1000.0, 200);
  for (double w : grid) h.push_back(1.0 / std::pow(C(1.0, w), 3));
  const auto phase = unwrapped_phase_deg(h);
  EXPECT_NEAR(phase.front(), -3.0 * std::atan(0.01) * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(phase.back(), -3.0 * std::atan(1000.0) * 180.0 / std::numbers::pi, 1e-9);
  const auto mag = magnitude_db(h);
  EXPECT_NEAR(mag.back(), -30.0 * std::log10(1.0 + 1e6), 1e-9);
}

}  // namespace
}  // namespace hic::analysis
