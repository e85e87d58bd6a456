#include "capkit/capacity/geometry/minkowski_sum.hpp"

#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/geometry/volume.hpp"
#include "geometry/geometry_test_util.hpp"
#include "algorithms/zonotope_oracles.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace capkit {
namespace {

using testing::message_of;
using testing::random_unit;
using testing::sphere_points;

void expect_support_is_sum(const Polytope& P, const Polytope& Q, const Polytope& S, std::mt19937& rng,
                            bool check_vertices = true) {
  const double eps = 1e-9 * (extent(P) + extent(Q));
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd c = random_unit(P.dim(), rng);
    EXPECT_NEAR(support(S, c), support(P, c) + support(Q, c), eps);
    EXPECT_NEAR(testing::lp_support(S.H(), S.d(), c), support(P, c) + support(Q, c), 1e-7 * extent(S));
  }
  if (!check_vertices) return;  // O(n_S n_P n_Q)
  // Every vertex of S is a sum of vertices.
  for (Eigen::Index j = 0; j < S.num_vertices(); ++j) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < P.num_vertices(); ++i)
      best = std::min(best, (Q.vertices().colwise() + P.vertices().col(i) - S.vertices().col(j).replicate(1, Q.num_vertices()))
                                .colwise().norm().minCoeff());
    EXPECT_LE(best, eps);
  }
}

TEST(MinkowskiSum, SupportIsTheSumOfSupports) {
  std::mt19937 rng(31);
  for (Eigen::Index dim = 2; dim <= 4; ++dim) {
    const Polytope P = Polytope::from_vertices(sphere_points(dim, 12, 5, rng));
    const Polytope Q = Polytope::from_vertices(0.3 * sphere_points(dim, 9, 5, rng));
    expect_support_is_sum(P, Q, minkowski_sum(P, Q), rng);
  }
}

TEST(MinkowskiSum, BoxesAddSidesAndSegmentsSweep) {
  Eigen::MatrixXd unit(2, 4), other(2, 4);
  unit << 0, 1, 0, 1, 0, 0, 1, 1;
  other << 0, 2, 0, 2, 0, 0, 3, 3;
  const Polytope S = minkowski_sum(Polytope::from_vertices(unit), Polytope::from_vertices(other));
  EXPECT_EQ(S.num_vertices(), 4);
  EXPECT_NEAR(volume(S), 3.0 * 4.0, 1e-12);
  // Square ⊕ segment in 3-D: a prism of volume area × height.
  Eigen::MatrixXd square(3, 4), segment(3, 2);
  square << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0;
  segment << 0, 0.5, 0, 0, 0, 2;
  const Polytope prism = minkowski_sum(Polytope::from_vertices(square), Polytope::from_vertices(segment));
  EXPECT_TRUE(prism.is_full_dimensional());
  EXPECT_EQ(prism.num_vertices(), 8);
  EXPECT_NEAR(volume(prism), 2.0, 1e-12);
}

// The 3-D path keeps only the vertex sums the Gauss-map overlay allows: it must give the hull of
// all n_P · n_Q sums (brute force) — on random hulls, on boxes and rotated boxes (parallel edges
// and facets, the degenerate overlays) and on slab polytopes {f | lo ≤ Jᵀf ≤ hi} (robot force
// polytopes).
TEST(MinkowskiSum, ThreeDimensionalSumEqualsTheHullOfAllPairwiseSums) {
  std::mt19937 rng(33);
  const auto brute = [](const Polytope& P, const Polytope& Q) {
    Eigen::MatrixXd sums(3, P.num_vertices() * Q.num_vertices());
    for (Eigen::Index i = 0; i < P.num_vertices(); ++i)
      for (Eigen::Index j = 0; j < Q.num_vertices(); ++j)
        sums.col(i * Q.num_vertices() + j) = P.vertices().col(i) + Q.vertices().col(j);
    return Polytope::from_vertices(sums);
  };
  const auto box = [](const Eigen::Matrix3d& R, const Eigen::Vector3d& half) {
    Eigen::MatrixXd V(3, 8);
    for (int k = 0; k < 8; ++k)
      V.col(k) = R * Eigen::Vector3d((k & 1 ? 1 : -1) * half(0), (k & 2 ? 1 : -1) * half(1),
                                     (k & 4 ? 1 : -1) * half(2));
    return Polytope::from_vertices(V);
  };
  const auto slabs = [&](int n) {  // {f | −1 ≤ Jᵀ f ≤ 1 + r}
    Eigen::MatrixXd H(2 * n, 3);
    Eigen::VectorXd d(2 * n);
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd j = random_unit(3, rng);
      H.row(2 * k) = j.transpose();
      H.row(2 * k + 1) = -j.transpose();
      d(2 * k) = 1 + std::uniform_real_distribution<double>(0, 1)(rng);
      d(2 * k + 1) = 1;
    }
    return Polytope::from_halfspaces(H, d);
  };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<std::pair<Polytope, Polytope>> cases = {
      {box(I, {1, 2, 3}), box(I, {0.5, 0.5, 2})},      // all edges parallel: a box
      {box(I, {1, 2, 3}), box(R, {0.5, 1, 0.2})},      // a generic zonotope
      {box(R, {1, 1, 1}), Polytope::from_vertices(sphere_points(3, 20, 0, rng))},
      {slabs(7), slabs(7)},
      {slabs(7), slabs(6)}};
  // P ⊕ P (every facet and edge parallel to its twin), P ⊕ 2P, and P ⊕ P turned by tiny angles
  // (nearly parallel facets, the numerically delicate overlay).
  const Polytope S7 = slabs(7);
  cases.emplace_back(S7, S7);
  cases.emplace_back(S7, Polytope::from_vertices(2 * S7.vertices()));
  for (const double angle : {1e-3, 1e-6, 1e-9}) {
    const Eigen::Matrix3d T = Eigen::AngleAxisd(angle, Eigen::Vector3d(3, 1, 2).normalized()).toRotationMatrix();
    cases.emplace_back(S7, Polytope::from_vertices(T * S7.vertices()));
  }
  // Operands of very different sizes (the small one within the tolerance of the large one's extent).
  cases.emplace_back(box(R, {1e6, 2e6, 3e6}), Polytope::from_vertices(1e-3 * sphere_points(3, 20, 0, rng)));
  cases.emplace_back(Polytope::from_vertices(1e-9 * sphere_points(3, 20, 0, rng)), box(I, {1, 1, 1}));
  for (int k = 0; k < 6; ++k)
    cases.emplace_back(Polytope::from_vertices(sphere_points(3, 4 + 6 * k, 0, rng)),
                       Polytope::from_vertices(0.4 * sphere_points(3, 30 - 4 * k, 0, rng)));
  for (const auto& [P, Q] : cases) {
    const Polytope S = minkowski_sum(P, Q), B = brute(P, Q);
    EXPECT_LE(hausdorff_distance(S, B), 1e-9 * extent(B));
    // The two forms of the sum describe one set: every vertex on or inside every facet, and the
    // H-form's support (an LP) equals the vertices'.
    EXPECT_LE(((S.H() * S.vertices()).colwise() - S.d()).maxCoeff(), 1e-9 * extent(B));
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd c = random_unit(3, rng);
      EXPECT_NEAR(testing::lp_support(S.H(), S.d(), c), support(B, c), 1e-7 * extent(B));
    }
    EXPECT_NEAR(volume(S), volume(B), 1e-9 * volume(B));
    testing::expect_closed_outward_mesh(S);  // the facet fans over the certified incidences
    EXPECT_TRUE(S.is_full_dimensional());
    EXPECT_LE((S.affine_hull().origin - S.vertices().rowwise().mean()).norm(), 1e-15 * extent(B));
  }
}

TEST(MinkowskiSum, LargeOperandsAreSummedInBlocks) {
  std::mt19937 rng(32);
  const Polytope P = Polytope::from_vertices(sphere_points(2, 400, 0, rng));
  const Polytope Q = Polytope::from_vertices(0.5 * sphere_points(2, 300, 0, rng));  // 120 000 sums
  expect_support_is_sum(P, Q, minkowski_sum(P, Q), rng, false);
}

TEST(MinkowskiSum, ErrorsNameTheArgument) {
  const Polytope P = Polytope::from_vertices(Eigen::MatrixXd::Identity(2, 2));
  const Polytope Q = Polytope::from_vertices(Eigen::MatrixXd::Identity(3, 3));
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)minkowski_sum(P, Q); }),
            "minkowski_sum: argument 'Q' has dimension 3, expected 2 (the dimension of P)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)minkowski_sum(Polytope(), Q); }),
            "minkowski_sum: argument 'P' is a default-constructed placeholder, expected a polytope");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)minkowski_sum(P, P, HullOptions{-1}); }),
            "minkowski_sum: argument 'options.tolerance' is -1, expected a finite number >= 0");
}

}  // namespace
}  // namespace capkit
