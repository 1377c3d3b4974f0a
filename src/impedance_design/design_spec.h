#pragma once
// A design problem (docs/design.md, schemas/design.schema.json): which manipulator impedance
// parameters of one stage and axis of a base scenario stay dual, stable, passive and fast for
// every environment of a range, at a given controller rate. Plain data, filled by
// design_loader.h; every field that came from the file keeps its JSON pointer.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace hic::impedance_design {

enum class Spacing { Linear, Logarithmic };

// One scenario parameter varied over [low, high] in `points` values (`points` is 0 for a free
// parameter the optimiser alone searches: it is not an axis of the chart).
struct ParameterRange {
  std::string name;
  double low = 0.0, high = 0.0;
  Spacing spacing = Spacing::Linear;
  int points = 2;
  std::string pointer;
};

// How the free parameters are searched (docs/design.md, "Search"): the chart's grid over the
// first two, or a bounded optimiser over all of them (NLopt's DIRECT-L, then Subplex from its
// best point) followed by the chart's grid through the optimum.
struct SearchSpec {
  enum class Method { Grid, Optimize };
  Method method = Method::Grid;  // Optimize when more than two parameters are free
  int evaluations = 3000;        // the optimiser's budget of candidate evaluations
  double tolerance = 1e-6;       // relative step in the free parameters at which it stops
  std::string pointer;
};

// The environments every candidate must serve: a product of parameter ranges (their 2^n
// corners, or the full grid) or a list of environment impedances (any classes).
struct EnvironmentRange {
  enum class Sampling { Corners, Grid };
  std::vector<ParameterRange> ranges;
  Sampling sampling = Sampling::Corners;
  std::vector<std::string> impedances;  // DSL texts over the scenario's parameters
  std::string pointer;
};

struct Constraints {
  bool duality = true;                   // dual, realisable, continuous loop stable (III-C)
  double radius_margin = 0.0;            // delta: sampled spectral radius <= 1 - delta
  std::optional<double> max_steady_state_error;  // |e_ss| of the step (m/s or N, eqs. 7/9)
  std::optional<double> max_overshoot_percent;   // of the sampled step response
  std::optional<double> max_settling_time;       // s, of the sampled step response
  std::optional<double> max_peak_force;          // N, |F| of the sampled step response
  std::optional<double> min_bandwidth;           // Hz, -3 dB of the sampled closed loop
  // Colgate-Schenkel passivity of the sampled controller port (docs/design.md).
  bool passivity = false;      // enforce it
  bool show_passivity = false;  // draw its boundary on the chart (true when passivity given)
  double robot_damping = 0.0;  // N s/m, the robot's physical damping b
  std::string pointer;
};

enum class Objective {
  SettlingEstimate,  // min over candidates of the worst 4 T / -ln(rho): the slowest mode
  SettlingTime,      // of the sampled step response, worst environment
  PassivityMargin,   // max of b - b_required
};
const char* to_string(Objective objective);

struct DesignSpec {
  std::string file;      // the design file, for messages
  std::string name, description;
  std::string scenario_file;          // resolved path of the base scenario
  nlohmann::json scenario_document;   // parsed once
  scenario::Scenario base;            // loaded once, without overrides
  std::string stage;                  // stage name
  int axis = 1;                       // 1-based
  double sample_rate = scenario::ControllerSpec{}.sample_rate;  // Hz (replaces the scenario's)
  int delay_samples = 0;              // whole samples between measurement and actuation
  EnvironmentRange environment;
  std::vector<ParameterRange> free;   // two or more: the first two are the chart's x and y axes
  SearchSpec search;
  Constraints constraints;
  Objective objective = Objective::SettlingEstimate;
  double step = 1.0;  // amplitude of the step (N or m/s) for e_ss, overshoot, peak force
  double verify_tolerance = 0.05;  // relative disagreement of simulation and prediction
  bool verify = true;
};

}  // namespace hic::impedance_design
