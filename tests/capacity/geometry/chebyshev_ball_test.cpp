#include "capkit/capacity/geometry/chebyshev_ball.hpp"

#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

namespace capkit {
namespace {

using testing::message_of;

TEST(ChebyshevBall, LiesInsideAndTouchesAtLeastDimPlusOneFacets) {
  std::mt19937 rng(51);
  for (Eigen::Index dim = 2; dim <= 5; ++dim) {
    const Polytope P = Polytope::from_vertices(testing::sphere_points(dim, 20, 0, rng));
    const ChebyshevBall ball = chebyshev_ball(P);
    ASSERT_GT(ball.radius, 0);
    // Inside: every facet at distance >= r from the centre (rows are unit).
    const Eigen::VectorXd gap = P.d() - P.H() * ball.center;
    EXPECT_GE(gap.minCoeff(), ball.radius - 1e-9);
    // Optimal: touches >= dim + 1 facets (generic position), and no larger ball fits (LP oracle:
    // the same ball grown by 1e-6 violates some facet).
    EXPECT_GE(((gap.array() - ball.radius).abs() < 1e-8).count(), dim + 1);
    EXPECT_LT((gap.array() - ball.radius * (1 + 1e-6)).minCoeff(), 0);
    // Unnormalised rows give the same ball.
    const ChebyshevBall scaled = chebyshev_ball(3.0 * P.H(), 3.0 * P.d());
    EXPECT_NEAR(scaled.radius, ball.radius, 1e-9);
  }
}

TEST(ChebyshevBall, BoxAndLowerDimensionalSet) {
  Eigen::MatrixXd H(4, 2);
  H << 1, 0, -1, 0, 0, 1, 0, -1;
  const ChebyshevBall box = chebyshev_ball(H, Eigen::Vector4d(3, -1, 10, 10));  // [1, 3] × [-10, 10]
  EXPECT_NEAR(box.radius, 1.0, 1e-12);
  EXPECT_NEAR(box.center(0), 2.0, 1e-12);
  const ChebyshevBall flat = chebyshev_ball(H, Eigen::Vector4d(1, -1, 1, 1));  // {1} × [-1, 1]
  EXPECT_NEAR(flat.radius, 0.0, 1e-9);
  EXPECT_NEAR(flat.center(0), 1.0, 1e-9);
  const Eigen::Vector4d tiny(3e-9, -1e-9, 10e-9, 10e-9);
  EXPECT_NEAR(chebyshev_ball(H, tiny).radius, 1e-9, 1e-20);
}

TEST(ChebyshevBall, ExactDataGiveAnExactCentre) {
  // The cube -0.5 <= x_i <= 1.5: the centre is 0.5 and the radius 1, both representable; the
  // polished vertex of the LP hits them to the last bit (CLP alone is within 1e-12).
  Eigen::MatrixXd H(6, 3);
  H << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  Eigen::VectorXd d(6);
  d << 1.5, 1.5, 1.5, 0.5, 0.5, 0.5;
  const ChebyshevBall ball = chebyshev_ball(H, d);
  EXPECT_EQ(ball.center, Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(ball.radius, 1.0);
  // A box whose centre is not unique ([1, 3] x [-10, 10] in the other test) keeps a centre of the
  // LP's; a simplex, whose centre is unique and irrational, equals the LP's within round-off and
  // stays inside (both checked against the plain LP bound r = min_i (d_i - H_i c)).
  Eigen::MatrixXd S(4, 3);
  S << -1, 0, 0, 0, -1, 0, 0, 0, -1, 1, 1, 1;
  Eigen::VectorXd e(4);
  e << 0, 0, 0, 1;
  const ChebyshevBall simplex = chebyshev_ball(S, e);
  const double expected = 1.0 / (3.0 + std::sqrt(3.0));  // r = (1 - 3r) / sqrt(3)
  EXPECT_NEAR(simplex.radius, expected, 1e-15);
  EXPECT_NEAR((Eigen::Vector3d::Constant(expected) - simplex.center).cwiseAbs().maxCoeff(), 0, 1e-15);
  const Eigen::VectorXd gap = (e - S * simplex.center).cwiseQuotient(S.rowwise().norm());
  EXPECT_GE(gap.minCoeff(), simplex.radius - 1e-15);
}

TEST(ChebyshevBall, EmptyUnboundedAndInvalidInputsAreReported) {
  Eigen::MatrixXd H(2, 1);
  H << 1, -1;
  EXPECT_EQ(message_of<EmptySet>([&] { (void)chebyshev_ball(H, Eigen::Vector2d(0, -1)); }),
            "chebyshev_ball: the set {x | H x <= d} is empty (the Chebyshev-ball LP is infeasible)");
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)chebyshev_ball(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(0, 0)); }),
            "chebyshev_ball: the set {x | H x <= d} is unbounded (it holds balls of any radius)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)chebyshev_ball(H, Eigen::Vector3d(0, 0, 0)); }),
            "chebyshev_ball: argument 'd' has size 3, expected 2 (the rows of H)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)chebyshev_ball(Polytope()); }),
            "chebyshev_ball: argument 'P' is a default-constructed placeholder, expected a polytope");
}

}  // namespace
}  // namespace capkit
