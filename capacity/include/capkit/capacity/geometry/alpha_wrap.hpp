#pragma once
/// @file
/// The alpha wrap of a 3-D point set: a closed, non-convex triangle mesh around the points, by CGAL's
/// 3-D alpha wrapping (Portaneri, Rouxel-Labbé, Hemmer, Cohen-Steiner, Alliez, "Alpha wrapping
/// with an offset", ACM Trans. Graph. 41(4), 2022; CGAL::alpha_wrap_3).
///
///   W ⊇ { p_1, …, p_n } strictly, the vertices of ∂W at distance offset from the points (within
///   1 %: CGAL places them on the offset surface; the triangles between them are chords of it), so
///   W ⊆ conv{p_j} ⊕ ball(1.01 offset); no cavity narrower than a ball of radius alpha is carved,
///
/// so that W tends to the shape of the sampled set as the sampling is refined and alpha, offset
/// shrink (large alpha: towards a rounded convex hull; pycapacity's default alpha rounds a notch's
/// inner edge coarsely: +12 % on the L-shaped block of the tests, against +64 % for the hull, +5 %
/// with half of it). The mesh is a watertight, 2-manifold, self-intersection-free triangle mesh, its faces counter-clockwise seen from outside (the
/// convention of TriangleMesh, mesh_export.hpp), so it can be written as OBJ, STL or PLY as it is.
///
/// Defaults are pycapacity's (alpha_shape_with_cgal, robot.py): alpha = the diagonal of the points'
/// axis-aligned bounding box / 5, offset = 0.01 (in the points' unit, m for positions).
/// Deterministic: the same points and options give the same mesh.

#include <Eigen/Core>
#include <optional>

#include "capkit/capacity/geometry/mesh_export.hpp"

namespace capkit {

struct AlphaWrapOptions {
  /// Radius of the carving ball (> 0, in the points' unit); unset: bounding-box diagonal / 5.
  std::optional<double> alpha;
  /// Distance of the mesh from the points (> 0, in the points' unit).
  double offset = 0.01;
};

/// A closed, consistently outward-oriented triangle mesh enclosing a point set, and what made it.
struct AlphaWrap {
  TriangleMesh mesh;  ///< vertices 3 × v, faces k × 3, counter-clockwise seen from outside
  double volume = 0;  ///< enclosed volume (unit³), > 0
  double alpha = 0;   ///< the alpha used (the default resolved)
  double offset = 0;  ///< the offset used
};

/// The alpha wrap of the columns of `points` (3 × n, n >= 1).
/// @throws InvalidArgument when points is not 3 × n with n >= 1 or has non-finite entries; when
///         options.alpha or options.offset is not a finite positive number; when alpha is unset and
///         the points all coincide (no bounding box to take it from); when the bounding-box diagonal
///         exceeds 10⁴ · alpha or 10⁴ · offset (a mesh of unbounded size), with the figures.
/// @throws SolverError when CGAL fails or its mesh is not closed and outward oriented (CGAL's
///         message in detail()).
[[nodiscard]] AlphaWrap alpha_wrap(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                   const AlphaWrapOptions& options = {});

}  // namespace capkit
