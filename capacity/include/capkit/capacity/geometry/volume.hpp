#pragma once
/// @file
/// Volume of a polytope: vol(P) = ∫_P dx, the dim-dimensional Lebesgue measure (units^dim; e.g.
/// N³ for a 3-D force polytope). A lower-dimensional P (flat polygon in 3-D, segment, point) has
/// volume 0 in R^dim. Computed by Qhull on the vertices (triangulated, 'Qt'), scale invariant.

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit {

/// vol(P); 0 when P is lower-dimensional; the length in 1-D.
/// @throws InvalidArgument for a placeholder P; SolverError when Qhull fails.
[[nodiscard]] double volume(const Polytope& P);

}  // namespace capkit
