#include "analysis/sampled_data.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "algebra/realization.h"
#include "analysis/kalman_decomposition.h"
#include "algebra/state_space.h"
#include "common/error.h"
#include "engine/model.h"
#include "design/environment_split.h"
#include "design/zrem_realization.h"

namespace hic::analysis {
namespace {

// A row vector over the closed-loop state, and one over the commands.
struct Signal {
  Eigen::RowVectorXd state;
  Eigen::RowVectorXd input;
};

Signal operator+(const Signal& a, const Signal& b) {
  return {a.state + b.state, a.input + b.input};
}
Signal operator*(double k, const Signal& a) {
  return {k * a.state, k * a.input};
}

struct Layout {
  int np = 0;  // plant states: x, v, Zr states
  int nr = 0;  // rest-filter states
  int nd = 0;  // loop delay: the actuations computed at k-1 .. k-nd, newest first
  int nu = 0;  // 1 when u_{k-1} is a state (Me != 0)
  int n() const { return np + nr + nd + nu; }
};

Signal unit_state(const Layout& l, int index) {
  Signal s{Eigen::RowVectorXd::Zero(l.n()), Eigen::RowVectorXd::Zero(4)};
  s.state(index) = 1.0;
  return s;
}

Signal unit_input(const Layout& l, int index) {
  Signal s{Eigen::RowVectorXd::Zero(l.n()), Eigen::RowVectorXd::Zero(4)};
  s.input(index) = 1.0;
  return s;
}

// Continuous plant p = [x, v, z]: x' = v, (m_r + Me) v' = u - Cz z - Dz v, z' = Az z + Bz v
// (v_e = F_e = 0: they are not commands and do not move eigenvalues).
StateSpace continuous_plant(double m_r, const design::EnvironmentSplit& env, const StateSpace& zr) {
  const int nz = zr.order();
  const int np = 2 + nz;
  const double m = m_r + env.Me;
  const double Dz = zr.D.size() ? zr.D(0, 0) : 0.0;
  StateSpace p;
  p.A = Eigen::MatrixXd::Zero(np, np);
  p.B = Eigen::MatrixXd::Zero(np, 1);
  p.C = Eigen::MatrixXd::Zero(1, np);
  p.D = Eigen::MatrixXd::Zero(1, 1);
  p.A(0, 1) = 1.0;
  p.A(1, 1) = -Dz / m;
  if (nz > 0) {
    p.A.block(1, 2, 1, nz) = -zr.C / m;
    p.A.block(2, 1, nz, 1) = zr.B;
    p.A.block(2, 2, nz, nz) = zr.A;
  }
  p.B(1, 0) = 1.0 / m;
  return p;
}

}  // namespace

namespace {

double sample_period(const SampledPort& port) {
  if (!(port.sample_rate > 0.0) || !std::isfinite(port.sample_rate)) {
    throw InputError(
        "sample rate must be a positive number of Hz, got " + std::to_string(port.sample_rate),
        {"", port.pointer, std::nullopt});
  }
  return 1.0 / port.sample_rate;
}

}  // namespace

SampledPlant build_sampled_plant(const SampledPort& port) {
  SampledPlant p;
  p.T = sample_period(port);
  const design::EnvironmentSplit env =
      design::split_environment(port.Ze, port.Ze.to_string(), port.pointer);
  p.Me = env.Me;
  p.zr = to_state_space(env.Zr);
  p.discrete = discretize_zoh(continuous_plant(port.robot_mass, env, p.zr), p.T);
  return p;
}

design::ZremRealization realize_port_law(const SampledPort& port) {
  return design::realize_zrem(port.Zm, port.zm_text, sample_period(port), port.method, port.pointer);
}

SampledLoop build_sampled_loop(const SampledPort& port) {
  // The law first: its errors (Zm not realisable) come before the environment's.
  const design::ZremRealization r = realize_port_law(port);
  return build_sampled_loop(port, build_sampled_plant(port), r);
}

SampledLoop build_sampled_loop(const SampledPort& port, const SampledPlant& sampled,
                               const design::ZremRealization& r) {
  const double T = sampled.T;
  const StateSpace& zr = sampled.zr;
  const StateSpace& plant = sampled.discrete;
  const StateSpace& rest = r.discrete;

  Layout l;
  l.np = plant.order();
  l.nr = rest.order();
  l.nd = port.delay_samples;
  l.nu = sampled.Me != 0.0 ? 1 : 0;
  const int n = l.n();
  const double m_r = port.robot_mass;
  const double m = m_r + sampled.Me;
  const bool position = port.mode == ControlMode::Position;

  // Sensors at t_k: F = u - m_r xdd = (m_r/m)(Dz v + Cz z) + (Me/m) u_{k-1}.
  const Signal X = unit_state(l, 0);
  const Signal V = unit_state(l, 1);
  Signal F{Eigen::RowVectorXd::Zero(n), Eigen::RowVectorXd::Zero(4)};
  F.state(1) = (m_r / m) * (zr.D.size() ? zr.D(0, 0) : 0.0);
  if (zr.order() > 0) F.state.segment(2, zr.order()) = (m_r / m) * zr.C;
  if (l.nu) F.state(n - 1) = sampled.Me / m;

  // Outer loop (control/axis_law.cpp): the rest filter sees v_m - v (position) or v (force).
  const Signal Eq = position ? unit_input(l, kInputVm) + (-1.0) * V : V;
  Signal Yr = rest.D(0, 0) * Eq;
  if (l.nr > 0) Yr.state.segment(l.np, l.nr) += rest.C;
  Signal a;
  if (position) {
    // a = dv_m/dt + M^-1 [K0 (x_m - x) + rest (v_m - v)] - M^-1 F              (eq. 17)
    a = unit_input(l, kInputAm) +
        (1.0 / r.M) * (r.K0 * unit_input(l, kInputXm) + (-r.K0) * X + Yr + (-1.0) * F);
  } else {
    // a = M^-1 [(F_m - F) - K0 x - rest v]                                      (eq. 23)
    a = (1.0 / r.M) * (unit_input(l, kInputFm) + (-1.0) * F + (-r.K0) * X + (-1.0) * Yr);
  }
  const Signal U = m_r * a + F;  // inner loop u = m_r a + F                      (eq. 3)

  SampledLoop loop;
  loop.T = T;
  loop.Phi = Eigen::MatrixXd::Zero(n, n);
  loop.Gamma = Eigen::MatrixXd::Zero(n, 4);
  loop.Phi.topLeftCorner(l.np, l.np) = plant.A;
  // The actuation held over [t_k, t_k+1]: u_k, or with a delay of nd samples u_{k-nd}.
  const int oldest = l.np + l.nr + l.nd - 1;
  Signal applied = U;
  if (l.nd > 0) applied = unit_state(l, oldest);
  loop.Phi.topRows(l.np) += plant.B * applied.state;
  loop.Gamma.topRows(l.np) = plant.B * applied.input;
  if (l.nr > 0) {
    loop.Phi.block(l.np, l.np, l.nr, l.nr) = rest.A;
    loop.Phi.middleRows(l.np, l.nr) += rest.B * Eq.state;
    loop.Gamma.middleRows(l.np, l.nr) = rest.B * Eq.input;
  }
  if (l.nd > 0) {
    const int first = l.np + l.nr;
    loop.Phi.row(first) = U.state;
    loop.Gamma.row(first) = U.input;
    for (int j = 1; j < l.nd; ++j) loop.Phi(first + j, first + j - 1) = 1.0;
  }
  if (l.nu) {
    loop.Phi.row(n - 1) = applied.state;
    loop.Gamma.row(n - 1) = applied.input;
  }
  loop.Cv = V.state;
  loop.CF = F.state;
  loop.position_integrator_decoupled = r.K0 == 0.0;
  return loop;
}

std::complex<double> sampled_response(const SampledLoop& loop, SampledOutput output,
                                      ControlMode mode, double omega) {
  using C = std::complex<double>;
  const C jw(0.0, omega);
  Eigen::Vector4cd w = Eigen::Vector4cd::Zero();
  if (mode == ControlMode::Position) {
    w << 1.0 / jw, 1.0, jw, 0.0;
  } else {
    w(kInputFm) = 1.0;
  }
  const int n = static_cast<int>(loop.Phi.rows());
  const C z = std::exp(jw * loop.T);
  const Eigen::MatrixXcd lhs = z * Eigen::MatrixXcd::Identity(n, n) - loop.Phi.cast<C>();
  const Eigen::VectorXcd xi = lhs.partialPivLu().solve(loop.Gamma.cast<C>() * w);
  const Eigen::RowVectorXd& c = output == SampledOutput::Velocity ? loop.Cv : loop.CF;
  return (c.cast<C>() * xi)(0);
}

std::string to_string(SampledVerdict verdict) {
  switch (verdict) {
    case SampledVerdict::Stable:
      return "stable";
    case SampledVerdict::Marginal:
      return "marginally stable";
    case SampledVerdict::UnstableSampled:
      return "unstable at this sample rate";
    case SampledVerdict::UnstableContinuous:
      return "unstable in continuous time";
    case SampledVerdict::NotRealizable:
      return "not realisable";
  }
  return "?";
}

namespace {

// The modes of the loop, split by the Kalman decomposition into the input-output ones (the
// minimal realisation from the commands w to x, v, F) and the hidden ones.
struct Modes {
  std::vector<std::complex<double>> eigenvalues;  // input-output modes
  std::vector<std::complex<double>> hidden;
  double radius = 0.0;         // of the input-output modes
  double hidden_radius = 0.0;  // of the hidden modes
  bool hidden_semisimple = true;  // no Jordan chain among the hidden modes on |z| = 1
  bool excluded = false;
};

double radius_of(const std::vector<std::complex<double>>& z) {
  double r = 0.0;
  for (const auto& zi : z) r = std::max(r, std::abs(zi));
  return r;
}

// Eigenvalues within this distance belong to one multiple eigenvalue: round-off splits a
// double eigenvalue of a Jordan block by ~sqrt(eps) = 1.5e-8.
constexpr double kEigenvalueCluster = 1e-6;

bool on_unit_circle(std::complex<double> z) {
  return std::abs(std::abs(z) - 1.0) <= kDiscreteStabilityTolerance;
}

bool unit_circle_semisimple(const Eigen::MatrixXd& block) {
  for (const auto& z : eigenvalues_of(block)) {
    if (on_unit_circle(z) && !semisimple_at(block, z, kEigenvalueCluster)) return false;
  }
  return true;
}

Modes modes_of(const SampledLoop& loop) {
  Eigen::MatrixXd Phi = loop.Phi, Gamma = loop.Gamma;
  Eigen::MatrixXd C(3, loop.Phi.cols());
  C.row(0) = Eigen::RowVectorXd::Unit(loop.Phi.cols(), 0);
  C.row(1) = loop.Cv;
  C.row(2) = loop.CF;
  Modes m;
  if (loop.position_integrator_decoupled) {
    // Column 0 is e_0 exactly: drop x, whose eigenvalue is 1.
    const auto n1 = Phi.rows() - 1;
    Phi = loop.Phi.bottomRightCorner(n1, n1);
    Gamma = loop.Gamma.bottomRows(n1);
    C = Eigen::MatrixXd(C.bottomRightCorner(2, n1));
    m.excluded = true;
  }
  if (Phi.rows() == 0) return m;
  const KalmanModes k = kalman_decomposition(Phi, Gamma, C);
  m.eigenvalues = eigenvalues_of(k.minimal);
  for (const auto* block : {&k.uncontrollable, &k.unobservable}) {
    for (const auto& z : eigenvalues_of(*block)) m.hidden.push_back(z);
    m.hidden_semisimple = m.hidden_semisimple && unit_circle_semisimple(*block);
  }
  std::sort(m.hidden.begin(), m.hidden.end(),
            [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  m.radius = radius_of(m.eigenvalues);
  m.hidden_radius = radius_of(m.hidden);
  return m;
}

bool stable_radius(double radius) {
  return radius < 1.0 - kDiscreteStabilityTolerance;
}

// Stable: all modes decay. Marginal: the input-output modes decay and the hidden ones on the
// unit circle neither grow nor decay. Anything else grows: an input-output mode on or outside
// the circle, a hidden mode outside it, or a Jordan chain of hidden modes on it.
enum class ModeClass { Stable, Marginal, Unstable };

ModeClass classify(const Modes& m) {
  if (!stable_radius(m.radius)) return ModeClass::Unstable;
  if (stable_radius(m.hidden_radius)) return ModeClass::Stable;
  if (m.hidden_radius <= 1.0 + kDiscreteStabilityTolerance && m.hidden_semisimple) {
    return ModeClass::Marginal;
  }
  return ModeClass::Unstable;
}

std::string format_hz(double hz) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g Hz", hz);
  return buf;
}

}  // namespace

SampledDataResult sampled_data_stability(const SampledPort& port) {
  const bool continuous_stable = check_duality(port.Ze, port.Zm, port.mode).closed_loop_stable;
  SampledLoop loop;
  try {
    loop = build_sampled_loop(port);
  } catch (const InputError& e) {
    SampledDataResult result;
    result.sample_rate = port.sample_rate;
    result.continuous_stable = continuous_stable;
    result.verdict = SampledVerdict::NotRealizable;
    result.message = e.what();
    return result;
  }
  return sampled_data_stability(port, loop, continuous_stable);
}

SampledDataResult sampled_data_stability(const SampledPort& port, const SampledLoop& loop,
                                         bool continuous_stable) {
  SampledDataResult result;
  result.sample_rate = port.sample_rate;
  result.continuous_stable = continuous_stable;
  const Modes m = modes_of(loop);
  result.eigenvalues = m.eigenvalues;
  result.spectral_radius = m.radius;
  result.integrator_mode_excluded = m.excluded;
  result.hidden_eigenvalues = m.hidden;
  result.hidden_radius = m.hidden_radius;
  char radius[64], hidden[64];
  std::snprintf(radius, sizeof radius, "%.9g", m.radius);
  std::snprintf(hidden, sizeof hidden, "%.9g", m.hidden_radius);
  const ModeClass c = classify(m);
  if (c == ModeClass::Stable) {
    result.verdict = SampledVerdict::Stable;
    result.message =
        "stable at " + format_hz(port.sample_rate) + " (spectral radius " + radius + " < 1)";
  } else if (c == ModeClass::Marginal) {
    result.verdict = SampledVerdict::Marginal;
    result.message = "marginally stable at " + format_hz(port.sample_rate) +
                     ": the input-output modes decay (spectral radius " + radius +
                     " < 1); a hidden mode with |z| = " + hidden +
                     " that the commands do not excite or x, v, F do not see is a conserved "
                     "combination of states (such as the environment's rest position): it "
                     "keeps its initial value and the run stays bounded";
  } else if (stable_radius(m.radius)) {
    result.verdict =
        result.continuous_stable ? SampledVerdict::UnstableSampled : SampledVerdict::UnstableContinuous;
    result.message = "internally unstable at " + format_hz(port.sample_rate) +
                     ": the input-output modes decay (spectral radius " + radius +
                     " < 1) but a hidden mode (not excited by the commands or not seen by x, "
                     "v, F) " +
                     (m.hidden_radius > 1.0 + kDiscreteStabilityTolerance
                          ? std::string("grows, |z| = ") + hidden
                          : std::string("on |z| = 1 has a Jordan chain and grows like t")) +
                     ": internal states blow up";
  } else if (result.continuous_stable) {
    result.verdict = SampledVerdict::UnstableSampled;
    result.message = "sampled-data instability: stable in continuous time but unstable at " +
                     format_hz(port.sample_rate) + " (spectral radius " + radius +
                     " >= 1): the run blows up; raise the sample rate or lower the gains";
  } else {
    result.verdict = SampledVerdict::UnstableContinuous;
    result.message =
        "unstable in continuous time already (closed-loop poles of Zm + Ze), and "
        "at " +
        format_hz(port.sample_rate) + " (spectral radius " + radius + ")";
  }
  return result;
}

namespace {

bool stable_at(const SampledPort& port) {
  try {
    return classify(modes_of(build_sampled_loop(port))) != ModeClass::Unstable;
  } catch (const InputError&) {
    return false;
  }
}

constexpr int kScanSteps = 40;       // factors of 2 scanned: 2^40 ~ 1e12
constexpr double kBisectRel = 1e-6;  // relative width at which bisection stops

// The edge between a stable and an unstable value of a positive parameter, scanning from
// `nominal` by factors of 2 in the direction `toward_unstable` (+1 up, -1 down) when stable
// there, and the other way when not. Returns the stable end of the final bracket.
std::optional<double> edge(const std::function<bool(double)>& stable, double nominal,
                           int toward_unstable, double lowest, double highest) {
  const bool nominal_stable = stable(nominal);
  const double step =
      nominal_stable ? (toward_unstable > 0 ? 2.0 : 0.5) : (toward_unstable > 0 ? 0.5 : 2.0);
  double good = nominal, bad = nominal;
  bool found = false;
  double p = nominal;
  for (int i = 0; i < kScanSteps; ++i) {
    const double next = p * step;
    if (next < lowest || next > highest) break;
    if (stable(next) != nominal_stable) {
      (nominal_stable ? bad : good) = next;
      (nominal_stable ? good : bad) = p;
      found = true;
      break;
    }
    p = next;
  }
  if (!found) return std::nullopt;
  while (std::abs(std::log(good / bad)) > kBisectRel) {
    const double mid = std::sqrt(good * bad);
    (stable(mid) ? good : bad) = mid;
  }
  return good;
}

struct SpringSplit {
  double Ke = 0.0;  // N/m
  Rational rest;    // N s/m
};

// Ze = Ke/s + rest when Ze has a simple pole at s = 0.
std::optional<SpringSplit> split_spring(const Rational& Ze) {
  const Rational Z = Ze.reduced();
  if (Z.den().lowest_order() != 1) return std::nullopt;
  const Polynomial D1 = Z.den().shifted_down(1);
  const double Ke = Z.num()(0.0) / D1(0.0);
  return SpringSplit{Ke, (Z - Rational(Polynomial::constant(Ke), Polynomial::s())).reduced()};
}

}  // namespace

StabilityEdges stability_edges(const SampledPort& port) {
  StabilityEdges edges;
  auto with_rate = [&port](double rate) {
    SampledPort p = port;
    p.sample_rate = rate;
    return stable_at(p);
  };
  const bool continuous = check_duality(port.Ze, port.Zm, port.mode).closed_loop_stable;
  if (continuous) {
    edges.min_sample_rate = edge(with_rate, port.sample_rate, -1, 1e-3, 1e8);
    if (!edges.min_sample_rate) edges.note = "no sample-rate edge between 1e-3 Hz and 1e8 Hz";
  } else {
    edges.note = "unstable in continuous time: no sample rate makes it stable";
  }
  if (const auto spring = split_spring(port.Ze)) {
    edges.stiffness = spring->Ke;
    auto with_kappa = [&port, &spring](double kappa) {
      SampledPort p = port;
      p.Ze = Rational(Polynomial::constant(kappa * spring->Ke), Polynomial::s()) + spring->rest;
      return stable_at(p);
    };
    if (const auto kappa = edge(with_kappa, 1.0, +1, 1e-12, 1e12)) {
      edges.max_stiffness = *kappa * spring->Ke;
    } else {
      edges.note += std::string(edges.note.empty() ? "" : "; ") +
                    "no stiffness edge within 1e-12..1e12 times Ke";
    }
  } else {
    edges.note += std::string(edges.note.empty() ? "" : "; ") +
                  "the environment has no spring term Ke/s to scale";
  }
  return edges;
}

std::vector<ScenarioPort> scenario_ports(const engine::Model& model) {
  const scenario::Scenario& s = model.spec();
  const std::vector<double>& masses = model.plant.task_inertia;
  std::vector<ScenarioPort> ports;
  for (const auto& stage : s.stages) {
    for (std::size_t i = 0; i < stage.axes.size(); ++i) {
      const auto& axis = stage.axes[i];
      SampledPort p;
      p.robot_mass = masses.at(i);
      p.Ze = axis.environment.Z;
      p.Zm = axis.manipulator.Z;
      p.zm_text = axis.manipulator.text;
      p.pointer = axis.manipulator.pointer;
      p.mode = axis.mode;
      p.sample_rate = s.controller.sample_rate;
      p.method = s.controller.zrem;
      p.delay_samples = s.controller.delay_samples;
      ports.push_back({stage.name, static_cast<int>(i) + 1, std::move(p)});
    }
  }
  return ports;
}

}  // namespace hic::analysis
