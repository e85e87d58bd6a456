#pragma once
/// @file
/// Ellipsoid: the set
///
///     E = {c + R diag(r) u | u ∈ R^dim, ‖u‖ <= 1}
///       = {x | Σ_i (R_iᵀ (x − c))² / r_i² <= 1, R_iᵀ (x − c) = 0 where r_i = 0},
///
/// centre c (dim), axes R (dim × dim, orthonormal columns: R_i is the i-th principal axis) and radii
/// r (dim, r_i >= 0). Zero radii are allowed: the ellipsoid is then degenerate (flat), contained in
/// the affine subspace c + span{R_i | r_i > 0}; all radii zero gives the point {c}.
/// This is pycapacity's (radii, rotation) convention. Units are those of the space (SI).
///
/// Value type: copyable, invariants checked on construction, no mutators; its value changes only as
/// a whole (assignment, or a metric's overload that writes a new ellipsoid into its storage, e.g.
/// metrics::robot::velocity_ellipsoid(J, dq_max, out)).

#include <Eigen/Core>

#include <utility>

namespace capkit {

class Ellipsoid {
 public:
  /// @param center c (dim >= 1)
  /// @param axes   R (dim × dim), columns orthonormal within 1e-8 (RᵀR = I); a reflection is
  ///               accepted (det R = −1)
  /// @param radii  r (dim), finite, >= 0
  /// Taken by value: a caller's temporaries are moved in, not copied.
  /// @throws InvalidArgument naming the offending argument.
  Ellipsoid(Eigen::VectorXd center, Eigen::MatrixXd axes, Eigen::VectorXd radii);

  /// E = {c + S^{1/2} u | ‖u‖ <= 1} for a symmetric positive semi-definite shape matrix S
  /// (dim × dim; e.g. J Jᵀ for a velocity ellipsoid): radii = sqrt(eigenvalues) in decreasing
  /// order, axes = eigenvectors. Eigenvalues down to −1e-12·max|λ| are clamped to 0.
  /// @throws InvalidArgument if S is not square, not symmetric (relative 1e-9), not finite, or
  ///         has a clearly negative eigenvalue.
  [[nodiscard]] static Ellipsoid from_shape_matrix(const Eigen::Ref<const Eigen::VectorXd>& center,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& S);

  [[nodiscard]] Eigen::Index dim() const { return center_.size(); }
  [[nodiscard]] const Eigen::VectorXd& center() const { return center_; }
  /// dim × dim, orthonormal columns (the principal axes).
  [[nodiscard]] const Eigen::MatrixXd& axes() const { return axes_; }
  /// dim, >= 0 (the semi-axis lengths along the columns of axes()).
  [[nodiscard]] const Eigen::VectorXd& radii() const { return radii_; }
  /// The shape matrix S = R diag(r²) Rᵀ.
  [[nodiscard]] Eigen::MatrixXd shape_matrix() const;

 private:
  friend struct EllipsoidAccess;  // the metrics in capacity/src, whose parts are valid by construction
                                  // (ellipsoid_building.hpp)
  struct Unchecked {};
  Ellipsoid(Unchecked, Eigen::VectorXd center, Eigen::MatrixXd axes, Eigen::VectorXd radii)
      : center_(std::move(center)), axes_(std::move(axes)), radii_(std::move(radii)) {}

  Eigen::VectorXd center_;
  Eigen::MatrixXd axes_;
  Eigen::VectorXd radii_;
};

/// h_E(c) = cᵀ center + ‖diag(r) Rᵀ c‖ (closed form).
/// @throws InvalidArgument when c has the wrong size or non-finite entries.
[[nodiscard]] double support(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c);

/// The point of E attaining support(E, c): center + R diag(r) u*, u* = diag(r) Rᵀ c / ‖diag(r) Rᵀ c‖
/// (the centre when that norm is 0).
[[nodiscard]] Eigen::VectorXd support_point(const Ellipsoid& E,
                                            const Eigen::Ref<const Eigen::VectorXd>& c);

/// Whether x ∈ E up to a relative tolerance: Σ_{r_i > 0} (R_iᵀ(x − c)/r_i)² <= (1 + tolerance)²
/// and |R_iᵀ(x − c)| <= tolerance · max_j r_j for the zero radii.
[[nodiscard]] bool contains(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& x,
                            double tolerance = 1e-9);

/// Deterministic points on the boundary of E (dim × count), images c + R diag(r) u of unit vectors
/// u: 1-D the two ends (count must be 2); 2-D equally spaced angles; 3-D a Fibonacci lattice;
/// higher dimensions normalised Gaussian vectors from a fixed-seed generator.
/// @throws InvalidArgument when count < 1 (or != 2 in 1-D).
[[nodiscard]] Eigen::MatrixXd boundary_points(const Ellipsoid& E, Eigen::Index count);

}  // namespace capkit
