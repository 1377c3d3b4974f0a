#pragma once
// Kalman decomposition of a discrete system xi_{k+1} = Phi xi_k + Gamma w_k, y_k = C xi_k:
// the modes that the inputs reach and the outputs see (the minimal realisation) apart from the
// hidden ones (uncontrollable, or controllable but unobservable). Orthogonal staircase: the
// controllable subspace is the Krylov space of (Phi, Gamma), built one block at a time and
// re-orthogonalised by SVD; it is Phi-invariant, so in the basis [Qc, Qc_perp] Phi is block
// upper triangular and the (2,2) block holds the uncontrollable modes. The unobservable
// subspace of the controllable part is found the same way from (Phi_c^T, C_c^T).
//
// Rank decisions: Phi is first balanced (diagonal similarity, which leaves the decomposition
// unchanged) and the columns of Gamma and rows of C are scaled to unit norm, so that states
// and signals in different units (m, m/s, N) compare; a direction counts when its singular
// value exceeds kRankTolerance times max(1, ||Phi||). A hidden mode in exact arithmetic (two
// states that integrate the same velocity) couples at round-off, ~1e-15; 1e-8 leaves seven
// orders of margin and calls "hidden" only a coupling that moves a unit-circle mode by less
// than 1e-8 per sample of unit input.
#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace hic::analysis {

inline constexpr double kRankTolerance = 1e-8;

struct KalmanModes {
  int minimal_order = 0;
  Eigen::MatrixXd minimal;       // Phi on the controllable, observable subspace
  Eigen::MatrixXd uncontrollable;  // Phi on the quotient by the controllable subspace
  Eigen::MatrixXd unobservable;    // Phi on the controllable, unobservable subspace
};

KalmanModes kalman_decomposition(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma,
                                 const Eigen::MatrixXd& C);

std::vector<std::complex<double>> eigenvalues_of(const Eigen::MatrixXd& m);

// True when every eigenvalue of `m` within `cluster` of `lambda` has a full set of
// eigenvectors (no Jordan block of size > 1 at lambda): then the mode neither grows nor
// decays, where a Jordan chain would grow like k.
bool semisimple_at(const Eigen::MatrixXd& m, std::complex<double> lambda, double cluster);

}  // namespace hic::analysis
