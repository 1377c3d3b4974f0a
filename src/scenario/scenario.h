#pragma once
// The scenario data model: plain structs with defaults, filled by io/scenario_loader from a
// JSON file (schemas/scenario.schema.json, docs/scenario-format.md) and read by the
// simulation and the checks. Nothing here knows about JSON or files.
//
// Every struct that came from the file keeps `pointer`, the JSON pointer (RFC 6901) of its
// object, so that errors found later (at run time) can still name the place.
//
// Units: SI throughout. Positions m, velocities m/s, forces N, times s, rates Hz,
// stiffness N/m, damping N s/m, masses kg, angles rad, inertia kg m^2.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "algebra/duality.h"   // ControlMode
#include "algebra/rational.h"  // Rational

namespace hic::model {
struct LoadedUrdf;  // model/urdf_library.h
}

namespace hic::scenario {

using ParameterMap = std::map<std::string, double, std::less<>>;

// An impedance as written (DSL text or coefficient lists) and as parsed, with the scenario's
// parameters substituted.
struct Impedance {
  std::string text;  // as written, or "num=[...], den=[...]" for coefficient lists
  Rational Z;        // N s/m: F(s) = Z(s) v(s)
  std::string pointer;
};

// Narrow-band noise: a seeded multisine, sum of `components` sines with frequencies drawn
// uniformly in [center - bandwidth/2, center + bandwidth/2] and uniform random phases, scaled
// so that its RMS value is `rms`. Smooth, so the integrator needs no special care, and
// reproducible from (seed, pointer) alone.
struct NoiseSpec {
  double rms = 0.0;        // units of the signal
  double center = 0.0;     // rad/s
  double bandwidth = 0.0;  // rad/s
  int components = 16;
  std::uint64_t seed = 0;  // combined with the scenario seed
};

// A signal of time: a command or an environment source.
// Built-in kinds are functions of the signal's clock: absolute time for environment
// sources, stage time for stage commands. Expressions (muparser syntax) may use `t`
// (absolute time), `ts` (stage time), the scenario's parameters and, in stage commands,
// values latched on entry to the stage.
struct Signal {
  enum class Kind { Constant, Step, Ramp, Sine, Noise, Expression, Sum };
  Kind kind = Kind::Constant;
  double value = 0.0;         // Constant: the value
  double time = 0.0;          // Step: switching time; Ramp: start time (s)
  double before = 0.0;        // Step: value before `time`
  double after = 0.0;         // Step: value from `time` on
  double slope = 0.0;         // Ramp: units per second, from `time` on
  double offset = 0.0;        // Ramp: value until `time`; Sine: added constant
  double amplitude = 0.0;     // Sine
  double omega = 0.0;         // Sine: rad/s
  double phase = 0.0;         // Sine: rad; value = offset + amplitude * sin(omega t + phase)
  NoiseSpec noise;            // Noise
  std::string expression;     // Expression
  std::vector<Signal> terms;  // Sum: the sum of the terms
  std::string pointer;
};

// Commands of one axis in one stage. Position mode: x_m, v_m, a_m = dv_m/dt (eq. 17 needs
// all three); when only `x` is given, v and a are its derivatives; when only `v` is given,
// x is the value at stage entry plus its integral. Force mode: F_m (eq. 23).
struct AxisCommand {
  std::optional<Signal> x;  // m
  std::optional<Signal> v;  // m/s
  std::optional<Signal> a;  // m/s^2
  std::optional<Signal> F;  // N
};

struct AxisStage {
  ControlMode mode = ControlMode::Position;
  Impedance manipulator;  // Zm (eqs. 16, 22)
  Impedance environment;  // Ze seen by this axis in this stage (the design model used by
                          // check-duality; for port plants it is the plant's own Ze)
  AxisCommand command;
  std::string pointer;
};

// Guards fire transitions. They are evaluated at controller samples on the measured signals.
struct Guard {
  enum class Kind {
    Expression,  // fires when `expression` is non-zero
    Settled,     // fires when |expression| <= band has held for `duration` s of stage time
    After,       // fires when stage time >= duration
    All,         // all children fire at the same sample
    Any          // any child fires
  };
  Kind kind = Kind::Expression;
  std::string expression;
  double band = 0.0;
  double duration = 0.0;
  std::vector<Guard> children;
  std::string pointer;
};

inline constexpr const char* kEndStage = "end";  // Transition::to that ends the run

struct Transition {
  Guard when;
  std::string to;  // a stage name, or kEndStage; default: the next stage (or the end)
  std::string pointer;
};

// A value computed once, on entry to the stage, from the measured signals, and usable by
// name in the stage's commands and guards ("hold the position you had at contact").
struct Latch {
  std::string name;
  std::string expression;
  std::string pointer;
};

struct Stage {
  std::string name;
  std::vector<AxisStage> axes;  // one per task axis
  std::vector<Latch> latches;
  std::vector<Transition> transitions;  // checked in order; the first that fires wins
  std::optional<double> timeout;        // s of stage time; exceeding it fails the run
  std::string pointer;
};

// --- plants ---------------------------------------------------------------------------------

// Independent one-DOF ports: the robot after its inverse-dynamics inner loop (eq. 3), a
// physical mass behind it so that the sampled force cancellation is realistic, in contact
// with an environment Ze(s) and sources: F = Ze (v - v_e) - F_e  (eqs. 14, 19, 21).
struct PortEnvironment {
  Impedance impedance;             // Ze
  std::optional<Signal> velocity;  // v_e, m/s (absolute time)
  std::optional<Signal> force;     // F_e, N (absolute time)
  std::string pointer;
};

struct PortPlant {
  double robot_mass = 1.0;                   // kg
  std::vector<PortEnvironment> environment;  // one per axis
};

// The revolute-prismatic arm of Fig. 11 (docs/paper-errata.md, docs/arm-model.md).
struct ArmModelParameters {
  double I1 = 0.0;  // kg m^2, link-1 inertia about joint 1
  double m2 = 0.0;  // kg, point mass at the end of the prismatic link
  double g = 9.81;  // m/s^2, gravity along -x2
};

// Passive spring-damper between wrist and tool; the wrist sensor reads its force.
struct ToolSpec {
  double mass = 0.0;       // kg
  double stiffness = 0.0;  // N/m (isotropic in the plane)
  double damping = 0.0;    // N s/m
};

// The surface x1 = surface_x1 (material at larger x1) with a slot (docs/contact-model.md).
struct SurfaceSpec {
  double surface_x1 = 0.0;       // m
  double hole_x2_low = 0.0;      // m
  double hole_x2_high = 0.0;     // m
  double depth = 0.0;            // m
  double stiffness = 0.0;        // N/m
  double damping = 0.0;          // N s/m
  double mu = 0.0;               // Coulomb friction coefficient
  double viscous = 0.0;          // N s/m, along the face
  double stick_stiffness = 0.0;  // N/m, tangential spring while sticking
  double stick_damping = 0.0;    // N s/m
  std::string pointer;
};

struct Limits2 {
  double low[2] = {0.0, 0.0};
  double high[2] = {0.0, 0.0};
};

struct ArmPlant {
  ArmModelParameters plant;             // the physical arm
  ArmModelParameters controller_model;  // what the inner loop believes (default: = plant)
  ToolSpec tool;
  std::optional<SurfaceSpec> surface;
  std::optional<std::vector<double>> torque_limit;  // |u1| N m, |u2| N
  std::optional<Limits2> joint_limits;              // q1 rad, q2 m
};

// A serial chain read from a URDF file (docs/serial-chain.md), carrying the same passive tool
// as the arm, in a task space of 2 or 3 of the tool point's base-frame coordinates.
// The half-space x . normal <= point . normal is free; material lies on the far side.
struct TableSpec {
  double point[3] = {0.0, 0.0, 0.0};   // m, a point of the plane
  double normal[3] = {0.0, 0.0, 1.0};  // unit, pointing out of the material
  double stiffness = 0.0;              // N/m
  double damping = 0.0;                // N s/m
  double viscous = 0.0;                // N s/m, along the face
  std::string pointer;
};

// One solid of the serial chain's 3-D contact geometry (docs/contact-3d.md), axis-aligned in
// the base frame; the loader has checked it. Material fields as the planar surface's.
struct ContactSolidSpec {
  enum class Kind { half_space, box, box_with_hole } kind = Kind::half_space;
  double point[3] = {0.0, 0.0, 0.0};   // m, half-space: a point of its plane
  double normal[3] = {0.0, 0.0, 1.0};  // unit, half-space: out of the material
  double min[3] = {0.0, 0.0, 0.0};     // m, boxes: lower corner
  double max[3] = {0.0, 0.0, 0.0};     // m, boxes: upper corner (top face z = max[2])
  bool round_hole = true;              // box_with_hole: round, else rectangular
  double hole_center[2] = {0.0, 0.0};  // m, (x, y) of the hole's axis
  double hole_size[2] = {0.0, 0.0};    // m, rectangular hole: widths along x and y
  double hole_radius = 0.0;            // m, round hole
  double hole_depth = 0.0;             // m, below the top face (blind)
  double stiffness = 0.0;              // N/m
  double damping = 0.0;                // N s/m
  double mu = 0.0;                     // 1, Coulomb (static = kinetic)
  double viscous = 0.0;                // N s/m, while slipping
  double stick_stiffness = 0.0;        // N/m, while sticking
  double stick_damping = 0.0;          // N s/m
  std::string pointer;
};

// Overrides of the serial chain's joint stops (docs/serial-chain.md, "Joint stops"); each
// list has one entry per moving joint. Absent: the URDF's <limit lower upper> of revolute and
// prismatic joints, the default stiffness of plants/joint_stops.h, critical damping.
struct JointStopsSpec {
  std::optional<std::vector<double>> stiffness;  // N m/rad | N/m, > 0
  std::optional<std::vector<double>> damping;    // N m s/rad | N s/m, >= 0
  // [low, high] rad|m, or none (no stop on that joint); replaces the URDF's limits
  std::optional<std::vector<std::optional<std::pair<double, double>>>> limits;
  std::string pointer;
};

// A rigid payload fixed to the tip link (docs/serial-chain.md, "Links below the tip and
// payload"), part of the arm: the plant's chain and the controller's model both carry it.
struct PayloadSpec {
  double mass = 0.0;                    // kg, >= 0
  double center[3] = {0.0, 0.0, 0.0};   // m, centre of mass in the tip link's frame
  // kg m^2 about the centre, in the tip link's frame: ixx, iyy, izz, ixy, ixz, iyz
  double inertia[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

struct SerialChainPlant {
  std::string urdf;                      // the file, resolved against the scenario's folder
  // The file as the loader read and parsed it (null in scenarios built in code): the compiled
  // model takes the chain from here, so that a run reads the URDF once.
  std::shared_ptr<const model::LoadedUrdf> loaded;
  std::string base;                      // link names
  std::string tip;
  std::vector<std::string> joint_names;  // the chain's moving joints (read at load time)
  std::vector<int> task_axes;            // 0 x, 1 y, 2 z of the tool point, in task order
  double gravity[3] = {0.0, 0.0, -9.81};  // m/s^2 in the base frame
  double tool_offset[3] = {0.0, 0.0, 0.0};  // m, tool point in the tip link's frame
  double controller_mass_scale = 1.0;   // the inner loop's model: link inertias times this
  bool lump_below_tip = true;  // "below_tip": "lump" (the links below ride on the tip) or "drop"
  PayloadSpec payload;                  // none: mass 0
  std::vector<double> posture;          // rad|m: IK start and null-space posture q0 (default 0)
  double posture_stiffness = 0.0;       // N m/rad (form torque) or 1/s^2 (acceleration)
  double posture_damping = 0.0;         // N m s/rad (torque) or 1/s (acceleration)
  bool posture_acceleration = false;    // "form": "acceleration" (docs/serial-chain.md)
  double manipulability_threshold = 1e-3;  // below it the pseudo-inverse is damped
  double max_damping = 0.05;               // lambda_max
  ToolSpec tool;
  std::optional<SurfaceSpec> surface;  // two-axis tasks: the surface with a hole (task plane)
  std::optional<TableSpec> table;      // three-axis tasks: a half-space
  std::vector<ContactSolidSpec> contacts;  // three-axis tasks: solids (not with `table`)
  std::optional<std::vector<double>> torque_limit;  // per joint; default: the URDF's efforts
  JointStopsSpec joint_stops;                       // overrides of the URDF's joint stops
  std::string pointer;
  int joints() const { return static_cast<int>(joint_names.size()); }
};

// A plant of a kind registered by the program (plants/plant_registry.h, docs/engine.md): its
// scenario object, checked by the kind at load time, is kept as JSON text for the kind to read.
struct ExtensionPlant {
  std::string kind;  // the registered name
  std::string json;  // the scenario's "plant" object, serialised
  int joints = 0;    // from the kind's check: q1..qn for the guards
  std::string pointer;
};

using Plant = std::variant<PortPlant, ArmPlant, SerialChainPlant, ExtensionPlant>;

// --- controller and solver -----------------------------------------------------------------

// --- joint-space tracking controllers (VSMFC, computed torque; docs/vsmfc.md) ---------------
// Units per joint i: joint 1 rad (torque N m), joint 2 m (force N). "rad|m" below means the
// joint's own unit.

// One joint of a joint-space tracking controller: the reference model (3a) for that joint,
//   qr_dd = Ar1 qr + Ar2 qr_d + Br2 r                (from wn, zeta: -wn^2, -2 zeta wn, wn^2)
// driven by r(t), and the gains of the controller in use.
struct JointTrackingSpec {
  double Ar1 = 0.0;                        // 1/s^2 (< 0 for a stable model)
  double Ar2 = 0.0;                        // 1/s   (< 0)
  double Br2 = 0.0;                        // 1/s^2
  Signal r;                                // rad|m, reference input, absolute clock (t, parameters)
  std::optional<double> initial_position;  // rad|m, qr(0); default: the arm's q(0)
  double initial_velocity = 0.0;           // rad/s|m/s, qr_d(0)
  // VSMFC: s = c e + e_d (eq. 6 with G = [C I]), e = qr - q (eq. 5)
  double c = 0.0;    // 1/s (> 0): the sliding dynamics e_d = -c e
  double eta = 0.0;  // rad/s^2|m/s^2 (> 0): reaching rate, s ds/dt <= -eta |s|
  double phi = 0.0;  // rad/s|m/s (>= 0): boundary-layer width in s; 0 = pure switching
  // computed torque: qdd_cmd = qr_dd + Kd e_d + Kp e
  double Kp = 0.0;  // 1/s^2
  double Kd = 0.0;  // 1/s
  std::string pointer;
};

// Element-wise bounds, over the task's range, of the terms of the plant (1)
//   J(q) qdd = G(q) g + F(q, qd) + u
// (for the arm: J = M(q), G g = -gravity(q), F = -C(q, qd) plus any unmodelled torque,
// such as the tool's spring).
struct JointBounds {
  double J_low[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // kg m^2 (1,1), kg m (1,2 / 2,1), kg (2,2)
  double J_high[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  double gravity_low[2] = {0.0, 0.0};  // N m, N: bounds of G(q) g
  double gravity_high[2] = {0.0, 0.0};
  double F_low[2] = {0.0, 0.0};  // N m, N: bounds of F(q, qd)
  double F_high[2] = {0.0, 0.0};
  std::string pointer;
};

// Plant-parameter and state ranges from which hic-sim derives JointBounds for the arm
// (docs/vsmfc.md, "Bounds from a parameter range").
struct ArmRange {
  double I1[2] = {0.0, 0.0};           // kg m^2, [low, high]
  double m2[2] = {0.0, 0.0};           // kg
  double q1[2] = {0.0, 0.0};           // rad, the task's range of q1
  double q2[2] = {0.0, 0.0};           // m, the task's range of q2
  double qd_max[2] = {0.0, 0.0};       // rad/s, m/s: |q1d|, |q2d| bounds over the task
  double disturbance[2] = {0.0, 0.0};  // N m, N: bound of unmodelled joint torques (tool)
  double g = 9.81;                     // m/s^2
  std::string pointer;
};

struct ControllerSpec {
  enum class Kind { Hic, Vsmfc, ComputedTorque };
  enum class Discretization { Zoh, Tustin };
  Kind kind = Kind::Hic;
  double sample_rate = 1000.0;                   // Hz
  Discretization zrem = Discretization::Tustin;  // how Zrem becomes a discrete filter
  // Vsmfc and ComputedTorque (revolute-prismatic arm only): one entry per joint.
  std::vector<JointTrackingSpec> joints;
  // Vsmfc: the bounds, given or derived from `range` (exactly one of the two in the file).
  std::optional<JointBounds> bounds;
  std::optional<ArmRange> range;
  std::string pointer;  // of the controller object
  bool joint_space() const { return kind != Kind::Hic; }
};

struct SolverSpec {
  // How the plant is advanced between samples (docs/simulation.md, "Integration methods").
  // Auto picks the fastest scheme that meets the accuracy contract for the plant's class.
  // ErkArkode and AdamsContinued are measured alternatives (docs/performance.md).
  // Rk4: fixed steps, `substeps` per controller interval, no error control.
  enum class Method { Auto, ExactZoh, Erk, Adams, Bdf, ErkArkode, AdamsContinued, Rk4 };
  Method method = Method::Auto;
  // Defaults keep forces within 1e-3 N of a converged run (rtol 1e-10) on the peg-in-the-hole
  // task (docs/performance.md). The loader and the schema take their defaults from here.
  double rtol = 1e-7;
  double atol = 1e-9;
  double max_step = 0.0;  // s; 0: no limit beyond the sample period
  int substeps = 10;      // rk4: steps per controller interval
};

// The scenario file's names of the methods, in the order of SolverSpec::Method: the one place
// they are written (the integrators report theirs through method_name).
inline constexpr const char* kSolverMethodNames[] = {
    "auto", "exact_zoh", "erk", "adams", "bdf", "erk_arkode", "adams_continued", "rk4"};
constexpr const char* method_name(SolverSpec::Method m) {
  return kSolverMethodNames[static_cast<int>(m)];
}

struct OutputSpec {
  int every = 1;  // one trace row per `every` controller samples
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;  // where it was loaded from ("" when built in code)
  ParameterMap parameters;
  std::uint64_t seed = 0;
  double duration = 1.0;  // s
  Plant plant;
  ControllerSpec controller;
  SolverSpec solver;
  OutputSpec output;
  std::vector<double> initial_x;  // m, task-space position per axis
  std::vector<double> initial_v;  // m/s
  // rad|m per joint, serial chains only ("initial": {"q"}): the start configuration, and
  // initial_x is then the plant's forward kinematics of it, not the zeros held here; empty:
  // q from initial_x by inverse kinematics inside the joint ranges.
  std::vector<double> initial_q;
  std::vector<Stage> stages;

  int axes() const { return static_cast<int>(initial_x.size()); }
  bool is_port() const { return std::holds_alternative<PortPlant>(plant); }
};

}  // namespace hic::scenario
