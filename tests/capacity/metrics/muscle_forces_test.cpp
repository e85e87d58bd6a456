// Muscle forces for a joint torque: LP (CLP) and minimum-norm QP (Ipopt) against brute force /
// closed forms, and the no-solution error.
#include "capkit/capacity/metrics/muscle_forces.hpp"

#include "capkit/capacity/checks.hpp"
#include "algorithms/ichm_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

namespace capkit::metrics::human {
namespace {

using capkit::testing::box_section_vertices;
using capkit::testing::message_of;
using capkit::testing::random_matrix;

TEST(MuscleForces, LpIsTheBestVertexOfTheFeasibleSet) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::MatrixXd N = random_matrix(2, 6, rng, -0.05, 0.05);
    const Eigen::VectorXd F_min = Eigen::VectorXd::Zero(6), F_max = random_matrix(6, 1, rng, 200, 800);
    const Eigen::VectorXd tau = N * (0.3 * F_max);
    const MuscleForceResult r = torque_to_muscle_force(N, F_min, F_max, tau);
    EXPECT_EQ(r.solver, "CLP");
    EXPECT_LT(r.residual, 1e-9);
    // Brute force: the LP optimum is a vertex of {F | N F = τ, F in box}.
    const Eigen::MatrixXd V = box_section_vertices(N, tau, F_min, F_max);
    const Eigen::VectorXd w = (F_max - F_min).cwiseInverse();
    EXPECT_NEAR(r.cost, (w.transpose() * V).minCoeff(), 1e-9);
  }
}

TEST(MuscleForces, QpIsTheWeightedMinimumNorm) {
  // Without active bounds the minimum of Σ (w_i F_i)² s.t. N F = τ is F = W⁻² Nᵀ (N W⁻² Nᵀ)⁻¹ τ.
  std::mt19937 rng(32);
  const Eigen::MatrixXd N = random_matrix(2, 5, rng, 0.01, 0.05);
  const Eigen::VectorXd F_min = -Eigen::VectorXd::Constant(5, 1e4), F_max = Eigen::VectorXd::Constant(5, 1e4);
  const Eigen::VectorXd tau = Eigen::Vector2d(1.0, 2.0);
  const MuscleForceResult r = torque_to_muscle_force(N, F_min, F_max, tau, {MuscleForceMethod::qp});
  EXPECT_EQ(r.solver, "Ipopt");
  const Eigen::MatrixXd Winv2 = Eigen::MatrixXd::Identity(5, 5);  // equal ranges: W ∝ I
  const Eigen::VectorXd expected = Winv2 * N.transpose() * (N * Winv2 * N.transpose()).inverse() * tau;
  EXPECT_LT((r.forces - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff());
  EXPECT_LT(r.residual, 1e-7);
}

TEST(MuscleForces, NoSolutionIsAClearError) {
  Eigen::MatrixXd N(1, 2);
  N << 0.02, 0.01;
  const Eigen::Vector2d F_min(0, 0), F_max(100, 100);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 10.0);  // max is 3 N·m
  EXPECT_THROW(static_cast<void>(torque_to_muscle_force(N, F_min, F_max, tau)), EmptySet);
  EXPECT_EQ(message_of([&] { static_cast<void>(torque_to_muscle_force(N, F_min, F_max, tau)); }),
            "torque_to_muscle_force: no muscle forces within [F_min, F_max] produce tau (CLP: the LP is "
            "infeasible)");
  EXPECT_THROW(static_cast<void>(torque_to_muscle_force(N, F_min, F_max, tau, {MuscleForceMethod::qp})),
               EmptySet);
  EXPECT_NE(message_of([&] { static_cast<void>(torque_to_muscle_force(N, F_min, F_max, tau, {MuscleForceMethod::qp})); })
                .find("torque_to_muscle_force: no muscle forces within [F_min, F_max] produce tau"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { static_cast<void>(torque_to_muscle_force(N, F_min, F_max, Eigen::Vector2d(1, 1))); }),
            "torque_to_muscle_force: argument 'tau' has size 2, expected 1 (the rows of N)");
  EXPECT_NE(message_of([&] { static_cast<void>(torque_to_muscle_force(N, F_max, F_min, tau)); })
                .find("torque_to_muscle_force: argument 'F_max'"),
            std::string::npos);
}

}  // namespace
}  // namespace capkit::metrics::human
