#include "analysis/kalman_decomposition.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace hic::analysis {
namespace {

// Osborne balancing by powers of 2 (exact in floating point): d such that diag(d)^-1 Phi
// diag(d) has rows and columns of comparable norm.
Eigen::VectorXd balancing(const Eigen::MatrixXd& Phi) {
  const int n = static_cast<int>(Phi.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  Eigen::MatrixXd A = Phi;
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      double c = A.col(i).lpNorm<1>() - std::abs(A(i, i));  // off-diagonal 1-norms
      double r = A.row(i).lpNorm<1>() - std::abs(A(i, i));
      if (!(c > 0.0) || !(r > 0.0)) continue;
      const double sum = c + r;
      double f = 1.0;
      while (c < r / 2.0) c *= 2.0, r /= 2.0, f *= 2.0;
      while (c >= r * 2.0) c /= 2.0, r *= 2.0, f /= 2.0;
      if (c + r >= 0.95 * sum) continue;  // LAPACK's criterion (dgebal)
      A.col(i) *= f;
      A.row(i) /= f;
      d(i) *= f;
      changed = true;
    }
    if (!changed) break;
  }
  return d;
}

Eigen::MatrixXd unit_columns(Eigen::MatrixXd m) {
  for (int j = 0; j < m.cols(); ++j) {
    const double norm = m.col(j).norm();
    if (norm > 0.0) m.col(j) /= norm;
  }
  return m;
}

// Orthonormal basis of span{B, A B, A^2 B, ...}.
Eigen::MatrixXd krylov_basis(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd Q(n, 0);
  Eigen::MatrixXd block = B;
  while (Q.cols() < n && block.cols() > 0) {
    Eigen::MatrixXd R = block - Q * (Q.transpose() * block);
    R -= Q * (Q.transpose() * R);  // twice is enough (Kahan–Parlett)
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeThinU);
    int k = 0;
    while (k < svd.singularValues().size() && svd.singularValues()(k) > tol) ++k;
    k = std::min(k, n - static_cast<int>(Q.cols()));
    if (k == 0) break;
    const Eigen::MatrixXd fresh = svd.matrixU().leftCols(k);
    Eigen::MatrixXd grown(n, Q.cols() + k);
    grown << Q, fresh;
    Q = std::move(grown);
    block = A * fresh;
  }
  return Q;
}

// An orthogonal matrix whose first columns span the columns of Q (orthonormal).
Eigen::MatrixXd completed(const Eigen::MatrixXd& Q) {
  const int n = static_cast<int>(Q.rows());
  if (Q.cols() == 0) return Eigen::MatrixXd::Identity(n, n);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

}  // namespace

KalmanModes kalman_decomposition(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma,
                                 const Eigen::MatrixXd& C) {
  const int n = static_cast<int>(Phi.rows());
  const Eigen::VectorXd d = balancing(Phi);
  const Eigen::MatrixXd A = d.cwiseInverse().asDiagonal() * Phi * d.asDiagonal();
  const Eigen::MatrixXd B = unit_columns(d.cwiseInverse().asDiagonal() * Gamma);
  const Eigen::MatrixXd Ct = unit_columns((C * d.asDiagonal()).transpose());
  const double tol = kRankTolerance * std::max(1.0, A.norm());

  KalmanModes out;
  const Eigen::MatrixXd Qc = krylov_basis(A, B, tol);
  const int nc = static_cast<int>(Qc.cols());
  const Eigen::MatrixXd Tc = completed(Qc);
  const Eigen::MatrixXd Ac = Tc.transpose() * A * Tc;
  out.uncontrollable = Ac.bottomRightCorner(n - nc, n - nc);
  const Eigen::MatrixXd Acc = Ac.topLeftCorner(nc, nc);
  const Eigen::MatrixXd Cc = (Ct.transpose() * Tc.leftCols(nc)).transpose();  // (nc x p)

  const Eigen::MatrixXd Qo = krylov_basis(Acc.transpose(), unit_columns(Cc), tol);
  const int no = static_cast<int>(Qo.cols());
  const Eigen::MatrixXd To = completed(Qo);
  const Eigen::MatrixXd Ao = To.transpose() * Acc * To;
  out.minimal = Ao.topLeftCorner(no, no);
  out.unobservable = Ao.bottomRightCorner(nc - no, nc - no);
  out.minimal_order = no;
  return out;
}

std::vector<std::complex<double>> eigenvalues_of(const Eigen::MatrixXd& m) {
  if (m.rows() == 0) return {};
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
  std::vector<std::complex<double>> z(solver.eigenvalues().data(),
                                      solver.eigenvalues().data() + m.rows());
  std::sort(z.begin(), z.end(),
            [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  return z;
}

bool semisimple_at(const Eigen::MatrixXd& m, std::complex<double> lambda, double cluster) {
  int multiplicity = 0;
  std::complex<double> centre = 0.0;
  for (const auto& z : eigenvalues_of(m)) {
    if (std::abs(z - lambda) <= cluster) {
      ++multiplicity;
      centre += z;
    }
  }
  if (multiplicity <= 1) return true;
  centre /= static_cast<double>(multiplicity);
  const int n = static_cast<int>(m.rows());
  const Eigen::MatrixXcd shifted =
      m.cast<std::complex<double>>() - centre * Eigen::MatrixXcd::Identity(n, n);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(shifted);
  const double tol = 1e3 * cluster * std::max(1.0, m.norm());
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()(i) > tol;
  return rank == n - multiplicity;
}

}  // namespace hic::analysis
