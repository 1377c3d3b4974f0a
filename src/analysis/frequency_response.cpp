#include "analysis/frequency_response.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/format_shortest.h"
#include "common/error.h"

namespace hic::analysis {

std::vector<double> log_grid(double from, double to, int points) {
  if (!std::isfinite(from) || !std::isfinite(to) || from <= 0.0 || to < from) {
    throw InputError("frequency range must satisfy 0 < --from <= --to (rad/s), got --from " +
                     format_shortest(from) + " --to " + format_shortest(to));
  }
  if (points < 1 || (to > from && points < 2)) {
    throw InputError("--points must be at least 2 for a range (1 when --from = --to), got " +
                     std::to_string(points));
  }
  std::vector<double> grid(static_cast<std::size_t>(points));
  const double a = std::log10(from), b = std::log10(to);
  for (int i = 0; i < points; ++i) {
    grid[i] = points == 1 ? from : std::pow(10.0, a + (b - a) * i / (points - 1));
  }
  grid.front() = from;  // exactly the bounds asked for
  grid.back() = to;
  return grid;
}

std::vector<double> magnitude_db(const std::vector<std::complex<double>>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const auto& h : values) {
    const double m = std::abs(h);
    out.push_back(std::isnan(m) ? m : std::max(kFloorDb, 20.0 * std::log10(m)));
  }
  return out;
}

std::vector<double> unwrapped_phase_deg(const std::vector<std::complex<double>>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  double offset = 0.0, previous = std::numeric_limits<double>::quiet_NaN();
  for (const auto& h : values) {
    const double raw = std::arg(h) * 180.0 / std::numbers::pi;
    if (std::isnan(raw) || std::abs(h) == 0.0) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    if (!std::isnan(previous)) {
      while (raw + offset - previous > 180.0) offset -= 360.0;
      while (raw + offset - previous < -180.0) offset += 360.0;
    }
    previous = raw + offset;
    out.push_back(previous);
  }
  return out;
}

void write_bode_csv(const BodeTable& table, std::ostream& out) {
  out << "omega";
  for (const auto& c : table.curves) out << ',' << c.name << ".dB," << c.name << ".deg";
  out << '\n';
  std::vector<std::vector<double>> mags, phases;
  for (const auto& c : table.curves) {
    mags.push_back(magnitude_db(c.values));
    phases.push_back(unwrapped_phase_deg(c.values));
  }
  for (std::size_t i = 0; i < table.omega.size(); ++i) {
    out << format_shortest(table.omega[i]);
    for (std::size_t c = 0; c < table.curves.size(); ++c) {
      out << ',' << format_shortest(mags[c][i]) << ',' << format_shortest(phases[c][i]);
    }
    out << '\n';
  }
}

}  // namespace hic::analysis
