#pragma once
// Private (not installed): what the sources that build polytopes share — building a Polytope from
// consistent parts, scaling, affine frames, facets and the hull and half-space builders.

#include "capkit/capacity/geometry/chebyshev_ball.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace capkit {
namespace detail {
Eigen::VectorXi boundary_of(const Eigen::Ref<const Eigen::MatrixXd>& V);  // (documented below)
}  // namespace detail

/// Builds Polytope values from already-consistent parts (the hull builders use it).
struct PolytopeAccess {
  static Polytope make(Eigen::MatrixXd V, Eigen::MatrixXd H, Eigen::VectorXd d, Eigen::MatrixXi faces,
                       Eigen::VectorXi boundary, AffineHull hull) {
    return Polytope(std::move(V), std::move(H), std::move(d), std::move(faces), std::move(boundary),
                    std::move(hull));
  }
  /// Rewrites P in place as the full-dimensional polytope that write(V, H, d, faces) puts into P's
  /// own matrices (which keep their storage when resized to their sizes: no allocation when the
  /// sizes repeat), then sets its affine hull and boundary as detail::full_dimensional_polytope does.
  template <class Write>
  static void rewrite_full_dimensional(Polytope& P, Write&& write) {
    write(P.vertices_, P.H_, P.d_, P.faces_);
    const Eigen::Index dim = P.vertices_.rows();
    P.affine_hull_.origin.resize(dim);
    P.affine_hull_.origin.noalias() = P.vertices_.rowwise().mean();
    P.affine_hull_.basis.setIdentity(dim, dim);
    if (dim == 3)
      P.boundary_.resize(0);
    else
      P.boundary_ = detail::boundary_of(P.vertices_);
  }
};

namespace detail {

/// The power of two 2^k by which numbers as large as `largest` (a max |entry|) are divided before
/// a computation whose squares and products would under- or overflow: 1 inside [2^-100, 2^100]
/// (so ordinary inputs are computed as given, bit for bit), else the nearest 2^k (division by it is
/// exact). 1 for 0 and non-finite values (those are refused elsewhere).
double unit_power_of_two(double largest);

/// P with every point multiplied by s > 0 (vertices, offsets, the affine hull's origin; normals,
/// faces and the boundary order unchanged).
Polytope scaled(const Polytope& P, double s);

/// max_j ‖p_j − p̄‖ (‖p̄‖ if all points coincide, 1 if they are all 0).
double extent_of(const Eigen::Ref<const Eigen::MatrixXd>& points);

/// An affine frame x = origin + scale · basis t, with complement the orthonormal normals of the
/// subspace (dim × (dim − k)).
struct AffineFrame {
  Eigen::VectorXd origin;
  Eigen::MatrixXd basis;
  Eigen::MatrixXd complement;
  double scale = 1;
};

/// The affine frame of the columns of `points`: origin = centroid, scale = max distance to it (1
/// if 0), basis = the principal directions along which the points spread by more than
/// tolerance · scale, complement = the others.
AffineFrame frame_of(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance);

/// Affine hull of the columns of `points`: a direction is kept when the points spread along it by
/// more than tolerance · extent_of(points). origin = centroid.
AffineHull affine_hull_of(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance);

/// Triangles (fan) of the convex polygon formed by the columns `ids` of V lying on a plane with
/// the given normal (3-D), counter-clockwise seen from the side the normal points to.
void triangulate_facet(const Eigen::Ref<const Eigen::MatrixXd>& V, const Eigen::Vector3d& normal,
                       const std::vector<int>& ids, std::vector<Eigen::Vector3i>& triangles);
/// The same, sorting in `by_angle` (reused across calls: no allocation once large enough).
void triangulate_facet(const Eigen::Ref<const Eigen::MatrixXd>& V, const Eigen::Vector3d& normal,
                       const std::vector<int>& ids, std::vector<Eigen::Vector3i>& triangles,
                       std::vector<std::pair<double, int>>& by_angle);

/// Indices of the 2-D points (columns of V, in convex position) in counter-clockwise order.
Eigen::VectorXi counter_clockwise_order(const Eigen::Ref<const Eigen::MatrixXd>& V);

/// 2-D: the counter-clockwise vertex order; 1-D: [argmin, argmax]; otherwise empty (the boundary()
/// of a Polytope with vertices V).
Eigen::VectorXi boundary_of(const Eigen::Ref<const Eigen::MatrixXd>& V);

/// Polytope::from_vertices_and_halfspaces for a set that its algorithm has derived exactly and
/// proven full-dimensional (V dim × n, unit rows H, d, and in 3-D its faces): without the factory's
/// checks and without re-deriving the affine hull (origin the vertex centroid, basis the identity).
Polytope full_dimensional_polytope(Eigen::MatrixXd V, Eigen::MatrixXd H, Eigen::VectorXd d,
                                   Eigen::MatrixXi faces = Eigen::MatrixXi(0, 3));

/// Faces (k × 3) of a 3-D polytope from the vertex–facet incidence |H_i v − d_i| <= tol.
Eigen::MatrixXi faces_from_incidence(const Eigen::Ref<const Eigen::MatrixXd>& V,
                                     const Eigen::Ref<const Eigen::MatrixXd>& H,
                                     const Eigen::Ref<const Eigen::VectorXd>& d, double tol);

/// Stacks rows into a k × 3 matrix.
Eigen::MatrixXi to_matrix(const std::vector<Eigen::Vector3i>& triangles);

/// A polytope known in the coordinates t of a frame: vertices (k × n), facets normals·t <= offsets
/// (rows of unit norm), and (3-D only) the vertex indices of each facet.
struct FramePolytope {
  Eigen::MatrixXd vertices;
  Eigen::MatrixXd normals;
  Eigen::VectorXd offsets;
  std::vector<std::vector<int>> facet_vertices;
};

/// The Polytope of R^dim that `local` describes in `frame`, with the representation of
/// docs/conventions.md (in-hull facets, then ± pairs of the complement; faces; boundary). When
/// `exact_vertices` is non-empty it replaces the mapped vertices (same count and order).
Polytope embed(const AffineFrame& frame, FramePolytope local,
               const Eigen::Ref<const Eigen::MatrixXd>& exact_vertices = Eigen::MatrixXd());

/// Checks two operands of a binary operation: neither a placeholder, the same dimension.
/// @throws InvalidArgument naming 'P' or 'Q'.
void check_operands(const std::string& where, const Polytope& P, const Polytope& Q);

/// Convex hull of the columns of `points` (checked by the caller). With `vertex_columns`, also the
/// column of `points` each vertex comes from (in the order of vertices()).
Polytope hull_of_points(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& points,
                        double tolerance, std::vector<Eigen::Index>* vertex_columns = nullptr);

/// P ⊕ Q (see minkowski_sum.hpp) with, for each of its vertices k, the vertices of P and Q it is the
/// sum of: polytope.vertices().col(k) ≈ P.vertices().col(pairs(0, k)) + Q.vertices().col(pairs(1, k)).
struct VertexSum {
  Polytope polytope;
  Eigen::Matrix<Eigen::Index, 2, Eigen::Dynamic> pairs;
};
VertexSum minkowski_sum_pairs(const std::string& where, const Polytope& P, const Polytope& Q,
                              double tolerance);

/// {x | H x <= d} for unit-norm rows H (checked by the caller). @throws EmptySet, UnboundedSet,
/// SolverError naming `where`.
Polytope polytope_of_halfspaces(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                const Eigen::Ref<const Eigen::VectorXd>& d, double tolerance);

/// Chebyshev ball of {x | H x <= d} with unit-norm rows H (LP on data scaled by max|d|).
ChebyshevBall unit_chebyshev_ball(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& d);

/// Checks and normalises H x <= d: rows scaled to unit norm, zero rows dropped (or EmptySet when
/// their d < 0).
void normalise_halfspaces(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                          const Eigen::Ref<const Eigen::VectorXd>& d, Eigen::MatrixXd& H_unit,
                          Eigen::VectorXd& d_unit);

}  // namespace detail
}  // namespace capkit
