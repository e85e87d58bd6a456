// The force polytopes of a human and a robot together, against hand-computed volumes and supports.
#include "capkit/capacity/metrics/cooperation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/geometry/volume.hpp"
#include "error_message.hpp"

namespace capkit::metrics {
namespace {

using Eigen::MatrixXd;

using capkit::testing::expect_message;

MatrixXd cube(double half) {
  MatrixXd V(3, 8);
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 3; ++i) V(i, c) = (c >> i) & 1 ? half : -half;
  return V;
}

TEST(CooperationPolytopes, PolytopesOfThePairByHand) {
  const Polytope human = Polytope::from_vertices(cube(10)), robot = Polytope::from_vertices(cube(5));
  const CooperativeForcePolytopes p = cooperative_force_polytopes(human, robot);
  EXPECT_NEAR(p.human_volume, 8000, 1e-6);
  EXPECT_NEAR(p.robot_volume, 1000, 1e-6);
  EXPECT_NEAR(p.together_volume, 27000, 1e-6);
  EXPECT_NEAR(p.volume_ratio, 8, 1e-9);
  EXPECT_EQ(p.together.num_vertices(), 8);
  EXPECT_NEAR(support(p.together, Eigen::Vector3d(1, 1, 1)), 45, 1e-9);
  EXPECT_EQ(p.human.num_vertices(), 8);
}

TEST(CooperationPolytopes, VolumesInOneTwoAndThreeDimensions) {
  // 2-D: triangle (0,0),(1,0),(0,1) ⊕ unit square = [0,2]² without the corner x + y > 3: area 3.5.
  MatrixXd tri(2, 3), sq(2, 4);
  tri << 0, 1, 0, 0, 0, 1;
  sq << 0, 1, 1, 0, 0, 0, 1, 1;
  const CooperativeForcePolytopes p2 =
      cooperative_force_polytopes(Polytope::from_vertices(tri), Polytope::from_vertices(sq));
  EXPECT_NEAR(p2.human_volume, 0.5, 1e-12);
  EXPECT_NEAR(p2.robot_volume, 1, 1e-12);
  EXPECT_NEAR(p2.together_volume, 3.5, 1e-12);
  EXPECT_NEAR(p2.volume_ratio, 0.5, 1e-12);
  // 1-D: [−1, 2] ⊕ [3, 4] = [2, 6].
  MatrixXd a(1, 2), b(1, 2);
  a << -1, 2;
  b << 3, 4;
  const CooperativeForcePolytopes p1 =
      cooperative_force_polytopes(Polytope::from_vertices(a), Polytope::from_vertices(b));
  EXPECT_NEAR(p1.together_volume, 4, 1e-12);
  EXPECT_NEAR(p1.volume_ratio, 3, 1e-12);
  // A flat robot polytope has no volume: the ratio is infinite.
  MatrixXd square3(3, 4);
  square3 << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  const CooperativeForcePolytopes flat = cooperative_force_polytopes(
      Polytope::from_vertices(cube(1)), Polytope::from_vertices(square3));
  EXPECT_EQ(flat.robot_volume, 0);
  EXPECT_TRUE(std::isinf(flat.volume_ratio));
  EXPECT_NEAR(flat.together_volume, 3 * 3 * 2, 1e-9);  // [−1,2]² × [−1,1]
  // A tetrahedron: volume 1/6 (oracle for the face orientation).
  MatrixXd tet(3, 4);
  tet << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_NEAR(volume(Polytope::from_vertices(tet)), 1.0 / 6.0, 1e-12);
}

TEST(CooperationPolytopes, PolytopeArgumentsAreChecked) {
  const Polytope c = Polytope::from_vertices(cube(1));
  MatrixXd sq(2, 4);
  sq << 0, 1, 1, 0, 0, 0, 1, 1;
  expect_message([&] { (void)cooperative_force_polytopes(Polytope(), c); },
                 "cooperative_force_polytopes: argument 'human' is a placeholder");
  expect_message([&] { (void)cooperative_force_polytopes(c, Polytope::from_vertices(sq)); },
                 "cooperative_force_polytopes: argument 'robot' has dimension 2, expected 3");
  expect_message([&] { (void)cooperative_force_polytopes(c, c, {}, 10); },
                 "cooperative_force_polytopes: argument 'robot' has 8 vertices: 8 x 8 vertex sums "
                 "exceed max_vertex_pairs = 10");
}

}  // namespace
}  // namespace capkit::metrics
