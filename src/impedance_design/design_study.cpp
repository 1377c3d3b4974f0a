#include "impedance_design/design_study.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <variant>

#include "analysis/format_shortest.h"
#include "common/text_table.h"
#include "impedance_design/design_scenario.h"

namespace hic::impedance_design {

DesignStudy::DesignStudy(const DesignSpec& spec, const StudyOptions& options)
    : spec_(&spec), evaluator_(spec) {
  std::vector<double> through;
  for (const auto& r : spec.free) through.push_back(range_point(r, 0.5));
  if (spec.search.method == SearchSpec::Method::Optimize) {
    optimizer_ = optimize_design(evaluator_);
    interrupted_ = optimizer_->interrupted;
    if (interrupted_) return;
    if (optimizer_->best) through = optimizer_->best->values;
  }
  grid_ = run_grid(evaluator_, options.threads, through);
  interrupted_ = grid_.interrupted;
  if (interrupted_) return;
  choose_best();
  if (!best_) return;
  warn_on_edges();
  verify(options);
}

// The optimiser's best, or the grid's when better (or when there is no optimiser): both are
// candidates of the same evaluator, so either is a valid answer; ties keep the optimiser's.
void DesignStudy::choose_best() {
  const CandidateResult* pick = nullptr;
  if (optimizer_ && optimizer_->best) {
    pick = &*optimizer_->best;
    by_grid_ = false;
  }
  if (grid_.best && (!pick || evaluator_.better(grid_.cells[*grid_.best], *pick))) {
    pick = &grid_.cells[*grid_.best];
    by_grid_ = true;
  }
  if (pick) best_ = evaluator_.evaluate(pick->values, true);
}

void DesignStudy::warn_on_edges() {
  const DesignSpec& spec = *spec_;
  if (by_grid_) {
    const std::size_t i = *grid_.best % grid_.x.size(), j = *grid_.best / grid_.x.size();
    if (i == 0 || j == 0 || i + 1 == grid_.x.size() || j + 1 == grid_.y.size())
      warnings_.push_back("the chosen design lies on the edge of the free parameters' grid: a "
                          "better one may lie outside it (widen the ranges)");
    return;
  }
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    const double u = range_fraction(spec.free[k], best_->values[k]);
    if (u <= 1e-6 || u >= 1.0 - 1e-6)
      warnings_.push_back("the chosen design lies on the " +
                          std::string(u < 0.5 ? "lower" : "upper") + " bound of '" +
                          spec.free[k].name + "': a better one may lie outside it (widen the range)");
  }
}

void DesignStudy::verify(const StudyOptions& options) {
  const DesignSpec& spec = *spec_;
  if (options.verify && spec.verify && spec.delay_samples > 0 &&
      !std::holds_alternative<scenario::PortPlant>(spec.base.plant)) {
    warnings_.push_back("not verified by simulation: a loop delay is simulated on port plants "
                        "only, the design has " + std::to_string(spec.delay_samples) +
                        " samples on another plant");
  } else if (options.verify && spec.verify) {
    verification_ = verify_design(evaluator_, *best_);
    for (auto& w : verification_warnings(verification_, spec.verify_tolerance))
      warnings_.push_back(std::move(w));
  }
}

std::optional<nlohmann::json> DesignStudy::scenario_document() const {
  if (!best_) return std::nullopt;
  return design_scenario_document(*spec_, best_->values);
}

namespace {

nlohmann::json number_or_null(std::optional<double> v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json range_json(const ParameterRange& r) {
  nlohmann::json j = nlohmann::json::object();
  j["name"] = r.name;
  j["low"] = r.low;
  j["high"] = r.high;
  j["points"] = r.points;
  j["spacing"] = r.spacing == Spacing::Logarithmic ? "log" : "linear";
  return j;
}

nlohmann::json pair_json(const PairResult& p, const EnvironmentCase& e, double step,
                         double margin) {
  nlohmann::json j = nlohmann::json::object();
  j["environment"] = e.label;
  j["impedance"] = e.text;
  j["dual"] = p.dual;
  j["realizable"] = p.realizable;
  j["continuous_stable"] = p.continuous_stable;
  j["sampled_stable"] = p.sampled_ok;
  j["spectral_radius"] = number_or_null(p.spectral_radius);
  j["radius_margin"] = number_or_null(1.0 - margin - p.spectral_radius);
  j["steady_state_error"] =
      number_or_null(p.steady_state_error ? std::optional<double>(*p.steady_state_error * step)
                                          : std::nullopt);
  j["overshoot_percent"] = number_or_null(p.step ? std::optional<double>(p.step->overshoot_percent)
                                                 : std::nullopt);
  j["settling_time"] = number_or_null(p.step ? p.step->settling_time : std::nullopt);
  j["peak_force"] =
      number_or_null(p.step ? std::optional<double>(p.step->peak_force * step) : std::nullopt);
  j["bandwidth"] = number_or_null(p.bandwidth);
  j["feasible"] = p.feasible;
  j["reason"] = p.reason;
  return j;
}

std::string cell(std::optional<double> v, int digits = 4) {
  if (!v || !std::isfinite(*v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, *v);
  return buf;
}

}  // namespace

nlohmann::json DesignStudy::report_json() const {
  const DesignSpec& s = *spec_;
  nlohmann::json j = nlohmann::json::object();
  j["design"] = s.name;
  j["file"] = s.file;
  j["scenario"] = s.scenario_file;
  j["stage"] = s.stage;
  j["axis"] = s.axis;
  j["mode"] = to_string(design_axis(s).mode);
  j["sample_rate"] = s.sample_rate;
  j["delay_samples"] = s.delay_samples;
  j["robot_mass"] = evaluator_.robot_mass();
  j["free"] = nlohmann::json::array();
  for (const auto& r : s.free) j["free"].push_back(range_json(r));
  nlohmann::json envs = nlohmann::json::array();
  for (const auto& e : evaluator_.environments()) {
    nlohmann::json ej = nlohmann::json::object();
    ej["label"] = e.label;
    ej["impedance"] = e.text;
    ej["Ze"] = e.Ze.to_string();
    envs.push_back(ej);
  }
  j["environments"] = envs;
  j["objective"] = to_string(s.objective);
  nlohmann::json grid = nlohmann::json::object();
  grid["candidates"] = grid_.cells.size();
  grid["feasible"] = grid_.feasible;
  grid["seconds"] = grid_.seconds;
  nlohmann::json through = nlohmann::json::object();
  for (std::size_t k = 2; k < s.free.size(); ++k) through[s.free[k].name] = grid_.through[k];
  grid["through"] = through;
  j["grid"] = grid;
  nlohmann::json search = nlohmann::json::object();
  search["method"] = optimizer_ ? "optimize" : "grid";
  if (optimizer_) {
    search["algorithm"] = "NLopt DIRECT-L, then Subplex";
    search["evaluations"] = optimizer_->evaluations;
    search["feasible"] = optimizer_->feasible;
    search["seconds"] = optimizer_->seconds;
  }
  search["found_by"] = best_ ? nlohmann::json(found_by()) : nlohmann::json(nullptr);
  j["search"] = search;
  if (!best_) {
    j["best"] = nullptr;
  } else {
    const CandidateResult& b = *best_;
    nlohmann::json bj = nlohmann::json::object();
    for (std::size_t k = 0; k < s.free.size(); ++k) bj[s.free[k].name] = b.values[k];
    bj["Zm"] = evaluator_.manipulator(b.values).to_string();
    bj["objective"] = number_or_null(b.objective);
    bj["worst_environment"] = evaluator_.environments()[static_cast<std::size_t>(b.worst)].label;
    nlohmann::json pj = nlohmann::json::object();
    pj["shown"] = s.constraints.show_passivity;
    pj["enforced"] = s.constraints.passivity;
    pj["robot_damping"] = s.constraints.robot_damping;
    pj["required_damping"] = number_or_null(b.required_damping);
    pj["margin"] = number_or_null(b.passivity_margin);
    bj["passivity"] = pj;
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t i = 0; i < b.pairs.size(); ++i)
      per.push_back(pair_json(b.pairs[i], evaluator_.environments()[i], s.step,
                              s.constraints.radius_margin));
    bj["environments"] = per;
    j["best"] = bj;
  }
  nlohmann::json ver = nlohmann::json::array();
  for (const auto& r : verification_) {
    nlohmann::json rj = nlohmann::json::object();
    rj["environment"] = r.label;
    rj["outcome"] = r.outcome;
    rj["step"] = number_or_null(r.step);
    rj["agrees"] = r.agrees();
    nlohmann::json cs = nlohmann::json::array();
    for (const auto& c : r.comparisons) {
      nlohmann::json cj = nlohmann::json::object();
      cj["quantity"] = c.quantity;
      cj["predicted"] = number_or_null(c.predicted);
      cj["simulated"] = number_or_null(c.measured);
      cj["allowed_difference"] = c.allowed;
      cj["agrees"] = c.agrees;
      cs.push_back(cj);
    }
    rj["comparisons"] = cs;
    ver.push_back(rj);
  }
  j["verification"] = ver;
  j["verification_tolerance"] = s.verify_tolerance;
  j["warnings"] = warnings_;
  return j;
}

std::string DesignStudy::report_text() const {
  const DesignSpec& s = *spec_;
  std::ostringstream out;
  out << "design " << s.name << ": " << s.scenario_file << ", stage '" << s.stage << "', axis "
      << s.axis << " (" << to_string(design_axis(s).mode) << " control), "
      << format_shortest(s.sample_rate) << " Hz";
  if (s.delay_samples) out << ", delay " << s.delay_samples << " samples";
  out << "\ngrid: " << grid_.x.size() << " " << s.free[0].name << " x " << grid_.y.size() << " "
      << s.free[1].name << " against " << evaluator_.environments().size()
      << " environments: " << grid_.feasible << " of " << grid_.cells.size()
      << " candidates feasible (" << cell(grid_.seconds, 3) << " s)";
  for (std::size_t k = 2; k < s.free.size(); ++k)
    out << (k == 2 ? ", through " : ", ") << s.free[k].name << " = "
        << format_shortest(grid_.through[k]);
  out << '\n';
  if (optimizer_)
    out << "optimizer (NLopt DIRECT-L, then Subplex) over " << s.free.size()
        << " free parameters: " << optimizer_->feasible << " of " << optimizer_->evaluations
        << " candidates feasible (" << cell(optimizer_->seconds, 3) << " s)\n";
  if (!best_) {
    out << "NO FEASIBLE DESIGN: no candidate meets every constraint for every environment\n";
    return out.str();
  }
  const CandidateResult& b = *best_;
  out << "chosen";
  if (optimizer_) out << " (by the " << found_by() << ")";
  out << ": ";
  for (std::size_t k = 0; k < s.free.size(); ++k)
    out << (k ? ", " : "") << s.free[k].name << " = " << format_shortest(b.values[k]);
  out << "  (Zm = " << evaluator_.manipulator(b.values).to_string() << ")\n";
  out << "objective " << to_string(s.objective) << ": " << cell(b.objective) << " (worst: "
      << evaluator_.environments()[static_cast<std::size_t>(b.worst)].label << ")\n";
  if (s.constraints.show_passivity) {
    out << "passivity (Colgate-Schenkel): robot damping " << format_shortest(s.constraints.robot_damping)
        << " N s/m, required " << cell(b.required_damping) << " N s/m, margin "
        << cell(b.passivity_margin) << (s.constraints.passivity ? "" : " (shown, not enforced)")
        << '\n';
  }
  std::vector<std::vector<std::string>> rows = {{"environment", "dual", "sampled", "rho",
                                                 "1-delta-rho", "e_ss", "overshoot %",
                                                 "settling s", "peak F", "bandwidth Hz",
                                                 "feasible"}};
  for (std::size_t i = 0; i < b.pairs.size(); ++i) {
    const PairResult& p = b.pairs[i];
    rows.push_back(
        {evaluator_.environments()[i].label, p.dual ? "yes" : "NO", p.sampled_ok ? "stable" : "NO",
         cell(p.spectral_radius, 6), cell(1.0 - s.constraints.radius_margin - p.spectral_radius, 3),
         p.steady_state_error ? cell(*p.steady_state_error * s.step) : "-",
         p.step ? cell(p.step->overshoot_percent, 3) : "-",
         p.step ? cell(p.step->settling_time, 4) : "-",
         p.step ? cell(p.step->peak_force * s.step, 4) : "-", cell(p.bandwidth, 4),
         p.feasible ? "yes" : "NO"});
  }
  hic::print_table(rows, out);
  if (!verification_.empty()) {
    out << "verification by simulation (run pipeline, tolerance "
        << format_shortest(s.verify_tolerance) << "):\n";
    std::vector<std::vector<std::string>> vrows = {
        {"environment", "outcome", "quantity", "predicted", "simulated", "agrees"}};
    for (const auto& r : verification_) {
      if (r.comparisons.empty()) vrows.push_back({r.label, r.outcome, "-", "-", "-", "NO"});
      for (const auto& c : r.comparisons)
        vrows.push_back({r.label, r.outcome, c.quantity, cell(c.predicted, 5),
                         cell(c.measured, 5), c.agrees ? "yes" : "NO"});
    }
    hic::print_table(vrows, out);
  }
  return out.str();
}

}  // namespace hic::impedance_design
