#include "sim/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "expr/symbol_table.h"
#include "model/revolute_prismatic_arm.h"
#include "scenario/symbols.h"
#include "sim/arm_plant.h"
#include "sim/cvode_integrator.h"
#include "sim/joint_controller.h"
#include "sim/plant_factory.h"
#include "sim/stage_machine.h"

namespace hic::sim {
namespace {

constexpr int kAxisColumns = 7;  // x v a xm vm F Fm

// Names bound in the symbol table: t, the parameters, the measured signals and every latch.
void define_symbols(const scenario::Scenario& s, expr::SymbolTable& symbols) {
  symbols.define("t");
  symbols.define("ts");
  for (const auto& [name, value] : s.parameters) symbols.define(name, value);
  for (const auto& name : scenario::measured_symbols(s)) symbols.define(name);
  for (const auto& stage : s.stages) {
    for (const auto& latch : stage.latches) symbols.define(latch.name);
  }
}

std::string describe_state(const double* y, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::to_string(y[i]);
  return out + "]";
}

}  // namespace

struct Simulation::Impl {
  const scenario::Scenario& scenario;
  expr::SymbolTable symbols;
  std::unique_ptr<ControlledPlant> plant;
  std::unique_ptr<StageMachine> machine;
  std::vector<std::string> extra_columns;
  // Joint-space controllers (VSMFC, computed torque) replace the HIC laws on the arm.
  ArmPlant* arm = nullptr;
  std::unique_ptr<JointController> joint;

  // Slots of the measured names, per axis: x v F xm vm Fm; then q1 q2 for the arm.
  std::vector<double*> slots;
  double* t_slot = nullptr;

  explicit Impl(const scenario::Scenario& s) : scenario(s) {
    define_symbols(s, symbols);
    t_slot = symbols.find("t");
    for (const auto& name : scenario::measured_symbols(s)) slots.push_back(symbols.find(name));
    plant = make_plant(s, symbols);
    machine = std::make_unique<StageMachine>(s, symbols);
    extra_columns = plant->extra_columns();
    if (s.controller.joint_space()) {
      arm = dynamic_cast<ArmPlant*>(plant.get());
      std::vector<double> y0(static_cast<std::size_t>(plant->state_size()));
      plant->initial_state(y0.data());
      joint = make_joint_controller(s, symbols, ArmPlant::joint_position(y0.data()));
      for (auto& name : joint->columns()) extra_columns.push_back(std::move(name));
    }
  }

  void publish(double t, const Sensors& m, const AxisCommandValues* c, const double* y) {
    *t_slot = t;
    const int n = plant->axes();
    for (int i = 0; i < n; ++i) {
      double* const* s = slots.data() + 6 * i;
      *s[0] = m.x[i];
      *s[1] = m.v[i];
      *s[2] = m.F[i];
      *s[3] = c[i].xm;
      *s[4] = c[i].vm;
      *s[5] = c[i].Fm;
    }
    if (slots.size() > static_cast<std::size_t>(6 * n)) {
      double q[2] = {0.0, 0.0};
      plant->extra_symbols(y, q);
      *slots[6 * n] = q[0];
      *slots[6 * n + 1] = q[1];
    }
  }
};

Simulation::Simulation(const scenario::Scenario& scenario)
    : impl_(std::make_unique<Impl>(scenario)) {}
Simulation::~Simulation() = default;

std::vector<std::string> Simulation::trace_columns() const {
  std::vector<std::string> names;
  for (int i = 1; i <= impl_->plant->axes(); ++i) {
    for (const char* base : {"x", "v", "a", "xm", "vm", "F", "Fm"}) {
      names.push_back(base + std::to_string(i));
    }
  }
  for (const auto& extra : impl_->extra_columns) names.push_back(extra);
  return names;
}

namespace {

struct Loop {
  const scenario::Scenario& scenario;
  ControlledPlant& plant;
  StageMachine& machine;
  CvodeIntegrator& solver;
  ArmPlant* arm;
  JointController* joint;
  TraceSink* sink;
  int every;
  RunSummary& summary;

  int n = plant.axes();
  Sensors sensors{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::vector<AxisCommandValues> commands = std::vector<AxisCommandValues>(n);
  std::vector<double> a = std::vector<double>(n, 0.0);
  std::vector<double> row{};
  std::size_t plant_extras = plant.extra_columns().size();
  std::vector<double> breakpoints{};
  std::size_t next_break = 0;

  bool diverged(double t, const double* y) {
    const double bound = plant.divergence_bound();
    for (int i = 0; i < plant.state_size(); ++i) {
      if (!std::isfinite(y[i]) || std::abs(y[i]) > bound) {
        summary.outcome = {Outcome::Status::Diverged,
                           "state " + std::to_string(i) + " = " + std::to_string(y[i]) +
                               " left the plant's range (|y| <= " + std::to_string(bound) +
                               "); state " + describe_state(y, plant.state_size()),
                           t, machine.stage_name()};
        return true;
      }
    }
    return false;
  }

  // The reference in task space for the x/v/a command columns and the guards:
  // xm = x(qr), vm = J(qr) qr_d, a = J(qr) qr_dd + Jd(qr, qr_d) qr_d.
  void control_joints(double t, const double* y) {
    const Eigen::Vector2d F(sensors.F[0], sensors.F[1]);
    arm->hold_joint_torque(
        joint->torque(t, ArmPlant::joint_position(y), ArmPlant::joint_velocity(y), F));
    const JointReference& r = joint->reference();
    const Eigen::Vector2d x = model::forward_kinematics(r.qr);
    const Eigen::Matrix2d J = model::jacobian(r.qr);
    const Eigen::Vector2d v = J * r.qrd;
    const Eigen::Vector2d acc = J * r.qrdd + model::jacobian_dot(r.qr, r.qrd) * r.qrd;
    for (int i = 0; i < 2; ++i) {
      commands[i] = {x[i], v[i], acc[i], std::numeric_limits<double>::quiet_NaN()};
      a[i] = acc[i];
    }
  }

  void control(double t, const double* y) {
    if (joint) {
      control_joints(t, y);
      return;
    }
    machine.commands(t, commands.data());
    for (int i = 0; i < n; ++i) {
      const AxisInputs in{sensors.x[i],   sensors.v[i],   sensors.F[i],  commands[i].xm,
                          commands[i].vm, commands[i].am, commands[i].Fm};
      a[i] = machine.law(i).acceleration(in);
    }
    plant.actuate(t, y, a.data(), sensors);
  }

  void write_row(double t, const double* y) {
    if (!sink) return;
    double* out = row.data();
    for (int i = 0; i < n; ++i) {
      *out++ = sensors.x[i];
      *out++ = sensors.v[i];
      *out++ = a[i];
      *out++ = commands[i].xm;
      *out++ = commands[i].vm;
      *out++ = sensors.F[i];
      *out++ = commands[i].Fm;
    }
    plant.extra_values(t, y, out);
    if (joint) joint->values(out + plant_extras);
    sink->row(t, machine.stage_name(), row.data());
  }

  // Integrates over one sample interval under the held actuation, stopping at source
  // breakpoints and at contact events (each a restart: CVODE never crosses one).
  void integrate(double t_next) {
    while (true) {
      while (next_break < breakpoints.size() && breakpoints[next_break] <= solver.time()) {
        ++next_break;
      }
      const double stop =
          next_break < breakpoints.size() ? std::min(t_next, breakpoints[next_break]) : t_next;
      const CvodeIntegrator::Reached r = solver.advance(stop);
      if (r.at_root) {
        if (plant.on_roots(r.t, solver.state(), solver.root_directions())) {
          summary.mode_events.push_back({r.t, plant.mode_name()});
        }
        solver.restart(r.t, solver.state());
        continue;
      }
      if (stop >= t_next) return;
      solver.restart(stop, solver.state());
    }
  }
};

}  // namespace

RunSummary Simulation::run(TraceSink* sink, int every) {
  const auto wall_start = std::chrono::steady_clock::now();
  const scenario::Scenario& s = impl_->scenario;
  ControlledPlant& plant = *impl_->plant;
  StageMachine& machine = *impl_->machine;
  RunSummary summary;

  std::vector<double> y0(static_cast<std::size_t>(plant.state_size()));
  plant.initial_state(y0.data());
  CvodeIntegrator solver(plant, s.solver, 0.0, y0.data());
  Loop loop{
      s, plant, machine, solver, impl_->arm, impl_->joint.get(), sink, std::max(every, 1), summary};
  loop.row.resize(trace_columns().size());
  loop.breakpoints = plant.breakpoints();
  std::sort(loop.breakpoints.begin(), loop.breakpoints.end());

  const double T = 1.0 / s.controller.sample_rate;
  const long last = static_cast<long>(std::floor(s.duration / T + 1e-9));
  long k = 0;
  try {
    for (;; ++k) {
      const double t = static_cast<double>(k) * T;
      const double* y = solver.state();
      if (loop.diverged(t, y)) break;
      plant.measure(t, y, loop.sensors);
      impl_->publish(t, loop.sensors, loop.commands.data(), y);
      StageMachine::Event event = StageMachine::Event::Stay;
      if (k == 0) {
        machine.enter(0, 0.0, loop.sensors.x.data());
        summary.stages.push_back({machine.stage_name(), 0.0});
      } else {
        event = machine.update(t, loop.sensors.x.data());
        if (event == StageMachine::Event::Switched) {
          summary.stages.push_back({machine.stage_name(), t});
        }
      }
      loop.control(t, y);
      const bool stop = event == StageMachine::Event::Ended ||
                        event == StageMachine::Event::TimedOut || k == last;
      if (k % loop.every == 0 || stop) loop.write_row(t, y);
      if (event == StageMachine::Event::Ended) {
        summary.outcome = {Outcome::Status::Completed, "a transition to \"end\" fired", t,
                           machine.stage_name()};
        break;
      }
      if (event == StageMachine::Event::TimedOut) {
        summary.outcome = {Outcome::Status::StageTimedOut,
                           "stage '" + machine.stage_name() + "' ran past its timeout of " +
                               std::to_string(*machine.timeout()) + " s",
                           t, machine.stage_name()};
        break;
      }
      if (k == last) {
        if (machine.has_transitions()) {
          summary.outcome = {Outcome::Status::GuardNeverFired,
                             "the end time came while stage '" + machine.stage_name() +
                                 "' still waited on its transitions",
                             t, machine.stage_name()};
        } else {
          summary.outcome = {Outcome::Status::Completed, "reached the end time", t,
                             machine.stage_name()};
        }
        break;
      }
      if (k > 0) solver.restart(t, solver.state());
      loop.integrate(static_cast<double>(k + 1) * T);
    }
  } catch (const SolverError& e) {
    summary.outcome = {Outcome::Status::SolverFailed,
                       std::string(e.what()) + " at t = " + std::to_string(solver.time()) +
                           " s; state " + describe_state(solver.state(), plant.state_size()),
                       solver.time(), machine.stage_name()};
  }

  summary.samples = k + 1;
  summary.simulated_time = static_cast<double>(k) * T;
  summary.solver = solver.stats();
  if (impl_->joint) {
    summary.controller =
        s.controller.kind == scenario::ControllerSpec::Kind::Vsmfc ? "vsmfc" : "computed_torque";
    summary.joints = impl_->joint->summary(summary.simulated_time);
  }
  for (int i = 0; i < loop.n && !impl_->joint; ++i) {
    AxisFinal f;
    f.mode = machine.mode(i) == ControlMode::Position ? "position" : "force";
    f.x = loop.sensors.x[i];
    f.v = loop.sensors.v[i];
    f.F = loop.sensors.F[i];
    f.xm = loop.commands[i].xm;
    f.vm = loop.commands[i].vm;
    f.Fm = loop.commands[i].Fm;
    f.velocity_error = f.v - f.vm;
    f.position_error = f.x - f.xm;
    f.force_error = f.F - f.Fm;
    summary.axes.push_back(f);
  }
  summary.plant_values = plant.final_values(solver.state());
  summary.warnings = plant.warnings();
  if (impl_->joint) {
    for (auto& w : impl_->joint->warnings()) summary.warnings.push_back(std::move(w));
  }
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace hic::sim
