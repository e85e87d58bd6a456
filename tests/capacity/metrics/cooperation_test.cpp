// Human–robot cooperation quantities against hand-computed cases and closed forms.
#include "capkit/capacity/metrics/cooperation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "error_message.hpp"

namespace capkit::metrics {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

// Human: J = I, N = I, u ∈ [−10, 10]³; robot: J = I, t ∈ [−5, 5]³. Force sets are these boxes.
ArmForceModel box_arm(double half, const VectorXd& bias = VectorXd::Zero(3)) {
  return ArmForceModel::robot(MatrixXd::Identity(3, 3), VectorXd::Constant(3, -half),
                              VectorXd::Constant(3, half), bias);
}

using capkit::testing::expect_message;

TEST(Cooperation, MaxForceAlongBoxesByHand) {
  const ArmForceModel human = box_arm(10), robot = box_arm(5);
  EXPECT_NEAR(max_force_along(human, vec({1, 0, 0})), 10, 1e-9);
  EXPECT_NEAR(max_force_along(robot, vec({0, 0, -3})), 5, 1e-9);  // normalised
  EXPECT_NEAR(max_force_along(human, vec({1, 1, 0})), 20 / std::sqrt(2.0), 1e-9);
  const auto table = max_forces_along(human, robot, {{"forward", vec({1, 0, 0})},
                                                      {"diagonal", vec({1, 1, 1})}});
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0].name, "forward");
  EXPECT_NEAR(table[0].human, 10, 1e-9);
  EXPECT_NEAR(table[0].robot, 5, 1e-9);
  EXPECT_NEAR(table[0].together, 15, 1e-9);
  EXPECT_NEAR(table[1].together, 45 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(table[1].direction.norm(), 1, 1e-15);
}

TEST(Cooperation, BiasShiftsTheForceSet) {
  // J = I: f = u − τ_bias, so f_x ∈ [−11, 9], f_y ∈ [−8, 12].
  const ArmForceModel human = box_arm(10, vec({1, -2, 0}));
  EXPECT_NEAR(max_force_along(human, vec({1, 0, 0})), 9, 1e-9);
  EXPECT_NEAR(max_force_along(human, vec({-1, 0, 0})), 11, 1e-9);
  EXPECT_NEAR(max_force_along(human, vec({0, 1, 0})), 12, 1e-9);
}

TEST(Cooperation, JacobianScalesTheForce) {
  // Jᵀ f = t with J = diag(2, 1): f_x = t_x / 2 ∈ [−2.5, 2.5].
  MatrixXd J(2, 2);
  J << 2, 0, 0, 1;
  const ArmForceModel robot = ArmForceModel::robot(J, vec({-5, -5}), vec({5, 5}), vec({0, 0}));
  EXPECT_NEAR(max_force_along(robot, vec({1, 0})), 2.5, 1e-9);
  EXPECT_NEAR(max_force_along(robot, vec({0, 1})), 5, 1e-9);
}

ArmForceModel muscle_arm() {
  // Joint torques τ_x = F1 − F2 ∈ [−6, 10], τ_y = F3 − F4 ∈ [−8, 4] with J = I.
  MatrixXd N(2, 4);
  N << 1, -1, 0, 0, 0, 0, 1, -1;
  return ArmForceModel(MatrixXd::Identity(2, 2), N, VectorXd::Zero(4), vec({10, 6, 4, 8}),
                       VectorXd::Zero(2));
}

TEST(Cooperation, HumanWithMusclesByHand) {
  const ArmForceModel human = muscle_arm();
  EXPECT_NEAR(max_force_along(human, vec({1, 0})), 10, 1e-9);
  EXPECT_NEAR(max_force_along(human, vec({-1, 0})), 6, 1e-9);
  EXPECT_NEAR(max_force_along(human, vec({0, 1})), 4, 1e-9);
  EXPECT_NEAR(max_force_along(human, vec({0, -1})), 8, 1e-9);

  const ArmForceModel robot =
      ArmForceModel::robot(MatrixXd::Identity(2, 2), vec({-5, -5}), vec({5, 5}), vec({0, 0}));
  const TaskForceResult r = assess_task_forces(human, robot, vec({12, 6}));
  ASSERT_EQ(r.forces.size(), 1u);
  const TaskForceAssessment& a = r.forces[0];
  EXPECT_FALSE(a.human_alone);
  EXPECT_TRUE(a.together);
  EXPECT_NEAR(a.robot_force_norm, 4, 1e-9);  // 2 along x, 2 along y
  EXPECT_NEAR(a.robot_force(0), 2, 1e-9);
  EXPECT_NEAR(a.robot_force(1), 2, 1e-9);
  EXPECT_NEAR((a.human_force - vec({10, 4})).norm(), 0, 1e-9);
  // The actuations realise the forces within their limits.
  const VectorXd tau_h = human.N() * a.human_actuation;
  EXPECT_NEAR((tau_h - human.J().transpose() * a.human_force).norm(), 0, 1e-9);
  EXPECT_TRUE((a.human_actuation.array() >= -1e-9).all());
  EXPECT_TRUE((a.human_actuation.array() <= human.u_max().array() + 1e-9).all());
  EXPECT_NEAR((a.robot_actuation - a.robot_force).norm(), 0, 1e-9);
}

TEST(Cooperation, TaskForcesBoxesByHand) {
  const ArmForceModel human = box_arm(10), robot = box_arm(5);
  MatrixXd required(3, 2);
  required.col(0) = vec({12, 0, -13});  // robot must add (2, 0, −3)
  required.col(1) = vec({3, 4, 0});     // the human alone
  const TaskForceResult r = assess_task_forces(human, robot, required);
  ASSERT_EQ(r.forces.size(), 2u);
  EXPECT_FALSE(r.forces[0].human_alone);
  EXPECT_TRUE(r.forces[0].together);
  EXPECT_NEAR(r.forces[0].robot_force_norm, 5, 1e-9);
  EXPECT_NEAR((r.forces[0].robot_force - vec({2, 0, -3})).norm(), 0, 1e-9);
  EXPECT_NEAR((r.forces[0].human_force - vec({10, 0, -10})).norm(), 0, 1e-9);
  EXPECT_TRUE(r.forces[1].human_alone);
  EXPECT_TRUE(r.forces[1].together);
  EXPECT_EQ(r.forces[1].robot_force, VectorXd::Zero(3));
  EXPECT_EQ(r.forces[1].robot_force_norm, 0);
  EXPECT_FALSE(r.human_alone);
  EXPECT_TRUE(r.together);
  EXPECT_NEAR(r.max_robot_force_norm, 5, 1e-9);
  EXPECT_EQ(r.report.lps_solved, 4);

  // Beyond the pair (15 N along x at most): an answer, not an error.
  const TaskForceResult beyond = assess_task_forces(human, robot, vec({16, 0, 0}));
  EXPECT_FALSE(beyond.forces[0].human_alone);
  EXPECT_FALSE(beyond.forces[0].together);
  EXPECT_TRUE(std::isnan(beyond.forces[0].robot_force_norm));
  EXPECT_TRUE(beyond.forces[0].robot_force.array().isNaN().all());
  EXPECT_FALSE(beyond.together);
  EXPECT_TRUE(std::isnan(beyond.max_robot_force_norm));
}

TEST(Cooperation, SmallestContributionMatchesClosedFormOnRandomBoxes) {
  // J = I, N = I: F_h, F_r are boxes; the smallest ‖f_r‖₁ is Σ_i dist(f*_i, [h_min_i, h_max_i]) when
  // the robot's box reaches that far, and the pair is infeasible otherwise.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd h_lo(3), h_hi(3), r_lo(3), r_hi(3), f(3), bias(3);
    for (int i = 0; i < 3; ++i) {
      h_lo(i) = -5 + U(rng);
      h_hi(i) = 5 + U(rng);
      r_lo(i) = -3 + U(rng);
      r_hi(i) = 3 + U(rng);
      f(i) = 8 * U(rng);
      bias(i) = U(rng);
    }
    const ArmForceModel human = ArmForceModel::robot(MatrixXd::Identity(3, 3), h_lo, h_hi, bias);
    const ArmForceModel robot = ArmForceModel::robot(MatrixXd::Identity(3, 3), r_lo, r_hi,
                                                     VectorXd::Zero(3));
    const VectorXd lo = h_lo - bias, hi = h_hi - bias;  // the human's force box
    double expected = 0;
    bool feasible = true, alone = true;
    for (int i = 0; i < 3; ++i) {
      const double need = f(i) > hi(i) ? f(i) - hi(i) : f(i) < lo(i) ? f(i) - lo(i) : 0.0;
      expected += std::abs(need);
      alone = alone && need == 0;
      feasible = feasible && need <= r_hi(i) && need >= r_lo(i);
    }
    const TaskForceAssessment a = assess_task_forces(human, robot, f).forces[0];
    EXPECT_EQ(a.human_alone, alone) << trial;
    EXPECT_EQ(a.together, feasible) << trial;
    if (feasible) {
      EXPECT_NEAR(a.robot_force_norm, expected, 1e-8) << trial;
    }
  }
}

TEST(Cooperation, MaxForceMatchesVertexEnumerationOnRandomRobots) {
  // {f | Jᵀ f = t, t ∈ box} = J⁻ᵀ (box) for square J: its support is the max over the 8 corners.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const MatrixXd J = MatrixXd::NullaryExpr(3, 3, [&] { return U(rng); }) + MatrixXd::Identity(3, 3);
    const VectorXd t_min = -VectorXd::NullaryExpr(3, [&] { return 2 + U(rng); });
    const VectorXd t_max = VectorXd::NullaryExpr(3, [&] { return 2 + U(rng); });
    const VectorXd bias = 0.5 * VectorXd::NullaryExpr(3, [&] { return U(rng); });
    const ArmForceModel robot = ArmForceModel::robot(J, t_min, t_max, bias);
    const VectorXd d = VectorXd::NullaryExpr(3, [&] { return U(rng); }).normalized();
    double best = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
      VectorXd t(3);
      for (int i = 0; i < 3; ++i) t(i) = (corner >> i) & 1 ? t_max(i) : t_min(i);
      best = std::max(best, d.dot(J.transpose().lu().solve(t - bias)));
    }
    EXPECT_NEAR(max_force_along(robot, d), best, 1e-8 * (1 + std::abs(best))) << trial;
  }
}

TEST(Cooperation, EmptyAndUnboundedForceSets) {
  MatrixXd J(2, 2);
  J << 1, 0, 0, 0;  // joint 2 cannot be loaded by the task: it must hold its bias alone
  const ArmForceModel heavy = ArmForceModel::robot(J, vec({-5, -5}), vec({5, 5}), vec({0, 20}));
  expect_message([&] { (void)max_force_along(heavy, vec({1, 0})); },
                 "max_force_along: the force set is empty");
  EXPECT_THROW((void)max_force_along(heavy, vec({1, 0})), EmptySet);
  // ... and forces along y need no torque at all: unbounded.
  const ArmForceModel flat = ArmForceModel::robot(J, vec({-5, -5}), vec({5, 5}), vec({0, 0}));
  EXPECT_NEAR(max_force_along(flat, vec({1, 0})), 5, 1e-9);
  EXPECT_THROW((void)max_force_along(flat, vec({0, 1})), UnboundedSet);
  expect_message([&] { (void)max_force_along(flat, vec({0, 1})); },
                 "max_force_along: the force set is unbounded along");
  // The pair cannot help a robot that cannot hold itself: together is false.
  const ArmForceModel human =
      ArmForceModel::robot(MatrixXd::Identity(2, 2), vec({-5, -5}), vec({5, 5}), vec({0, 0}));
  const TaskForceAssessment a = assess_task_forces(human, heavy, vec({1, 1})).forces[0];
  EXPECT_TRUE(a.human_alone);
  EXPECT_FALSE(a.together);
}

TEST(Cooperation, InvalidArgumentsNameTheArgument) {
  const MatrixXd I = MatrixXd::Identity(3, 3);
  const VectorXd lo = VectorXd::Constant(3, -1), hi = VectorXd::Constant(3, 1), z = VectorXd::Zero(3);
  MatrixXd bad = I;
  bad(1, 1) = NAN;
  expect_message([&] { (void)ArmForceModel::robot(bad, lo, hi, z); },
                 "ArmForceModel: argument 'J' has a non-finite entry");
  expect_message([&] { (void)ArmForceModel::robot(MatrixXd(0, 3), lo, hi, z); },
                 "ArmForceModel: argument 'J' is empty");
  expect_message([&] { (void)ArmForceModel(I, MatrixXd::Identity(2, 2), lo, hi, z); },
                 "ArmForceModel: argument 'N' is 2x2, expected 3x2");
  expect_message([&] { (void)ArmForceModel(I, MatrixXd(3, 0), lo, hi, z); },
                 "ArmForceModel: argument 'N' has no columns");
  expect_message([&] { (void)ArmForceModel::robot(I, hi, lo, z); },
                 "ArmForceModel: argument 'u_max' is -1 at index 0, below 'u_min'");
  expect_message([&] { (void)ArmForceModel::robot(I, lo, hi, VectorXd::Zero(2)); },
                 "ArmForceModel: argument 'tau_bias' has size 2, expected 3");
  expect_message([&] { (void)ArmForceModel::robot(I, VectorXd::Zero(2), hi, z); },
                 "ArmForceModel: argument 'u_min' has size 2, expected 3");

  const ArmForceModel arm = box_arm(1);
  expect_message([&] { (void)max_force_along(arm, VectorXd::Zero(3)); },
                 "max_force_along: argument 'direction' is zero");
  expect_message([&] { (void)max_force_along(arm, VectorXd::Ones(2)); },
                 "max_force_along: argument 'direction' has size 2, expected 3");
  expect_message([&] { (void)max_force_along(arm, vec({1, NAN, 0})); },
                 "max_force_along: argument 'direction' has a non-finite entry");
  const ArmForceModel planar =
      ArmForceModel::robot(MatrixXd::Identity(2, 2), vec({-1, -1}), vec({1, 1}), vec({0, 0}));
  expect_message([&] { (void)max_forces_along(arm, planar, {}); },
                 "max_forces_along: argument 'robot' has task dimension 2 (rows of J), expected 3");
  expect_message([&] { (void)max_forces_along(arm, arm, {{"up", vec({0, 0, 0})}}); },
                 "max_forces_along: argument 'directions[0] ('up')' is zero");
  expect_message([&] { (void)assess_task_forces(arm, planar, vec({1, 0, 0})); },
                 "assess_task_forces: argument 'robot' has task dimension 2");
  expect_message([&] { (void)assess_task_forces(arm, arm, MatrixXd::Zero(2, 1)); },
                 "assess_task_forces: argument 'required' is 2x1, expected 3x1");
  expect_message([&] { (void)assess_task_forces(arm, arm, MatrixXd::Zero(3, 0)); },
                 "assess_task_forces: argument 'required' has no columns");
  expect_message([&] { (void)assess_task_forces(arm, arm, vec({0, INFINITY, 0})); },
                 "assess_task_forces: argument 'required' has a non-finite entry");
}

}  // namespace
}  // namespace capkit::metrics
