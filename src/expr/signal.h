#pragma once
// Runtime signals of time built from scenario::Signal: commands (stage clock) and
// environment sources (absolute clock), with their first two time derivatives and, where a
// closed form exists, their integral.
#include <cstdint>
#include <memory>
#include <optional>

#include "expr/symbol_table.h"
#include "scenario/scenario.h"

namespace hic::expr {

// The time a built-in signal kind is a function of: absolute time t (environment sources) or
// stage time ts (stage commands; ts = 0 on entry to the stage).
enum class Clock { Absolute, Stage };

struct SignalSample {
  double value = 0.0;  // units of the signal
  double d1 = 0.0;     // d value / dt, units per s
  double d2 = 0.0;     // d^2 value / dt^2, units per s^2
};

class SignalFunction {
 public:
  explicit SignalFunction(Clock clock) : clock_(clock) {}
  virtual ~SignalFunction() = default;
  SignalFunction(const SignalFunction&) = delete;
  SignalFunction& operator=(const SignalFunction&) = delete;

  // The signal at absolute time t (s) and stage time ts (s). Never allocates.
  virtual SignalSample at(double t, double ts) const = 0;

  // Integral of the value over the signal's clock from its origin (t = 0, or stage entry
  // ts = 0) to now, units s, when known in closed form: constant, step, ramp, sine, noise
  // and sums of those. nullopt for expressions (and sums containing one).
  virtual std::optional<double> integral(double t, double ts) const;

  Clock clock() const { return clock_; }

 protected:
  double clock_time(double t, double ts) const { return clock_ == Clock::Absolute ? t : ts; }

 private:
  Clock clock_;
};

// Builds the runtime signal. Expression kinds are compiled against `symbols`, which the caller
// has filled (t, ts, parameters, latches, ...) and keeps alive and owns: at(t, ts) writes t
// and ts into the table's `t` and `ts` slots (when defined) while it evaluates and restores
// their previous contents before returning. Noise is the multisine of expr/multisine.h seeded
// from (scenario_seed, noise.seed). Throws hic::InputError (with the signal's pointer) for an
// invalid expression or noise specification.
//
// Expression derivatives are finite differences of five evaluations at tau + k h,
// h = kDerivativeStep = 2^-12 s (about 0.24 ms; a power of two, so tau + k h is exact), with
// k = -2..2 (central, 4th order), or k = 0..4 (forward) while the clock time tau < 2h, so that
// nothing is evaluated before the clock's origin. Both t and ts are shifted by k h.
// Error bounds for a signal of amplitude |f| and angular frequency w (rad/s), eps = 2.2e-16:
//   central  d1: h^4 w^5 |f| / 30   + 1.5 eps |f| / h     (w = 10 rad/s: 1e-11 |f| per s)
//            d2: h^4 w^6 |f| / 90   + 5.3 eps |f| / h^2   (w = 10 rad/s: 2e-8 |f| per s^2)
//   forward  d1: h^4 w^5 |f| / 5    + 10.7 eps |f| / h    (w = 10 rad/s: 8e-11 |f| per s)
//            d2: 5/6 h^3 w^5 |f|    + 26.7 eps |f| / h^2  (w = 10 rad/s: 1.3e-6 |f| per s^2)
// The relative error of the central derivatives reaches 1e-4 near w = 1000 rad/s, of the
// forward ones near w = 200 rad/s. Kinks (min, step, ?:) are smeared over 4h.
std::unique_ptr<SignalFunction> make_signal(const scenario::Signal& signal, Clock clock,
                                            SymbolTable& symbols, std::uint64_t scenario_seed);

// The finite-difference step of expression derivatives, s.
inline constexpr double kDerivativeStep = 0x1.0p-12;

}  // namespace hic::expr
