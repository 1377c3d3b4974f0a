#include "expr/signal.h"
#include <algorithm>

#include <cmath>
#include <utility>
#include <vector>

#include "common/error.h"
#include "expr/expression.h"
#include "expr/multisine.h"

namespace hic::expr {

std::optional<double> SignalFunction::integral(double, double) const {
  return std::nullopt;
}

namespace {

using scenario::Signal;

class ConstantSignal final : public SignalFunction {
 public:
  ConstantSignal(Clock clock, double value) : SignalFunction(clock), value_(value) {}
  SignalSample at(double, double) const override { return {value_, 0.0, 0.0}; }
  std::optional<double> integral(double t, double ts) const override {
    return value_ * clock_time(t, ts);
  }

 private:
  double value_;
};

// before for tau < time, after from time on; the jump is not differentiated.
class StepSignal final : public SignalFunction {
 public:
  StepSignal(Clock clock, const Signal& s)
      : SignalFunction(clock), time_(s.time), before_(s.before), after_(s.after) {}
  SignalSample at(double t, double ts) const override {
    return {clock_time(t, ts) < time_ ? before_ : after_, 0.0, 0.0};
  }
  std::optional<double> integral(double t, double ts) const override {
    return antiderivative(clock_time(t, ts)) - antiderivative(0.0);
  }

 private:
  double antiderivative(double tau) const {
    return tau < time_ ? before_ * tau : before_ * time_ + after_ * (tau - time_);
  }
  double time_, before_, after_;
};

// offset until time, then offset + slope (tau - time); d1 is the right derivative at time.
class RampSignal final : public SignalFunction {
 public:
  RampSignal(Clock clock, const Signal& s)
      : SignalFunction(clock), time_(s.time), slope_(s.slope), offset_(s.offset) {}
  SignalSample at(double t, double ts) const override {
    const double tau = clock_time(t, ts);
    if (tau < time_) return {offset_, 0.0, 0.0};
    return {offset_ + slope_ * (tau - time_), slope_, 0.0};
  }
  std::optional<double> integral(double t, double ts) const override {
    return antiderivative(clock_time(t, ts)) - antiderivative(0.0);
  }

 private:
  double antiderivative(double tau) const {
    const double late = tau > time_ ? tau - time_ : 0.0;
    return offset_ * tau + 0.5 * slope_ * late * late;
  }
  double time_, slope_, offset_;
};

// offset + amplitude sin(omega tau + phase)
class SineSignal final : public SignalFunction {
 public:
  SineSignal(Clock clock, const Signal& s)
      : SignalFunction(clock),
        offset_(s.offset),
        amplitude_(s.amplitude),
        omega_(s.omega),
        phase_(s.phase) {}
  SignalSample at(double t, double ts) const override {
    const double angle = omega_ * clock_time(t, ts) + phase_;
    const double sin = std::sin(angle);
    const double cos = std::cos(angle);
    return {offset_ + amplitude_ * sin, amplitude_ * omega_ * cos,
            -amplitude_ * omega_ * omega_ * sin};
  }
  std::optional<double> integral(double t, double ts) const override {
    const double tau = clock_time(t, ts);
    return offset_ * tau + sine_integral(amplitude_, omega_, phase_, tau);
  }

 private:
  double offset_, amplitude_, omega_, phase_;
};

class NoiseSignal final : public SignalFunction {
 public:
  NoiseSignal(Clock clock, Multisine noise) : SignalFunction(clock), noise_(std::move(noise)) {}
  SignalSample at(double t, double ts) const override {
    SignalSample s;
    noise_.evaluate(clock_time(t, ts), s.value, s.d1, s.d2);
    return s;
  }
  std::optional<double> integral(double t, double ts) const override {
    return noise_.integral(clock_time(t, ts));
  }

 private:
  Multisine noise_;
};

class ExpressionSignal final : public SignalFunction {
 public:
  ExpressionSignal(Clock clock, Expression expression, double* t_slot, double* ts_slot)
      : SignalFunction(clock),
        expression_(std::move(expression)),
        t_slot_(t_slot),
        ts_slot_(ts_slot),
        timeless_(!uses(expression_, "t") && !uses(expression_, "ts")) {}

  SignalSample at(double t, double ts) const override {
    // Without t or ts the value is constant while the stage lasts (parameters and latches
    // do not change): no differences to take.
    if (timeless_) return {expression_.evaluate(), 0.0, 0.0};
    const double saved_t = t_slot_ ? *t_slot_ : 0.0;
    const double saved_ts = ts_slot_ ? *ts_slot_ : 0.0;
    const SignalSample sample = differentiate(t, ts);
    if (t_slot_) *t_slot_ = saved_t;
    if (ts_slot_) *ts_slot_ = saved_ts;
    return sample;
  }

  // A timeless expression integrates in closed form: value times the clock time.
  std::optional<double> integral(double t, double ts) const override {
    if (!timeless_) return std::nullopt;
    return expression_.evaluate() * clock_time(t, ts);
  }

 private:
  static bool uses(const Expression& e, std::string_view name) {
    const auto& used = e.used_names();
    return std::find(used.begin(), used.end(), name) != used.end();
  }

  double value_at(double t, double ts, double shift) const {
    if (t_slot_) *t_slot_ = t + shift;
    if (ts_slot_) *ts_slot_ = ts + shift;
    return expression_.evaluate();
  }

  SignalSample differentiate(double t, double ts) const {
    constexpr double h = kDerivativeStep;
    const double f0 = value_at(t, ts, 0.0);
    if (clock_time(t, ts) >= 2.0 * h) {
      const double fm2 = value_at(t, ts, -2.0 * h), fm1 = value_at(t, ts, -h);
      const double fp1 = value_at(t, ts, h), fp2 = value_at(t, ts, 2.0 * h);
      // f' = (f-2 - 8 f-1 + 8 f1 - f2) / 12h;  f'' = (-f-2 + 16 f-1 - 30 f0 + 16 f1 - f2) / 12h^2
      return {f0, (fm2 - 8.0 * fm1 + 8.0 * fp1 - fp2) / (12.0 * h),
              (-fm2 + 16.0 * fm1 - 30.0 * f0 + 16.0 * fp1 - fp2) / (12.0 * h * h)};
    }
    const double f1 = value_at(t, ts, h), f2 = value_at(t, ts, 2.0 * h);
    const double f3 = value_at(t, ts, 3.0 * h), f4 = value_at(t, ts, 4.0 * h);
    // f' = (-25 f0 + 48 f1 - 36 f2 + 16 f3 - 3 f4) / 12h
    // f'' = (35 f0 - 104 f1 + 114 f2 - 56 f3 + 11 f4) / 12h^2
    return {f0, (-25.0 * f0 + 48.0 * f1 - 36.0 * f2 + 16.0 * f3 - 3.0 * f4) / (12.0 * h),
            (35.0 * f0 - 104.0 * f1 + 114.0 * f2 - 56.0 * f3 + 11.0 * f4) / (12.0 * h * h)};
  }

  Expression expression_;
  double* t_slot_;   // nullptr when the table has no `t`
  double* ts_slot_;  // nullptr when the table has no `ts`
  bool timeless_;
};

class SumSignal final : public SignalFunction {
 public:
  SumSignal(Clock clock, std::vector<std::unique_ptr<SignalFunction>> terms)
      : SignalFunction(clock), terms_(std::move(terms)) {}
  SignalSample at(double t, double ts) const override {
    SignalSample sum;
    for (const auto& term : terms_) {
      const SignalSample s = term->at(t, ts);
      sum.value += s.value;
      sum.d1 += s.d1;
      sum.d2 += s.d2;
    }
    return sum;
  }
  std::optional<double> integral(double t, double ts) const override {
    double sum = 0.0;
    for (const auto& term : terms_) {
      const auto part = term->integral(t, ts);
      if (!part) return std::nullopt;
      sum += *part;
    }
    return sum;
  }

 private:
  std::vector<std::unique_ptr<SignalFunction>> terms_;
};

std::unique_ptr<SignalFunction> make_expression(const Signal& signal, Clock clock,
                                                SymbolTable& symbols) {
  try {
    Expression expression(signal.expression, symbols);
    return std::make_unique<ExpressionSignal>(clock, std::move(expression), symbols.find("t"),
                                              symbols.find("ts"));
  } catch (const InputError& error) {
    throw error.within({}, signal.pointer);
  }
}

}  // namespace

std::unique_ptr<SignalFunction> make_signal(const Signal& signal, Clock clock, SymbolTable& symbols,
                                            std::uint64_t scenario_seed) {
  switch (signal.kind) {
    case Signal::Kind::Constant:
      return std::make_unique<ConstantSignal>(clock, signal.value);
    case Signal::Kind::Step:
      return std::make_unique<StepSignal>(clock, signal);
    case Signal::Kind::Ramp:
      return std::make_unique<RampSignal>(clock, signal);
    case Signal::Kind::Sine:
      return std::make_unique<SineSignal>(clock, signal);
    case Signal::Kind::Noise:
      return std::make_unique<NoiseSignal>(
          clock, make_multisine(signal.noise, scenario_seed, signal.pointer));
    case Signal::Kind::Expression:
      return make_expression(signal, clock, symbols);
    case Signal::Kind::Sum: {
      std::vector<std::unique_ptr<SignalFunction>> terms;
      for (const auto& term : signal.terms) {
        terms.push_back(make_signal(term, clock, symbols, scenario_seed));
      }
      return std::make_unique<SumSignal>(clock, std::move(terms));
    }
  }
  throw InputError("unknown signal kind", Location{{}, signal.pointer, std::nullopt});
}

}  // namespace hic::expr
