#pragma once
/// @file
/// Distances between convex polytopes — capkit's validation tool.
///
///     dist(x, P)  = min_{y ∈ P} ‖x − y‖,
///     d_H(P, Q)   = max( max_{p ∈ P} dist(p, Q), max_{q ∈ Q} dist(q, P) ).
///
/// dist(·, Q) is convex, so its maximum over P is attained at a vertex of P: d_H is exact as the
/// max over the vertices of each polytope of the distance to the other. dist(x, P) is computed
/// exactly (up to roundoff) as the minimum-norm point of conv{v_j − x}, by Wolfe's algorithm
/// (P. Wolfe, "Finding the nearest point in a polytope", Math. Programming 11, 1976), after a
/// quick H-form containment test (0 inside). Euclidean norm, units of the space.
///
/// Between finite point sets X = {x_i} and Y = {y_j} (no hull):
///
///     d_H(X, Y)   = max( max_i min_j ‖x_i − y_j‖, max_j min_i ‖y_j − x_i‖ ).

#include "capkit/capacity/geometry/polytope.hpp"

#include <Eigen/Core>

namespace capkit {

/// The point of P nearest to x (exact: Wolfe's minimum-norm-point algorithm on the vertices).
/// @throws InvalidArgument when x has the wrong size or non-finite entries, or P is a
///         placeholder; SolverError if Wolfe's algorithm does not converge (degenerate cycling).
[[nodiscard]] Eigen::VectorXd closest_point(const Polytope& P,
                                            const Eigen::Ref<const Eigen::VectorXd>& x);

/// dist(x, P) = ‖x − closest_point(P, x)‖; 0 when x ∈ P.
[[nodiscard]] double distance(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x);

/// d_H(P, Q), exact for convex polytopes (max over vertices, see the file comment).
/// @throws InvalidArgument when the dimensions differ or an operand is a placeholder.
[[nodiscard]] double hausdorff_distance(const Polytope& P, const Polytope& Q);

/// d_H(X, Y) of the point sets whose points are the columns of X (dim × n) and Y (dim × m), by
/// all n·m distances; 0 when the sets are equal (in any order, with repeats).
/// @throws InvalidArgument naming 'X' or 'Y' when it has no column or a non-finite entry, or when
///         Y's dimension differs from X's.
[[nodiscard]] double point_set_hausdorff_distance(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& Y);

}  // namespace capkit
