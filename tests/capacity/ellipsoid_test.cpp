#include "capkit/capacity/geometry/ellipsoid.hpp"

#include "capkit/capacity/checks.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>
#include "error_message.hpp"

namespace capkit {
namespace {

using capkit::testing::message_of;


Eigen::MatrixXd random_rotation(Eigen::Index n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

Ellipsoid random_ellipsoid(Eigen::Index n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 3.0);
  Eigen::VectorXd c(n), r(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    c(i) = u(rng) - 1.5;
    r(i) = u(rng);
  }
  return Ellipsoid(c, random_rotation(n, rng), r);
}

TEST(Ellipsoid, BoundaryPointsSatisfyTheEquation) {
  std::mt19937 rng(1);
  for (Eigen::Index n = 1; n <= 6; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    const Eigen::Index count = n == 1 ? 2 : 200;
    const Eigen::MatrixXd X = boundary_points(E, count);
    ASSERT_EQ(X.rows(), n);
    ASSERT_EQ(X.cols(), count);
    // (x - c)^T S^{-1} (x - c) = 1 on the boundary.
    const Eigen::MatrixXd S_inv = E.shape_matrix().inverse();
    for (Eigen::Index j = 0; j < count; ++j) {
      const Eigen::VectorXd y = X.col(j) - E.center();
      EXPECT_NEAR(y.dot(S_inv * y), 1.0, 1e-9) << "dim " << n << " point " << j;
      EXPECT_TRUE(contains(E, X.col(j)));
      EXPECT_FALSE(contains(E, E.center() + 1.001 * y));
    }
  }
}

TEST(Ellipsoid, BoundaryPointsAreDeterministic) {
  std::mt19937 rng(2);
  for (Eigen::Index n = 2; n <= 5; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    EXPECT_EQ(boundary_points(E, 50), boundary_points(E, 50));
  }
}

TEST(Ellipsoid, SupportMatchesClosedFormAndSamples) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (Eigen::Index n = 2; n <= 3; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    const Eigen::MatrixXd X = boundary_points(E, 20000);
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd c(n);
      for (Eigen::Index i = 0; i < n; ++i) c(i) = g(rng);
      // Closed form: h(c) = c^T center + sqrt(c^T S c).
      const double h = support(E, c);
      EXPECT_NEAR(h, c.dot(E.center()) + std::sqrt(c.dot(E.shape_matrix() * c)), 1e-12 * (1 + std::abs(h)));
      const double sampled = (c.transpose() * X).maxCoeff();
      EXPECT_LE(sampled, h + 1e-12);
      EXPECT_GE(sampled, h - 1e-2 * c.norm());  // dense samples come close to the maximum
      const Eigen::VectorXd p = support_point(E, c);
      EXPECT_NEAR(c.dot(p), h, 1e-12 * (1 + std::abs(h)));
      EXPECT_TRUE(contains(E, p));
    }
  }
}

TEST(Ellipsoid, DegenerateRadiiGiveAFlatSet) {
  const Eigen::Vector3d c(1, 2, 3);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Ellipsoid E(c, R, Eigen::Vector3d(2, 1, 0));
  EXPECT_TRUE(contains(E, c + 1.9 * R.col(0)));
  EXPECT_FALSE(contains(E, c + 0.01 * R.col(2)));  // off the plane of the flat ellipse
  EXPECT_NEAR(support(E, R.col(2)), c.dot(R.col(2)), 1e-14);
  const Eigen::MatrixXd X = boundary_points(E, 100);
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    EXPECT_NEAR(R.col(2).dot(X.col(j) - c), 0.0, 1e-12);
    EXPECT_TRUE(contains(E, X.col(j)));
  }
  const Ellipsoid point(c, R, Eigen::Vector3d::Zero());
  EXPECT_TRUE(contains(point, c));
  EXPECT_FALSE(contains(point, c + Eigen::Vector3d(0, 0, 1e-3)));
  EXPECT_EQ(support_point(point, Eigen::Vector3d(1, 0, 0)), Eigen::VectorXd(c));
}

TEST(Ellipsoid, FromShapeMatrixRecoversRadiiAndAxes) {
  std::mt19937 rng(4);
  const Ellipsoid E = random_ellipsoid(4, rng);
  const Ellipsoid F = Ellipsoid::from_shape_matrix(E.center(), E.shape_matrix());
  EXPECT_TRUE(F.shape_matrix().isApprox(E.shape_matrix(), 1e-12));
  for (Eigen::Index i = 0; i + 1 < F.dim(); ++i) EXPECT_GE(F.radii()(i), F.radii()(i + 1));
  Eigen::VectorXd sorted = E.radii();
  std::sort(sorted.data(), sorted.data() + sorted.size(), std::greater<double>());
  EXPECT_TRUE(F.radii().isApprox(sorted, 1e-12));
  // A rank-deficient J J^T (a velocity ellipsoid at a singularity) gives a zero radius.
  Eigen::MatrixXd J(3, 2);
  J << 1, 0, 0, 1, 1, 1;
  const Ellipsoid flat = Ellipsoid::from_shape_matrix(Eigen::Vector3d::Zero(), J * J.transpose());
  EXPECT_NEAR(flat.radii()(2), 0.0, 1e-7);
}

TEST(Ellipsoid, ErrorsNameTheArgument) {
  const Eigen::Vector3d c(0, 0, 0);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_EQ(message_of([&] { Ellipsoid(c, I, Eigen::Vector3d(1, -1, 1)); }),
            "Ellipsoid: argument 'radii' has -1 at index 1, expected radii >= 0");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, 2 * I, Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'axes' is not orthonormal (max |R^T R - I| = 3), expected unit "
            "orthogonal columns");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, Eigen::Matrix2d::Identity(), Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'axes' is 2x2, expected 3x3 (dim x dim, dim = size of 'center')");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, I, Eigen::Vector2d(1, 1)); }),
            "Ellipsoid: argument 'radii' has size 2, expected 3 (the size of 'center')");
  EXPECT_EQ(message_of([&] { Ellipsoid(Eigen::VectorXd(0), Eigen::MatrixXd(0, 0), Eigen::VectorXd(0)); }),
            "Ellipsoid: argument 'center' is empty, expected dimension >= 1");
  Eigen::Vector3d nan_c(0, std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(message_of([&] { Ellipsoid(nan_c, I, Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'center' has a non-finite entry nan at (1, 0), expected finite numbers");
  Eigen::Matrix3d S = I;
  S(0, 1) = 0.5;
  EXPECT_EQ(message_of([&] { (void)Ellipsoid::from_shape_matrix(c, S); }),
            "Ellipsoid::from_shape_matrix: argument 'S' is not symmetric (max |S - S^T| = 0.5)");
  EXPECT_EQ(message_of([&] { (void)Ellipsoid::from_shape_matrix(c, -I); }),
            "Ellipsoid::from_shape_matrix: argument 'S' has eigenvalue -1, expected positive "
            "semi-definite");
  const Ellipsoid E(c, I, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(message_of([&] { (void)support(E, Eigen::Vector2d(1, 0)); }),
            "support: argument 'c' has size 2, expected 3 (the dimension of the ellipsoid)");
  EXPECT_EQ(message_of([&] { (void)contains(E, c, -1); }),
            "contains: argument 'tolerance' is -1, expected a finite number >= 0");
  EXPECT_EQ(message_of([&] { (void)boundary_points(E, 0); }),
            "boundary_points: argument 'count' is 0, expected count >= 1");
  const Ellipsoid segment(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1));
  EXPECT_EQ(message_of([&] { (void)boundary_points(segment, 3); }),
            "boundary_points: argument 'count' is 3, expected 2 in 1-D (the two ends)");
}

}  // namespace
}  // namespace capkit
