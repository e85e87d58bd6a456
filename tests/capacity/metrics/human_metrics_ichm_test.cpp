// Human capacity polytopes by ICHM: physical checks (gravity bias), oracles (brute force, Ipopt,
// the original constraints) and input errors.
#include "capkit/capacity/metrics/human_metrics_ichm.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/algorithms/support_check.hpp"
#include "algorithms/ichm_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace capkit::metrics::human {
namespace {

using capkit::testing::message_of;
using capkit::testing::random_matrix;

// A one-link planar arm (length l, angle 0: horizontal) with two antagonist muscles. Holding it
// still against gravity, the muscles must also supply τ_g = m g l/2; the hand can push up less
// than down.
TEST(HumanForcePolytope, GravityBiasLeavesLessUpwardThanDownwardForce) {
  const double l = 0.3, mass = 2.0, g = 9.81;
  Eigen::MatrixXd J(2, 1);
  J << 0.0, l;  // the hand at (l, 0) moves vertically: ∂y/∂q = l
  Eigen::MatrixXd N(1, 2);
  N << 0.02, -0.02;  // flexor, extensor moment arms (m)
  const Eigen::Vector2d F_min(0, 0), F_max(500, 500);
  const Eigen::VectorXd tau_bias = Eigen::VectorXd::Constant(1, mass * g * l / 2);
  // J has rank 1 < 2: the horizontal force costs no torque → unbounded, said so.
  EXPECT_THROW(static_cast<void>(force_polytope(J, N, F_min, F_max, tau_bias)), UnboundedSet);
  EXPECT_NE(message_of([&] { static_cast<void>(force_polytope(J, N, F_min, F_max, tau_bias)); })
                .find("force_polytope: the set is unbounded: J (2 × 1) has rank 1 < 2"),
            std::string::npos);
  // The vertical force alone (1-D): an interval [down, up].
  const Eigen::MatrixXd Jv = J.bottomRows(1);
  const CapacityPolytope<IchmReport> r = force_polytope(Jv, N, F_min, F_max, tau_bias, IchmOptions{0.0});
  const double up = r.polytope.vertices().maxCoeff(), down = -r.polytope.vertices().minCoeff();
  const double tau_max = 0.02 * 500;
  EXPECT_NEAR(up, (tau_max - tau_bias(0)) / l, 1e-9 * up);
  EXPECT_NEAR(down, (tau_max + tau_bias(0)) / l, 1e-9 * down);
  EXPECT_LT(up, down);
  // Without bias the two are equal.
  const CapacityPolytope<IchmReport> free = force_polytope(Jv, N, F_min, F_max, Eigen::VectorXd(), IchmOptions{0.0});
  EXPECT_NEAR(free.polytope.vertices().maxCoeff(), -free.polytope.vertices().minCoeff(), 1e-9);
  // The muscle forces at each vertex balance: N F = Jᵀ f + τ_bias.
  for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j)
    EXPECT_NEAR((N * r.inputs.muscle_forces.col(j))(0), l * r.polytope.vertices()(0, j) + tau_bias(0), 1e-9);
}

TEST(HumanForcePolytope, BiasBeyondTheMusclesIsEmpty) {
  Eigen::MatrixXd J(1, 1);
  J << 0.3;
  Eigen::MatrixXd N(1, 2);
  N << 0.02, -0.02;
  const Eigen::VectorXd tau_bias = Eigen::VectorXd::Constant(1, 50.0);  // > 0.02 · 500 = 10 N·m
  const auto call = [&] {
    static_cast<void>(force_polytope(J, N, Eigen::Vector2d(0, 0), Eigen::Vector2d(500, 500), tau_bias));
  };
  // With J invertible any bias is balanced by some hand force; the set is empty only when the
  // torque cannot be produced in joint directions J does not see. Use a 2-joint arm, 1-D task.
  Eigen::MatrixXd J2(1, 2);
  J2 << 0.3, 0.0;  // the second joint does not move the hand
  Eigen::MatrixXd N2(2, 2);
  N2 << 0.02, -0.02, 0.01, -0.01;
  const Eigen::Vector2d bias2(0, 50.0);  // the second joint needs 50 N·m, its muscles give ≤ 5
  EXPECT_NO_THROW(call());
  EXPECT_THROW(static_cast<void>(force_polytope(J2, N2, Eigen::Vector2d(0, 0), Eigen::Vector2d(500, 500), bias2)),
               EmptySet);
  EXPECT_NE(message_of([&] {
              static_cast<void>(force_polytope(J2, N2, Eigen::Vector2d(0, 0), Eigen::Vector2d(500, 500), bias2));
            }).find("force_polytope: the set is empty: no muscle forces within [F_min, F_max] balance tau_bias"),
            std::string::npos);
}

TEST(HumanForcePolytope, MatchesIpoptAndConstraints) {
  std::mt19937 rng(11);
  const Eigen::MatrixXd J = random_matrix(3, 5, rng), N = random_matrix(5, 20, rng, -0.05, 0.05);
  const Eigen::VectorXd F_min = Eigen::VectorXd::Zero(20), F_max = random_matrix(20, 1, rng, 100, 1000);
  const Eigen::VectorXd bias = 0.2 * N * F_max;
  const CapacityPolytope<IchmReport> r = force_polytope(J, N, F_min, F_max, bias, IchmOptions{1.0});
  ASSERT_TRUE(r.report.converged);
  const IchmProblem p = force_polytope_problem(J, N, F_min, F_max, bias);
  const SupportCheckReport check = check_support(p, r.polytope, SupportCheckOptions{100, 2, 100});
  const double eps = 1e-6 * extent(r.polytope);
  EXPECT_LT(check.max_outer_violation, eps);
  EXPECT_LT(check.max_facet_gap, 1.0 + eps);
  for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j) {
    const Eigen::VectorXd residual =
        J.transpose() * r.polytope.vertices().col(j) - (N * r.inputs.muscle_forces.col(j) - bias);
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-8 * (1 + (N.cwiseAbs() * F_max).maxCoeff()));
    EXPECT_LT((r.inputs.joint_torques.col(j) - N * r.inputs.muscle_forces.col(j)).norm(), 1e-12);
  }
}

TEST(HumanForcePolytope, BadInput) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(2, 3), N = Eigen::MatrixXd::Ones(3, 4);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(4), hi = Eigen::VectorXd::Ones(4);
  EXPECT_EQ(message_of([&] { static_cast<void>(force_polytope(J, Eigen::MatrixXd::Ones(2, 4), lo, hi, Eigen::VectorXd())); }),
            "force_polytope: argument 'N' is 2x4, expected 3x4 (the columns of J: one row per joint)");
  EXPECT_NE(message_of([&] { static_cast<void>(force_polytope(J, N, hi, lo, Eigen::VectorXd())); }).find("force_polytope: argument 'F_max'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { static_cast<void>(force_polytope(J, N, lo, hi, Eigen::VectorXd::Ones(2))); })
                .find("force_polytope: argument 'tau_bias' has size 2"),
            std::string::npos);
  Eigen::MatrixXd Jnan = J;
  Jnan(0, 0) = std::nan("");
  EXPECT_NE(message_of([&] { static_cast<void>(force_polytope(Jnan, N, lo, hi, Eigen::VectorXd())); }).find("force_polytope: argument 'J'"),
            std::string::npos);
}

TEST(HumanAccelerationPolytopeIchm, ToleranceZeroEqualsBruteForceZonotope) {
  std::mt19937 rng(12);
  const Eigen::MatrixXd J = random_matrix(3, 4, rng), N = random_matrix(4, 6, rng);
  Eigen::MatrixXd R = random_matrix(4, 4, rng);
  const Eigen::MatrixXd M = R * R.transpose() + Eigen::MatrixXd::Identity(4, 4);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(6), hi = Eigen::VectorXd::Ones(6);
  const CapacityPolytope<IchmReport> r = acceleration_polytope_ichm(J, N, M, lo, hi, Eigen::VectorXd(), IchmOptions{0.0});
  Eigen::MatrixXd corners(3, 64);
  const Eigen::MatrixXd B = J * M.inverse() * N;
  for (int mask = 0; mask < 64; ++mask) {
    Eigen::VectorXd y(6);
    for (int i = 0; i < 6; ++i) y(i) = (mask >> i) & 1;
    corners.col(mask) = B * y;
  }
  const Polytope brute = Polytope::from_vertices(corners);
  EXPECT_EQ(r.polytope.num_vertices(), brute.num_vertices());
  EXPECT_LT(point_set_hausdorff_distance(r.polytope.vertices(), brute.vertices()), 1e-9 * extent(brute));
  Eigen::MatrixXd Msing = M;
  Msing.row(3) = Msing.row(2);  // symmetric positive semi-definite, rank 3
  Msing.col(3) = Msing.col(2);
  EXPECT_EQ(message_of([&] { static_cast<void>(acceleration_polytope_ichm(J, N, Msing, lo, hi, Eigen::VectorXd())); })
                .rfind("acceleration_polytope_ichm: argument 'M' is not positive definite (eigenvalues "
                       "from ", 0),
            0u);
}

TEST(HumanVelocityPolytope, MuscleLimitsMatchIpoptAndRankDeficientJIsFlat) {
  std::mt19937 rng(13);
  const Eigen::MatrixXd J = random_matrix(3, 4, rng), N = random_matrix(4, 10, rng, -0.05, 0.05);
  const Eigen::VectorXd lo = -random_matrix(10, 1, rng, 0.5, 1.0), hi = random_matrix(10, 1, rng, 0.5, 1.0);
  const CapacityPolytope<IchmReport> r = velocity_polytope(J, N, lo, hi, IchmOptions{0.01});
  ASSERT_TRUE(r.report.converged);
  const SupportCheckReport check =
      check_support(velocity_polytope_problem(J, N, lo, hi), r.polytope, SupportCheckOptions{60, 4, 60});
  EXPECT_LT(check.max_outer_violation, 1e-6 * extent(r.polytope));
  EXPECT_LT(check.max_facet_gap, 0.01 + 1e-6 * extent(r.polytope));
  for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j) {
    EXPECT_LT((J * r.inputs.joint_velocities.col(j) - r.polytope.vertices().col(j)).norm(), 1e-9);
    const Eigen::VectorXd dl = r.inputs.muscle_velocities.col(j);
    EXPECT_LE((dl - hi).maxCoeff(), 1e-9);
    EXPECT_LE((lo - dl).maxCoeff(), 1e-9);
  }
  // Rank-2 J: the flat polygon.
  Eigen::MatrixXd Jflat = J;
  Jflat.row(2) = 0.5 * J.row(0) - 2 * J.row(1);
  const CapacityPolytope<IchmReport> flat = velocity_polytope(Jflat, N, lo, hi, IchmOptions{0.0});
  EXPECT_EQ(flat.polytope.affine_dim(), 2);
  EXPECT_EQ(flat.report.affine_dimension, 2);
}

TEST(HumanVelocityPolytope, JointAndMuscleLimitsTogether) {
  std::mt19937 rng(14);
  const Eigen::MatrixXd J = random_matrix(3, 4, rng), N = random_matrix(4, 8, rng, -0.05, 0.05);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Constant(8, 0.05), hi = Eigen::VectorXd::Constant(8, 0.05);
  const Eigen::VectorXd dq_lo = -Eigen::VectorXd::Constant(4, 0.5), dq_hi = Eigen::VectorXd::Constant(4, 0.5);
  const CapacityPolytope<IchmReport> both = velocity_polytope(J, N, lo, hi, dq_lo, dq_hi, IchmOptions{0.0});
  const CapacityPolytope<IchmReport> muscles = velocity_polytope(J, N, lo, hi, IchmOptions{0.0});
  const CapacityPolytope<IchmReport> joints = velocity_polytope_joint_limits(J, dq_lo, dq_hi, IchmOptions{0.0});
  // The intersection's support is at most each one's, and equals an LP on the stacked limits.
  std::mt19937 dirs(15);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd c = random_matrix(3, 1, dirs).normalized();
    EXPECT_LE(support(both.polytope, c), support(muscles.polytope, c) + 1e-9);
    EXPECT_LE(support(both.polytope, c), support(joints.polytope, c) + 1e-9);
  }
  for (Eigen::Index j = 0; j < both.polytope.num_vertices(); ++j) {
    const Eigen::VectorXd dq = both.inputs.joint_velocities.col(j);
    EXPECT_LE((dq - dq_hi).maxCoeff(), 1e-9);
    EXPECT_LE((-N.transpose() * dq - hi).maxCoeff(), 1e-9);
    EXPECT_LE((lo + N.transpose() * dq).maxCoeff(), 1e-9);
  }
  // Contradictory limits: joint velocities forced away from 0 while muscles must stay still.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  EXPECT_THROW(static_cast<void>(velocity_polytope(J, N, zero, zero, dq_lo.array() + 1.0, dq_hi.array() + 1.0)),
               EmptySet);
}

TEST(HumanVelocityPolytope, JointVelocityUnseenByMusclesIsUnbounded) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd N(2, 3);
  N << 0.02, -0.02, 0.01, 0, 0, 0;  // no muscle crosses joint 2
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(3), hi = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(static_cast<void>(velocity_polytope(J, N, lo, hi)), UnboundedSet);
  EXPECT_NE(message_of([&] { static_cast<void>(velocity_polytope(J, N, lo, hi)); })
                .find("velocity_polytope: the set is unbounded: some joint velocities change no muscle length"),
            std::string::npos);
}

}  // namespace
}  // namespace capkit::metrics::human
