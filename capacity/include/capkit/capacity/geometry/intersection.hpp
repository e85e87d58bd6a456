#pragma once
/// @file
/// Intersection of two polytopes of R^dim,
///
///     P ∩ Q = {x | H_P x <= d_P, H_Q x <= d_Q},
///
/// the stacked half-spaces converted by Polytope::from_halfspaces (Chebyshev LP, polar hull with
/// Qhull). An empty intersection throws capkit::EmptySet (a Polytope is never empty). Touching
/// polytopes give a lower-dimensional result (a shared face, edge or vertex).

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit {

/// P ∩ Q.
/// @throws InvalidArgument when the dimensions differ or an operand is a placeholder; EmptySet
///         when P ∩ Q = ∅; SolverError when the LP or Qhull fails.
[[nodiscard]] Polytope intersection(const Polytope& P, const Polytope& Q,
                                    const HullOptions& options = {});

}  // namespace capkit
