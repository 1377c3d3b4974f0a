#include "impedance_design/design_optimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "common/interrupt.h"
#include "impedance_design/nlopt_library.h"

namespace hic::impedance_design {

double range_point(const ParameterRange& r, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (u == 0.0) return r.low;  // exact end points, as range_values gives them
  if (u == 1.0) return r.high;
  return r.spacing == Spacing::Logarithmic ? r.low * std::pow(r.high / r.low, u)
                                           : r.low + u * (r.high - r.low);
}

double range_fraction(const ParameterRange& r, double value) {
  const double u = r.spacing == Spacing::Logarithmic
                       ? std::log(value / r.low) / std::log(r.high / r.low)
                       : (value - r.low) / (r.high - r.low);
  return std::clamp(u, 0.0, 1.0);
}

namespace {

// The number both phases minimise (design_optimizer.h): feasible in [-1, 1), ordered as
// CandidateEvaluator::better orders objectives; infeasible in [1, 2), ordered by violation.
double score(const CandidateEvaluator& evaluator, const CandidateResult& c) {
  if (!c.feasible) return 1.0 + c.violation / (1.0 + c.violation);
  constexpr double kWorstFeasible = 1.0 - 1e-9;  // a feasible candidate that never settles
  const DesignSpec& spec = evaluator.spec();
  if (std::isnan(c.objective)) return kWorstFeasible;
  if (spec.objective == Objective::PassivityMargin) {
    const double b = spec.constraints.robot_damping > 0.0 ? spec.constraints.robot_damping : 1.0;
    return -c.objective / (std::abs(c.objective) + b);
  }
  if (!std::isfinite(c.objective)) return kWorstFeasible;
  const double t_ref = 100.0 / spec.sample_rate;  // a hundred samples: the scale of settling
  return std::min(c.objective / (c.objective + t_ref), kWorstFeasible);
}

struct Search {
  const CandidateEvaluator* evaluator = nullptr;
  nlopt_opt active = nullptr;
  OptimizerResult* result = nullptr;
  std::vector<double> best_u, least_infeasible_u;
  double least_violation = std::numeric_limits<double>::infinity();
  std::exception_ptr error;

  double evaluate(const double* u) {
    const DesignSpec& spec = evaluator->spec();
    std::vector<double> values(spec.free.size());
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = range_point(spec.free[k], u[k]);
    CandidateResult c = evaluator->evaluate(values);
    ++result->evaluations;
    const double s = score(*evaluator, c);
    const std::vector<double> at(u, u + values.size());
    if (c.feasible) {
      ++result->feasible;
      if (!result->best || evaluator->better(c, *result->best)) {
        result->best = std::move(c);
        best_u = at;
      }
    } else if (!result->best && c.violation < least_violation) {
      least_violation = c.violation;
      least_infeasible_u = at;
    }
    return s;
  }
};

// NLopt calls back into C: an exception or a stop request ends the phase by force_stop.
double objective(unsigned /*n*/, const double* u, double* /*grad*/, void* data) {
  auto& search = *static_cast<Search*>(data);
  if (search.error || search.result->interrupted) return 2.0;
  if (interrupt_requested()) {
    search.result->interrupted = true;
    nlopt_library().force_stop(search.active);
    return 2.0;
  }
  try {
    return search.evaluate(u);
  } catch (...) {
    search.error = std::current_exception();
    nlopt_library().force_stop(search.active);
    return 2.0;
  }
}

void run_phase(Search& search, nlopt_algorithm algorithm, int evaluations, std::vector<double>& u) {
  if (evaluations <= 0) return;
  const unsigned n = static_cast<unsigned>(u.size());
  const NloptLibrary& nlopt = nlopt_library();
  using Optimizer = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, decltype(nlopt.destroy)>;
  const Optimizer opt(nlopt.create(algorithm, n), nlopt.destroy);
  if (!opt) throw std::runtime_error("NLopt cannot create its optimiser");
  search.active = opt.get();
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt.set_lower_bounds(opt.get(), lower.data());
  nlopt.set_upper_bounds(opt.get(), upper.data());
  nlopt.set_min_objective(opt.get(), &objective, &search);
  nlopt.set_maxeval(opt.get(), evaluations);
  nlopt.set_xtol_rel(opt.get(), search.evaluator->spec().search.tolerance);
  if (algorithm == NLOPT_LN_SBPLX) nlopt.set_initial_step1(opt.get(), 0.05);
  double f = 0.0;
  // Its return code is not the answer: every evaluation is recorded, and the best kept.
  (void)nlopt.optimize(opt.get(), u.data(), &f);
  search.active = nullptr;
  if (search.error) std::rethrow_exception(search.error);
}

}  // namespace

OptimizerResult optimize_design(const CandidateEvaluator& evaluator) {
  const auto start = std::chrono::steady_clock::now();
  const SearchSpec& spec = evaluator.spec().search;
  OptimizerResult result;
  Search search;
  search.evaluator = &evaluator;
  search.result = &result;
  const std::size_t n = evaluator.spec().free.size();
  // Two thirds of the budget to the global phase: the region is found first, then refined.
  const int global = spec.evaluations * 2 / 3;
  std::vector<double> u(n, 0.5);
  run_phase(search, NLOPT_GN_DIRECT_L, global, u);
  if (!result.interrupted) {
    u = result.best ? search.best_u : search.least_infeasible_u;
    if (u.size() != n) u.assign(n, 0.5);
    run_phase(search, NLOPT_LN_SBPLX, spec.evaluations - result.evaluations, u);
  }
  if (result.interrupted) result.best.reset();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hic::impedance_design
