#pragma once
/// @file
/// Polytope: a bounded convex polytope of R^dim held in both of its forms,
///
///     P = conv{v_1, ..., v_n} = {x ∈ R^dim | H x <= d},
///
/// vertices V = [v_1 ... v_n] (dim × n, one column per vertex, no interior or duplicate points
/// when built by from_vertices/from_halfspaces), H (m × dim, unit-norm rows, one row per facet —
/// coplanar triangles merged), d (m). See docs/conventions.md.
///
/// Dimension-specific extras:
///  - 3-D: faces() is a k × 3 matrix of vertex indices (columns of vertices()), triangles of the
///    facets, counter-clockwise seen from outside (outward normal by the right-hand rule).
///  - 2-D: boundary() lists the vertex indices counter-clockwise.
///  - 1-D: an interval, vertices() = [min max] (1 × 2), H = [1; -1], d = [max; -min].
///
/// Lower-dimensional sets (a flat polygon in 3-D, a segment, a point) are detected with a relative
/// tolerance and represented in their affine hull A = {o + U t}: affine_hull() gives o and the
/// orthonormal basis U (dim × k, k = affine_dim() < dim). H then holds first the facets inside the
/// hull (normals in span U) and, last, one ± pair of rows per normal n of the hull
/// (n x <= n o and -n x <= -n o), so `H x <= d` still describes the set exactly. A flat polygon in
/// 3-D has faces() triangulating it once, oriented along the first complement normal; a segment or a
/// point in 3-D has no faces.
///
/// A default-constructed Polytope is a placeholder of dimension 0 with no vertices (for result
/// structs); every factory returns a non-empty polytope of dimension >= 1.
///
/// Value type: immutable after construction, copyable, safe to share between threads.

#include "capkit/capacity/geometry/affine_hull.hpp"

#include <Eigen/Core>

namespace capkit {

/// Tolerances of the hull computations, relative to the size of the input (scale invariant).
struct HullOptions {
  /// Relative tolerance: points within tolerance · (extent of the set) of a facet or of an affine
  /// subspace are considered on it (merging nearly coplanar facets, detecting lower dimension).
  double tolerance = 1e-9;
};

class Polytope {
 public:
  /// Placeholder of dimension 0 (no vertices, no half-spaces).
  Polytope() = default;

  /// Convex hull of the columns of `points` (dim × n, dim >= 1, n >= 1), computed with Qhull:
  /// interior points and duplicates removed, coplanar facets merged. Lower-dimensional point sets
  /// are detected and represented in their affine hull (see the file comment).
  /// @throws InvalidArgument on empty or non-finite input; SolverError when Qhull fails (its
  ///         message is in the text).
  [[nodiscard]] static Polytope from_vertices(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                              const HullOptions& options = {});

  /// The polytope {x | H x <= d} (H m × dim, rows need not be normalised; zero rows with d >= 0 are
  /// ignored), by Qhull's half-space intersection about the Chebyshev centre (an LP). Redundant
  /// rows are removed; implicit equalities (e.g. a ± pair) give a lower-dimensional polytope.
  /// @throws InvalidArgument on bad shapes or non-finite entries; EmptySet when the set is empty;
  ///         UnboundedSet when it is unbounded; SolverError when Qhull or the LP fails.
  [[nodiscard]] static Polytope from_halfspaces(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                                const Eigen::Ref<const Eigen::VectorXd>& d,
                                                const HullOptions& options = {});

  /// For algorithms that already know both forms (e.g. HPSM): takes V (dim × n), H (m × dim, rows
  /// of unit norm within 1e-6), d (m) and, in 3-D, optionally faces (k × 3 vertex indices, outward
  /// orientation). Only cheap checks (shapes, finiteness, unit normals, index range); the caller
  /// guarantees that V and (H, d) describe the same set and that H has one row per facet.
  /// Vertex order is kept. In 3-D, empty faces are computed from the vertex–facet incidence
  /// (O(m·n)); in 2-D the boundary order is computed (O(n log n)).
  /// @throws InvalidArgument naming the offending argument.
  [[nodiscard]] static Polytope from_vertices_and_halfspaces(
      const Eigen::Ref<const Eigen::MatrixXd>& V, const Eigen::Ref<const Eigen::MatrixXd>& H,
      const Eigen::Ref<const Eigen::VectorXd>& d,
      const Eigen::Ref<const Eigen::MatrixXi>& faces = Eigen::MatrixXi(0, 3));

  /// Ambient dimension (rows of vertices(), columns of H()).
  [[nodiscard]] Eigen::Index dim() const { return vertices_.rows(); }
  /// Dimension k of the affine hull (k <= dim()).
  [[nodiscard]] Eigen::Index affine_dim() const { return affine_hull_.basis.cols(); }
  /// Whether affine_dim() == dim().
  [[nodiscard]] bool is_full_dimensional() const { return affine_dim() == dim(); }
  /// Number of vertices (columns of vertices()).
  [[nodiscard]] Eigen::Index num_vertices() const { return vertices_.cols(); }

  /// dim × n, one column per vertex.
  [[nodiscard]] const Eigen::MatrixXd& vertices() const { return vertices_; }
  /// m × dim, unit-norm rows (see the file comment for lower-dimensional sets).
  [[nodiscard]] const Eigen::MatrixXd& H() const { return H_; }
  /// m, right-hand side of H x <= d.
  [[nodiscard]] const Eigen::VectorXd& d() const { return d_; }
  /// 3-D: k × 3 triangle vertex indices, outward orientation; otherwise 0 × 3.
  [[nodiscard]] const Eigen::MatrixXi& faces() const { return faces_; }
  /// 2-D: vertex indices in counter-clockwise order; 1-D: [argmin, argmax]; otherwise empty.
  [[nodiscard]] const Eigen::VectorXi& boundary() const { return boundary_; }
  /// Affine hull: origin (vertex centroid) and orthonormal basis (dim × affine_dim()).
  [[nodiscard]] const AffineHull& affine_hull() const { return affine_hull_; }

 private:
  Polytope(Eigen::MatrixXd V, Eigen::MatrixXd H, Eigen::VectorXd d, Eigen::MatrixXi faces,
           Eigen::VectorXi boundary, AffineHull hull);
  friend struct PolytopeAccess;  // the hull builders in capacity/src

  Eigen::MatrixXd vertices_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd d_;
  Eigen::MatrixXi faces_ = Eigen::MatrixXi(0, 3);
  Eigen::VectorXi boundary_;
  AffineHull affine_hull_;
};

/// max_{x ∈ P} cᵀx (the support function h_P(c)), the maximum over the vertices.
/// @throws InvalidArgument when c has the wrong size or non-finite entries, or P is a placeholder.
[[nodiscard]] double support(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& c);

/// A vertex of P attaining support(P, c).
[[nodiscard]] Eigen::VectorXd support_point(const Polytope& P,
                                            const Eigen::Ref<const Eigen::VectorXd>& c);

/// Whether H x <= d + tolerance · extent(P), extent(P) = max_j ‖v_j − v̄‖ (v̄ the vertex centroid;
/// ‖v̄‖ if P is a point, 1 if P = {0}): a relative, scale-invariant test.
[[nodiscard]] bool contains(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x,
                            double tolerance = 1e-9);

/// extent(P) = max_j ‖v_j − v̄‖ (‖v̄‖ if P is a point, 1 if P = {0}): the length that relative
/// tolerances multiply.
[[nodiscard]] double extent(const Polytope& P);

}  // namespace capkit
