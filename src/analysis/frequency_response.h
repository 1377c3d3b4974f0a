#pragma once
// Frequency responses on a log-spaced grid, written as CSV for plots (docs/analysis.md):
//   omega,<curve>.dB,<curve>.deg,...
// omega in rad/s, magnitude 20 log10 |H| in dB (clamped at kFloorDb, so an exact notch stays
// plottable), phase in degrees, unwrapped along the grid. A value that does not exist (a
// sampled response at or above the Nyquist frequency) is written `nan`.
#include <complex>
#include <ostream>
#include <string>
#include <vector>

namespace hic::analysis {

inline constexpr double kFloorDb = -400.0;  // |H| = 1e-20: far below any physical response

// `points` frequencies from `from` to `to` (rad/s), equally spaced in log10; from = to is
// one point. Throws InputError unless 0 < from <= to, both finite, and points >= 1
// (points >= 2 when from < to).
std::vector<double> log_grid(double from, double to, int points);

struct ResponseCurve {
  std::string name;                          // column stem, no ','
  std::vector<std::complex<double>> values;  // one per grid frequency; NaN = none
};

struct BodeTable {
  std::vector<double> omega;  // rad/s
  std::vector<ResponseCurve> curves;
};

// Magnitude in dB (>= kFloorDb) and the phases of `values` in degrees, unwrapped.
std::vector<double> magnitude_db(const std::vector<std::complex<double>>& values);
std::vector<double> unwrapped_phase_deg(const std::vector<std::complex<double>>& values);

void write_bode_csv(const BodeTable& table, std::ostream& out);

}  // namespace hic::analysis
