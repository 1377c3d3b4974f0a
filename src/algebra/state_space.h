#pragma once
// SISO state-space realisations of proper rational functions and their discretisation, for
// filters such as Zrem in the outer loops (eqs. 17, 23) run by a sampled controller.
#include <optional>

#include <Eigen/Dense>

#include "algebra/rational.h"

namespace hic {

// x' = A x + B u, y = C x + D u (continuous), or x[k+1] = A x[k] + B u[k] (discrete).
struct StateSpace {
  Eigen::MatrixXd A;  // (n x n)
  Eigen::MatrixXd B;  // (n x 1)
  Eigen::MatrixXd C;  // (1 x n)
  Eigen::MatrixXd D;  // (1 x 1)
  int order() const { return static_cast<int>(A.rows()); }
};

// Controllable canonical form of the reduced function: with den = s^n + a_{n-1} s^{n-1} + ...
// + a_0 and num = D den + c_{n-1} s^{n-1} + ... + c_0, A has ones on the superdiagonal and
// last row -a, B = e_n, C = c. n = 0 for a constant. Throws InputError when improper.
StateSpace to_state_space(const Rational& proper);

// Exact zero-order hold: [[Ad Bd]; [0 1]] = expm([[A B]; [0 0]] T). T in s, > 0.
StateSpace discretize_zoh(const StateSpace& continuous, double T);

// Bilinear (Tustin) map s = k (z - 1)/(z + 1) with k = 2/T, or k = w/tan(w T/2) with a
// prewarp frequency w (rad/s, 0 < w < pi/T) where the discrete response matches exactly.
StateSpace discretize_tustin(const StateSpace& continuous, double T,
                             std::optional<double> prewarp_rad_s = std::nullopt);

// C (sI - A)^-1 B + D: the transfer function of a continuous realisation at s (or of a
// discrete one at z).
std::complex<double> frequency_response(const StateSpace& system, std::complex<double> s);

}  // namespace hic
