#include "capkit/capacity/geometry/hausdorff_distance.hpp"

#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

namespace capkit {
namespace {

using testing::message_of;
using testing::random_unit;
using testing::sphere_points;

// Independent oracle: the exact distance from x to a point of a triangle (Ericson, Real-Time
// Collision Detection, 5.1.5), and to a 3-D polytope as the min over its boundary triangles
// (0 inside).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double oracle_distance(const Polytope& P, const Eigen::Vector3d& x) {
  if (((P.H() * x - P.d()).array() <= 0).all()) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < P.faces().rows(); ++k)
    best = std::min(best, (x - closest_on_triangle(x, P.vertices().col(P.faces()(k, 0)), P.vertices().col(P.faces()(k, 1)),
                                                   P.vertices().col(P.faces()(k, 2))))
                              .norm());
  return best;
}

TEST(Distance, MatchesTheTriangleOracleOutsideAndIsZeroInside) {
  std::mt19937 rng(61);
  const Polytope P = Polytope::from_vertices(sphere_points(3, 40, 0, rng));
  std::uniform_real_distribution<double> u(0.0, 3.0);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d x = u(rng) * random_unit(3, rng);
    const Eigen::VectorXd y = closest_point(P, x);
    EXPECT_NEAR(distance(P, x), oracle_distance(P, x), 1e-12);
    EXPECT_TRUE(contains(P, y, 1e-9));
    // Optimality: x − y is a normal of P at y (max over P of (x − y)·z is attained at y).
    EXPECT_LE(support(P, x - y) - (x - y).dot(y), 1e-12);
  }
}

TEST(Distance, PointsOnVerticesEdgesAndFacesOfACube) {
  Eigen::MatrixXd V(3, 8);
  for (int j = 0; j < 8; ++j) V.col(j) << (j & 1 ? 1 : -1), (j & 2 ? 1 : -1), (j & 4 ? 1 : -1);
  const Polytope cube = Polytope::from_vertices(V);
  EXPECT_NEAR(distance(cube, Eigen::Vector3d(3, 0, 0)), 2.0, 1e-14);             // facet
  EXPECT_NEAR(distance(cube, Eigen::Vector3d(2, 2, 0)), std::sqrt(2.0), 1e-14);  // edge
  EXPECT_NEAR(distance(cube, Eigen::Vector3d(2, 2, 2)), std::sqrt(3.0), 1e-14);  // vertex
  EXPECT_EQ(distance(cube, Eigen::Vector3d(0.5, -0.5, 0.9)), 0.0);
  // A segment and a point (lower-dimensional polytopes).
  Eigen::MatrixXd seg(2, 2);
  seg << 0, 2, 0, 0;
  EXPECT_NEAR(distance(Polytope::from_vertices(seg), Eigen::Vector2d(1, 3)), 3.0, 1e-14);
  EXPECT_NEAR(distance(Polytope::from_vertices(seg), Eigen::Vector2d(-3, 4)), 5.0, 1e-14);
}

TEST(Hausdorff, ExactAtVerticesAndNeverBeatenByDenseSamples) {
  std::mt19937 rng(62);
  for (int trial = 0; trial < 5; ++trial) {
    const Polytope P = Polytope::from_vertices(sphere_points(3, 12, 0, rng));
    Eigen::MatrixXd q = sphere_points(3, 10, 0, rng);
    q.row(0).array() += 0.4;
    const Polytope Q = Polytope::from_vertices(1.2 * q);
    const double h = hausdorff_distance(P, Q);
    double vertices = 0;
    for (Eigen::Index j = 0; j < P.num_vertices(); ++j) vertices = std::max(vertices, oracle_distance(Q, P.vertices().col(j)));
    for (Eigen::Index j = 0; j < Q.num_vertices(); ++j) vertices = std::max(vertices, oracle_distance(P, Q.vertices().col(j)));
    EXPECT_NEAR(h, vertices, 1e-12);
    // Dense random points of P and Q (convex combinations) never exceed it, and come close.
    std::uniform_real_distribution<double> u(0, 1);
    double sampled = 0;
    for (const auto& [A, B] : {std::pair<const Polytope*, const Polytope*>{&P, &Q}, {&Q, &P}})
      for (int k = 0; k < 2000; ++k) {
        Eigen::VectorXd w(A->num_vertices());
        for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = std::pow(u(rng), 8);  // near vertices
        const Eigen::Vector3d x = A->vertices() * (w / w.sum());
        sampled = std::max(sampled, oracle_distance(*B, x));
      }
    EXPECT_LE(sampled, h + 1e-12);
    EXPECT_GE(sampled, 0.8 * h);
    // Support-function identity for convex sets: d_H = max_{|c|=1} |h_P(c) − h_Q(c)| (sampled).
    double by_support = 0;
    for (int k = 0; k < 20000; ++k) {
      const Eigen::VectorXd c = random_unit(3, rng);
      by_support = std::max(by_support, std::abs(support(P, c) - support(Q, c)));
    }
    EXPECT_LE(by_support, h + 1e-12);
    EXPECT_GE(by_support, 0.95 * h);
  }
}

TEST(Hausdorff, IdentitiesTranslatesAndDilates) {
  std::mt19937 rng(63);
  const Eigen::MatrixXd V = sphere_points(4, 30, 0, rng);
  const Polytope P = Polytope::from_vertices(V);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(V.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::MatrixXd permuted(V.rows(), V.cols());
  for (Eigen::Index j = 0; j < V.cols(); ++j) permuted.col(j) = V.col(order[static_cast<std::size_t>(j)]);
  EXPECT_EQ(hausdorff_distance(P, Polytope::from_vertices(permuted)), 0.0);
  const Eigen::Vector4d t(0.1, -0.2, 0.05, 0.3);
  EXPECT_NEAR(hausdorff_distance(P, Polytope::from_vertices(V.colwise() + Eigen::VectorXd(t))), t.norm(), 1e-12);
  // d_H(P, λP) = (λ − 1) max_j ‖v_j‖ when 0 ∈ P.
  const double rmax = V.colwise().norm().maxCoeff();
  EXPECT_NEAR(hausdorff_distance(P, Polytope::from_vertices(1.25 * V)), 0.25 * rmax, 1e-12);
  // Scale invariant.
  EXPECT_NEAR(hausdorff_distance(Polytope::from_vertices(1e-9 * V), Polytope::from_vertices(1e-9 * (V.colwise() + Eigen::VectorXd(t)))),
              1e-9 * t.norm(), 1e-21);
}

TEST(Hausdorff, ErrorsNameTheArgument) {
  const Polytope P = Polytope::from_vertices(Eigen::MatrixXd::Identity(2, 2));
  const Polytope Q = Polytope::from_vertices(Eigen::MatrixXd::Identity(3, 3));
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)hausdorff_distance(P, Q); }),
            "hausdorff_distance: argument 'Q' has dimension 3, expected 2 (the dimension of P)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)hausdorff_distance(P, Polytope()); }),
            "hausdorff_distance: argument 'Q' is a default-constructed placeholder, expected a polytope");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)distance(P, Eigen::Vector3d(0, 0, 0)); }),
            "distance: argument 'x' has size 3, expected 2 (the dimension of P)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)closest_point(P, Eigen::Vector2d(0, NAN)); }),
            "closest_point: argument 'x' has a non-finite entry nan at (1, 0), expected finite numbers");
}

// The point-set distance against its definition, written out for small sets.
TEST(PointSetHausdorff, DefinitionOrderRepeatsAndErrors) {
  Eigen::MatrixXd X(2, 1), Y(2, 2);
  X << 0, 0;
  Y << 0, 3,  //
      0, 4;
  EXPECT_EQ(point_set_hausdorff_distance(X, Y), 5.0);  // Y's (3, 4) is 5 from X; X's 0 is in Y
  EXPECT_EQ(point_set_hausdorff_distance(Y, X), 5.0);
  std::mt19937 rng(11);
  const Eigen::MatrixXd V = sphere_points(3, 12, 0, rng);
  Eigen::MatrixXd shuffled(3, 14);
  shuffled << V.rightCols(6), V.leftCols(6), V.col(0), V.col(7);  // another order, two repeats
  EXPECT_EQ(point_set_hausdorff_distance(V, shuffled), 0.0);
  const Eigen::Vector3d t(0.1, -0.2, 0.05);
  EXPECT_NEAR(point_set_hausdorff_distance(V, V.colwise() + t), t.norm(), 1e-15);
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)point_set_hausdorff_distance(X, Eigen::MatrixXd(2, 0)); }),
            "point_set_hausdorff_distance: argument 'Y' has no column, expected at least one point");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)point_set_hausdorff_distance(X, V); }),
            "point_set_hausdorff_distance: argument 'Y' has dimension 3, expected 2 (the dimension of X)");
}

}  // namespace
}  // namespace capkit
