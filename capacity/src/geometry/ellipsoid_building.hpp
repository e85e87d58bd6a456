#pragma once
// Private (not installed): what the ellipsoid metrics (metrics::robot and metrics::human) share to
// build an Ellipsoid: the image of the unit ball, written into an Ellipsoid's own storage.

#include "capkit/capacity/geometry/ellipsoid.hpp"

#include <Eigen/Core>

#include <string>

namespace capkit {

/// The metrics in capacity/src, whose parts are valid by construction: an Ellipsoid without the
/// public constructor's checks, and views of its storage to write in place (valid again when they
/// return).
struct EllipsoidAccess {
  template <int Dim>
  using VectorMap = Eigen::Map<Eigen::Matrix<double, Dim, 1>, Eigen::AlignedMax>;
  template <int Dim>
  using MatrixMap = Eigen::Map<Eigen::Matrix<double, Dim, Dim>, Eigen::AlignedMax>;
  using Vector = VectorMap<Eigen::Dynamic>;
  using Matrix = MatrixMap<Eigen::Dynamic>;
  /// An Ellipsoid of dimension dim whose numbers the caller writes (no allocation for dim <= 6).
  static Ellipsoid of_dim(Eigen::Index dim) { return Ellipsoid(dim); }
  /// Gives E the dimension dim, its numbers unspecified until written: its storage kept when it
  /// has that dimension already, no allocation for dim <= 6.
  static void set_dim(Ellipsoid& E, Eigen::Index dim) { E.set_dim(dim); }
  /// Views of E's c, R and r to write, of size Dim (= E.dim(), fixed) or of E.dim() (Dynamic).
  template <int Dim = Eigen::Dynamic>
  static VectorMap<Dim> center(Ellipsoid& E) {
    return VectorMap<Dim>(E.data(), E.dim_);
  }
  template <int Dim = Eigen::Dynamic>
  static MatrixMap<Dim> axes(Ellipsoid& E) {
    return MatrixMap<Dim>(E.data() + Ellipsoid::Layout::axes_offset(E.dim_), E.dim_, E.dim_);
  }
  template <int Dim = Eigen::Dynamic>
  static VectorMap<Dim> radii(Ellipsoid& E) {
    return VectorMap<Dim>(E.data() + Ellipsoid::Layout::radii_offset(E.dim_), E.dim_);
  }
};

}  // namespace capkit

namespace capkit::detail {

/// How image_of_unit_ball scales the columns of A: B = A diag(s) or B = A diag(s)⁻¹.
enum class ColumnScale { times, divided_by };

/// The ellipsoid {B u | ‖u‖ <= 1} of B = A diag(s) (A dim × k; s k finite entries, > 0 for
/// divided_by, or empty: B = A): with the SVD B = U Σ Vᵀ its axes are U (written to out's axes, dim
/// × dim, orthonormal columns) and its radii the singular values σ (written to out's radii, dim,
/// decreasing; zero where B has rank < dim, e.g. k < dim); out's centre is left unwritten (the
/// caller's, e.g. centre_at_origin). `out` is given dimension dim (EllipsoidAccess::set_dim: no
/// allocation for dim <= 6 or when it has dimension dim already).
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
                        ColumnScale scale, Ellipsoid& out);

/// Makes `out` the point {0} of its axes' dimension (centre 0, axes I, radii 0): what a metric
/// writing in place leaves under an exception thrown after it wrote (a valid Ellipsoid).
void reset_to_origin(Ellipsoid& out);

/// Completes `out`, whose axes (orthonormal by construction) and radii (>= 0, derived from
/// image_of_unit_ball's σ) were written in place, without the public constructor's checks of
/// those: its centre set to 0. The radii are still checked finite: an overflow is a SolverError
/// naming `where`, `out` then reset_to_origin.
void centre_at_origin(const std::string& where, Ellipsoid& out);

}  // namespace capkit::detail
