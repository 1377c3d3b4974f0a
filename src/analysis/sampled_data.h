#pragma once
// Sampled-data stability of one one-DOF port as the simulator runs it (docs/analysis.md):
// the continuous plant m_r xdd = u - F, F = Ze (v - v_e) - F_e, Ze = Me s + Zr, driven by
// the actuation u held over each sample (zero-order hold, exact via the matrix exponential);
// x, v, F sampled at t_k under the held u_{k-1}; the outer loop realised exactly as
// design/zrem_realization.h does (M, K0 on position, the discrete `rest` filter); the inner loop
// u_k = m_r a_k + F_k (eq. 3). The discrete closed loop is xi_{k+1} = Phi xi_k + Gamma w_k with
// xi = [x, v, Zr states, rest-filter states, delayed actuations (a loop delay),
// u_{k-1} (only when Me != 0)] and commands
// w = [x_m, v_m, dv_m/dt, F_m].
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "algebra/duality.h"
#include "algebra/rational.h"
#include "algebra/state_space.h"
#include "design/zrem_realization.h"
#include "scenario/scenario.h"

namespace hic::engine {
struct Model;  // engine/model.h
}

namespace hic::analysis {

// A discrete mode counts as stable when |z| < 1 - kDiscreteStabilityTolerance: a mode that
// decays by less than 1e-9 per sample (a time constant beyond 1e6 s at 1 kHz) does not decay
// at all, and eigenvalue round-off of the small, well-scaled Phi is ~1e-14.
inline constexpr double kDiscreteStabilityTolerance = 1e-9;

// One axis of one stage as the sampled controller sees it.
struct SampledPort {
  double robot_mass = 1.0;  // kg, m_r behind the inner loop (for the arm: D_ii, see docs)
  Rational Ze;              // N s/m, environment
  Rational Zm;              // N s/m, manipulator design (eqs. 16, 22)
  std::string zm_text;      // as written, for messages
  std::string pointer;      // JSON pointer of the design, for messages
  ControlMode mode = ControlMode::Position;
  double sample_rate = scenario::ControllerSpec{}.sample_rate;  // Hz
  scenario::ControllerSpec::Discretization method =
      scenario::ControllerSpec::Discretization::Tustin;
  // Whole samples between a measurement and the actuation it computes (the scenario's
  // controller.delay_samples, or a design study's). Each adds one state u_{k-j}.
  int delay_samples = 0;
};

// Indices of the command inputs (columns of Gamma).
enum CommandInput { kInputXm = 0, kInputVm = 1, kInputAm = 2, kInputFm = 3 };

struct SampledLoop {
  Eigen::MatrixXd Phi;    // (n x n)
  Eigen::MatrixXd Gamma;  // (n x 4): x_m (m), v_m (m/s), dv_m/dt (m/s^2), F_m (N)
  Eigen::RowVectorXd Cv;  // v_k = Cv xi_k (m/s)
  Eigen::RowVectorXd CF;  // F_k = CF xi_k (N)
  double T = 1e-3;        // s, sample period
  // True when the design has no position feedback (K0 = 0): x_{k+1} = x_k + (...) and no
  // other state depends on x, so Phi has the eigenvalue 1 of x = integral of v, which no
  // input-output map sees (the continuous analysis cancels the same mode).
  bool position_integrator_decoupled = false;
};

// Throws InputError (at port.pointer) when Zm cannot be realised or Ze is improper by more
// than one power of s.
SampledLoop build_sampled_loop(const SampledPort& port);

// The two halves of the loop, for studies that pair many laws with a few environments
// (impedance_design/): the environment side depends on Ze, the robot mass and the rate only,
// the realised law on Zm and the rate only. build_sampled_loop(port) is
// build_sampled_loop(port, build_sampled_plant(port), realize_port_law(port)).
struct SampledPlant {
  double T = 1e-3;       // s
  double Me = 0.0;       // kg, the environment's mass term
  StateSpace zr;         // Zr of Ze = Me s + Zr, continuous
  StateSpace discrete;   // [x, v, Zr states] under the zero-order hold
};
SampledPlant build_sampled_plant(const SampledPort& port);
design::ZremRealization realize_port_law(const SampledPort& port);
SampledLoop build_sampled_loop(const SampledPort& port, const SampledPlant& plant,
                               const design::ZremRealization& law);

// Discrete frequency response at omega (rad/s, 0 < omega < pi/T) of the sampled output
// (v or F) to a sampled sinusoidal command: for v/v_m the commands x_m = v_m/(j omega) and
// dv_m/dt = j omega v_m go with it, as eq. (6) assumes.
enum class SampledOutput { Velocity, Force };
std::complex<double> sampled_response(const SampledLoop& loop, SampledOutput output,
                                      ControlMode mode, double omega);

enum class SampledVerdict {
  Stable,              // every mode inside the unit circle
  // Every input-output mode inside the unit circle, and a hidden mode (one that the commands
  // do not excite or the outputs x, v, F do not see) on it, without a Jordan chain: a
  // conserved combination of states, such as the environment's rest position when both the
  // robot and the environment spring integrate the same velocity. It holds its initial
  // value; the run stays bounded. Counts as passing.
  Marginal,
  UnstableSampled,     // stable in continuous time, unstable at this rate: a failure
  UnstableContinuous,  // unstable already in continuous time (check-duality says so too)
  NotRealizable,       // Zm cannot be run by the controller
};
std::string to_string(SampledVerdict verdict);  // "stable", "unstable at this sample rate", ...

struct SampledDataResult {
  SampledVerdict verdict = SampledVerdict::NotRealizable;
  bool continuous_stable = false;  // roots of the reduced numerator of Zm + Ze (duality.h)
  double sample_rate = 0.0;        // Hz
  double spectral_radius = 0.0;    // over the input-output modes (the minimal realisation)
  // Of the minimal realisation from the commands to x, v, F (analysis/kalman_decomposition.h),
  // largest |z| first; the excluded integrator mode omitted.
  std::vector<std::complex<double>> eigenvalues;
  // The modes the minimal realisation removed (uncontrollable from the commands, or not seen
  // by x, v, F), largest |z| first; hidden_radius is their largest |z| (0 when none).
  std::vector<std::complex<double>> hidden_eigenvalues;
  double hidden_radius = 0.0;
  bool integrator_mode_excluded = false;  // the z = 1 of x = integral of v, see above
  std::string message;                    // one sentence for the user; names the failure
  // Stable and marginally stable designs pass: the run stays bounded.
  bool ok() const {
    return verdict == SampledVerdict::Stable || verdict == SampledVerdict::Marginal;
  }
};

// The verdict at port.sample_rate.
SampledDataResult sampled_data_stability(const SampledPort& port);
// The same on a loop built for `port`, with the continuous verdict already known (the
// closed-loop stability of check_duality).
SampledDataResult sampled_data_stability(const SampledPort& port, const SampledLoop& loop,
                                         bool continuous_stable);

// Searches for the edge of stability around the given design (docs/analysis.md):
//  - min_sample_rate: scanning down (or up, when unstable) from the nominal rate by factors
//    of 2, then bisecting in log(rate) to 1e-6 relative; the smallest rate found stable.
//  - max_stiffness: for an environment with a spring term Ke/s (a simple pole at s = 0), the
//    same search on a factor kappa of Ke alone (Ze = kappa Ke/s + rest); the largest
//    kappa Ke found stable.
struct StabilityEdges {
  std::optional<double> min_sample_rate;  // Hz
  std::optional<double> stiffness;        // N/m, the environment's Ke
  std::optional<double> max_stiffness;    // N/m
  std::string note;                       // why an edge is missing
};
StabilityEdges stability_edges(const SampledPort& port);

// The ports of a compiled scenario: one per stage and axis, each with the effective mass the
// compiled plant states for its task axis (plants/plant_model.h: the port's robot mass, the
// diagonal of the task inertia at the initial position) and the stage's declared Ze.
struct ScenarioPort {
  std::string stage;
  int axis = 1;  // 1-based
  SampledPort port;
};
std::vector<ScenarioPort> scenario_ports(const engine::Model& model);

}  // namespace hic::analysis
