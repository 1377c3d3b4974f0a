#include "engine/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/interrupt.h"
#include "engine/integrators/integrator_factory.h"
#include "engine/stage_machine.h"
#include "expr/symbol_table.h"
#include "engine/run_data.h"

namespace hic::engine {
namespace {

constexpr long kInterruptPoll = 64;  // samples between polls of the stop request

std::string describe_state(const double* y, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::to_string(y[i]);
  return out + "]";
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const engine::Model> model) : model_(std::move(model)) {
  if (model_->refusal) throw *model_->refusal;
  fresh_ = engine::placed_in(model_->spec(),
                             [&] { return std::make_unique<engine::Data>(*model_); });
}

Simulation::Simulation(std::shared_ptr<const scenario::Scenario> scenario)
    : Simulation(engine::compile(std::move(scenario))) {}

Simulation::Simulation(const scenario::Scenario& scenario)
    : Simulation(std::make_shared<const scenario::Scenario>(scenario)) {}

Simulation::~Simulation() = default;

namespace {

struct Loop {
  engine::Data& state;
  plants::ControlledPlant& plant;
  StageMachine& machine;
  Integrator& solver;
  TraceSink* sink;
  int every;
  RunSummary& summary;

  int n = plant.axes();
  plants::Sensors sensors{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::vector<AxisCommandValues> commands = std::vector<AxisCommandValues>(n);
  std::vector<double> a = std::vector<double>(n, 0.0);
  std::vector<double> row{};
  std::size_t plant_extras = plant.extra_columns().size();
  bool remode = false;  // the plant's mode changed at this sample (on_actuation)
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

  void control(double t, const double* y) {
    state.controller->control(t, summary.stages.size() - 1, y, sensors, commands.data(),
                              a.data());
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
    state.controller->values(out + plant_extras);
    sink->row(t, machine.stage_name(), row.data());
  }

  // Integrates over one sample interval under the held actuation, stopping at source
  // breakpoints and at contact events (each a restart: no scheme crosses one).
  void integrate(double t_next) {
    while (true) {
      while (next_break < breakpoints.size() && breakpoints[next_break] <= solver.time()) {
        ++next_break;
      }
      const double stop =
          next_break < breakpoints.size() ? std::min(t_next, breakpoints[next_break]) : t_next;
      const Integrator::Reached r = solver.advance(stop);
      if (r.at_root) {
        if (plant.on_roots(r.t, solver.state(), solver.root_directions())) {
          summary.mode_events.push_back(
              {r.t, plant.mode_name(), plant.stop_events(), plant.friction_events()});
        }
        solver.restart(r.t, solver.state());
        continue;
      }
      if (stop >= t_next) return;
      solver.restart(stop, solver.state());
    }
  }

  // One controller sample at t = k T: measure, step the stage machine, control, write.
  // Returns false when the run ends here (summary.outcome says why).
  bool sample(long k, double t, long last) {
    const double* y = solver.state();
    if (diverged(t, y)) return false;
    plant.measure(t, y, sensors);
    state.publish(t, sensors, commands.data(), y);
    StageMachine::Event event = StageMachine::Event::Stay;
    if (k == 0) {
      machine.enter(0, 0.0, sensors.x.data());
      summary.stages.push_back({machine.stage_name(), 0.0});
    } else {
      event = machine.update(t, sensors.x.data());
      if (event == StageMachine::Event::Switched) {
        summary.stages.push_back({machine.stage_name(), t});
      }
    }
    control(t, y);
    if (plant.on_actuation(t, y)) {
      summary.mode_events.push_back({t, plant.mode_name(), {}, plant.friction_events()});
      remode = true;
    }
    const bool stop = event == StageMachine::Event::Ended ||
                      event == StageMachine::Event::TimedOut || k == last;
    if (k % every == 0 || stop) write_row(t, y);
    if (!stop) return true;
    summary.outcome = ending(event, t);
    return false;
  }

  Outcome ending(StageMachine::Event event, double t) const {
    if (event == StageMachine::Event::Ended) {
      return {Outcome::Status::Completed, "a transition to \"end\" fired", t,
              machine.stage_name()};
    }
    if (event == StageMachine::Event::TimedOut) {
      return {Outcome::Status::StageTimedOut,
              "stage '" + machine.stage_name() + "' ran past its timeout of " +
                  std::to_string(*machine.timeout()) + " s",
              t, machine.stage_name()};
    }
    if (machine.has_transitions()) {
      return {Outcome::Status::GuardNeverFired,
              "the end time came while stage '" + machine.stage_name() +
                  "' still waited on its transitions",
              t, machine.stage_name()};
    }
    return {Outcome::Status::Completed, "reached the end time", t, machine.stage_name()};
  }

  void finish(long k, double T) {
    summary.samples = k + 1;
    summary.simulated_time = static_cast<double>(k) * T;
    summary.solver = solver.stats();
    summary.plant_values = plant.final_values(solver.state());
    summary.warnings = plant.warnings();
    state.controller->finish(sensors, commands.data(), summary);
  }
};

Outcome failure(Outcome::Status status, const std::string& what, const Integrator* solver,
                int state_size, const std::string& stage) {
  if (!solver) return {status, what, 0.0, stage};
  return {status,
          what + " at t = " + std::to_string(solver->time()) + " s; state " +
              describe_state(solver->state(), state_size),
          solver->time(), stage};
}

}  // namespace

RunSummary Simulation::run(TraceSink* sink, int every) {
  const auto wall_start = std::chrono::steady_clock::now();
  const scenario::Scenario& s = model_->spec();
  const std::unique_ptr<engine::Data> state =
      fresh_ ? std::move(fresh_)
             : engine::placed_in(s, [&] { return std::make_unique<engine::Data>(*model_); });
  plants::ControlledPlant& plant = *state->plant;
  RunSummary summary;

  std::vector<double> y0(static_cast<std::size_t>(plant.state_size()));
  plant.initial_state(y0.data());
  std::unique_ptr<Integrator> solver;
  try {
    solver = make_integrator(plant, s.solver, 0.0, y0.data());
  } catch (const SolverError& e) {
    summary.outcome = failure(Outcome::Status::SolverFailed, e.what(), nullptr, 0,
                              state->machine->stage_name());
    summary.wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return summary;
  }
  Loop loop{*state, plant, *state->machine, *solver, sink, std::max(every, 1), summary};
  loop.row.resize(model_->trace_columns.size());
  loop.breakpoints = plant.breakpoints();
  std::sort(loop.breakpoints.begin(), loop.breakpoints.end());

  const double T = 1.0 / s.controller.sample_rate;
  const long last = static_cast<long>(std::floor(s.duration / T + 1e-9));
  long k = 0;
  try {
    for (;; ++k) {
      const double t = static_cast<double>(k) * T;
      if (k % kInterruptPoll == 0 && interrupt_requested()) {
        summary.outcome = {Outcome::Status::Interrupted, "stopped on request (signal)", t,
                           state->machine->stage_name()};
        break;
      }
      if (!loop.sample(k, t, last)) break;
      if (loop.remode) {
        loop.remode = false;
        solver->restart(t, solver->state());
      } else if (k > 0) {
        solver->sample(t);
      }
      loop.integrate(static_cast<double>(k + 1) * T);
    }
  } catch (const SolverError& e) {
    summary.outcome = failure(Outcome::Status::SolverFailed, e.what(), solver.get(),
                              plant.state_size(), state->machine->stage_name());
  } catch (const plants::PlantFailure& e) {
    summary.outcome = failure(Outcome::Status::PlantFailed, e.what(), solver.get(),
                              plant.state_size(), state->machine->stage_name());
  }
  loop.finish(k, T);
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace hic::engine
