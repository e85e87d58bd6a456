#include "capkit/capacity/geometry/intersection.hpp"

#include "capkit/capacity/geometry/volume.hpp"
#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

namespace capkit {
namespace {

using testing::message_of;
using testing::random_unit;
using testing::sphere_points;

TEST(Intersection, SupportIsBelowBothAndEqualsTheStackedLp) {
  std::mt19937 rng(41);
  for (Eigen::Index dim = 2; dim <= 4; ++dim) {
    const Polytope P = Polytope::from_vertices(sphere_points(dim, 15, 0, rng));
    Eigen::MatrixXd shifted = sphere_points(dim, 15, 0, rng);
    shifted.row(0).array() += 0.5;
    const Polytope Q = Polytope::from_vertices(shifted);
    const Polytope I = intersection(P, Q);
    Eigen::MatrixXd H(P.H().rows() + Q.H().rows(), dim);
    H << P.H(), Q.H();
    Eigen::VectorXd d(H.rows());
    d << P.d(), Q.d();
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd c = random_unit(dim, rng);
      const double h = support(I, c);
      EXPECT_LE(h, support(P, c) + 1e-9);
      EXPECT_LE(h, support(Q, c) + 1e-9);
      EXPECT_NEAR(h, testing::lp_support(H, d, c), 1e-8);
    }
    for (Eigen::Index j = 0; j < I.num_vertices(); ++j) {
      EXPECT_TRUE(contains(P, I.vertices().col(j), 1e-8));
      EXPECT_TRUE(contains(Q, I.vertices().col(j), 1e-8));
    }
  }
}

TEST(Intersection, OverlappingBoxesAndTouchingBoxes) {
  Eigen::MatrixXd a(3, 8), b(3, 8);
  for (int j = 0; j < 8; ++j) {
    a.col(j) << (j & 1), (j & 2 ? 1 : 0), (j & 4 ? 1 : 0);
    b.col(j) = a.col(j) + Eigen::Vector3d(0.5, 0.25, -0.5);
  }
  const Polytope A = Polytope::from_vertices(a);
  const Polytope overlap = intersection(A, Polytope::from_vertices(b));
  EXPECT_NEAR(volume(overlap), 0.5 * 0.75 * 0.5, 1e-9);
  EXPECT_EQ(overlap.num_vertices(), 8);
  // Boxes sharing the face x = 1: the intersection is that unit square, a flat polytope.
  const Polytope touching = intersection(A, Polytope::from_vertices(a.colwise() + Eigen::Vector3d(1, 0, 0)));
  EXPECT_EQ(touching.affine_dim(), 2);
  EXPECT_EQ(touching.num_vertices(), 4);
  for (Eigen::Index j = 0; j < 4; ++j) EXPECT_NEAR(touching.vertices()(0, j), 1.0, 1e-9);
  EXPECT_EQ(volume(touching), 0.0);
  // Sharing only the corner (1, 1, 1): a point.
  const Polytope corner = intersection(A, Polytope::from_vertices(a.colwise() + Eigen::Vector3d(1, 1, 1)));
  EXPECT_EQ(corner.affine_dim(), 0);
  EXPECT_TRUE(corner.vertices().isApprox(Eigen::MatrixXd(Eigen::Vector3d(1, 1, 1)), 1e-8));
}

TEST(Intersection, EmptyIntersectionsThrowEmptySet) {
  Eigen::MatrixXd a(2, 3);
  a << 0, 1, 0, 0, 0, 1;
  const Polytope P = Polytope::from_vertices(a);
  const Polytope Q = Polytope::from_vertices(a.array() + 2.0);
  EXPECT_EQ(message_of<EmptySet>([&] { (void)intersection(P, Q); }),
            "intersection: P and Q do not intersect (their stacked half-spaces are infeasible)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)intersection(P, Polytope::from_vertices(Eigen::MatrixXd::Identity(3, 3))); }),
            "intersection: argument 'Q' has dimension 3, expected 2 (the dimension of P)");
}

TEST(Intersection, ScaledProblemsGiveScaledAnswers) {
  std::mt19937 rng(42);
  const Eigen::MatrixXd p = sphere_points(3, 30, 0, rng), q = sphere_points(3, 30, 0, rng).array() + 0.3;
  const Polytope reference = intersection(Polytope::from_vertices(p), Polytope::from_vertices(q));
  for (double s : {1e-9, 1e9}) {
    const Polytope I = intersection(Polytope::from_vertices(s * p), Polytope::from_vertices(s * q));
    EXPECT_EQ(I.num_vertices(), reference.num_vertices());
    EXPECT_TRUE(testing::same_point_sets(I.vertices() / s, reference.vertices(), 1e-8));
  }
}

}  // namespace
}  // namespace capkit
