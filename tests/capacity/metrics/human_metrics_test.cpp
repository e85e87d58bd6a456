#include "capkit/capacity/metrics/human_metrics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "algorithms/zonotope_oracles.hpp"
#include "random_matrix.hpp"
#include "error_message.hpp"

namespace capkit::metrics::human {
namespace {

using capkit::testing::random_matrix;
using capkit::testing::message_of;


struct Arm {
  Eigen::MatrixXd J, N, M;
  Eigen::VectorXd F_min, F_max;
};
Arm random_arm(std::mt19937& rng, Eigen::Index joints, Eigen::Index muscles) {
  Arm a;
  a.J = random_matrix(rng, 3, joints);
  a.N = 0.05 * random_matrix(rng, joints, muscles);
  const Eigen::MatrixXd R = random_matrix(rng, joints, joints);
  a.M = R * R.transpose() + 0.2 * Eigen::MatrixXd::Identity(joints, joints);
  a.F_min = Eigen::VectorXd::LinSpaced(muscles, 0, 5);
  a.F_max = Eigen::VectorXd::LinSpaced(muscles, 100, 900);
  return a;
}

TEST(HumanMetrics, JointTorqueAndAccelerationPolytopesAreTheExactZonotopes) {
  std::mt19937 rng(5);
  const Arm a = random_arm(rng, 4, 12);
  const CapacityPolytope<HpsmReport> t = joint_torques_polytope(a.N.topRows(3), a.F_min, a.F_max);
  const CapacityPolytope<HpsmReport> acc = acceleration_polytope(a.J, a.N, a.M, a.F_min, a.F_max);
  const Eigen::MatrixXd B = a.J * a.M.inverse() * a.N;
  std::normal_distribution<double> g;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    EXPECT_NEAR(support(t.polytope, u), testing::zonotope_support(a.N.topRows(3), a.F_min, a.F_max, u), 1e-9);
    EXPECT_NEAR(support(acc.polytope, u), testing::zonotope_support(B, a.F_min, a.F_max, u),
                1e-9 * extent(acc.polytope));
  }
  EXPECT_LE((a.N.topRows(3) * t.inputs.muscle_forces - t.polytope.vertices()).norm(), 1e-9);
  EXPECT_LE((t.inputs.joint_torques - t.polytope.vertices()).norm(), 1e-9);
  EXPECT_LE((B * acc.inputs.muscle_forces - acc.polytope.vertices()).norm(), 1e-9 * extent(acc.polytope));
  EXPECT_LE((a.N * acc.inputs.muscle_forces - acc.inputs.joint_torques).norm(), 1e-9);
  testing::expect_closed_outward_mesh(acc.polytope);
  // 4-D joint torque polytope: the generic zonotope counts 2·C(12, 3) facets
  const CapacityPolytope<HpsmReport> t4 = joint_torques_polytope(a.N, a.F_min, a.F_max);
  EXPECT_EQ(t4.polytope.H().rows(), 2 * 220);
  EXPECT_EQ(message_of([&] { (void)joint_torques_polytope(a.N, a.F_max, a.F_min); }),
            "joint_torques_polytope: argument 'F_max' is 0 at index 0, below 'F_min' = 100; expected "
            "F_min <= F_max (limits are never swapped)");
  EXPECT_EQ(message_of([&] { (void)acceleration_polytope(a.J, a.N.topRows(3), a.M, a.F_min, a.F_max); }),
            "acceleration_polytope: argument 'N' is 3x12, expected 4x12 (rows: the columns of J)");
}

TEST(HumanMetrics, EllipsoidBoundariesSatisfyTheirDefinitions) {
  std::mt19937 rng(6);
  const Arm a = random_arm(rng, 5, 10);
  const Eigen::VectorXd dl_max = Eigen::VectorXd::LinSpaced(10, 0.1, 0.5);
  const Ellipsoid v = velocity_ellipsoid(a.J, a.N, dl_max);
  const Ellipsoid acc = acceleration_ellipsoid(a.J, a.N, a.M, a.F_max);
  const Ellipsoid f = force_ellipsoid(a.J, a.N, a.F_max);
  // velocity: x on the boundary ⇔ min {‖W⁻¹ Nᵀ q̇‖ : J q̇ = x} = 1, i.e. xᵀ (J K⁻¹ Jᵀ)⁻¹ x = 1
  const Eigen::MatrixXd K = a.N * dl_max.cwiseInverse().cwiseAbs2().asDiagonal() * a.N.transpose();
  const Eigen::MatrixXd S = a.J * K.inverse() * a.J.transpose();
  for (Eigen::Index i = 0; i < 100; ++i) {
    const Eigen::VectorXd x = boundary_points(v, 100).col(i);
    EXPECT_NEAR(x.dot(S.ldlt().solve(x)), 1.0, 1e-8);
  }
  // acceleration: the least ‖W⁻¹F‖ with J M⁻¹ N F = x is 1
  const Eigen::MatrixXd BW = a.J * a.M.inverse() * a.N * a.F_max.asDiagonal();
  const Eigen::MatrixXd X = boundary_points(acc, 100);
  for (Eigen::Index i = 0; i < X.cols(); ++i)
    EXPECT_NEAR(BW.completeOrthogonalDecomposition().solve(X.col(i)).norm(), 1.0, 1e-8);
  // force: the least ‖W⁻¹F‖ with N F = Jᵀ f is 1
  const Eigen::MatrixXd NW = a.N * a.F_max.asDiagonal();
  const Eigen::MatrixXd F = boundary_points(f, 100);
  for (Eigen::Index i = 0; i < F.cols(); ++i)
    EXPECT_NEAR(NW.completeOrthogonalDecomposition().solve(a.J.transpose() * F.col(i)).norm(), 1.0, 1e-8);
  // unbounded / bad input
  Eigen::MatrixXd N0 = a.N;
  N0.row(4).setZero();  // a joint no muscle crosses
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)velocity_ellipsoid(a.J, N0, dl_max); }),
            "velocity_ellipsoid: the velocity ellipsoid is unbounded: argument 'N' has rank < 5 (its "
            "rows), so some joint velocity stretches no muscle");
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(a.J, N0, a.F_max); }),
            "force_ellipsoid: argument 'N' has rank < 5 (its rows): some joint torque no muscle produces");
  Eigen::MatrixXd Jr = a.J;
  Jr.row(1) = 2 * Jr.row(0);
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)force_ellipsoid(Jr, a.N, a.F_max); }),
            "force_ellipsoid: the force ellipsoid is unbounded: argument 'J' has rank < 3 (its rows), "
            "so a force in its left null space costs no joint torque");
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(a.J, a.N, Eigen::VectorXd::Zero(10)); }),
            "force_ellipsoid: argument 'F_max' is 0 at index 0, expected limits > 0");
}

}  // namespace
}  // namespace capkit::metrics::human
