#pragma once
/// @file
/// Minkowski sum of two polytopes of R^dim,
///
///     P ⊕ Q = {p + q | p ∈ P, q ∈ Q} = conv{v_i + w_j},
///
/// the hull of vertex sums (Qhull). Its support function is h_{P⊕Q}(c) = h_P(c) + h_Q(c).
///
/// Full-dimensional 3-D operands: no hull computation. Every facet of P ⊕ Q has an outer normal n
/// that is a facet normal of P or of Q, or the cross product of an edge of P and an edge of Q whose
/// normal-cone arcs cross (the overlay of their Gauss maps); the facet is face_P(n) ⊕ face_Q(n), its
/// offset h_P(n) + h_Q(n), and the vertices are the sums lying on three facets of independent
/// normals. Cost O((m_P + m_Q + e_P e_Q) (n_P + n_Q)) (m facets, e edges). The result is certified
/// (Euler's formula V − E + F = 2, every vertex inside every facet), else the general case runs.
/// General case: the hull of all pairwise vertex sums, in blocks so that at most ~10⁵ candidate
/// points are alive at once. Cost: O(n_P · n_Q) candidate points (n the vertex counts).

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit {

/// P ⊕ Q. Lower-dimensional operands and results are handled (see polytope.hpp).
/// @throws InvalidArgument when the dimensions differ or an operand is a placeholder; SolverError
///         when Qhull fails.
[[nodiscard]] Polytope minkowski_sum(const Polytope& P, const Polytope& Q,
                                     const HullOptions& options = {});

}  // namespace capkit
