#pragma once
// The design chart over the two free parameters (docs/design.md, "Chart"): the feasible cells
// for the worst environment of the range, the edge of sampled-data stability (worst spectral
// radius = 1 - delta), the Colgate-Schenkel passivity boundary, contours of the objective on
// the feasible region and the chosen design, drawn by the plot layer (analysis/plot.h).
#include <utility>
#include <vector>

#include "analysis/plot.h"
#include "impedance_design/contour.h"
#include "impedance_design/design_grid.h"

namespace hic::impedance_design {

struct ChartLines {
  std::vector<Segment> feasible_boundary;   // between feasible and infeasible cells
  std::vector<Segment> stability_edge;      // worst spectral radius = 1 - delta
  std::vector<Segment> passivity_boundary;  // b = required damping (when asked)
  std::vector<std::pair<double, std::vector<Segment>>> objective_contours;  // level, lines
};

// In the parameters' own units (a log axis is contoured in log10, then mapped back).
ChartLines chart_lines(const DesignSpec& spec, const DesignGrid& grid);

// `chosen`: the design to mark (DesignStudy::best), or none.
analysis::Figure design_chart(const DesignSpec& spec, const DesignGrid& grid,
                              const CandidateResult* chosen);

}  // namespace hic::impedance_design
