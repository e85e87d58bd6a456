#pragma once
/// @file
/// Affine hull of a point set,
///
///     aff{p_1, ..., p_n} = {o + U t | t ∈ R^k},
///
/// o a point (the centroid), U (dim × k) an orthonormal basis of the directions along which the
/// points spread by more than tolerance · extent, extent = max_j ‖p_j − o‖ (relative, so scale
/// invariant). k = dim for a full-dimensional set, 0 for coincident points.

#include <Eigen/Core>

namespace capkit {

/// Affine hull {origin + basis t | t ∈ R^k} of a set, basis dim × k with orthonormal columns.
struct AffineHull {
  Eigen::VectorXd origin;  ///< a point of the set (the centroid of its points or vertices)
  Eigen::MatrixXd basis;   ///< dim × k, orthonormal columns; the identity for a full-dimensional set
};

/// Affine hull of the columns of `points` (dim × n, n >= 1), by the principal directions of the
/// centred points; a direction is kept when max_j |u·(p_j − o)| > tolerance · extent.
/// @throws InvalidArgument on empty or non-finite points or a negative tolerance.
[[nodiscard]] AffineHull affine_hull(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                     double tolerance = 1e-9);

}  // namespace capkit
