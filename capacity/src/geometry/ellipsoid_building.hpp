#pragma once
// Private (not installed): what the ellipsoid metrics (metrics::robot and metrics::human) share to
// build an Ellipsoid: the image of the unit ball and the checked centred ellipsoid.

#include "capkit/capacity/geometry/ellipsoid.hpp"

#include <Eigen/Core>

#include <string>

namespace capkit {

struct EllipsoidAccess {
  static Ellipsoid make(Eigen::VectorXd center, Eigen::MatrixXd axes, Eigen::VectorXd radii) {
    return Ellipsoid(Ellipsoid::Unchecked{}, std::move(center), std::move(axes), std::move(radii));
  }
};

}  // namespace capkit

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

/// The ellipsoid centred at 0 with the axes image_of_unit_ball_axes_radii() returned (orthonormal
/// by construction) and radii >= 0 derived from its σ, without the public constructor's checks of
/// those; the radii are still checked finite (an overflow is a SolverError naming `where`).
[[nodiscard]] Ellipsoid centred_ellipsoid(const std::string& where, Eigen::MatrixXd axes,
                                          Eigen::VectorXd radii);

}  // namespace capkit::detail
