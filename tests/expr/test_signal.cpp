#include "expr/signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "alloc_counter.h"
#include "common/error.h"
#include "expr/multisine.h"

namespace hic::expr {
namespace {

using scenario::Signal;

Signal constant(double v) {
  Signal s;
  s.kind = Signal::Kind::Constant;
  s.value = v;
  return s;
}

Signal step(double time, double before, double after) {
  Signal s;
  s.kind = Signal::Kind::Step;
  s.time = time;
  s.before = before;
  s.after = after;
  return s;
}

Signal ramp(double time, double offset, double slope) {
  Signal s;
  s.kind = Signal::Kind::Ramp;
  s.time = time;
  s.offset = offset;
  s.slope = slope;
  return s;
}

Signal sine(double offset, double amplitude, double omega, double phase) {
  Signal s;
  s.kind = Signal::Kind::Sine;
  s.offset = offset;
  s.amplitude = amplitude;
  s.omega = omega;
  s.phase = phase;
  return s;
}

Signal noise(double rms, double center, double bandwidth, std::uint64_t seed) {
  Signal s;
  s.kind = Signal::Kind::Noise;
  s.noise.rms = rms;
  s.noise.center = center;
  s.noise.bandwidth = bandwidth;
  s.noise.seed = seed;
  return s;
}

Signal expression(std::string text) {
  Signal s;
  s.kind = Signal::Kind::Expression;
  s.expression = std::move(text);
  s.pointer = "/stages/1/axes/0/command/x";
  return s;
}

Signal sum(std::vector<Signal> terms) {
  Signal s;
  s.kind = Signal::Kind::Sum;
  s.terms = std::move(terms);
  return s;
}

// Composite Simpson of the signal's value over its clock from 0 to tau (an independent
// quadrature); `kink` splits the interval where the integrand is not smooth.
double simpson(const SignalFunction& f, double tau, double kink = -1.0, int n = 2000) {
  auto value = [&](double s) {
    return f.clock() == Clock::Absolute ? f.at(s, 0.0).value : f.at(0.0, s).value;
  };
  auto piece = [&](double a, double b) {
    const double h = (b - a) / n;
    double total = value(a) + value(b);
    for (int i = 1; i < n; ++i) total += (i % 2 ? 4.0 : 2.0) * value(a + i * h);
    return total * h / 3.0;
  };
  // The left piece ends just before the kink, so it sees the value from the left.
  if (kink > 0.0 && kink < tau) return piece(0.0, std::nextafter(kink, 0.0)) + piece(kink, tau);
  return piece(0.0, tau);
}

class SignalTest : public ::testing::Test {
 protected:
  SignalTest() {
    t_ = symbols_.define("t", -111.0);
    ts_ = symbols_.define("ts", -222.0);
    symbols_.define("A", 0.02);
    symbols_.define("w", 3.0);
    symbols_.define("x0", 0.4);
  }
  std::unique_ptr<SignalFunction> make(const Signal& s, Clock clock = Clock::Absolute,
                                       std::uint64_t seed = 1) {
    return make_signal(s, clock, symbols_, seed);
  }
  SymbolTable symbols_;
  double* t_;
  double* ts_;
};

TEST_F(SignalTest, Constant) {
  const auto f = make(constant(2.5));
  const SignalSample s = f->at(3.0, 1.0);
  EXPECT_EQ(s.value, 2.5);
  EXPECT_EQ(s.d1, 0.0);
  EXPECT_EQ(s.d2, 0.0);
  EXPECT_DOUBLE_EQ(*f->integral(3.0, 1.0), 7.5);
  EXPECT_DOUBLE_EQ(*make(constant(2.5), Clock::Stage)->integral(3.0, 1.0), 2.5);
}

TEST_F(SignalTest, StepSwitchesAtItsTimeAndIsNotDifferentiated) {
  const auto f = make(step(0.5, -1.0, 3.0));
  EXPECT_EQ(f->at(0.4999, 0.0).value, -1.0);
  EXPECT_EQ(f->at(0.5, 0.0).value, 3.0);
  EXPECT_EQ(f->at(0.5, 0.0).d1, 0.0);
  EXPECT_EQ(f->at(0.5, 0.0).d2, 0.0);
  // int_0^2 = -1 * 0.5 + 3 * 1.5
  EXPECT_DOUBLE_EQ(*f->integral(2.0, 0.0), 4.0);
  EXPECT_DOUBLE_EQ(*f->integral(0.2, 0.0), -0.2);
  // A step before the origin is `after` all along.
  EXPECT_DOUBLE_EQ(*make(step(-1.0, 5.0, 2.0))->integral(3.0, 0.0), 6.0);
  EXPECT_NEAR(*f->integral(2.0, 0.0), simpson(*f, 2.0, 0.5), 1e-12);
}

TEST_F(SignalTest, RampStartsAtItsTime) {
  const auto f = make(ramp(1.0, 0.1, -0.05));
  EXPECT_EQ(f->at(0.5, 0.0).value, 0.1);
  EXPECT_EQ(f->at(0.5, 0.0).d1, 0.0);
  EXPECT_DOUBLE_EQ(f->at(3.0, 0.0).value, 0.1 - 0.05 * 2.0);
  EXPECT_EQ(f->at(3.0, 0.0).d1, -0.05);
  EXPECT_EQ(f->at(3.0, 0.0).d2, 0.0);
  // int_0^3 = 0.1 * 3 - 0.05 * 2^2 / 2, and Simpson (exact for this piecewise linear).
  EXPECT_DOUBLE_EQ(*f->integral(3.0, 0.0), 0.3 - 0.1);
  EXPECT_NEAR(*f->integral(3.0, 0.0), simpson(*f, 3.0, 1.0), 1e-12);
}

TEST_F(SignalTest, SineHasExactDerivatives) {
  const double offset = 0.3, a = 0.02, w = 7.0, phi = 0.4;
  const auto f = make(sine(offset, a, w, phi));
  for (double t : {0.0, 0.1, 2.7, 100.0}) {
    const SignalSample s = f->at(t, 0.0);
    EXPECT_DOUBLE_EQ(s.value, offset + a * std::sin(w * t + phi));
    EXPECT_DOUBLE_EQ(s.d1, a * w * std::cos(w * t + phi));
    EXPECT_DOUBLE_EQ(s.d2, -a * w * w * std::sin(w * t + phi));
  }
  // Simpson with 4000 intervals over 2.7 s: error T h^4 a w^4 / 180 = 1e-14.
  EXPECT_NEAR(*f->integral(2.7, 0.0), simpson(*f, 2.7), 1e-12);
}

TEST_F(SignalTest, StageClockFollowsStageTime) {
  const auto absolute = make(sine(0.0, 1.0, 2.0, 0.0), Clock::Absolute);
  const auto stage = make(sine(0.0, 1.0, 2.0, 0.0), Clock::Stage);
  EXPECT_DOUBLE_EQ(absolute->at(1.0, 0.25).value, std::sin(2.0));
  EXPECT_DOUBLE_EQ(stage->at(1.0, 0.25).value, std::sin(0.5));
  EXPECT_DOUBLE_EQ(*stage->integral(9.0, 0.25), (1.0 - std::cos(0.5)) / 2.0);
  EXPECT_EQ(stage->clock(), Clock::Stage);
  const auto ramp_stage = make(ramp(0.0, 0.0, 1.0), Clock::Stage);
  EXPECT_EQ(ramp_stage->at(5.0, 0.5).value, 0.5);
}

TEST_F(SignalTest, NoiseIsTheSeededMultisine) {
  const Signal s = noise(0.5, 40.0, 10.0, 9);
  const auto f = make(s, Clock::Absolute, 77);
  const Multisine m = make_multisine(s.noise, 77);
  // The multisine's own tests cover RMS, band and derivatives; here the plumbing.
  for (double t : {0.0, 1.0, 33.3}) {
    EXPECT_EQ(f->at(t, 0.0).value, m.value(t));
    EXPECT_EQ(f->at(t, 0.0).d1, m.d1(t));
    EXPECT_EQ(f->at(t, 0.0).d2, m.d2(t));
  }
  EXPECT_NEAR(*f->integral(2.0, 0.0), simpson(*f, 2.0, -1.0, 8000), 1e-9);
  // Same seeds: same values. Another scenario seed or noise seed: different values.
  EXPECT_EQ(make(s, Clock::Absolute, 77)->at(1.5, 0.0).value, f->at(1.5, 0.0).value);
  EXPECT_NE(make(s, Clock::Absolute, 78)->at(1.5, 0.0).value, f->at(1.5, 0.0).value);
  EXPECT_NE(make(noise(0.5, 40.0, 10.0, 10), Clock::Absolute, 77)->at(1.5, 0.0).value,
            f->at(1.5, 0.0).value);
}

// x = x0 + A sin(w t) - 0.01 ts^3: value, d1, d2 in closed form.
struct Closed {
  double value, d1, d2;
};
Closed reference(double t, double ts) {
  const double x0 = 0.4, A = 0.02, w = 3.0;
  return {x0 + A * std::sin(w * t) - 0.01 * ts * ts * ts, A * w * std::cos(w * t) - 0.03 * ts * ts,
          -A * w * w * std::sin(w * t) - 0.06 * ts};
}

// Bounds from signal.h for |f| <= 0.5, w = 3 rad/s and the cubic (whose 5th derivative is 0):
// central d1 1.5 eps |f| / h = 2e-13, d2 5.3 eps |f| / h^2 = 1e-8; forward d1 4e-13,
// d2 5e-8 + 5/6 h^3 A w^5 = 6e-11. Each tolerance is the bound times 10.
constexpr double kCentralD1 = 2e-12, kCentralD2 = 1e-7;
constexpr double kForwardD1 = 4e-12, kForwardD2 = 5e-7;

TEST_F(SignalTest, ExpressionDerivativesMatchTheAnalyticOnesCentral) {
  const auto f = make(expression("x0 + A*sin(w*t) - 0.01*ts^3"), Clock::Stage);
  for (auto [t, ts] : {std::pair{1.0, 0.5}, {7.3, 2.0}, {250.0, 10.0}}) {
    const SignalSample s = f->at(t, ts);
    const Closed r = reference(t, ts);
    EXPECT_NEAR(s.value, r.value, 1e-15) << t;
    // at t = 250 s the expression's own rounding of w t (eps w t) adds 5.3 eps w t A / h^2.
    const double large_t = 5.3 * 2.2e-16 * 3.0 * t * 0.02 / (kDerivativeStep * kDerivativeStep);
    EXPECT_NEAR(s.d1, r.d1, kCentralD1 + 1.5 * 2.2e-16 * 3.0 * t * 0.02 / kDerivativeStep) << t;
    EXPECT_NEAR(s.d2, r.d2, kCentralD2 + 10 * large_t) << t;
  }
}

TEST_F(SignalTest, ExpressionDerivativesAtStageEntryLookOnlyForward) {
  // sqrt(ts) is NaN before the stage: a central difference at ts = 0 would be NaN.
  const auto root = make(expression("sqrt(ts + 1)"), Clock::Stage);
  const SignalSample r = root->at(4.0, 0.0);
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  // d/dts sqrt(ts + 1) = 1/2, d2 = -1/4 at ts = 0; 5/6 h^3 |f^(5)| with f^(5)(0) = 105/32.
  EXPECT_NEAR(r.d1, 0.5, kForwardD1 + 0.2 * std::pow(kDerivativeStep, 4) * 105.0 / 32.0 * 10);
  EXPECT_NEAR(r.d2, -0.25, kForwardD2 + 5.0 / 6.0 * std::pow(kDerivativeStep, 3) * 4.0 * 10);
  const auto f = make(expression("x0 + A*sin(w*t) - 0.01*ts^3"), Clock::Stage);
  for (double ts : {0.0, kDerivativeStep}) {
    const SignalSample s = f->at(3.0, ts);
    const Closed c = reference(3.0, ts);
    EXPECT_NEAR(s.d1, c.d1, kForwardD1) << ts;
    EXPECT_NEAR(s.d2, c.d2, kForwardD2) << ts;
  }
}

TEST_F(SignalTest, ExpressionRestoresTheCallersTimeSlots) {
  const auto f = make(expression("t + 10*ts"), Clock::Stage);
  EXPECT_DOUBLE_EQ(f->at(2.0, 0.5).value, 7.0);
  EXPECT_EQ(*t_, -111.0);
  EXPECT_EQ(*ts_, -222.0);
  EXPECT_FALSE(f->integral(2.0, 0.5).has_value());
}

TEST_F(SignalTest, ExpressionSeesTheCallersOtherVariables) {
  const auto f = make(expression("x0 + 0*t"));
  EXPECT_EQ(f->at(1.0, 0.0).value, 0.4);
  *symbols_.find("x0") = 0.7;  // a latch set on stage entry
  EXPECT_EQ(f->at(1.0, 0.0).value, 0.7);
}

TEST_F(SignalTest, ExpressionErrorsNameThePointerAndColumn) {
  try {
    make(expression("x0 + Ax"));
    FAIL() << "compiled";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().pointer, "/stages/1/axes/0/command/x");
    EXPECT_EQ(e.where().column, 6);
    EXPECT_EQ(e.message(), "unknown name 'Ax' (did you mean 'A'?)");
  }
}

TEST_F(SignalTest, SourceContextWithoutStageTime) {
  SymbolTable source;
  source.define("t");
  const auto f = make_signal(expression("2*t"), Clock::Absolute, source, 0);
  EXPECT_DOUBLE_EQ(f->at(1.5, 99.0).value, 3.0);
  EXPECT_NEAR(f->at(1.5, 99.0).d1, 2.0, kCentralD1);
  EXPECT_THROW(make_signal(expression("2*ts"), Clock::Absolute, source, 0), InputError);
}

TEST_F(SignalTest, SumAddsItsTermsAndTheirIntegrals) {
  const auto f = make(sum({constant(1.0), ramp(0.5, 0.0, 2.0), sine(0.0, 0.1, 4.0, 0.2)}));
  const double t = 1.7;
  const SignalSample s = f->at(t, 0.0);
  EXPECT_DOUBLE_EQ(s.value, 1.0 + 2.0 * 1.2 + 0.1 * std::sin(4.0 * t + 0.2));
  EXPECT_DOUBLE_EQ(s.d1, 2.0 + 0.4 * std::cos(4.0 * t + 0.2));
  EXPECT_DOUBLE_EQ(s.d2, -1.6 * std::sin(4.0 * t + 0.2));
  EXPECT_NEAR(*f->integral(t, 0.0), simpson(*f, t, 0.5), 1e-12);
  const auto with_expression = make(sum({constant(1.0), expression("t")}));
  EXPECT_DOUBLE_EQ(with_expression->at(2.0, 0.0).value, 3.0);
  EXPECT_FALSE(with_expression->integral(2.0, 0.0).has_value());
}

TEST_F(SignalTest, SamplingDoesNotAllocate) {
  std::vector<std::unique_ptr<SignalFunction>> signals;
  signals.push_back(make(constant(1.0)));
  signals.push_back(make(step(0.5, 0.0, 1.0)));
  signals.push_back(make(ramp(0.5, 0.0, 1.0)));
  signals.push_back(make(sine(0.0, 1.0, 2.0, 0.0)));
  signals.push_back(make(noise(1.0, 50.0, 20.0, 1)));
  signals.push_back(make(expression("x0 + A*sin(w*t) - 0.01*ts^3"), Clock::Stage));
  signals.push_back(make(sum({sine(0.0, 1.0, 2.0, 0.0), expression("ts")}), Clock::Stage));
  double sink = 0.0;
  const auto count = test::allocations_during([&] {
    for (int i = 0; i < 200; ++i) {
      for (const auto& f : signals) {
        sink += f->at(i * 1e-3, i * 5e-4).d2;
        sink += f->integral(i * 1e-3, i * 5e-4).value_or(0.0);
      }
    }
  });
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hic::expr
