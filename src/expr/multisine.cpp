#include "expr/multisine.h"

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.h"

namespace hic::expr {

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t mix_seeds(std::uint64_t scenario_seed, std::uint64_t noise_seed) {
  return splitmix64(splitmix64(scenario_seed) ^ noise_seed);
}

double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

double sine_integral(double a, double omega, double phi, double tau) {
  const double half = 0.5 * omega * tau;
  if (half == 0.0) return a * tau * std::sin(phi);
  // sin(half)/omega = tau/2 * sin(half)/half, finite for every omega != 0.
  return 2.0 * a * std::sin(half + phi) * (0.5 * tau * (std::sin(half) / half));
}

double Multisine::value(double tau) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) sum += std::sin(omega[k] * tau + phase[k]);
  return amplitude * sum;
}

double Multisine::d1(double tau) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    sum += omega[k] * std::cos(omega[k] * tau + phase[k]);
  }
  return amplitude * sum;
}

double Multisine::d2(double tau) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    sum -= omega[k] * omega[k] * std::sin(omega[k] * tau + phase[k]);
  }
  return amplitude * sum;
}

void Multisine::evaluate(double tau, double& value, double& rate, double& curvature) const {
  double v = 0.0, d = 0.0, c = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double angle = omega[k] * tau + phase[k];
    const double sine = std::sin(angle), cosine = std::cos(angle);  // one sincos per component
    v += sine;
    d += omega[k] * cosine;
    c -= omega[k] * omega[k] * sine;
  }
  value = amplitude * v;
  rate = amplitude * d;
  curvature = amplitude * c;
}

double Multisine::integral(double tau) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    sum += sine_integral(amplitude, omega[k], phase[k], tau);
  }
  return sum;
}

Multisine make_multisine(const scenario::NoiseSpec& noise, std::uint64_t scenario_seed,
                         const std::string& pointer) {
  const Location where{{}, pointer, std::nullopt};
  if (noise.components < 1) {
    throw InputError("noise components must be at least 1, got " + std::to_string(noise.components),
                     where);
  }
  if (!(noise.rms >= 0.0)) throw InputError("noise rms must be >= 0", where);
  if (!(noise.bandwidth >= 0.0)) throw InputError("noise bandwidth must be >= 0 rad/s", where);

  Multisine out;
  const auto n = static_cast<std::size_t>(noise.components);
  out.amplitude = noise.rms * std::sqrt(2.0 / static_cast<double>(n));
  out.omega.reserve(n);
  out.phase.reserve(n);
  std::mt19937_64 generator(mix_seeds(scenario_seed, noise.seed));
  const double low = noise.center - 0.5 * noise.bandwidth;
  for (std::size_t k = 0; k < n; ++k) {
    out.omega.push_back(low + noise.bandwidth * unit_interval(generator()));
    out.phase.push_back(2.0 * std::numbers::pi * unit_interval(generator()));
  }
  return out;
}

}  // namespace hic::expr
