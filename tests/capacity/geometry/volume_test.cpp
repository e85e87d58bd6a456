#include "capkit/capacity/geometry/volume.hpp"

#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace capkit {
namespace {

double factorial(Eigen::Index n) { return n <= 1 ? 1.0 : static_cast<double>(n) * factorial(n - 1); }

TEST(Volume, BoxesSimplicesAndCrossPolytopesMatchClosedForms) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.2, 3.0);
  for (Eigen::Index dim = 1; dim <= 6; ++dim) {
    SCOPED_TRACE("dim " + std::to_string(dim));
    // Box with sides a_i: prod a_i.
    Eigen::VectorXd a(dim), lo(dim);
    for (Eigen::Index i = 0; i < dim; ++i) {
      a(i) = u(rng);
      lo(i) = u(rng) - 1.5;
    }
    Eigen::MatrixXd box(dim, Eigen::Index(1) << dim);
    for (Eigen::Index j = 0; j < box.cols(); ++j)
      for (Eigen::Index i = 0; i < dim; ++i) box(i, j) = lo(i) + ((j >> i) & 1 ? a(i) : 0.0);
    EXPECT_NEAR(volume(Polytope::from_vertices(box)), a.prod(), 1e-12 * a.prod());
    // Simplex conv{v_0..v_dim}: |det(v_i − v_0)| / dim!.
    Eigen::MatrixXd S(dim, dim + 1);
    for (Eigen::Index i = 0; i < S.size(); ++i) S(i) = u(rng);
    const double simplex = std::abs((S.rightCols(dim).colwise() - S.col(0)).determinant()) / factorial(dim);
    EXPECT_NEAR(volume(Polytope::from_vertices(S)), simplex, 1e-10 * simplex);
    // Cross-polytope conv{±r_i e_i}: 2^dim prod r_i / dim!.
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(dim, 2 * dim);
    for (Eigen::Index i = 0; i < dim; ++i) {
      X(i, 2 * i) = a(i);
      X(i, 2 * i + 1) = -a(i);
    }
    const double cross = std::pow(2.0, static_cast<double>(dim)) * a.prod() / factorial(dim);
    EXPECT_NEAR(volume(Polytope::from_vertices(X)), cross, 1e-12 * cross);
    // The same through the H-form.
    const Polytope from_h = Polytope::from_halfspaces(Polytope::from_vertices(X).H(), Polytope::from_vertices(X).d());
    EXPECT_NEAR(volume(from_h), cross, 1e-9 * cross);
  }
}

TEST(Volume, LowerDimensionalSetsHaveZeroVolumeAndScalingIsExact) {
  Eigen::MatrixXd flat(3, 4);
  flat << 0, 1, 0, 1, 0, 0, 1, 1, 2, 2, 2, 2;
  EXPECT_EQ(volume(Polytope::from_vertices(flat)), 0.0);
  std::mt19937 rng(22);
  const Eigen::MatrixXd points = testing::sphere_points(3, 50, 10, rng);
  const double reference = volume(Polytope::from_vertices(points));
  for (double s : {1e-9, 1e9}) EXPECT_NEAR(volume(Polytope::from_vertices(s * points)) / (s * s * s), reference, 1e-12 * reference);
  EXPECT_EQ(testing::message_of<InvalidArgument>([] { (void)volume(Polytope()); }),
            "volume: argument 'P' is a default-constructed placeholder, expected a polytope");
}

}  // namespace
}  // namespace capkit
