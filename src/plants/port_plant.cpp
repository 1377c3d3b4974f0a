#include "plants/port_plant.h"

#include "design/environment_split.h"
#include "plants/signal_breakpoints.h"

namespace hic::sim {
namespace {

std::unique_ptr<expr::SignalFunction> source(const std::optional<scenario::Signal>& spec,
                                             expr::SymbolTable& symbols, std::uint64_t seed) {
  if (!spec) return nullptr;
  return expr::make_signal(*spec, expr::Clock::Absolute, symbols, seed);
}

}  // namespace

PortPlant::PortPlant(const scenario::Scenario& scenario, expr::SymbolTable& symbols) {
  const auto& port = std::get<scenario::PortPlant>(scenario.plant);
  for (std::size_t i = 0; i < port.environment.size(); ++i) {
    const auto& env = port.environment[i];
    Axis axis;
    axis.robot_mass = port.robot_mass;
    const EnvironmentSplit split =
        split_environment(env.impedance.Z, env.impedance.text, env.impedance.pointer);
    axis.Me = split.Me;
    axis.Zr = to_state_space(split.Zr);
    axis.v_e = source(env.velocity, symbols, scenario.seed);
    axis.F_e = source(env.force, symbols, scenario.seed);
    axis.offset = state_size_;
    axis.x0 = i < scenario.initial_x.size() ? scenario.initial_x[i] : 0.0;
    axis.v0 = i < scenario.initial_v.size() ? scenario.initial_v[i] : 0.0;
    state_size_ += 2 + axis.Zr.order();
    for (const auto& s : {env.velocity, env.force}) {
      if (s) append_breakpoints(*s, 0.0, breakpoints_);
    }
    axes_.push_back(std::move(axis));
  }
}

void PortPlant::initial_state(double* y) const {
  for (const Axis& axis : axes_) {
    y[axis.offset] = axis.x0;
    y[axis.offset + 1] = axis.v0;
    for (int k = 0; k < axis.Zr.order(); ++k) y[axis.offset + 2 + k] = 0.0;
  }
}

void PortPlant::axis_dynamics(const Axis& axis, double t, const double* y, double& xdd, double& F,
                              double& w) const {
  const double v = y[axis.offset + 1];
  const double* z = y + axis.offset + 2;
  const int n = axis.Zr.order();
  double ve = 0.0, ae = 0.0;
  if (axis.v_e) {
    const expr::SignalSample s = axis.v_e->at(t, t);
    ve = s.value;
    ae = s.d1;
  }
  const double Fe = axis.F_e ? axis.F_e->at(t, t).value : 0.0;
  w = v - ve;
  double Fr = axis.Zr.D(0, 0) * w;  // F_r = C z + D w
  for (int k = 0; k < n; ++k) Fr += axis.Zr.C(0, k) * z[k];
  xdd = (axis.u + axis.Me * ae - Fr + Fe) / (axis.robot_mass + axis.Me);
  F = axis.u - axis.robot_mass * xdd;  // Newton on the robot's own mass
}

bool PortPlant::derivative(double t, const double* y, double* ydot) const {
  for (const Axis& axis : axes_) {
    double xdd = 0.0, F = 0.0, w = 0.0;
    axis_dynamics(axis, t, y, xdd, F, w);
    const int o = axis.offset;
    const int n = axis.Zr.order();
    ydot[o] = y[o + 1];
    ydot[o + 1] = xdd;
    const double* z = y + o + 2;
    for (int r = 0; r < n; ++r) {  // z' = A z + B w
      double dz = axis.Zr.B(r, 0) * w;
      for (int c = 0; c < n; ++c) dz += axis.Zr.A(r, c) * z[c];
      ydot[o + 2 + r] = dz;
    }
  }
  return true;
}

void PortPlant::measure(double t, const double* y, Sensors& out) const {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const Axis& axis = axes_[i];
    double xdd = 0.0, F = 0.0, w = 0.0;
    axis_dynamics(axis, t, y, xdd, F, w);
    out.x[i] = y[axis.offset];
    out.v[i] = y[axis.offset + 1];
    out.F[i] = F;
  }
}

void PortPlant::actuate(double, const double*, const double* a, const Sensors& measured) {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    // u = D a + h + F with D = m_r, h = 0                                        (eq. 3)
    axes_[i].u = axes_[i].robot_mass * a[i] + measured.F[i];
  }
}

}  // namespace hic::sim
