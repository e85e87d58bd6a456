#include "capkit/capacity/geometry/planar.hpp"

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "geometry/geometry_test_util.hpp"
#include "random_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace capkit {
namespace {

using testing::message_of;
using testing::random_matrix;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

TEST(ConvexHull2d, HoldsEveryPointTurnsLeftAndMatchesQhull) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix2Xd points = random_matrix(rng, 2, 5 + 3 * trial);
    const Eigen::Matrix2Xd hull = convex_hull_2d(points);
    ASSERT_GE(hull.cols(), 3);
    for (Eigen::Index i = 0; i < hull.cols(); ++i) {
      const Eigen::Vector2d a = hull.col(i), b = hull.col((i + 1) % hull.cols());
      EXPECT_GT(cross(a, b, hull.col((i + 2) % hull.cols())), 0) << "a strict left turn at every vertex";
      for (Eigen::Index j = 0; j < points.cols(); ++j) EXPECT_GE(cross(a, b, points.col(j)), -1e-12);
    }
    // The same vertices as the general hull (Qhull), every one an input point.
    EXPECT_EQ(point_set_hausdorff_distance(hull, Polytope::from_vertices(points).vertices()), 0.0);
  }
}

TEST(ConvexHull2d, DropsCollinearAndRepeatedPointsKeepsFewAsGiven) {
  Eigen::Matrix2Xd square(2, 9);
  square << 0, 1, 1, 0, 0.5, 1, 0.5, 0, 1,  //
      0, 0, 1, 1, 0, 0.5, 1, 0.5, 1;
  Eigen::Matrix2Xd expected(2, 4);  // counter-clockwise from the lowest x, then y
  expected << 0, 1, 1, 0,  //
      0, 0, 1, 1;
  EXPECT_EQ(convex_hull_2d(square), expected);
  Eigen::Matrix2Xd two(2, 2);
  two << 3, 1,  //
      0, 2;
  Eigen::Matrix2Xd sorted(2, 2);
  sorted << 1, 3,  //
      2, 0;
  EXPECT_EQ(convex_hull_2d(two), sorted);
  EXPECT_EQ(convex_hull_2d(Eigen::Matrix2Xd(2, 0)).cols(), 0);
}

TEST(ConvexHull2d, RefusesNonFinitePoints) {
  Eigen::Matrix2Xd points = Eigen::Matrix2Xd::Zero(2, 3);
  points(1, 2) = NAN;
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)convex_hull_2d(points); }),
            "convex_hull_2d: argument 'points' has a non-finite entry nan at (1, 2), expected finite numbers");
}

// The ellipse's support in every direction d is the ellipsoid's in the direction aᵀd₁ + bᵀd₂
// (closed form, support(Ellipsoid)): the image under x ↦ (aᵀx, bᵀx), for any a, b.
TEST(ProjectedEllipse, SupportIsTheEllipsoidsAlongTheMappedDirection) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d G = random_matrix(rng, 3, 3);
    const Eigen::Matrix3d S = G * G.transpose();
    const Eigen::Vector3d a = random_matrix(rng, 3, 1), b = random_matrix(rng, 3, 1);
    const Ellipse2d e = projected_ellipse(S, a, b);
    EXPECT_NEAR(e.major_axis.norm(), 1.0, 1e-12);
    EXPECT_GE(e.major_radius, e.minor_radius);
    const Eigen::Vector2d minor_axis(-e.major_axis.y(), e.major_axis.x());
    const Ellipsoid E = Ellipsoid::from_shape_matrix(Eigen::Vector3d::Zero(), S);
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * M_PI * k / 16;
      const Eigen::Vector2d d(std::cos(t), std::sin(t));
      const double ellipse_support = std::hypot(e.major_radius * e.major_axis.dot(d),
                                                e.minor_radius * minor_axis.dot(d));
      EXPECT_NEAR(ellipse_support, support(E, d.x() * a + d.y() * b), 1e-9 * (1 + e.major_radius));
    }
  }
}

TEST(ProjectedEllipse, ShadowOfAFlatEllipsoidAndErrors) {
  const Eigen::Matrix3d S = Eigen::Vector3d(4, 1, 0).asDiagonal();  // radii 2, 1, 0
  const Ellipse2d top = projected_ellipse(S, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_NEAR(top.major_radius, 2, 1e-15);
  EXPECT_NEAR(top.minor_radius, 1, 1e-15);
  EXPECT_NEAR(std::abs(top.major_axis.x()), 1, 1e-15);
  const Ellipse2d side = projected_ellipse(S, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(side.major_radius, 1, 1e-15);
  EXPECT_EQ(side.minor_radius, 0);  // a segment
  EXPECT_EQ(message_of<InvalidArgument>(
                [&] { (void)projected_ellipse(S, Eigen::Vector3d(0, INFINITY, 0), Eigen::Vector3d::UnitZ()); }),
            "projected_ellipse: argument 'a' has a non-finite entry inf at (1, 0), expected finite numbers");
}

}  // namespace
}  // namespace capkit
