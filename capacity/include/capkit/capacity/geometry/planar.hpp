#pragma once
/// @file
/// Sets in the plane ℝ², for 2-D sets and for pictures of 3-D ones:
///
///     convex_hull_2d(P)           the vertices of conv{p_1, …, p_n}, the columns of P (2 × n);
///     projected_ellipse(S, a, b)  the ellipse {(aᵀx, bᵀx) | x ∈ E}, the image of the ellipsoid
///                                 E = {c + S^{1/2} u | ‖u‖ <= 1} (c = 0) of shape matrix S
///                                 (3 × 3, symmetric positive semi-definite) under x ↦ (aᵀx, bᵀx):
///                                 the ellipse of shape matrix T = [aᵀ; bᵀ] S [a b] (2 × 2). With a
///                                 and b orthonormal it is E's shadow on their plane (a view).
///
/// Units are those of the points (or of S's square roots).

#include <Eigen/Core>

namespace capkit {

/// The vertices of conv{columns of `points`} (2 × n), counter-clockwise from the lowest-x (then
/// lowest-y) point, collinear and repeated points dropped (Andrew's monotone chain, A. M. Andrew,
/// "Another efficient algorithm for convex hulls in two dimensions", Inf. Process. Lett. 9, 1979).
/// Fewer than 3 points are returned as given, sorted by x then y (0, 1 or 2 columns: the hull is
/// empty, a point or a segment).
/// @throws InvalidArgument naming 'points' when an entry is not finite.
[[nodiscard]] Eigen::Matrix2Xd convex_hull_2d(const Eigen::Ref<const Eigen::Matrix2Xd>& points);

/// An ellipse in the plane, centred at the origin: {major_radius · s · major_axis + minor_radius ·
/// t · minor_axis | s² + t² <= 1}, minor_axis = major_axis turned by +90°.
struct Ellipse2d {
  Eigen::Vector2d major_axis = Eigen::Vector2d::UnitX();  ///< unit
  double major_radius = 0;  ///< >= minor_radius >= 0
  double minor_radius = 0;
};

/// The image of the ellipsoid {S^{1/2} u | ‖u‖ <= 1} under x ↦ (aᵀx, bᵀx) (see the file comment):
/// the eigen-decomposition of T = [aᵀ; bᵀ] S [a b], its radii the square roots of T's eigenvalues
/// (negative rounding noise taken as 0), the major axis T's eigenvector of the larger one (sign as
/// the eigensolver returns it).
/// @throws InvalidArgument naming 'S', 'a' or 'b' when an entry is not finite.
[[nodiscard]] Ellipse2d projected_ellipse(const Eigen::Matrix3d& S, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b);

}  // namespace capkit
