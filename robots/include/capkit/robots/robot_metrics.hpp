#pragma once
/// @file
/// Robot capacity metrics from a robot and a posture. The robot evaluates, at q, the tool point's
/// Jacobian J (3 × n, base frame), M and the gravity torques g = ∂V/∂q (robot.hpp); these and the
/// robot's limits go to capacity/'s robot suite (capacity/robot_metrics.hpp)
/// unchanged — see there for the sets, algorithms and the bias convention (τ = Jᵀ f + t_bias):
///
///   velocity polytope      { J dq | dq_min ≤ dq ≤ dq_max }                     (HPSM)
///   acceleration polytope  { J M⁻¹ (τ − t_bias) | t_min ≤ τ ≤ t_max }          (HPSM)
///   force polytope         { f | Jᵀ f + t_bias = τ, t_min ≤ τ ≤ t_max }        (VEPOLI²)
///   ellipsoids             velocity { J dq | ‖diag(dq_max)⁻¹ dq‖ ≤ 1 }, acceleration
///                          { J M⁻¹ τ | ‖diag(t_max)⁻¹ τ‖ ≤ 1 }, force { f | ‖diag(t_max)⁻¹ Jᵀ f‖ ≤ 1 }
///   two arms               sum and intersection of two robots' force polytopes
///   reachable space        { x(q) + J Δq | Δq = M⁻¹ (τ − t_bias) h²/2, t_min ≤ τ ≤ t_max,
///                            dq_min ≤ M⁻¹ (τ − t_bias) h ≤ dq_max, q_min ≤ q + Δq ≤ q_max,
///                            A_x x ≤ b_x }                                    (ICHM)
///                          (capacity/reachable_space.hpp: at rest at q, a constant torque held for
///                          the horizon h; x(q) the tool position, so the set is in the base frame)
///
/// t_bias = g(q) when options.gravity (the default), else 0. Units SI (m/s, m/s², N, m).
/// A joint without position limits (a continuous joint) gets none in the reachable space: its
/// bounds are replaced by q ± dq_max·h, which the velocity limit already implies (|Δq| ≤ |dq| h / 2).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "capkit/capacity/ellipsoid.hpp"
#include "capkit/capacity/reachable_space.hpp"
#include "capkit/capacity/robot_metrics.hpp"
#include "capkit/robots/robot.hpp"

namespace capkit::robots {

struct RobotMetricOptions {
  bool gravity = true;  ///< bias the torques by the gravity torques at q
  HpsmOptions hpsm;
  Vepoli2Options vepoli2;
  double horizon = 0.2;  ///< reachable space: h > 0, s
  /// reachable space: ICHM options; the tolerance is in metres (default 1 mm).
  IchmOptions reachable_space;
  /// reachable space: optional Cartesian constraints A_x x ≤ b_x on the tool position x (base frame);
  /// both empty for none.
  Eigen::MatrixXd cartesian_A;
  Eigen::VectorXd cartesian_b;
};

/// Every robot metric at one posture.
struct RobotMetrics {
  musculoskeletal::Evaluation state;
  robot::JointPolytopeResult velocity_polytope, acceleration_polytope, force_polytope;
  Ellipsoid velocity_ellipsoid, acceleration_ellipsoid, force_ellipsoid;
  robot::ReachableSpaceResult reachable_space;
};

/// @throws InvalidArgument (bad q; a joint without finite velocity or torque limits,
///         naming it); UnboundedSet (force polytope or ellipsoid at a singular posture); EmptySet
///         (gravity beyond the torque limits); SolverError.
[[nodiscard]] RobotMetrics robot_metrics(const Robot& robot, musculoskeletal::Workspace& workspace,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const RobotMetricOptions& options = {});

[[nodiscard]] robot::JointPolytopeResult velocity_polytope(const Robot& robot, musculoskeletal::Workspace& workspace,
                                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                                           const RobotMetricOptions& options = {});
[[nodiscard]] robot::JointPolytopeResult acceleration_polytope(
    const Robot& robot, musculoskeletal::Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
    const RobotMetricOptions& options = {});
[[nodiscard]] robot::JointPolytopeResult force_polytope(const Robot& robot, musculoskeletal::Workspace& workspace,
                                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                                        const RobotMetricOptions& options = {});
/// The reachable space over options.horizon (see the file comment), by ICHM to
/// options.reachable_space.tolerance.
/// @throws InvalidArgument (bad q or options; a joint without finite velocity or torque limits);
///         EmptySet (q outside the position limits, gravity beyond the torque limits).
[[nodiscard]] robot::ReachableSpaceResult reachable_space(const Robot& robot, musculoskeletal::Workspace& workspace,
                                                          const Eigen::Ref<const Eigen::VectorXd>& q,
                                                          const RobotMetricOptions& options = {});
/// Force polytopes of two robots holding one object at postures q1, q2; R1, R2 rotate each base frame
/// into the common task frame (x_task = R x_base). Their Minkowski sum, and their intersection.
[[nodiscard]] robot::TwoArmForcePolytopeResult force_polytope_sum(
    const Robot& robot1, const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Matrix3d& R1,
    const Robot& robot2, const Eigen::Ref<const Eigen::VectorXd>& q2, const Eigen::Matrix3d& R2,
    const RobotMetricOptions& options = {});
[[nodiscard]] robot::TwoArmForcePolytopeResult force_polytope_intersection(
    const Robot& robot1, const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Matrix3d& R1,
    const Robot& robot2, const Eigen::Ref<const Eigen::VectorXd>& q2, const Eigen::Matrix3d& R2,
    const RobotMetricOptions& options = {});

}  // namespace capkit::robots
