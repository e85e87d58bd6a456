#pragma once
// Private helper of the ellipsoid metrics (metrics::robot and metrics::human), not installed.

#include <Eigen/Core>

namespace capkit::detail {

/// The ellipsoid {A u | ‖u‖ <= 1} of an A (dim × k): with the SVD A = U Σ Vᵀ its axes are U
/// (returned, dim × dim, orthonormal columns) and its radii the singular values σ (written to
/// `radii`, dim, decreasing; zero where A has rank < dim, e.g. k < dim).
/// dim = 1: U = [1], σ = ‖A‖. dim = 2, 3 (and k <= 128), in fixed-size storage without allocation
/// but the results': one-sided Jacobi rotations of A's rows (Hestenes 1958) started from the
/// closed-form eigenvectors of A Aᵀ, with the accuracy of a Jacobi SVD (Demmel & Veselić 1992) — a
/// rank-deficient A gives σ_min / σ_max ~ 1e-16, where the eigenvalues of A Aᵀ alone give ~1e-8,
/// too large to tell a singular force ellipsoid. Otherwise: Eigen's JacobiSVD.
[[nodiscard]] Eigen::MatrixXd image_of_unit_ball_axes_radii(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                            Eigen::VectorXd& radii);

}  // namespace capkit::detail
