#include "capkit/robots/robot_metrics.hpp"

#include <cmath>

#include "capkit/capacity/checks.hpp"
#include "limit_checks.hpp"

namespace capkit::robots {

void detail::require_finite_limits(const std::string& where, const Robot& robot, const Eigen::VectorXd& min,
                                   const Eigen::VectorXd& max, const std::string& what) {
  for (Eigen::Index i = 0; i < min.size(); ++i)
    if (!std::isfinite(min(i)) || !std::isfinite(max(i)))
      checks::fail(where, "robot",
                   "has no finite " + what + " limit for joint '" +
                       robot.coordinate_names()[static_cast<std::size_t>(i)] + "'");
}

namespace {

Eigen::VectorXd bias(const musculoskeletal::Evaluation& e, const RobotMetricOptions& options) {
  return options.gravity ? e.gravity : Eigen::VectorXd::Zero(e.gravity.size());
}

void check_limits(const Robot& robot, const std::string& where, bool velocity, bool torque,
                  bool position) {
  const RobotLimits& l = robot.limits();
  if (velocity) detail::require_finite_limits(where, robot, l.dq_min, l.dq_max, "velocity");
  if (torque) detail::require_finite_limits(where, robot, l.t_min, l.t_max, "torque");
  if (position) detail::require_finite_limits(where, robot, l.q_min, l.q_max, "position");
}

robot::ReachableSpaceResult reachable_space_at(const Robot& robot, const musculoskeletal::Evaluation& e,
                                               const RobotMetricOptions& options) {
  const RobotLimits& l = robot.limits();
  robot::ReachableSpaceProblem p;
  p.J = e.J;
  p.M = e.M;
  p.q0 = e.q;
  p.x0 = e.position;
  p.horizon = options.horizon;
  p.t_min = l.t_min;
  p.t_max = l.t_max;
  p.t_bias = bias(e, options);
  p.dq_min = l.dq_min;
  p.dq_max = l.dq_max;
  // Unlimited joints: q ± dq_max·h is implied by the velocity limit (|Δq| ≤ |dq| h / 2).
  const Eigen::VectorXd reach = options.horizon * l.dq_min.cwiseAbs().cwiseMax(l.dq_max.cwiseAbs());
  p.q_min = l.q_min.array().isFinite().select(l.q_min, e.q - reach);
  p.q_max = l.q_max.array().isFinite().select(l.q_max, e.q + reach);
  p.A_x = options.cartesian_A;
  p.b_x = options.cartesian_b;
  return robot::reachable_space_approximation(p, options.reachable_space);
}

}  // namespace

robot::ReachableSpaceResult reachable_space(const Robot& robot, musculoskeletal::Workspace& workspace,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const RobotMetricOptions& options) {
  check_limits(robot, "reachable_space", true, true, false);
  return reachable_space_at(robot, robot.evaluate(workspace, q), options);
}

robot::JointPolytopeResult velocity_polytope(const Robot& robot, musculoskeletal::Workspace& workspace,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const RobotMetricOptions& options) {
  check_limits(robot, "velocity_polytope", true, false, false);
  const musculoskeletal::Evaluation e = robot.evaluate(workspace, q);
  return robot::velocity_polytope(e.J, robot.limits().dq_min, robot.limits().dq_max, options.hpsm);
}

robot::JointPolytopeResult acceleration_polytope(const Robot& robot, musculoskeletal::Workspace& workspace,
                                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                                 const RobotMetricOptions& options) {
  check_limits(robot, "acceleration_polytope", false, true, false);
  const musculoskeletal::Evaluation e = robot.evaluate(workspace, q);
  return robot::acceleration_polytope(e.J, e.M, robot.limits().t_min, robot.limits().t_max,
                                      bias(e, options), options.hpsm);
}

robot::JointPolytopeResult force_polytope(const Robot& robot, musculoskeletal::Workspace& workspace,
                                          const Eigen::Ref<const Eigen::VectorXd>& q,
                                          const RobotMetricOptions& options) {
  check_limits(robot, "force_polytope", false, true, false);
  const musculoskeletal::Evaluation e = robot.evaluate(workspace, q);
  return robot::force_polytope(e.J, robot.limits().t_min, robot.limits().t_max, bias(e, options),
                               options.vepoli2);
}

RobotMetrics robot_metrics(const Robot& robot, musculoskeletal::Workspace& workspace,
                           const Eigen::Ref<const Eigen::VectorXd>& q, const RobotMetricOptions& options) {
  check_limits(robot, "robot_metrics", true, true, false);
  const RobotLimits& l = robot.limits();
  musculoskeletal::Evaluation e = robot.evaluate(workspace, q);
  const Eigen::VectorXd t_bias = bias(e, options);
  robot::JointPolytopeResult velocity = robot::velocity_polytope(e.J, l.dq_min, l.dq_max, options.hpsm);
  robot::JointPolytopeResult acceleration =
      robot::acceleration_polytope(e.J, e.M, l.t_min, l.t_max, t_bias, options.hpsm);
  robot::JointPolytopeResult force = robot::force_polytope(e.J, l.t_min, l.t_max, t_bias, options.vepoli2);
  Ellipsoid ve = robot::velocity_ellipsoid(e.J, l.dq_max);
  Ellipsoid ae = robot::acceleration_ellipsoid(e.J, e.M, l.t_max);
  Ellipsoid fe = robot::force_ellipsoid(e.J, l.t_max);
  robot::ReachableSpaceResult reach = reachable_space_at(robot, e, options);
  return RobotMetrics{std::move(e),  std::move(velocity), std::move(acceleration), std::move(force),
                      std::move(ve), std::move(ae),       std::move(fe),           std::move(reach)};
}

namespace {
template <typename F>
robot::TwoArmForcePolytopeResult two_arms(const std::string& where, const Robot& robot1,
                                          const Eigen::Ref<const Eigen::VectorXd>& q1,
                                          const Eigen::Matrix3d& R1, const Robot& robot2,
                                          const Eigen::Ref<const Eigen::VectorXd>& q2,
                                          const Eigen::Matrix3d& R2, const RobotMetricOptions& options,
                                          F&& combine) {
  check_limits(robot1, where, false, true, false);
  check_limits(robot2, where, false, true, false);
  checks::rotation(where, "R1", R1);
  checks::rotation(where, "R2", R2);
  const musculoskeletal::Evaluation e1 = robot1.evaluate(q1), e2 = robot2.evaluate(q2);
  const RobotLimits &l1 = robot1.limits(), &l2 = robot2.limits();
  return combine(Eigen::MatrixXd(R1 * e1.J), Eigen::MatrixXd(R2 * e2.J), l1.t_min, l1.t_max, l2.t_min,
                 l2.t_max, bias(e1, options), bias(e2, options), options.vepoli2);
}
}  // namespace

robot::TwoArmForcePolytopeResult force_polytope_sum(const Robot& robot1,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q1,
                                                    const Eigen::Matrix3d& R1, const Robot& robot2,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q2,
                                                    const Eigen::Matrix3d& R2,
                                                    const RobotMetricOptions& options) {
  return two_arms("force_polytope_sum", robot1, q1, R1, robot2, q2, R2, options,
                  [](auto&&... a) { return robot::force_polytope_sum(a...); });
}

robot::TwoArmForcePolytopeResult force_polytope_intersection(
    const Robot& robot1, const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Matrix3d& R1,
    const Robot& robot2, const Eigen::Ref<const Eigen::VectorXd>& q2, const Eigen::Matrix3d& R2,
    const RobotMetricOptions& options) {
  return two_arms("force_polytope_intersection", robot1, q1, R1, robot2, q2, R2, options,
                  [](auto&&... a) { return robot::force_polytope_intersection(a...); });
}

}  // namespace capkit::robots
