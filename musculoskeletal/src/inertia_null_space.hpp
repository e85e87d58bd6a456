#pragma once
// Private (not installed): M's numerical null space, the one rule of moving_coordinates() and of
// the mass-matrix check of validation.cpp.

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace capkit::musculoskeletal::detail {

/// The eigen-decomposition of M's symmetric part (eigenvalues ascending) and its null directions:
/// the first `null` eigenvectors, those whose eigenvalues are <= 1e-10 λ_max.
struct InertiaNullSpace {
  explicit InertiaNullSpace(const Eigen::MatrixXd& M) : eig(0.5 * (M + M.transpose())) {
    const Eigen::VectorXd& lambda = eig.eigenvalues();
    const Eigen::Index n = lambda.size();
    largest = n ? std::max(lambda(n - 1), 0.0) : 0.0;
    while (null < n && lambda(null) <= 1e-10 * largest) ++null;
  }

  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
  double largest = 0;     ///< max(λ_max, 0)
  Eigen::Index null = 0;  ///< how many eigenvalues are null
};

}  // namespace capkit::musculoskeletal::detail
