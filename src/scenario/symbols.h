#pragma once
// The names an expression may use, by context. The loader checks every expression against
// these lists when the file is read; the simulation binds exactly these names to its signals.
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hic::scenario {

enum class ExpressionContext {
  Source,   // environment sources: t, parameters
  Command,  // stage commands: t, ts, parameters, the stage's latches
  Measure   // guards and latches: t, ts, parameters, measured signals, latches before it
};

// Measured signals of axis i (1-based): x{i} m, v{i} m/s, F{i} N, and the commands in force
// xm{i} m, vm{i} m/s, Fm{i} N; for the arm also q1 rad, q2 m;
// for a serial chain q1..qn (rad or m by joint type).
std::vector<std::string> measured_symbols(const Scenario& scenario);

// Every name usable in `context` inside `stage`; for Measure, only the latches of the stage
// that come before `latch_limit` (pass stage.latches.size() for guards).
std::vector<std::string> symbols_for(const Scenario& scenario, const Stage* stage,
                                     ExpressionContext context, std::size_t latch_limit);

}  // namespace hic::scenario
