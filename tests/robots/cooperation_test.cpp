// The robot's force model in a task frame, against one built from the independent DH model, and a
// human–robot comparison on the Panda with a hand-built human arm.
#include "capkit/robots/cooperation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "capkit/robots/urdf.hpp"
#include "dh_oracle.hpp"
#include "shared_data.hpp"
#include "unlimited_robot.hpp"

namespace capkit::robots {
namespace {

namespace dh = capkit::testing::dh;
using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd ready() {
  VectorXd q(7);
  q << 0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398;
  return q;
}

TEST(RobotCooperation, ForceModelMatchesTheDenavitHartenbergModel) {
  const Robot panda = load_urdf(capkit::testing::source_dir() / "data/robots/panda.urdf");
  multibody::Workspace ws(panda.evaluator());
  const VectorXd q = ready();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const metrics::ArmForceModel model = arm_force_model(panda, ws, q, R);
  // Oracle: DH J rotated into the task frame, gravity from the DH potential energy.
  const dh::Arm arm = dh::panda();
  const MatrixXd J = R * dh::flange_jacobian(arm, q).bottomRows(3);
  VectorXd g(7);
  for (Eigen::Index i = 0; i < 7; ++i) {
    VectorXd qp = q, qm = q;
    qp(i) += 1e-6;
    qm(i) -= 1e-6;
    const Eigen::Vector3d G(0, 0, -9.80665);
    g(i) = (dh::potential_energy(arm, qp, G) - dh::potential_energy(arm, qm, G)) / 2e-6;
  }
  const metrics::ArmForceModel oracle = metrics::ArmForceModel::robot(J, -arm.t_max, arm.t_max, g);
  EXPECT_LT((model.J() - J).norm(), 1e-12);
  EXPECT_LT((model.tau_bias() - g).norm(), 1e-6);
  for (const Eigen::Vector3d& d : std::vector<Eigen::Vector3d>{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                                       Eigen::Vector3d(1, -1, 2)}) {
    const double expected = metrics::max_force_along(oracle, d);
    EXPECT_NEAR(metrics::max_force_along(model, d), expected, 1e-6 * (1 + std::abs(expected)));
  }
  // Gravity: the Panda pushes up less than down; without the bias the two are equal (symmetric box).
  const double up = metrics::max_force_along(model, R * Eigen::Vector3d::UnitZ());
  const double down = metrics::max_force_along(model, -(R * Eigen::Vector3d::UnitZ()));
  EXPECT_LT(up, down);
  const metrics::ArmForceModel still = arm_force_model(panda, ws, q, R, false);
  EXPECT_NEAR(metrics::max_force_along(still, R * Eigen::Vector3d::UnitZ()),
              metrics::max_force_along(still, -(R * Eigen::Vector3d::UnitZ())), 1e-6);
}

TEST(RobotCooperation, PandaHelpsAWeakHuman) {
  // Human: J = I (task frame), antagonist muscle pairs giving a force box [−20, 20]³ N.
  MatrixXd N(3, 6);
  N << MatrixXd::Identity(3, 3), -MatrixXd::Identity(3, 3);
  const metrics::ArmForceModel human(MatrixXd::Identity(3, 3), N, VectorXd::Zero(6), VectorXd::Constant(6, 20),
                            VectorXd::Zero(3));
  const Robot panda = load_urdf(capkit::testing::source_dir() / "data/robots/panda.urdf");
  multibody::Workspace ws(panda.evaluator());
  const metrics::ArmForceModel robot = arm_force_model(panda, ws, ready());
  const double robot_up = metrics::max_force_along(robot, Eigen::Vector3d::UnitZ());
  // 30 N up: beyond the human (20 N), feasible with the Panda's help: exactly 10 N of robot force.
  const metrics::TaskForceResult r = metrics::assess_task_forces(human, robot, Eigen::Vector3d(0, 0, 30));
  ASSERT_GT(robot_up, 10);
  EXPECT_FALSE(r.forces[0].human_alone);
  EXPECT_TRUE(r.forces[0].together);
  EXPECT_NEAR(r.forces[0].robot_force_norm, 10, 1e-6);
  EXPECT_NEAR(r.forces[0].robot_force(2), 10, 1e-6);
}

TEST(RobotCooperation, ArgumentsAreChecked) {
  const Robot panda = load_urdf(capkit::testing::source_dir() / "data/robots/panda.urdf");
  multibody::Workspace ws(panda.evaluator());
  try {
    (void)arm_force_model(panda, ws, ready(), 2 * Eigen::Matrix3d::Identity());
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("arm_force_model: argument 'R_task' is not a rotation matrix"),
              std::string::npos)
        << e.what();
  }
  const Robot spinning = capkit::testing::unlimited_robot();
  multibody::Workspace ws2(spinning.evaluator());
  try {
    (void)arm_force_model(spinning, ws2, VectorXd::Zero(1));
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("arm_force_model: argument 'robot' has no finite torque limit for joint 'c'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace capkit::robots
