#pragma once
// The values of a `linspace` / `logspace` [low, high, n] of a sweep file (docs/sweep.md),
// equal to numpy's bit for bit (sweep_loader.cpp says how); the design files use them too.
#include <cstdint>
#include <vector>

namespace hic::sweep {

// numpy.linspace(low, high, n), n >= 1.
std::vector<double> linear_grid(double low, double high, std::int64_t n);
// numpy.geomspace(low, high, n) for low, high > 0, n >= 1.
std::vector<double> geometric_grid(double low, double high, std::int64_t n);

}  // namespace hic::sweep
