#include "capkit/capacity/geometry/polytope.hpp"

#include "capkit/capacity/checks.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <limits>
#include "error_message.hpp"

namespace capkit {
namespace {

using capkit::testing::message_of;


// The cube [-1, 1]^3 in both forms.
Eigen::MatrixXd cube_vertices() {
  Eigen::MatrixXd V(3, 8);
  for (int j = 0; j < 8; ++j) V.col(j) << (j & 1 ? 1 : -1), (j & 2 ? 1 : -1), (j & 4 ? 1 : -1);
  return V;
}
Eigen::MatrixXd cube_H() {
  Eigen::MatrixXd H(6, 3);
  H << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  return H;
}

TEST(Polytope, FromBothFormsKeepsVertexOrderAndTriangulatesOutward) {
  const Eigen::MatrixXd V = cube_vertices();
  const Polytope P = Polytope::from_vertices_and_halfspaces(V, cube_H(), Eigen::VectorXd::Ones(6));
  EXPECT_EQ(P.dim(), 3);
  EXPECT_EQ(P.affine_dim(), 3);
  EXPECT_EQ(P.vertices(), V);
  ASSERT_EQ(P.faces().rows(), 12);  // two triangles per square
  // Outward orientation: the triangle normals point away from the centre (0), and the signed
  // volume of the closed mesh is the cube's 8.
  double volume = 0;
  for (Eigen::Index k = 0; k < P.faces().rows(); ++k) {
    const Eigen::Vector3d a = V.col(P.faces()(k, 0)), b = V.col(P.faces()(k, 1)), c = V.col(P.faces()(k, 2));
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0);
    volume += a.dot(b.cross(c)) / 6;
  }
  EXPECT_NEAR(volume, 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(support(P, Eigen::Vector3d(1, 2, -3)), 6.0);
  EXPECT_EQ(support_point(P, Eigen::Vector3d(1, 2, -3)), Eigen::VectorXd(Eigen::Vector3d(1, 1, -1)));
  EXPECT_TRUE(contains(P, Eigen::Vector3d(1, 1, 1)));
  EXPECT_TRUE(contains(P, Eigen::Vector3d(1 + 1e-10, 0, 0)));
  EXPECT_FALSE(contains(P, Eigen::Vector3d(1 + 1e-6, 0, 0)));
}

TEST(Polytope, TwoDimensionalBoundaryIsCounterClockwise) {
  Eigen::MatrixXd V(2, 4);
  V << 1, -1, 1, -1, 1, -1, -1, 1;  // (1,1) (-1,-1) (1,-1) (-1,1)
  Eigen::MatrixXd H(4, 2);
  H << 1, 0, -1, 0, 0, 1, 0, -1;
  const Polytope P = Polytope::from_vertices_and_halfspaces(V, H, Eigen::VectorXd::Ones(4));
  ASSERT_EQ(P.boundary().size(), 4);
  double area2 = 0;  // shoelace: positive for counter-clockwise
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = V.col(P.boundary()(k)), b = V.col(P.boundary()((k + 1) % 4));
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area2, 8.0, 1e-12);
  EXPECT_EQ(P.faces().rows(), 0);
}

TEST(Polytope, FromBothFormsErrorsNameTheArgument) {
  const Eigen::MatrixXd V = cube_vertices();
  const Eigen::MatrixXd H = cube_H();
  const Eigen::VectorXd d = Eigen::VectorXd::Ones(6);
  const std::string f = "Polytope::from_vertices_and_halfspaces: ";
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(Eigen::MatrixXd(3, 0), H, d); }),
            f + "argument 'V' is 3x0, expected at least one vertex of dimension >= 1");
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(V, H.leftCols(2), d); }),
            f + "argument 'H' has 2 columns, expected 3 (the rows of V)");
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(V, H, d.head(5)); }),
            f + "argument 'd' has size 5, expected 6 (the rows of H)");
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(V, 2 * H, d); }),
            f + "argument 'H' row 0 has norm 2, expected unit-norm rows");
  Eigen::MatrixXd bad_V = V;
  bad_V(2, 5) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(bad_V, H, d); }),
            f + "argument 'V' has a non-finite entry inf at (2, 5), expected finite numbers");
  Eigen::MatrixXi faces(1, 3);
  faces << 0, 1, 8;
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(V, H, d, faces); }),
            f + "argument 'faces' has index 8 at (0, 2), expected 0 to 7 (the columns of V)");
  EXPECT_EQ(message_of([&] { (void)Polytope::from_vertices_and_halfspaces(V, H, d, Eigen::MatrixXi::Zero(2, 2)); }),
            f + "argument 'faces' is 2x2, expected k x 3 (triangles)");
  const Polytope P = Polytope::from_vertices_and_halfspaces(V, H, d);
  EXPECT_EQ(message_of([&] { (void)support(P, Eigen::Vector2d(1, 0)); }),
            "support: argument 'c' has size 2, expected 3 (the dimension of P)");
  EXPECT_EQ(message_of([&] { (void)support(Polytope(), Eigen::Vector2d(1, 0)); }),
            "support: argument 'P' is a default-constructed placeholder, expected a polytope");
  EXPECT_EQ(message_of([&] { (void)contains(P, Eigen::Vector3d(0, 0, 0), -1); }),
            "contains: argument 'tolerance' is -1, expected a finite number >= 0");
}

}  // namespace
}  // namespace capkit
