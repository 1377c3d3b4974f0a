#pragma once
// Level lines of a field sampled on a rectangular grid (marching squares): for each grid cell,
// the segments joining the points where linear interpolation along its edges crosses the
// level. The chart's region boundaries and objective contours (design_chart.h).
#include <functional>
#include <vector>

namespace hic::impedance_design {

struct Segment {
  double x0, y0, x1, y1;
};

// f(i, j) at (x[i], y[j]); NaN values leave their cells out. Crossings are placed by linear
// interpolation in the coordinates given (pass log10 values for a log axis).
std::vector<Segment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::function<double(std::size_t, std::size_t)>& f,
                                      double level);

}  // namespace hic::impedance_design
