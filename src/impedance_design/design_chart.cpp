#include "impedance_design/design_chart.h"

#include <algorithm>
#include <cmath>

#include <cstdio>

namespace hic::impedance_design {

namespace {

bool is_log(const ParameterRange& r) { return r.spacing == Spacing::Logarithmic; }

std::vector<double> plot_coordinates(const std::vector<double>& v, bool log) {
  std::vector<double> out = v;
  if (log) for (double& x : out) x = std::log10(x);
  return out;
}

std::vector<Segment> contour(const DesignSpec& spec, const DesignGrid& grid,
                             const std::function<double(const CandidateResult&)>& field,
                             double level) {
  const bool lx = is_log(spec.free[0]), ly = is_log(spec.free[1]);
  auto segs = contour_segments(plot_coordinates(grid.x, lx), plot_coordinates(grid.y, ly),
                               [&](std::size_t i, std::size_t j) { return field(grid.at(i, j)); },
                               level);
  for (auto& s : segs) {
    if (lx) s.x0 = std::pow(10.0, s.x0), s.x1 = std::pow(10.0, s.x1);
    if (ly) s.y0 = std::pow(10.0, s.y0), s.y1 = std::pow(10.0, s.y1);
  }
  return segs;
}

analysis::PlotSeries segments_series(const std::vector<Segment>& segs, const std::string& label,
                                     const std::string& style) {
  analysis::PlotSeries s;
  s.label = label;
  s.style = style;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& g : segs) {
    s.x.insert(s.x.end(), {g.x0, g.x1, nan});
    s.y.insert(s.y.end(), {g.y0, g.y1, nan});
  }
  return s;
}

}  // namespace

ChartLines chart_lines(const DesignSpec& spec, const DesignGrid& grid) {
  ChartLines lines;
  lines.feasible_boundary =
      contour(spec, grid, [](const CandidateResult& c) { return c.feasible ? 1.0 : -1.0; }, 0.0);
  const double limit = 1.0 - spec.constraints.radius_margin;
  lines.stability_edge = contour(
      spec, grid,
      [limit](const CandidateResult& c) {
        return std::isfinite(c.worst_radius) ? limit - c.worst_radius : -1.0;
      },
      0.0);
  if (spec.constraints.show_passivity) {
    lines.passivity_boundary = contour(
        spec, grid, [](const CandidateResult& c) { return c.passivity_margin; }, 0.0);
  }
  std::vector<double> values;
  for (const auto& c : grid.cells)
    if (c.feasible && std::isfinite(c.objective)) values.push_back(c.objective);
  std::sort(values.begin(), values.end());
  if (values.size() >= 4) {
    for (const double q : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const double level = values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
      auto segs = contour(
          spec, grid,
          [](const CandidateResult& c) {
            return c.feasible && std::isfinite(c.objective) ? c.objective
                                                            : std::numeric_limits<double>::quiet_NaN();
          },
          level);
      if (!segs.empty()) lines.objective_contours.emplace_back(level, std::move(segs));
    }
  }
  return lines;
}

analysis::Figure design_chart(const DesignSpec& spec, const DesignGrid& grid,
                              const CandidateResult* chosen) {
  const ChartLines lines = chart_lines(spec, grid);
  analysis::PlotPanel panel;
  panel.xlabel = spec.free[0].name;
  panel.ylabel = spec.free[1].name;
  panel.log_x = is_log(spec.free[0]);
  panel.log_y = is_log(spec.free[1]);
  panel.xrange = {grid.x.front(), grid.x.back()};
  panel.yrange = {grid.y.front(), grid.y.back()};
  // Feasible cells as markers on a grid thinned to at most 60 x 60.
  analysis::PlotSeries feasible;
  feasible.label = "feasible for every environment";
  feasible.style = "points pt 5 ps 0.5 lc rgb \"#a6dba0\"";
  const std::size_t si = std::max<std::size_t>(1, grid.x.size() / 60);
  const std::size_t sj = std::max<std::size_t>(1, grid.y.size() / 60);
  for (std::size_t j = 0; j < grid.y.size(); j += sj) {
    for (std::size_t i = 0; i < grid.x.size(); i += si) {
      if (!grid.at(i, j).feasible) continue;
      feasible.x.push_back(grid.x[i]);
      feasible.y.push_back(grid.y[j]);
    }
  }
  auto add = [&panel](analysis::PlotSeries series) {
    // gnuplot refuses an empty datablock.
    if (!series.x.empty()) panel.series.push_back(std::move(series));
  };
  add(std::move(feasible));
  add(segments_series(lines.feasible_boundary, "feasible region boundary",
                                         "lines lw 2 lc rgb \"#1b7837\""));
  add(segments_series(lines.stability_edge,
                                         "spectral radius = 1 - delta (worst environment)",
                                         "lines lw 2 dt 2 lc rgb \"#d73027\""));
  if (spec.constraints.show_passivity) {
    add(segments_series(lines.passivity_boundary,
                                           "passivity boundary (Colgate-Schenkel)",
                                           "lines lw 2 dt 4 lc rgb \"#4575b4\""));
  }
  bool first = true;
  for (const auto& [level, segs] : lines.objective_contours) {
    add(segments_series(
        segs, first ? std::string(to_string(spec.objective)) + " contours" : "",
        "lines lw 1 lc rgb \"#999999\""));
    first = false;
  }
  if (chosen) {
    const CandidateResult& b = *chosen;
    analysis::PlotSeries mark;
    mark.x = {b.values[0]};
    mark.y = {b.values[1]};
    char label[160];
    std::snprintf(label, sizeof label, "chosen: %s = %.4g, %s = %.4g", spec.free[0].name.c_str(),
                  b.values[0], spec.free[1].name.c_str(), b.values[1]);
    mark.label = label;
    mark.style = "points pt 7 ps 2 lc rgb \"#000000\"";
    add(std::move(mark));
  }
  analysis::Figure figure;
  figure.title = "hic-sim design: " + spec.name;
  for (std::size_t k = 2; k < spec.free.size(); ++k) {
    char through[160];
    std::snprintf(through, sizeof through, "%s %s = %.4g", k == 2 ? ", through" : ",",
                  spec.free[k].name.c_str(), grid.through[k]);
    figure.title += through;
  }
  figure.width = 1000;
  figure.height = 650;
  figure.panels.push_back(std::move(panel));
  return figure;
}

}  // namespace hic::impedance_design
