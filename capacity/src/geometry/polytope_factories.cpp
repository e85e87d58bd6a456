// Polytope's factories: from_vertices (the convex hull, by Qhull), from_halfspaces (the polar hull
// about the Chebyshev centre, or the implicit equalities by LP for flat sets) and
// from_vertices_and_halfspaces (both given, checked).
#include "capkit/capacity/geometry/polytope.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "geometry/polytope_building.hpp"
#include "geometry/qhull.hpp"
#include "capkit/capacity/numerical_rank.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <cassert>
#include <iomanip>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

namespace capkit {
namespace detail {

namespace {

/// A hull as Qhull gives it, for the columns of a k × n point matrix (k >= 2, of unit scale).
struct QhullOutput {
  std::vector<int> vertex_points;              ///< column indices of the hull vertices
  Eigen::MatrixXd normals;                     ///< F × k unit outward facet normals (rows)
  Eigen::VectorXd offsets;                     ///< F: normal·y + offset <= 0 inside
  std::vector<std::vector<int>> facet_points;  ///< column indices of each facet's vertices
};

/// Qhull on the columns of `points`; `tolerance` is the pre-merge centrum radius ('C-').
QhullOutput qhull_of(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& points,
                     double tolerance) {
  const Eigen::Index k = points.rows();
  assert(k >= 2 && points.cols() > k);
  std::ostringstream options;
  options << "Pp C-" << std::setprecision(3) << std::max(tolerance, 1e-14);
  const Qhull qhull(where, points, options.str());
  QhullOutput hull;
  hull.vertex_points = qhull.vertices();
  std::vector<Qhull::Facet> facets;
  qhull.facets(facets);
  const auto count = static_cast<Eigen::Index>(facets.size());
  hull.normals.resize(count, k);
  hull.offsets.resize(count);
  for (Eigen::Index f = 0; f < count; ++f) {
    const Qhull::Facet& facet = facets[static_cast<std::size_t>(f)];
    hull.normals.row(f) = Eigen::Map<const Eigen::RowVectorXd>(facet.normal, k);
    hull.offsets(f) = facet.offset;
  }
  hull.facet_points = qhull.facet_vertices(false);
  return hull;
}

}  // namespace

Polytope hull_of_points(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& points,
                        double tolerance, std::vector<Eigen::Index>* vertex_columns) {
  const AffineFrame frame = frame_of(points, tolerance);
  const Eigen::Index k = frame.basis.cols();
  const Eigen::MatrixXd T =
      frame.basis.transpose() * ((points.colwise() - frame.origin) / frame.scale);
  FramePolytope local;
  std::vector<Eigen::Index> kept;  // columns of `points` that are vertices
  if (k == 0) {
    local.vertices = Eigen::MatrixXd(0, 1);
    local.normals = Eigen::MatrixXd(0, 0);
    local.offsets = Eigen::VectorXd(0);
    kept.push_back(0);
  } else if (k == 1) {
    Eigen::Index lo = 0, hi = 0;
    const double t_min = T.row(0).minCoeff(&lo), t_max = T.row(0).maxCoeff(&hi);
    local.vertices = Eigen::RowVector2d(t_min, t_max);
    local.normals = Eigen::Vector2d(1, -1);
    local.offsets = Eigen::Vector2d(t_max, -t_min);
    kept = {lo, hi};
  } else {
    QhullOutput q = qhull_of(where, T, tolerance);
    std::vector<int> index_of(static_cast<std::size_t>(points.cols()), -1);
    local.vertices.resize(k, static_cast<Eigen::Index>(q.vertex_points.size()));
    for (std::size_t j = 0; j < q.vertex_points.size(); ++j) {
      index_of[static_cast<std::size_t>(q.vertex_points[j])] = static_cast<int>(j);
      local.vertices.col(static_cast<Eigen::Index>(j)) = T.col(q.vertex_points[j]);
      kept.push_back(q.vertex_points[j]);
    }
    local.normals = std::move(q.normals);
    local.offsets = -q.offsets;
    for (auto& ids : q.facet_points) {
      for (int& id : ids) id = index_of[static_cast<std::size_t>(id)];
      local.facet_vertices.push_back(std::move(ids));
    }
  }
  if (vertex_columns) *vertex_columns = kept;
  if (k < points.rows()) return embed(frame, std::move(local));
  // Full-dimensional: the vertices are the input points themselves, exactly.
  Eigen::MatrixXd exact(points.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t j = 0; j < kept.size(); ++j) exact.col(static_cast<Eigen::Index>(j)) = points.col(kept[j]);
  return embed(frame, std::move(local), exact);
}

namespace {

const double kInf = std::numeric_limits<double>::infinity();

/// The box [lo, hi] ⊃ {x | H x <= d} by 2·dim LPs (warm-started); throws UnboundedSet.
void bounding_box(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                  const Eigen::Ref<const Eigen::VectorXd>& d, double scale, Eigen::VectorXd& lo,
                  Eigen::VectorXd& hi) {
  const Eigen::Index dim = H.cols();
  ClpSolver solver(LinearProgram(H, Eigen::VectorXd::Constant(H.rows(), -kInf), d / scale,
                                 Eigen::VectorXd::Constant(dim, -kInf),
                                 Eigen::VectorXd::Constant(dim, kInf)));
  lo.resize(dim);
  hi.resize(dim);
  for (Eigen::Index i = 0; i < dim; ++i)
    for (int sign : {1, -1}) {
      const LpResult r = solver.maximize(sign * Eigen::VectorXd::Unit(dim, i));
      if (r.status == LpStatus::unbounded) {
        std::ostringstream s;
        s << where << ": the set {x | H x <= d} is unbounded (along " << (sign > 0 ? "+" : "-") << "x"
          << i << ")";
        throw UnboundedSet(s.str());
      }
      if (!r.optimal())
        throw SolverError(where + ": the bounding-box LP failed (CLP status " + to_string(r.status) +
                          "): " + r.message);
      (sign > 0 ? hi : lo)(i) = scale * r.x(i);
    }
}

AffineFrame identity_frame(Eigen::Index dim) {
  return AffineFrame{Eigen::VectorXd::Zero(dim), Eigen::MatrixXd::Identity(dim, dim),
                     Eigen::MatrixXd(dim, 0), 1.0};
}

/// 1-D: {x | h_i x <= d_i, h_i = ±1} is [max_{h=-1} −d, min_{h=+1} d].
Polytope interval_of_halfspaces(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                const Eigen::Ref<const Eigen::VectorXd>& d) {
  double lo = -kInf, hi = kInf;
  for (Eigen::Index i = 0; i < H.rows(); ++i)
    (H(i, 0) > 0 ? hi : lo) = H(i, 0) > 0 ? std::min(hi, d(i)) : std::max(lo, -d(i));
  if (!std::isfinite(hi) || !std::isfinite(lo))
    throw UnboundedSet(where + ": the set {x | H x <= d} is unbounded (along " +
                       (std::isfinite(hi) ? "-" : "+") + "x0)");
  hi = std::max(hi, lo);  // within the Chebyshev LP's tolerance of a point
  return embed(identity_frame(1), FramePolytope{Eigen::RowVector2d(lo, hi), Eigen::Vector2d(1, -1),
                                                Eigen::Vector2d(hi, -lo), {}});
}

/// Half-space intersection by polarity about the Chebyshev centre c: the facets of the hull of
/// the dual points H_i / ((d_i − H_i c) / r) are the vertices of the polytope, its vertices the
/// non-redundant rows. Empty when the set is too thin for the polar (flat, or unbounded): the
/// caller then takes the LP path.
std::optional<Polytope> polar_hull(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                   const Eigen::Ref<const Eigen::VectorXd>& d, const ChebyshevBall& ball,
                                   double tolerance) {
  const Eigen::Index dim = H.cols();
  const Eigen::VectorXd& c = ball.center;
  const double r = ball.radius;
  if (!(r > 0) || H.rows() <= dim) return std::nullopt;
  const Eigen::VectorXd slack = (d - H * c) / r;
  if ((slack.array() < 0.5).any()) return std::nullopt;  // LP noise: r is at roundoff level
  const Eigen::MatrixXd dual = H.transpose() * slack.cwiseInverse().asDiagonal();
  if (frame_of(dual, 1e-10).basis.cols() < dim) return std::nullopt;  // normals do not span
  QhullOutput q = qhull_of(where, dual, std::max(tolerance * 1e-3, 1e-13));
  const Eigen::Index vertices = q.normals.rows();
  FramePolytope local;
  local.vertices.resize(dim, vertices);
  for (Eigen::Index f = 0; f < vertices; ++f) {
    if (!(q.offsets(f) < -1e-12)) return std::nullopt;  // the polar misses the centre: unbounded
    local.vertices.col(f) = c + (r / -q.offsets(f)) * q.normals.row(f).transpose();
  }
  if (r <= tolerance * extent_of(local.vertices)) return std::nullopt;  // flat at this tolerance
  const Eigen::Index facets = static_cast<Eigen::Index>(q.vertex_points.size());
  local.normals.resize(facets, dim);
  local.offsets.resize(facets);
  std::vector<int> facet_of(static_cast<std::size_t>(H.rows()), -1);
  for (Eigen::Index i = 0; i < facets; ++i) {
    const int row = q.vertex_points[static_cast<std::size_t>(i)];
    facet_of[static_cast<std::size_t>(row)] = static_cast<int>(i);
    local.normals.row(i) = H.row(row);
    local.offsets(i) = d(row);
  }
  if (dim == 3) {
    local.facet_vertices.resize(static_cast<std::size_t>(facets));
    for (Eigen::Index f = 0; f < vertices; ++f)
      for (int row : q.facet_points[static_cast<std::size_t>(f)])
        local.facet_vertices[static_cast<std::size_t>(facet_of[static_cast<std::size_t>(row)])]
            .push_back(static_cast<int>(f));
  }
  return embed(identity_frame(dim), std::move(local));
}

}  // namespace

Polytope polytope_of_halfspaces(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                const Eigen::Ref<const Eigen::VectorXd>& d, double tolerance) {
  const Eigen::Index dim = H.cols();
  const ChebyshevBall ball = unit_chebyshev_ball(where, H, d);  // throws EmptySet
  if (dim == 1) return interval_of_halfspaces(where, H, d);
  if (std::optional<Polytope> P = polar_hull(where, H, d, ball, tolerance)) return std::move(*P);

  // Unbounded, flat, or a point. The bounding box (2·dim LPs) proves boundedness and sizes the
  // set; then the implicit equalities, rows i with min_{x in P} H_i x = d_i, one LP per row on the
  // set recentred at c and scaled by its size, give its affine hull.
  const Eigen::VectorXd& c = ball.center;
  const double scale = d.size() > 0 && d.cwiseAbs().maxCoeff() > 0 ? d.cwiseAbs().maxCoeff() : 1.0;
  Eigen::VectorXd lo, hi;
  bounding_box(where, H, d, scale, lo, hi);
  const double length = (hi - lo).norm();
  const double size = length > 0 ? length : 1.0;
  const Eigen::VectorXd e = (d - H * c) / size;
  ClpSolver solver(LinearProgram(H, Eigen::VectorXd::Constant(H.rows(), -kInf), e,
                                 Eigen::VectorXd::Constant(dim, -kInf),
                                 Eigen::VectorXd::Constant(dim, kInf)));
  const double equality_gap = std::max(4 * tolerance, 1e-8);
  std::vector<Eigen::Index> equalities, inequalities;
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    const LpResult result = solver.minimize(H.row(i).transpose());
    if (!result.optimal())
      throw SolverError(where + ": the implicit-equality LP failed (CLP status " +
                        to_string(result.status) + "): " + result.message);
    (e(i) - result.objective <= equality_gap ? equalities : inequalities).push_back(i);
  }
  Eigen::MatrixXd E(static_cast<Eigen::Index>(equalities.size()), dim);
  for (std::size_t k = 0; k < equalities.size(); ++k) E.row(static_cast<Eigen::Index>(k)) = H.row(equalities[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(E, Eigen::ComputeFullV);
  // Not the library's rank rule: the rows of E are those the LPs found tight to within
  // equality_gap, so they are known to LP accuracy only; rows that agree to ~1e-6 are one equality,
  // and a singular value below implicit_equality_rank_tolerance σ₁ is their noise, not a further
  // flat direction.
  constexpr double implicit_equality_rank_tolerance = 1e-6;
  const Eigen::Index rank = numerical_rank(svd.singularValues(), implicit_equality_rank_tolerance);
  if (rank == 0) {
    std::ostringstream s;
    s << where << ": the polar hull failed on a bounded set with no implicit equality (Chebyshev radius "
      << ball.radius << ", size " << length << ")";
    throw SolverError(s.str());
  }
  const AffineFrame frame{c, svd.matrixV().rightCols(dim - rank), svd.matrixV().leftCols(rank), 1.0};
  const Eigen::Index k = frame.basis.cols();
  FramePolytope local;
  if (k == 0) {
    local.vertices = Eigen::MatrixXd(0, 1);
    local.normals = Eigen::MatrixXd(0, 0);
    local.offsets = Eigen::VectorXd(0);
    return embed(frame, std::move(local));
  }
  // The remaining rows restricted to the hull c + U t: (H_i U) t <= d_i − H_i c.
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  for (Eigen::Index i : inequalities) {
    const Eigen::RowVectorXd h = H.row(i) * frame.basis;
    const double norm = h.norm();
    if (norm <= 1e-9) continue;  // constant on the hull, and not tight: redundant
    rows.push_back(h / norm);
    rhs.push_back((d(i) - H.row(i).dot(c)) / norm);
  }
  Eigen::MatrixXd H_local(static_cast<Eigen::Index>(rows.size()), k);
  Eigen::VectorXd d_local(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    H_local.row(static_cast<Eigen::Index>(i)) = rows[i];
    d_local(static_cast<Eigen::Index>(i)) = rhs[i];
  }
  const Polytope reduced = polytope_of_halfspaces(where, H_local, d_local, tolerance);
  local.vertices = reduced.vertices();
  local.normals = reduced.H();
  local.offsets = reduced.d();
  return embed(frame, std::move(local));
}

}  // namespace detail

Polytope Polytope::from_vertices(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                 const HullOptions& options) {
  const std::string where = "Polytope::from_vertices";
  if (points.rows() < 1 || points.cols() < 1) {
    std::ostringstream s;
    s << "is " << points.rows() << "x" << points.cols()
      << ", expected at least one point of dimension >= 1";
    checks::fail(where, "points", s.str());
  }
  checks::finite(where, "points", points);
  checks::non_negative(where, "options.tolerance", options.tolerance);
  if (const double s = detail::unit_power_of_two(points.cwiseAbs().maxCoeff()); s != 1)
    return detail::scaled(detail::hull_of_points(where, points / s, options.tolerance), s);
  return detail::hull_of_points(where, points, options.tolerance);
}

Polytope Polytope::from_halfspaces(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                   const Eigen::Ref<const Eigen::VectorXd>& d,
                                   const HullOptions& options) {
  const std::string where = "Polytope::from_halfspaces";
  Eigen::MatrixXd H_unit;
  Eigen::VectorXd d_unit;
  detail::normalise_halfspaces(where, H, d, H_unit, d_unit);
  checks::non_negative(where, "options.tolerance", options.tolerance);
  const double s = detail::unit_power_of_two(d_unit.size() > 0 ? d_unit.cwiseAbs().maxCoeff() : 0.0);
  if (s != 1)
    return detail::scaled(detail::polytope_of_halfspaces(where, H_unit, d_unit / s, options.tolerance), s);
  return detail::polytope_of_halfspaces(where, H_unit, d_unit, options.tolerance);
}

Polytope Polytope::from_vertices_and_halfspaces(const Eigen::Ref<const Eigen::MatrixXd>& V,
                                                const Eigen::Ref<const Eigen::MatrixXd>& H,
                                                const Eigen::Ref<const Eigen::VectorXd>& d,
                                                const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  const std::string where = "Polytope::from_vertices_and_halfspaces";
  if (V.rows() < 1 || V.cols() < 1) {
    std::ostringstream s;
    s << "is " << V.rows() << "x" << V.cols() << ", expected at least one vertex of dimension >= 1";
    checks::fail(where, "V", s.str());
  }
  checks::finite(where, "V", V);
  if (H.cols() != V.rows()) {
    std::ostringstream s;
    s << "has " << H.cols() << " columns, expected " << V.rows() << " (the rows of V)";
    checks::fail(where, "H", s.str());
  }
  checks::finite(where, "H", H);
  checks::size(where, "d", d, H.rows(), "(the rows of H)");
  checks::finite(where, "d", d);
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    const double norm = H.row(i).norm();
    if (std::abs(norm - 1.0) > 1e-6) {
      std::ostringstream s;
      s << "row " << i << " has norm " << norm << ", expected unit-norm rows";
      checks::fail(where, "H", s.str());
    }
  }
  const Eigen::Index dim = V.rows();
  if (faces.size() > 0) {
    if (dim != 3) checks::fail(where, "faces", "is given for a polytope of dimension " +
                                                   std::to_string(dim) + ", expected 3-D only");
    if (faces.cols() != 3) {
      std::ostringstream s;
      s << "is " << faces.rows() << "x" << faces.cols() << ", expected k x 3 (triangles)";
      checks::fail(where, "faces", s.str());
    }
    for (Eigen::Index i = 0; i < faces.rows(); ++i)
      for (Eigen::Index j = 0; j < 3; ++j)
        if (faces(i, j) < 0 || faces(i, j) >= V.cols()) {
          std::ostringstream s;
          s << "has index " << faces(i, j) << " at (" << i << ", " << j << "), expected 0 to "
            << V.cols() - 1 << " (the columns of V)";
          checks::fail(where, "faces", s.str());
        }
  }
  const double scale = detail::extent_of(V);
  AffineHull hull = detail::affine_hull_of(V, HullOptions{}.tolerance);
  Eigen::MatrixXi tri(0, 3);
  Eigen::VectorXi boundary;
  if (dim == 3) {
    if (faces.size() > 0) {
      tri = faces;
    } else if (hull.basis.cols() == 3) {
      tri = detail::faces_from_incidence(V, H, d, 1e-7 * scale);
    } else if (hull.basis.cols() == 2) {
      std::vector<int> ids(static_cast<std::size_t>(V.cols()));
      std::iota(ids.begin(), ids.end(), 0);
      std::vector<Eigen::Vector3i> triangles;
      const Eigen::Vector3d n =
          Eigen::Vector3d(hull.basis.col(0)).cross(Eigen::Vector3d(hull.basis.col(1)));
      detail::triangulate_facet(V, n, ids, triangles);
      tri = detail::to_matrix(triangles);
    }
  } else {
    boundary = detail::boundary_of(V);
  }
  return Polytope(V, H, d, std::move(tri), std::move(boundary), std::move(hull));
}

}  // namespace capkit
