#include "impedance_design/contour.h"

#include <array>
#include <cmath>

namespace hic::impedance_design {

std::vector<Segment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::function<double(std::size_t, std::size_t)>& f,
                                      double level) {
  std::vector<Segment> out;
  if (x.size() < 2 || y.size() < 2) return out;
  for (std::size_t j = 0; j + 1 < y.size(); ++j) {
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      // Corners counter-clockwise from (i, j).
      const std::array<double, 4> cx = {x[i], x[i + 1], x[i + 1], x[i]};
      const std::array<double, 4> cy = {y[j], y[j], y[j + 1], y[j + 1]};
      const std::array<double, 4> v = {f(i, j) - level, f(i + 1, j) - level,
                                       f(i + 1, j + 1) - level, f(i, j + 1) - level};
      if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
      std::array<double, 4> px{}, py{};
      int n = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if ((v[a] < 0.0) == (v[b] < 0.0)) continue;
        const double t = v[a] / (v[a] - v[b]);
        px[n] = cx[a] + t * (cx[b] - cx[a]);
        py[n] = cy[a] + t * (cy[b] - cy[a]);
        ++n;
      }
      // Two crossings: one segment; four (a saddle): pair them along the edges' order.
      if (n >= 2) out.push_back({px[0], py[0], px[1], py[1]});
      if (n == 4) out.push_back({px[2], py[2], px[3], py[3]});
    }
  }
  return out;
}

}  // namespace hic::impedance_design
