// The rank rule of capkit/capacity/numerical_rank.hpp: relative to the largest singular value,
// so the rank of a matrix does not change with its units, and the named exceptions to it.
#include "capkit/capacity/numerical_rank.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "random_matrix.hpp"

namespace capkit {
namespace {

using testing::random_matrix;

Eigen::VectorXd singular_values(const Eigen::MatrixXd& A) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
}

TEST(NumericalRank, ProductsOfKnownRankAtAnyScale) {
  std::mt19937 rng(5);
  for (int r = 0; r <= 4; ++r) {
    const Eigen::MatrixXd A = random_matrix(rng, 6, r) * random_matrix(rng, r, 7);  // rank r
    for (const double scale : {1e-100, 1e-6, 1.0, 1e6, 1e100})
      EXPECT_EQ(numerical_rank(singular_values(scale * A)), r) << "rank " << r << " at scale " << scale;
  }
}

TEST(NumericalRank, TheRuleAndItsParameters) {
  const Eigen::Vector4d sigma(2.0, 1.0, 3e-10, 1e-10);  // decreasing
  EXPECT_EQ(numerical_rank(sigma), 3);          // 3e-10 > 1e-10 · 2, 1e-10 is not
  EXPECT_EQ(numerical_rank(sigma, 1e-6), 2);
  EXPECT_EQ(numerical_rank(sigma, ellipsoid_rank_tolerance), 4);
  EXPECT_EQ(numerical_rank(Eigen::VectorXd::Zero(3)), 0);
  EXPECT_EQ(numerical_rank(Eigen::VectorXd(0)), 0);
  EXPECT_EQ(numerical_rank(Eigen::Vector2d(1.0, 0.0), 0.0), 1);  // zero never counts
  EXPECT_EQ(rank_above(sigma, 0.5), 2);                          // an absolute floor
  EXPECT_EQ(rank_above(sigma, 0.0), 4);
}

}  // namespace
}  // namespace capkit
