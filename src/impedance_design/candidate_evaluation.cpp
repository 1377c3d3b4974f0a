#include "impedance_design/candidate_evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "algebra/duality.h"
#include "algebra/impedance_parser.h"
#include "design/zrem_realization.h"
#include "engine/model.h"
#include "engine/stage_metrics.h"
#include "impedance_design/closed_loop_bandwidth.h"
#include "impedance_design/passivity.h"

namespace hic::impedance_design {

double settling_estimate(double spectral_radius, double T) {
  if (!(spectral_radius < 1.0)) return std::numeric_limits<double>::infinity();
  if (spectral_radius <= 0.0) return 0.0;
  // |z|^k = band  ->  k = ln(band) / ln(rho)
  return std::log(engine::kSettlingBand) / std::log(spectral_radius) * T;
}

CandidateEvaluator::CandidateEvaluator(const DesignSpec& spec)
    : spec_(&spec), environments_(environment_cases(spec)) {
  const auto model = engine::compile(spec.base);
  for (const auto& p : analysis::scenario_ports(*model)) {
    if (p.stage == spec.stage && p.axis == spec.axis) port_ = p.port;
  }
  port_.sample_rate = spec.sample_rate;
  port_.delay_samples = spec.delay_samples;
  for (const auto& e : environments_) {
    analysis::SampledPort p = port_;
    p.Ze = e.Ze;
    try {
      plants_.emplace_back(analysis::build_sampled_plant(p));
      plant_errors_.emplace_back();
    } catch (const InputError& error) {
      plants_.emplace_back(std::nullopt);
      plant_errors_.emplace_back(error.what());
    }
  }
}

Rational CandidateEvaluator::manipulator(const std::vector<double>& values) const {
  if (values.size() != spec_->free.size())
    throw std::invalid_argument("a candidate needs " + std::to_string(spec_->free.size()) +
                                " free values, got " + std::to_string(values.size()));
  scenario::ParameterMap params = spec_->base.parameters;
  for (std::size_t k = 0; k < values.size(); ++k) params[spec_->free[k].name] = values[k];
  return parse_impedance(port_.zm_text, params);
}

bool CandidateEvaluator::needs_step() const {
  const Constraints& c = spec_->constraints;
  return c.max_overshoot_percent || c.max_settling_time || c.max_peak_force ||
         spec_->objective == Objective::SettlingTime;
}

PairResult CandidateEvaluator::evaluate_pair(const analysis::SampledPort& port,
                                             std::size_t environment,
                                             const design::ZremRealization* law,
                                             bool detailed) const {
  const Constraints& c = spec_->constraints;
  PairResult r;
  // The reasons are built in detailed mode only: strings for 10^5 grid cells cost more than
  // the checks.
  // Each failed constraint adds its relative excess to r.violation (at least 1 for a verdict
  // without a size), which guides the optimiser (design_optimizer.h) back to feasibility.
  auto fail = [&](double excess, const auto& why) {
    r.violation += std::isfinite(excess) ? std::max(excess, 0.0) : 1.0;
    if (r.reason.empty()) r.reason = detailed ? std::string(why()) : std::string("x");
  };
  auto relative = [](double value, double bound) {
    return (value - bound) / std::max(std::abs(bound), 1e-12);
  };
  const DualityResult d = check_duality(port.Ze, port.Zm, port.mode);
  r.dual = d.dual;
  r.realizable = d.realizable;
  r.continuous_stable = d.closed_loop_stable;
  r.steady_state_error = d.steady_state_error;
  if (c.duality && !d.ok()) fail(1.0, [&] { return d.reason; });
  if (!d.realizable) {
    fail(10.0, [&] { return d.realizability_reason; });
    return r;
  }
  if (!law || !plants_[environment]) {
    fail(10.0, [&] {
      return law ? plant_errors_[environment] : std::string("Zm cannot be realised");
    });
    return r;
  }
  // The loop from the candidate's realised law and the environment's sampled plant, and the
  // verdict of analysis/sampled_data.h on it (the same as sampled_data_stability(port)).
  const analysis::SampledLoop loop = analysis::build_sampled_loop(port, *plants_[environment], *law);
  const analysis::SampledDataResult s =
      analysis::sampled_data_stability(port, loop, d.closed_loop_stable);
  r.sampled_ok = s.ok();
  r.spectral_radius = s.spectral_radius;
  if (!s.ok()) fail(1.0 + (s.spectral_radius - 1.0), [&] { return s.message; });
  if (s.ok() && s.spectral_radius > 1.0 - c.radius_margin)
    fail(s.spectral_radius - (1.0 - c.radius_margin), [&] {
      return "spectral radius " + std::to_string(s.spectral_radius) + " > 1 - delta = " +
             std::to_string(1.0 - c.radius_margin);
    });
  if (c.max_steady_state_error &&
      !(d.steady_state_error &&
        std::abs(*d.steady_state_error) * spec_->step <= *c.max_steady_state_error))
    fail(d.steady_state_error
             ? relative(std::abs(*d.steady_state_error) * spec_->step, *c.max_steady_state_error)
             : 1.0,
         [] { return "steady-state error above the bound"; });
  if (s.ok() && (detailed || (c.min_bandwidth && r.reason.empty()))) {
    r.bandwidth = closed_loop_bandwidth(loop, port.mode);
    if (c.min_bandwidth && !(r.bandwidth >= *c.min_bandwidth))
      fail(relative(*c.min_bandwidth, r.bandwidth), [] { return "bandwidth below the bound"; });
  }
  if (s.ok() && (detailed || (needs_step() && r.reason.empty()))) {
    r.step = predict_step(loop, port.mode, step_horizon(s.spectral_radius));
    if (c.max_overshoot_percent && r.step->overshoot_percent > *c.max_overshoot_percent)
      fail(relative(r.step->overshoot_percent, std::max(*c.max_overshoot_percent, 1.0)),
           [] { return "overshoot above the bound"; });
    if (c.max_settling_time &&
        !(r.step->settling_time && *r.step->settling_time <= *c.max_settling_time))
      fail(r.step->settling_time ? relative(*r.step->settling_time, *c.max_settling_time) : 1.0,
           [] { return "settling time above the bound"; });
    if (c.max_peak_force && r.step->peak_force * spec_->step > *c.max_peak_force)
      fail(relative(r.step->peak_force * spec_->step, *c.max_peak_force),
           [] { return "peak force above the bound"; });
  }
  r.feasible = r.reason.empty();
  if (!detailed) r.reason.clear();
  return r;
}

CandidateResult CandidateEvaluator::evaluate(const std::vector<double>& values,
                                             bool detailed) const {
  CandidateResult out;
  out.values = values;
  analysis::SampledPort port = port_;
  port.Zm = manipulator(values);
  const Constraints& c = spec_->constraints;
  const double T = 1.0 / spec_->sample_rate;
  std::optional<design::ZremRealization> law;
  try {
    law = analysis::realize_port_law(port);
  } catch (const InputError&) {
    // Not realisable: the pairs say so (check_duality's reason).
  }
  if (c.show_passivity && law) {
    out.required_damping =
        required_damping(controller_port_law(*law, port.robot_mass, T, spec_->delay_samples), T);
    out.passivity_margin = c.robot_damping - out.required_damping;
  }
  out.feasible = true;
  out.worst_radius = 0.0;
  double worst_value = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < environments_.size(); ++i) {
    port.Ze = environments_[i].Ze;
    PairResult p = evaluate_pair(port, i, law ? &*law : nullptr, detailed);
    out.feasible = out.feasible && p.feasible;
    out.worst_radius = std::isnan(p.spectral_radius) ? std::numeric_limits<double>::infinity()
                                                     : std::max(out.worst_radius, p.spectral_radius);
    double value = kNaN;
    if (spec_->objective == Objective::SettlingEstimate) {
      value = settling_estimate(p.spectral_radius, T);
    } else if (spec_->objective == Objective::SettlingTime) {
      value = p.step && p.step->settling_time ? *p.step->settling_time
                                              : std::numeric_limits<double>::infinity();
    }
    if (!(value <= worst_value)) {  // NaN-safe: the first environment always sets it
      worst_value = value;
      out.worst = static_cast<int>(i);
    }
    out.pairs.push_back(std::move(p));
  }
  for (const PairResult& p : out.pairs) out.violation += p.violation;
  if (c.passivity && !(out.passivity_margin >= 0.0)) {
    out.feasible = false;
    out.violation += std::isfinite(out.passivity_margin)
                         ? -out.passivity_margin / std::max(out.required_damping, 1e-12)
                         : 1.0;
  }
  if (spec_->objective == Objective::PassivityMargin) {
    out.objective = out.passivity_margin;
    out.worst = 0;
  } else {
    out.objective = worst_value;
  }
  return out;
}

bool CandidateEvaluator::better(const CandidateResult& a, const CandidateResult& b) const {
  if (std::isnan(a.objective)) return false;
  if (std::isnan(b.objective)) return true;
  return spec_->objective == Objective::PassivityMargin ? a.objective > b.objective
                                                        : a.objective < b.objective;
}

}  // namespace hic::impedance_design
