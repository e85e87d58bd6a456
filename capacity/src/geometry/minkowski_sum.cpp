#include "capkit/capacity/geometry/minkowski_sum.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <bitset>
#include <cstdint>
#include <cmath>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"

namespace capkit {
namespace {

/// The hull of the vertex sums V.col(i) + W.col(j) over `pairs`, each vertex with its pair.
detail::VertexSum hull_of_sums(const std::string& where, const Eigen::MatrixXd& V,
                                        const Eigen::MatrixXd& W,
                                        const std::vector<std::pair<Eigen::Index, Eigen::Index>>& pairs,
                                        double tolerance) {
  Eigen::MatrixXd points(V.rows(), static_cast<Eigen::Index>(pairs.size()));
  for (std::size_t c = 0; c < pairs.size(); ++c)
    points.col(static_cast<Eigen::Index>(c)) = V.col(pairs[c].first) + W.col(pairs[c].second);
  std::vector<Eigen::Index> columns;
  detail::VertexSum out{detail::hull_of_points(where, points, tolerance, &columns), {}};
  out.pairs.resize(2, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const auto& [i, j] = pairs[static_cast<std::size_t>(columns[k])];
    out.pairs.col(static_cast<Eigen::Index>(k)) << i, j;
  }
  return out;
}

/// An edge of a 3-D polytope: its direction u = n1 × n2 (unit) and the unit outer normals n1, n2 of
/// its two facets; its normal cone is the arc of directions a n1 + b n2, a, b ≥ 0.
struct Edge {
  Eigen::Vector3d u, n1, n2;
};

/// The edges of a full-dimensional 3-D polytope: the pairs of facets sharing two or more vertices
/// (each facet's vertices as a bit set, so a pair is two word-wise ANDs and a population count).
std::vector<Edge> edges_of(const Polytope& P, double tol) {
  const Eigen::MatrixXd& V = P.vertices();
  const Eigen::MatrixXd& H = P.H();
  const Eigen::Index words = (V.cols() + 63) / 64;
  std::vector<std::uint64_t> on(static_cast<std::size_t>(H.rows() * words), 0);
  for (Eigen::Index k = 0; k < H.rows(); ++k)
    for (Eigen::Index i = 0; i < V.cols(); ++i)
      if (std::abs(H.row(k).dot(V.col(i)) - P.d()(k)) <= tol)
        on[static_cast<std::size_t>(k * words + i / 64)] |= std::uint64_t{1} << (i % 64);
  std::vector<Edge> edges;
  for (Eigen::Index k = 0; k < H.rows(); ++k)
    for (Eigen::Index l = k + 1; l < H.rows(); ++l) {
      int common = 0;
      for (Eigen::Index w = 0; w < words && common < 2; ++w)
        common += std::bitset<64>(on[static_cast<std::size_t>(k * words + w)] &
                                  on[static_cast<std::size_t>(l * words + w)]).count();
      if (common < 2) continue;
      const Eigen::Vector3d n1 = H.row(k).transpose(), n2 = H.row(l).transpose();
      const Eigen::Vector3d u = n1.cross(n2);
      if (u.norm() < 1e-9) continue;
      edges.push_back({u.normalized(), n1, n2});
    }
  return edges;
}

/// Whether the unit direction c (⊥ e.u) lies in the normal cone of e (generously: over-inclusion
/// only adds candidates).
bool in_normal_cone(const Edge& e, const Eigen::Vector3d& c) {
  const double g = e.n1.dot(e.n2), r1 = c.dot(e.n1), r2 = c.dot(e.n2);
  const double det = 1 - g * g;
  return r1 - g * r2 >= -1e-7 * det && r2 - g * r1 >= -1e-7 * det;
}

/// Whether the points sum over face_P × face_Q (indices into V and W) span a plane, not only a
/// segment or a point: two non-parallel differences among the faces' own.
bool spans_a_plane(const Eigen::MatrixXd& V, const std::vector<Eigen::Index>& fp, const Eigen::MatrixXd& W,
                   const std::vector<Eigen::Index>& fq, double tol) {
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  bool have_first = false;
  const auto test = [&](const Eigen::Vector3d& e) {
    if (e.norm() <= tol) return false;
    if (!have_first) {
      first = e;
      have_first = true;
      return false;
    }
    return first.cross(e).norm() > tol * e.norm();
  };
  for (std::size_t a = 1; a < fp.size(); ++a)
    if (test(V.col(fp[a]) - V.col(fp[0]))) return true;
  for (std::size_t b = 1; b < fq.size(); ++b)
    if (test(W.col(fq[b]) - W.col(fq[0]))) return true;
  return false;
}

/// Whether the unit normals with the indices ids[0..count) span ℝ³.
bool span_space(const std::vector<Eigen::Vector3d>& normals, const int* ids, std::size_t count) {
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = a + 1; b < count; ++b) {
      const Eigen::Vector3d ab = normals[static_cast<std::size_t>(ids[a])].cross(normals[static_cast<std::size_t>(ids[b])]);
      if (ab.norm() < 1e-9) continue;
      for (std::size_t c = b + 1; c < count; ++c)
        if (std::abs(ab.dot(normals[static_cast<std::size_t>(ids[c])])) > 1e-9) return true;
    }
  return false;
}

/// P ⊕ Q for full-dimensional 3-D P, Q, both forms at once, without a hull computation. Every facet
/// of P ⊕ Q has an outer normal n that is a facet normal of P or of Q, or the cross product of an
/// edge of P and an edge of Q whose normal-cone arcs cross (the overlay of their Gauss maps); the
/// facet is face_P(n) ⊕ face_Q(n), with offset h_P(n) + h_Q(n). The vertices are the sums lying on
/// facets whose normals span ℝ³. Certified by Euler's formula V − E + F = 2 (a facet missed through
/// round-off breaks it) and H V ≤ d; std::nullopt when the certificate fails.
std::optional<detail::VertexSum> minkowski_sum_3d(const Polytope& P, const Polytope& Q) {
  const Eigen::MatrixXd &V = P.vertices(), &W = Q.vertices();
  const double scale = detail::extent_of(V) + detail::extent_of(W);
  const double tol = 1e-9 * scale;
  const std::vector<Edge> ep = edges_of(P, tol), eq = edges_of(Q, tol);
  std::vector<Eigen::Vector3d> normals;
  const auto add_normal = [&](const Eigen::Vector3d& c) {
    for (const Eigen::Vector3d& n : normals)
      if (n.dot(c) > 1 - 1e-12) return;
    normals.push_back(c);
  };
  for (Eigen::Index k = 0; k < P.H().rows(); ++k) add_normal(P.H().row(k).transpose());
  for (Eigen::Index k = 0; k < Q.H().rows(); ++k) add_normal(Q.H().row(k).transpose());
  for (const Edge& e : ep) {
    const Eigen::Vector3d mid = e.n1 + e.n2;
    for (const Edge& f : eq) {
      Eigen::Vector3d c = e.u.cross(f.u);
      const double norm = c.norm();
      if (norm < 1e-9) continue;  // parallel edges make no facet of their own
      c /= norm;
      if (c.dot(mid) < 0) c = -c;  // the arc of e is shorter than a half circle
      if (in_normal_cone(e, c) && in_normal_cone(f, c)) add_normal(c);
    }
  }
  Eigen::Matrix3Xd C(3, static_cast<Eigen::Index>(normals.size()));
  for (std::size_t k = 0; k < normals.size(); ++k) C.col(static_cast<Eigen::Index>(k)) = normals[k];
  Eigen::MatrixXd DP(V.cols(), C.cols()), DQ(W.cols(), C.cols());
  DP.noalias() = V.transpose().lazyProduct(C);  // coefficient-wise: 3-long dot products
  DQ.noalias() = W.transpose().lazyProduct(C);
  // The facets, and the incidences (vertex sum, facet) of the sums on them, flat.
  std::vector<Eigen::Vector3d> facet_normals;
  std::vector<double> offsets;
  Eigen::MatrixXi point_of = Eigen::MatrixXi::Constant(V.cols(), W.cols(), -1);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> points;
  std::vector<std::pair<int, int>> incidence;  // (point, facet)
  std::vector<Eigen::Index> fp, fq;
  for (Eigen::Index k = 0; k < C.cols(); ++k) {
    const double hp = DP.col(k).maxCoeff(), hq = DQ.col(k).maxCoeff();
    fp.clear();
    fq.clear();
    for (Eigen::Index i = 0; i < V.cols(); ++i)
      if (DP(i, k) >= hp - tol) fp.push_back(i);
    for (Eigen::Index j = 0; j < W.cols(); ++j)
      if (DQ(j, k) >= hq - tol) fq.push_back(j);
    if (!spans_a_plane(V, fp, W, fq, tol)) continue;  // a supporting plane through an edge or vertex
    const int facet = static_cast<int>(facet_normals.size());
    facet_normals.push_back(C.col(k));
    offsets.push_back(hp + hq);
    for (const Eigen::Index i : fp)
      for (const Eigen::Index j : fq) {
        int& id = point_of(i, j);
        if (id < 0) {
          id = static_cast<int>(points.size());
          points.emplace_back(i, j);
        }
        incidence.emplace_back(id, facet);
      }
  }
  // each point's facets, contiguous and in facet order: on[first[id] .. first[id + 1])
  std::vector<std::size_t> first(points.size() + 1, 0);
  for (const auto& [id, facet] : incidence) ++first[static_cast<std::size_t>(id) + 1];
  for (std::size_t id = 0; id < points.size(); ++id) first[id + 1] += first[id];
  std::vector<int> on(incidence.size());
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (const auto& [id, facet] : incidence) on[next[static_cast<std::size_t>(id)]++] = facet;
  std::vector<std::size_t> vertices;
  std::size_t incidences = 0;
  for (std::size_t id = 0; id < points.size(); ++id) {
    const std::size_t count = first[id + 1] - first[id];
    if (span_space(facet_normals, on.data() + first[id], count)) {
      vertices.push_back(id);
      incidences += count;
    }
  }
  const long euler = static_cast<long>(vertices.size()) - static_cast<long>(incidences / 2) +
                     static_cast<long>(facet_normals.size());
  if (incidences % 2 != 0 || euler != 2) return std::nullopt;
  Eigen::MatrixXd S(3, static_cast<Eigen::Index>(vertices.size()));
  detail::VertexSum out;
  out.pairs.resize(2, S.cols());
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const auto& [i, j] = points[vertices[k]];
    S.col(static_cast<Eigen::Index>(k)) = V.col(i) + W.col(j);
    out.pairs.col(static_cast<Eigen::Index>(k)) << i, j;
  }
  Eigen::MatrixXd H(static_cast<Eigen::Index>(facet_normals.size()), 3);
  Eigen::VectorXd d(H.rows());
  for (Eigen::Index k = 0; k < H.rows(); ++k) {
    H.row(k) = facet_normals[static_cast<std::size_t>(k)].transpose();
    d(k) = offsets[static_cast<std::size_t>(k)];
  }
  if (((H.lazyProduct(S).colwise() - d).array() > 1e-7 * scale).any()) return std::nullopt;
  // each facet's fan over the vertices on it (the incidences just certified)
  std::vector<std::vector<int>> facet_vertices(facet_normals.size());
  for (std::size_t k = 0; k < vertices.size(); ++k)
    for (std::size_t e = first[vertices[k]]; e < first[vertices[k] + 1]; ++e)
      facet_vertices[static_cast<std::size_t>(on[e])].push_back(static_cast<int>(k));
  std::vector<Eigen::Vector3i> triangles;
  for (std::size_t f = 0; f < facet_vertices.size(); ++f)
    detail::triangulate_facet(S, facet_normals[f], facet_vertices[f], triangles);
  out.polytope = detail::full_dimensional_polytope(std::move(S), std::move(H), std::move(d),
                                                           detail::to_matrix(triangles));
  return out;
}

}  // namespace

namespace detail {

VertexSum minkowski_sum_pairs(const std::string& where, const Polytope& P, const Polytope& Q,
                              double tolerance) {
  if (P.dim() == 3 && P.is_full_dimensional() && Q.is_full_dimensional())
    if (std::optional<VertexSum> S = minkowski_sum_3d(P, Q)) return std::move(*S);
  // All pairwise sums, in blocks of Q's vertices: conv ∪_blocks conv(V ⊕ W_block), each block
  // keeping only its hull's vertices.
  const Eigen::MatrixXd &V = P.vertices(), &W = Q.vertices();
  const Eigen::Index block = std::max<Eigen::Index>(1, 100000 / V.cols());
  std::vector<std::pair<Eigen::Index, Eigen::Index>> kept, sums;
  for (Eigen::Index begin = 0; begin < W.cols(); begin += block) {
    const Eigen::Index end = std::min(W.cols(), begin + block);
    sums.clear();
    for (Eigen::Index j = begin; j < end; ++j)
      for (Eigen::Index i = 0; i < V.cols(); ++i) sums.emplace_back(i, j);
    VertexSum partial = hull_of_sums(where, V, W, sums, tolerance);
    if (begin == 0 && end == W.cols()) return partial;
    for (Eigen::Index k = 0; k < partial.pairs.cols(); ++k) kept.emplace_back(partial.pairs(0, k), partial.pairs(1, k));
  }
  return hull_of_sums(where, V, W, kept, tolerance);
}

}  // namespace detail

Polytope minkowski_sum(const Polytope& P, const Polytope& Q, const HullOptions& options) {
  const std::string where = "minkowski_sum";
  detail::check_operands(where, P, Q);
  checks::non_negative(where, "options.tolerance", options.tolerance);
  return detail::minkowski_sum_pairs(where, P, Q, options.tolerance).polytope;
}

}  // namespace capkit
