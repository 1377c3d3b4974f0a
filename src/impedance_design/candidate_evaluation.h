#pragma once
// One candidate design (values of the free parameters) against every environment of the
// range: the constraints of docs/design.md, each from the library that owns it — duality,
// realisability, continuous stability and the step error of eqs. 7/9 (algebra/duality.h), the
// sampled-data verdict and spectral radius of the minimal realisation (analysis/sampled_data.h),
// the sampled step response (step_prediction.h) and the Colgate-Schenkel passivity of the
// controller port (passivity.h).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analysis/sampled_data.h"
#include "impedance_design/design_spec.h"
#include "impedance_design/environment_cases.h"
#include "impedance_design/step_prediction.h"

namespace hic::impedance_design {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One candidate, one environment.
struct PairResult {
  bool dual = false, realizable = false, continuous_stable = false;
  bool sampled_ok = false;   // stable or marginal at the design rate
  double spectral_radius = kNaN;
  std::optional<double> steady_state_error;  // per unit step (m/s or N), eqs. 7/9
  std::optional<StepPrediction> step;        // when a constraint, the objective or detail asks
  double bandwidth = kNaN;  // Hz (closed_loop_bandwidth.h), when the constraint or detail asks
  bool feasible = false;
  double violation = 0.0;  // the failed constraints' summed relative excess (0 when feasible)
  std::string reason;  // the first failed constraint ("" when feasible); detailed mode only
};

struct CandidateResult {
  std::vector<double> values;      // the free parameters, in the file's order
  std::vector<PairResult> pairs;   // per environment
  double required_damping = kNaN;  // N s/m, Colgate-Schenkel's right-hand side
  double passivity_margin = kNaN;  // b - required (N s/m)
  bool feasible = false;           // every pair feasible, and passive when enforced
  double violation = 0.0;          // summed over the pairs and the passivity constraint
  double worst_radius = kNaN;      // the largest spectral radius over the environments
  int worst = -1;                  // the environment that decides the objective
  double objective = kNaN;         // NaN when infeasible (and for the passivity objective, b - req)
};

// The settling estimate of the slowest mode: t = -ln(0.02) T / -ln(rho) (s).
double settling_estimate(double spectral_radius, double T);

class CandidateEvaluator {
 public:
  explicit CandidateEvaluator(const DesignSpec& spec);
  const DesignSpec& spec() const { return *spec_; }
  const std::vector<EnvironmentCase>& environments() const { return environments_; }
  double robot_mass() const { return port_.robot_mass; }
  // `detailed`: every pair's step response and failure reasons (for the table), not only
  // what feasibility and the objective need.
  // `values`: one per free parameter, in the file's order (std::invalid_argument otherwise).
  CandidateResult evaluate(const std::vector<double>& values, bool detailed = false) const;
  // The same for a design of exactly two free parameters.
  CandidateResult evaluate(double x, double y, bool detailed = false) const {
    return evaluate(std::vector<double>{x, y}, detailed);
  }
  // The manipulator impedance for the free values (the base scenario's Zm text).
  Rational manipulator(const std::vector<double>& values) const;
  Rational manipulator(double x, double y) const { return manipulator(std::vector<double>{x, y}); }
  // Whether feasible `a` beats feasible `b` on the objective (a settling time is minimised, a
  // passivity margin maximised); NaN never beats a number. Ties keep the earlier candidate.
  bool better(const CandidateResult& a, const CandidateResult& b) const;

 private:
  PairResult evaluate_pair(const analysis::SampledPort& port, std::size_t environment,
                           const design::ZremRealization* law, bool detailed) const;
  bool needs_step() const;

  const DesignSpec* spec_;
  std::vector<EnvironmentCase> environments_;
  // The environment side of each sampled loop, built once (none: Ze cannot be sampled, and
  // plant_errors_ says why).
  std::vector<std::optional<analysis::SampledPlant>> plants_;
  std::vector<std::string> plant_errors_;
  analysis::SampledPort port_;  // robot mass, mode, rate, method, delay of the design's axis
};

}  // namespace hic::impedance_design
