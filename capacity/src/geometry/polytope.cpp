#include "capkit/capacity/geometry/polytope.hpp"

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <sstream>

namespace capkit {
namespace detail {

double unit_power_of_two(double largest) {
  if (!std::isfinite(largest) || !(largest > 0) || (largest >= 0x1p-100 && largest <= 0x1p100)) return 1.0;
  return std::exp2(std::round(std::log2(largest)));
}

Polytope scaled(const Polytope& P, double s) {
  const AffineHull& hull = P.affine_hull();
  return PolytopeAccess::make(P.vertices() * s, P.H(), P.d() * s, P.faces(), P.boundary(),
                              AffineHull{hull.origin * s, hull.basis});
}

double extent_of(const Eigen::Ref<const Eigen::MatrixXd>& points) {
  if (points.cols() == 0) return 1.0;
  const Eigen::VectorXd centroid = points.rowwise().mean();
  const double spread = (points.colwise() - centroid).colwise().norm().maxCoeff();
  if (spread > 0) return spread;
  const double norm = centroid.norm();
  return norm > 0 ? norm : 1.0;
}

Polytope embed(const AffineFrame& frame, FramePolytope local,
               const Eigen::Ref<const Eigen::MatrixXd>& exact_vertices) {
  const Eigen::Index dim = frame.origin.size();
  const Eigen::Index k = frame.basis.cols();
  Eigen::MatrixXd V = exact_vertices.size() > 0
                          ? Eigen::MatrixXd(exact_vertices)
                          : Eigen::MatrixXd((frame.scale * frame.basis * local.vertices).colwise() +
                                            frame.origin);
  const Eigen::Index m = local.normals.rows(), c = frame.complement.cols();
  Eigen::MatrixXd H(m + 2 * c, dim);
  Eigen::VectorXd d(m + 2 * c);
  if (m > 0) {
    H.topRows(m) = local.normals * frame.basis.transpose();
    d.head(m) = frame.scale * local.offsets + H.topRows(m) * frame.origin;
  }
  for (Eigen::Index j = 0; j < c; ++j) {
    const Eigen::VectorXd n = frame.complement.col(j);
    H.row(m + 2 * j) = n.transpose();
    H.row(m + 2 * j + 1) = -n.transpose();
    d(m + 2 * j) = n.dot(frame.origin);
    d(m + 2 * j + 1) = -n.dot(frame.origin);
  }
  std::vector<Eigen::Vector3i> triangles;
  Eigen::VectorXi boundary;
  if (dim == 3 && k == 3) {
    for (Eigen::Index i = 0; i < m; ++i)
      triangulate_facet(V, H.row(i).transpose(), local.facet_vertices[static_cast<std::size_t>(i)],
                        triangles);
  } else if (dim == 3 && k == 2) {
    std::vector<int> ids(static_cast<std::size_t>(V.cols()));
    std::iota(ids.begin(), ids.end(), 0);
    triangulate_facet(V, frame.complement.col(0), ids, triangles);
  } else if (dim == 2 && k == 2) {
    boundary = counter_clockwise_order(V);
  } else if (dim <= 2 && k == 1) {
    Eigen::Index lo = 0, hi = 0;
    local.vertices.row(0).minCoeff(&lo);
    local.vertices.row(0).maxCoeff(&hi);
    boundary = Eigen::Vector2i(static_cast<int>(lo), static_cast<int>(hi));
  } else if (dim <= 2 && k == 0) {
    boundary = Eigen::VectorXi::Zero(1);
  }
  AffineHull hull{V.rowwise().mean(), frame.basis};
  return PolytopeAccess::make(std::move(V), std::move(H), std::move(d), to_matrix(triangles),
                              std::move(boundary), std::move(hull));
}

namespace {

/// A strictly increasing function of atan2(y, x) on (−π, π], in (−2, 2], without a transcendental
/// call (the polygon orders below only compare angles); 0 at the origin, as atan2(0, 0).
double pseudo_angle(double x, double y) {
  const double size = std::abs(x) + std::abs(y);
  if (size == 0) return 0;
  const double r = x / size;
  return y < 0 ? r - 1 : 1 - r;
}

}  // namespace

void triangulate_facet(const Eigen::Ref<const Eigen::MatrixXd>& V, const Eigen::Vector3d& normal,
                       const std::vector<int>& ids, std::vector<Eigen::Vector3i>& triangles) {
  std::vector<std::pair<double, int>> by_angle;
  triangulate_facet(V, normal, ids, triangles, by_angle);
}

void triangulate_facet(const Eigen::Ref<const Eigen::MatrixXd>& V, const Eigen::Vector3d& normal,
                       const std::vector<int>& ids, std::vector<Eigen::Vector3i>& triangles,
                       std::vector<std::pair<double, int>>& by_angle) {
  if (ids.size() < 3) return;
  const Eigen::Vector3d n = normal.normalized();
  // e1, e2, n right-handed.
  Eigen::Vector3d e1 = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(n)
                                             : Eigen::Vector3d::UnitY().cross(n);
  e1.normalize();
  const Eigen::Vector3d e2 = n.cross(e1);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int id : ids) centre += V.col(id).head<3>();
  centre /= static_cast<double>(ids.size());
  by_angle.clear();
  for (int id : ids) {
    const Eigen::Vector3d p = V.col(id).head<3>() - centre;
    by_angle.emplace_back(pseudo_angle(p.dot(e1), p.dot(e2)), id);
  }
  std::sort(by_angle.begin(), by_angle.end());
  for (std::size_t k = 1; k + 1 < by_angle.size(); ++k)
    triangles.emplace_back(by_angle[0].second, by_angle[k].second, by_angle[k + 1].second);
}

Eigen::VectorXi counter_clockwise_order(const Eigen::Ref<const Eigen::MatrixXd>& V) {
  const Eigen::Vector2d centre = V.rowwise().mean();
  std::vector<std::pair<double, int>> by_angle;
  for (Eigen::Index j = 0; j < V.cols(); ++j) {
    const Eigen::Vector2d p = V.col(j) - centre;
    by_angle.emplace_back(pseudo_angle(p.x(), p.y()), static_cast<int>(j));
  }
  std::sort(by_angle.begin(), by_angle.end());
  Eigen::VectorXi order(V.cols());
  for (Eigen::Index j = 0; j < V.cols(); ++j) order(j) = by_angle[static_cast<std::size_t>(j)].second;
  return order;
}

Eigen::VectorXi boundary_of(const Eigen::Ref<const Eigen::MatrixXd>& V) {
  if (V.rows() == 2) return counter_clockwise_order(V);
  if (V.rows() != 1) return Eigen::VectorXi();
  Eigen::Index lo = 0, hi = 0;
  V.row(0).minCoeff(&lo);
  V.row(0).maxCoeff(&hi);
  return Eigen::Vector2i(static_cast<int>(lo), static_cast<int>(hi));
}

Polytope full_dimensional_polytope(Eigen::MatrixXd V, Eigen::MatrixXd H, Eigen::VectorXd d,
                                   Eigen::MatrixXi faces) {
  const Eigen::Index dim = V.rows();
  Eigen::VectorXi boundary = boundary_of(V);
  AffineHull hull{V.rowwise().mean(), Eigen::MatrixXd::Identity(dim, dim)};
  return PolytopeAccess::make(std::move(V), std::move(H), std::move(d), std::move(faces),
                              std::move(boundary), std::move(hull));
}

Eigen::MatrixXi faces_from_incidence(const Eigen::Ref<const Eigen::MatrixXd>& V,
                                     const Eigen::Ref<const Eigen::MatrixXd>& H,
                                     const Eigen::Ref<const Eigen::VectorXd>& d, double tol) {
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> ids;
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    ids.clear();
    const Eigen::Vector3d n = H.row(i).transpose();
    for (Eigen::Index j = 0; j < V.cols(); ++j)
      if (std::abs(n.dot(V.col(j)) - d(i)) <= tol) ids.push_back(static_cast<int>(j));
    triangulate_facet(V, n, ids, triangles);
  }
  return to_matrix(triangles);
}

Eigen::MatrixXi to_matrix(const std::vector<Eigen::Vector3i>& triangles) {
  Eigen::MatrixXi faces(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t k = 0; k < triangles.size(); ++k)
    faces.row(static_cast<Eigen::Index>(k)) = triangles[k].transpose();
  return faces;
}

void check_operands(const std::string& where, const Polytope& P, const Polytope& Q) {
  if (P.num_vertices() == 0)
    checks::fail(where, "P", "is a default-constructed placeholder, expected a polytope");
  if (Q.num_vertices() == 0)
    checks::fail(where, "Q", "is a default-constructed placeholder, expected a polytope");
  if (P.dim() != Q.dim()) {
    std::ostringstream s;
    s << "has dimension " << Q.dim() << ", expected " << P.dim() << " (the dimension of P)";
    checks::fail(where, "Q", s.str());
  }
}

}  // namespace detail

using namespace detail;

Polytope::Polytope(Eigen::MatrixXd V, Eigen::MatrixXd H, Eigen::VectorXd d, Eigen::MatrixXi faces,
                   Eigen::VectorXi boundary, AffineHull hull)
    : vertices_(std::move(V)),
      H_(std::move(H)),
      d_(std::move(d)),
      faces_(std::move(faces)),
      boundary_(std::move(boundary)),
      affine_hull_(std::move(hull)) {
  assert(H_.cols() == vertices_.rows() && d_.size() == H_.rows());
  assert(faces_.cols() == 3);
  assert(affine_hull_.basis.rows() == vertices_.rows());
}

namespace {

void check_direction(const std::string& where, const Polytope& P,
                     const Eigen::Ref<const Eigen::VectorXd>& c, const std::string& name) {
  if (P.num_vertices() == 0)
    checks::fail(where, "P", "is a default-constructed placeholder, expected a polytope");
  checks::size(where, name, c, P.dim(), "(the dimension of P)");
  checks::finite(where, name, c);
}

}  // namespace

double support(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_direction("support", P, c, "c");
  return (c.transpose() * P.vertices()).maxCoeff();
}

Eigen::VectorXd support_point(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_direction("support_point", P, c, "c");
  Eigen::Index best = 0;
  (c.transpose() * P.vertices()).maxCoeff(&best);
  return P.vertices().col(best);
}

double extent(const Polytope& P) { return extent_of(P.vertices()); }

bool contains(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x, double tolerance) {
  check_direction("contains", P, x, "x");
  checks::non_negative("contains", "tolerance", tolerance);
  const double slack = tolerance * extent(P);
  return ((P.H() * x - P.d()).array() <= slack).all();
}

}  // namespace capkit
