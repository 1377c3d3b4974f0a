#pragma once
// The environments of a design's range (design_spec.h) as impedances: the 2^n corners or the
// full grid of the parameter ranges, or the listed impedances, each parsed with the base
// scenario's parameters.
#include <string>
#include <utility>
#include <vector>

#include "algebra/rational.h"
#include "impedance_design/design_spec.h"

namespace hic::impedance_design {

struct EnvironmentCase {
  std::string label;                                 // "k=500", or the impedance text
  std::vector<std::pair<std::string, double>> values;  // the range's parameters
  std::string text;                                  // Ze as written
  Rational Ze;                                       // N s/m
};

// The values of one range (its corners: low and high; or its grid).
std::vector<double> range_values(const ParameterRange& range, bool corners_only);

// Throws InputError at the range's pointer when an environment does not parse.
std::vector<EnvironmentCase> environment_cases(const DesignSpec& spec);

// The design's axis of the base scenario (the loader has checked it exists).
const scenario::AxisStage& design_axis(const DesignSpec& spec);

}  // namespace hic::impedance_design
