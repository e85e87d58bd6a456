#pragma once
// Oracles shared by the zonotope / force-polytope tests: closed-form supports, brute-force vertex
// sets, and mesh checks. Independent of the algorithms under test.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit::testing {

/// h(u) = max {uᵀB y | y in box} in closed form.
inline double zonotope_support(const Eigen::MatrixXd& B, const Eigen::VectorXd& lo,
                               const Eigen::VectorXd& hi, const Eigen::VectorXd& u) {
  const Eigen::VectorXd p = B.transpose() * u;
  double s = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) s += std::max(p(i) * lo(i), p(i) * hi(i));
  return s;
}

/// All 2^L box corners mapped through B (dim × 2^L).
inline Eigen::MatrixXd mapped_corners(const Eigen::MatrixXd& B, const Eigen::VectorXd& lo,
                                      const Eigen::VectorXd& hi) {
  const Eigen::Index L = B.cols();
  Eigen::MatrixXd P(B.rows(), Eigen::Index{1} << L);
  for (Eigen::Index c = 0; c < P.cols(); ++c) {
    Eigen::VectorXd y(L);
    for (Eigen::Index i = 0; i < L; ++i) y(i) = ((c >> i) & 1) ? hi(i) : lo(i);
    P.col(c) = B * y;
  }
  return P;
}

/// Brute force: every point of {x | lo <= A x <= hi} where m independent limits are active.
inline Eigen::MatrixXd section_vertices_brute_force(const Eigen::MatrixXd& A,
                                                    const Eigen::VectorXd& lo,
                                                    const Eigen::VectorXd& hi) {
  const Eigen::Index n = A.rows(), m = A.cols();
  std::vector<Eigen::VectorXd> out;
  const double size = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  for (Eigen::Index mask = 0; mask < (Eigen::Index{1} << n); ++mask) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < n; ++i)
      if ((mask >> i) & 1) rows.push_back(i);
    if (static_cast<Eigen::Index>(rows.size()) != m) continue;
    Eigen::MatrixXd S(m, m);
    for (Eigen::Index j = 0; j < m; ++j) S.row(j) = A.row(rows[j]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
    if (lu.rank() < m) continue;
    for (Eigen::Index side = 0; side < (Eigen::Index{1} << m); ++side) {
      Eigen::VectorXd r(m);
      for (Eigen::Index j = 0; j < m; ++j) r(j) = ((side >> j) & 1) ? hi(rows[j]) : lo(rows[j]);
      const Eigen::VectorXd x = lu.solve(r);
      const Eigen::VectorXd b = A * x;
      if (((b - lo).array() >= -1e-9 * size).all() && ((hi - b).array() >= -1e-9 * size).all()) {
        bool dup = false;
        for (const auto& o : out) dup = dup || (o - x).norm() <= 1e-9 * (1 + x.norm());
        if (!dup) out.push_back(x);
      }
    }
  }
  Eigen::MatrixXd V(m, static_cast<Eigen::Index>(out.size()));
  for (std::size_t j = 0; j < out.size(); ++j) V.col(static_cast<Eigen::Index>(j)) = out[j];
  return V;
}

/// Every column of P is within tol of some column of Q, and vice versa (the same point sets).
inline void expect_same_point_sets(const Eigen::MatrixXd& P, const Eigen::MatrixXd& Q, double tol) {
  ASSERT_EQ(P.rows(), Q.rows());
  EXPECT_EQ(P.cols(), Q.cols());
  auto covered = [&](const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
    for (Eigen::Index i = 0; i < X.cols(); ++i) {
      double best = INFINITY;
      for (Eigen::Index j = 0; j < Y.cols(); ++j) best = std::min(best, (X.col(i) - Y.col(j)).norm());
      EXPECT_LE(best, tol) << "point " << i << " = " << X.col(i).transpose() << " unmatched";
    }
  };
  covered(P, Q);
  covered(Q, P);
}

/// H, d describe the hull of the vertices: every vertex inside, every facet touched by >= dim
/// vertices, unit rows.
inline void expect_consistent_forms(const Polytope& P, double tol) {
  const Eigen::MatrixXd slack =
      (-(P.H() * P.vertices())).colwise() + P.d();  // d - H v, m × n
  const double scale = extent(P);
  EXPECT_GE(slack.minCoeff(), -tol * scale);
  for (Eigen::Index f = 0; f < P.H().rows(); ++f) {
    EXPECT_NEAR(P.H().row(f).norm(), 1.0, 1e-12);
    Eigen::Index touching = 0;
    for (Eigen::Index v = 0; v < P.num_vertices(); ++v) touching += slack(f, v) <= tol * scale;
    EXPECT_GE(touching, P.affine_dim()) << "facet " << f;
  }
}

/// The 3-D faces form a closed, consistently outward-oriented triangle mesh on the facets.
inline void expect_closed_outward_mesh(const Polytope& P) {
  const Eigen::MatrixXi& F = P.faces();
  ASSERT_GT(F.rows(), 0);
  std::map<std::pair<int, int>, int> edges;
  const Eigen::Vector3d centre = P.vertices().rowwise().mean();
  double area = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector3d a = P.vertices().col(F(t, 0)), b = P.vertices().col(F(t, 1)),
                          c = P.vertices().col(F(t, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += n.norm();
    EXPECT_GT(n.dot((a + b + c) / 3 - centre), 0) << "triangle " << t << " points inwards";
    for (int j = 0; j < 3; ++j) ++edges[{F(t, j), F(t, (j + 1) % 3)}];
  }
  for (const auto& [e, count] : edges) {
    EXPECT_EQ(count, 1) << "edge used twice in one direction";
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "open edge " << e.first << "-" << e.second;
  }
  EXPECT_GT(area, 0);
}

}  // namespace capkit::testing
