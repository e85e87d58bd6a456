#include "capkit/capacity/geometry/affine_hull.hpp"

#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

namespace capkit {
namespace {

TEST(AffineHull, RecoversRandomSubspacesAtAnyScale) {
  std::mt19937 rng(81);
  std::normal_distribution<double> g;
  for (Eigen::Index k = 0; k <= 5; ++k)
    for (double scale : {1e-9, 1.0, 1e9}) {
      Eigen::MatrixXd A(5, 5);
      for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(rng);
      const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
      const Eigen::MatrixXd U = Q.leftCols(k);
      Eigen::MatrixXd T(k, 20);
      for (Eigen::Index i = 0; i < T.size(); ++i) T(i) = g(rng);
      const Eigen::VectorXd o = Eigen::VectorXd::Constant(5, 0.7);
      const Eigen::MatrixXd points = scale * ((U * T).colwise() + o);
      const AffineHull hull = affine_hull(points);
      ASSERT_EQ(hull.basis.cols(), k) << "scale " << scale;
      EXPECT_TRUE((hull.basis.transpose() * hull.basis).isApprox(Eigen::MatrixXd::Identity(k, k), 1e-12));
      // Same subspace: the projector onto it is the same, and every point is o + U t.
      if (k > 0) {
        EXPECT_TRUE((hull.basis * hull.basis.transpose()).isApprox(U * U.transpose(), 1e-9));
      }
      const Eigen::MatrixXd centred = points.colwise() - hull.origin;
      EXPECT_LE((centred - hull.basis * (hull.basis.transpose() * centred)).norm(), 1e-10 * scale);
    }
}

TEST(AffineHull, NoiseBelowTheToleranceIsFlattened) {
  Eigen::MatrixXd square(3, 4);
  square << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1e-12;  // the last corner 1e-12 off the plane
  EXPECT_EQ(affine_hull(square).basis.cols(), 2);
  EXPECT_EQ(affine_hull(square, 0.0).basis.cols(), 3);
  EXPECT_EQ(testing::message_of<InvalidArgument>([] { (void)affine_hull(Eigen::MatrixXd(2, 0)); }),
            "affine_hull: argument 'points' is 2x0, expected at least one point of dimension >= 1");
  EXPECT_EQ(testing::message_of<InvalidArgument>([&] { (void)affine_hull(square, -1.0); }),
            "affine_hull: argument 'tolerance' is -1, expected a finite number >= 0");
}

}  // namespace
}  // namespace capkit
