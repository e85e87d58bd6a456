#pragma once
/// @file
/// Chebyshev ball: the largest ball inside a polyhedron,
///
///     max r  subject to  H_i c + ‖H_i‖ r <= d_i  (i = 1..m),  r >= 0,
///
/// an LP solved by CLP (ClpSolver). The ball B(c, r) = {x | ‖x − c‖ <= r} ⊂ {x | H x <= d}.
/// For a lower-dimensional set (e.g. one with a ± pair of rows) the radius is 0 and the centre is a
/// point of the set. The LP is solved on data scaled by max|d| (scale invariant); when the optimum
/// is a vertex of the LP (dim + 1 independent rows H_i c + ‖H_i‖ r = d_i active there), the ball is
/// then solved exactly from those rows, so exact data give an exact centre (the box
/// −0.5 <= x_i <= 1.5 gives c = 0.5 to the last bit, not CLP's 0.5 ± 1e-12).

#include "capkit/capacity/geometry/polytope.hpp"

#include <Eigen/Core>

namespace capkit {

/// A ball {x | ‖x − center‖ <= radius}.
struct ChebyshevBall {
  Eigen::VectorXd center;
  double radius = 0;
};

/// Largest ball inside {x | H x <= d} (H m × dim, rows need not be normalised; zero rows with
/// d >= 0 are ignored).
/// @throws InvalidArgument on bad shapes or non-finite entries; EmptySet when the set is empty;
///         UnboundedSet when balls of any radius fit; SolverError when the LP fails.
[[nodiscard]] ChebyshevBall chebyshev_ball(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                           const Eigen::Ref<const Eigen::VectorXd>& d);

/// Largest ball inside P (radius 0 for a lower-dimensional P, the centre then a point of P).
[[nodiscard]] ChebyshevBall chebyshev_ball(const Polytope& P);

}  // namespace capkit
