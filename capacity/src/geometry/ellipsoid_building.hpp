#pragma once
// Private (not installed): what the ellipsoid metrics (metrics::robot and metrics::human) share to
// build an Ellipsoid: the image of the unit ball, written into an Ellipsoid's own storage.

#include "capkit/capacity/geometry/ellipsoid.hpp"

#include <Eigen/Core>

#include <string>

namespace capkit {

/// The metrics in capacity/src, whose parts are valid by construction: an Ellipsoid without the
/// public constructor's checks, and its arrays to write in place (valid again when they return).
struct EllipsoidAccess {
  static Ellipsoid make(Eigen::VectorXd center, Eigen::MatrixXd axes, Eigen::VectorXd radii) {
    return Ellipsoid(Ellipsoid::Unchecked{}, std::move(center), std::move(axes), std::move(radii));
  }
  static Eigen::VectorXd& center(Ellipsoid& E) { return E.center_; }
  static Eigen::MatrixXd& axes(Ellipsoid& E) { return E.axes_; }
  static Eigen::VectorXd& radii(Ellipsoid& E) { return E.radii_; }
};

}  // namespace capkit

namespace capkit::detail {

/// How image_of_unit_ball scales the columns of A: B = A diag(s) or B = A diag(s)⁻¹.
enum class ColumnScale { times, divided_by };

/// The ellipsoid {B u | ‖u‖ <= 1} of B = A diag(s) (A dim × k; s k finite entries, > 0 for
/// divided_by, or empty: B = A): with the SVD B = U Σ Vᵀ its axes are U (written to `axes`, dim ×
/// dim, orthonormal columns) and its radii the singular values σ (written to `radii`, dim,
/// decreasing; zero where B has rank < dim, e.g. k < dim). `axes` and `radii` keep their storage
/// when their sizes are already these (no allocation).
/// dim = 1: U = [1], σ = ‖B‖. dim = 2, 3 (and k <= 128), in fixed-size storage, B never formed on
/// the heap: one-sided Jacobi rotations of B's rows (Hestenes 1958) started from the closed-form
/// eigenvectors of B Bᵀ (computeDirect), to the tolerance 16 ε of orthogonality of the rows — every
/// σ_i within a relative 3.6e-15 of the singular value of W = Gᵀ B (whose rounding is ~ε σ_max): each
/// radius to ~ε σ_max, the accuracy of a Jacobi SVD (Demmel & Veselić 1992): a rank-deficient B gives
/// σ_min / σ_max ~ 1e-16, where the eigenvalues of B Bᵀ alone give ~1e-8, too large to tell a
/// singular force ellipsoid. The rotations are a repair:
/// where computeDirect's eigenvectors already make the rows orthogonal (a B far from singular and
/// without nearly repeated σ) none is made. Otherwise: Eigen's JacobiSVD of B.
/// @returns whether every entry of B is finite (when not, the radii are not finite either, or NaN:
///          the caller tells a non-finite A from an overflow).
bool image_of_unit_ball(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& s,
                        ColumnScale scale, Eigen::MatrixXd& axes, Eigen::VectorXd& radii);

/// Makes `out` the point {0} of its axes' dimension (centre 0, axes I, radii 0): what a metric
/// writing in place leaves under an exception thrown after it wrote (a valid Ellipsoid).
void reset_to_origin(Ellipsoid& out);

/// Completes `out`, whose axes (orthonormal by construction) and radii (>= 0, derived from
/// image_of_unit_ball's σ) were written in place, without the public constructor's checks of
/// those: its centre set to 0. The radii are still checked finite: an overflow is a SolverError
/// naming `where`, `out` then reset_to_origin.
void centre_at_origin(const std::string& where, Ellipsoid& out);

}  // namespace capkit::detail
