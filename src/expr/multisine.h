#pragma once
// The seeded multisine behind scenario::NoiseSpec: narrow-band noise that is smooth (exact
// derivatives and integral) and reproducible bit for bit on every platform from the two seeds.
//
//   n(tau) = sum_k A sin(omega_k tau + phi_k),   k = 1..components
//   omega_k uniform in [center - bandwidth/2, center + bandwidth/2] (rad/s)
//   phi_k   uniform in [0, 2 pi)
//   A = rms sqrt(2 / components), so that the mean square over a long window, sum A^2/2,
//   is rms^2 when the frequencies are distinct and non-zero (bandwidth > 0 makes them
//   distinct with probability 1).
//
// Random numbers: std::mt19937_64 (its output is fixed by the C++ standard) seeded with
// mix_seeds(scenario_seed, noise.seed); each draw maps the top 53 bits of one 64-bit output
// to [0, 1) exactly (u = (x >> 11) 2^-53), not std::uniform_real_distribution, whose results
// differ between standard libraries. Draw order: omega_1, phi_1, omega_2, phi_2, ...
#include <cstdint>
#include <vector>

#include "scenario/scenario.h"

namespace hic::expr {

// splitmix64 (Steele, Lea, Flood 2014), the finaliser that spreads nearby seeds apart.
std::uint64_t splitmix64(std::uint64_t x);

// The generator seed: splitmix64(splitmix64(scenario_seed) ^ noise_seed).
std::uint64_t mix_seeds(std::uint64_t scenario_seed, std::uint64_t noise_seed);

// [0, 1) from the top 53 bits of a 64-bit random word.
double unit_interval(std::uint64_t bits);

struct Multisine {
  double amplitude = 0.0;     // A, units of the signal
  std::vector<double> omega;  // rad/s, one per component
  std::vector<double> phase;  // rad, one per component

  double value(double tau) const;
  double d1(double tau) const;  // d/dtau, units per s
  double d2(double tau) const;  // units per s^2
  // value, d1 and d2 together: the sines are computed once, not three times.
  void evaluate(double tau, double& value, double& rate, double& curvature) const;
  // Integral of the value from 0 to tau, units s.
  double integral(double tau) const;
};

// Throws hic::InputError (pointer = `pointer`) for components < 1, rms < 0 or bandwidth < 0.
Multisine make_multisine(const scenario::NoiseSpec& noise, std::uint64_t scenario_seed,
                         const std::string& pointer = {});

// Integral of a sin(omega s + phi) for s from 0 to tau, written so that small omega does not
// cancel: (2a/omega) sin(omega tau/2 + phi) sin(omega tau/2), which tends to a tau sin(phi).
double sine_integral(double a, double omega, double phi, double tau);

}  // namespace hic::expr
