#include "impedance_design/design_verification.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/format_shortest.h"
#include "analysis/run_pipeline.h"
#include "impedance_design/design_scenario.h"
#include "scenario_loader/scenario_loader.h"

namespace hic::impedance_design {

bool VerifiedRun::agrees() const {
  if (!complete) return false;
  for (const auto& c : comparisons)
    if (!c.agrees) return false;
  return true;
}

std::vector<int> verification_environments(const CandidateResult& best, std::size_t count) {
  std::vector<int> out;
  const int worst = best.worst >= 0 ? best.worst : 0;
  out.push_back(worst);
  const int n = static_cast<int>(count);
  for (int i = 0; i < n; ++i) {
    if (i == worst) continue;
    if (n <= 8 || i == 0 || i == n - 1) out.push_back(i);
  }
  return out;
}

namespace {

Comparison compare(std::string quantity, std::optional<double> predicted,
                   std::optional<double> measured, double allowed) {
  Comparison c{std::move(quantity), predicted, measured, allowed, true};
  if (predicted.has_value() != measured.has_value()) {
    c.agrees = false;
  } else if (predicted) {
    c.agrees = std::abs(*predicted - *measured) <= allowed;
  }
  return c;
}

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

VerifiedRun run_one(const CandidateEvaluator& evaluator, const CandidateResult& best, int env) {
  const DesignSpec& spec = evaluator.spec();
  const EnvironmentCase& e = evaluator.environments()[static_cast<std::size_t>(env)];
  VerifiedRun run;
  run.environment = env;
  run.label = e.label;
  nlohmann::json doc = design_scenario_document(spec, best.values, &e);
  const PairResult& pair = best.pairs[static_cast<std::size_t>(env)];
  // Long enough for the predicted settling after a step anywhere in the base scenario's
  // time (at most ten times that time): a run cut short would report "not settled".
  if (pair.step && pair.step->settling_time)
    doc["duration"] = spec.base.duration +
                      std::min(*pair.step->settling_time, 9.0 * spec.base.duration);
  auto scenario = std::make_shared<const scenario::Scenario>(
      scenario_loader::parse_scenario(doc, spec.scenario_file + " (designed, " + e.label + ")"));
  analysis::RunPipeline pipeline(scenario);
  const engine::RunSummary summary = pipeline.run(nullptr);
  run.outcome = engine::to_string(summary.outcome.status);
  run.complete = summary.outcome.complete();
  const engine::StageMetrics* visit = nullptr;
  for (const auto& m : summary.stage_metrics)
    if (m.stage == spec.stage) visit = &m;  // the last visit
  if (!visit || summary.axes.size() < static_cast<std::size_t>(spec.axis)) return run;
  const engine::AxisStageMetrics& m = visit->axes[static_cast<std::size_t>(spec.axis - 1)];
  const engine::AxisFinal& final = summary.axes[static_cast<std::size_t>(spec.axis - 1)];
  const bool force = m.mode == ControlMode::Force;
  run.step = m.step;
  const double step = std::isfinite(m.step) ? m.step : spec.step;
  const double tol = spec.verify_tolerance;
  const double T = 1.0 / spec.sample_rate;
  std::optional<double> e_pred;
  if (pair.steady_state_error) e_pred = *pair.steady_state_error * step;
  run.comparisons.push_back(compare("steady_state_error", e_pred,
                                    force ? final.force_error : final.velocity_error,
                                    tol * std::abs(step)));
  if (pair.step) {
    run.comparisons.push_back(compare("overshoot_percent", pair.step->overshoot_percent,
                                      finite(m.overshoot_percent), 100.0 * tol));
    const auto pred = pair.step->settling_time;
    run.comparisons.push_back(compare("settling_time", pred, finite(m.settling_time),
                                      std::max(tol * pred.value_or(0.0), 2.0 * T)));
    const double peak = pair.step->peak_force * std::abs(step);
    run.comparisons.push_back(compare("peak_force", peak, finite(m.peak_force), tol * peak));
  }
  return run;
}

}  // namespace

std::vector<VerifiedRun> verify_design(const CandidateEvaluator& evaluator,
                                       const CandidateResult& best) {
  std::vector<VerifiedRun> runs;
  for (const int env : verification_environments(best, evaluator.environments().size()))
    runs.push_back(run_one(evaluator, best, env));
  return runs;
}

std::vector<std::string> verification_warnings(const std::vector<VerifiedRun>& runs,
                                               double tolerance) {
  std::vector<std::string> out;
  auto show = [](const std::optional<double>& v) {
    return v ? format_shortest(*v) : std::string("none");
  };
  for (const auto& r : runs) {
    if (!r.complete)
      out.push_back(r.label + ": the simulated run ended '" + r.outcome + "'");
    for (const auto& c : r.comparisons) {
      if (c.agrees) continue;
      out.push_back(r.label + ": " + c.quantity + " predicted " + show(c.predicted) +
                    ", simulated " + show(c.measured) + " (tolerance " +
                    format_shortest(tolerance) + ": |difference| <= " +
                    format_shortest(c.allowed) + ")");
    }
  }
  return out;
}

}  // namespace hic::impedance_design
