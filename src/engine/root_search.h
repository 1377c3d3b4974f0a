#pragma once
// Event location inside one accepted step of a one-step scheme (erk, rk4): the earliest falling
// crossing of the watched root functions, found on the step's interpolant by the Illinois
// method (a regula falsi that halves the stale end's value), as CVODE's rootfinding does.
#include <functional>

#include "plants/plant.h"

namespace hic::sim {

struct RootBracket {
  int count;           // root functions
  const char* active;  // watched (positive when the step started)
  const double* g0;    // at the step's start
  const double* g1;    // at the step's end: a watched function <= 0 there has crossed
};

// y on the step [t, t + h] at t + theta h, theta in [0, 1].
using StepInterpolant = std::function<void(double theta, double* y)>;

// The earliest crossing's theta, bracketed to `width` (in theta) from the far side: the state
// there has the crossing function <= 0. Needs at least one crossed function. tmp (state size)
// and gm (count) are work space.
double earliest_root(const Plant& plant, double t, double h, const RootBracket& bracket,
                     double width, const StepInterpolant& interpolant, double* tmp, double* gm);

}  // namespace hic::sim
