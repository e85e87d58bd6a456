#pragma once
/// @file
/// An independent check of a claimed polytope against the original constraint set it claims to
/// describe, by Ipopt (an interior-point NLP solver, an algorithm unrelated to ICHM's simplex):
///
///     X = { x = P z  |  A z = B y + b,  G_in y ≤ h_in,  G_eq y = h_eq,  y_min ≤ y ≤ y_max }
///
/// (the general form of ichm.hpp, which covers every capacity set of capkit). For each direction
/// c (unit) the support h_X(c) = max cᵀx is solved by Ipopt over (z, y) and compared with the
/// polytope's support h_P(c) = max over its vertices:
///
///   inner gap        h_X(c) − h_P(c)   (> 0: the polytope misses part of X in direction c)
///   outer violation  h_P(c) − h_X(c)   (> 0: the polytope sticks out of X in direction c)
///
/// An inner approximation (ICHM's polytope) has outer violations ≤ Ipopt's accuracy and inner gaps
/// ≤ its tolerance along its facet normals; an outer approximation the reverse; an exact polytope
/// both ≈ 0. Directions: `random_directions` uniformly distributed unit vectors from a fixed seed,
/// then the polytope's facet normals (at most `max_facet_normals`, evenly spread over its H rows).

#include <Eigen/Core>

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit {

struct SupportCheckOptions {
  int random_directions = 200;   ///< seeded uniform unit directions
  unsigned seed = 1;             ///< seed of the random directions (results are reproducible)
  int max_facet_normals = 200;   ///< facet normals of the polytope checked in addition (0: none)
  double ipopt_tolerance = 1e-10;  ///< Ipopt's relative convergence tolerance ("tol")
  int ipopt_max_iterations = 3000;
};

struct SupportCheckReport {
  int directions = 0;              ///< directions checked (Ipopt solves that succeeded)
  int ipopt_failures = 0;          ///< directions where Ipopt did not converge (not counted above)
  double max_inner_gap = 0;        ///< max over c of h_X(c) − h_P(c) (may be negative)
  double max_outer_violation = 0;  ///< max over c of h_P(c) − h_X(c) (may be negative)
  Eigen::VectorXd worst_inner_direction;  ///< the c of max_inner_gap
  Eigen::VectorXd worst_outer_direction;  ///< the c of max_outer_violation
  /// Max over the facet normals checked of h_X(n) − d (the facet gap ICHM's tolerance bounds).
  double max_facet_gap = 0;
};

/// Compares `polytope` with the constraint set `constraints` (see the file comment) by Ipopt.
/// Ipopt prints nothing (print_level 0, sb yes).
/// @throws InvalidArgument as ichm() does on a malformed constraint set, or when the polytope's
///         dimension differs from the set's; SolverError when Ipopt cannot be set up.
[[nodiscard]] SupportCheckReport check_support(const IchmProblem& constraints,
                                               const Polytope& polytope,
                                               const SupportCheckOptions& options = {});

/// h_X(c) = max cᵀx over the constraint set by Ipopt, or NaN when Ipopt did not converge.
[[nodiscard]] double ipopt_support(const IchmProblem& constraints,
                                   const Eigen::Ref<const Eigen::VectorXd>& c,
                                   const SupportCheckOptions& options = {});

}  // namespace capkit
