#include "capkit/robots/robot_capacity.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/metrics/set_failures.hpp"
#include "limit_checks.hpp"
#include "robot_capacity_sets.hpp"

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

Eigen::VectorXd bias(const multibody::Evaluation& e, const RobotCapacityOptions& options) {
  return options.gravity_bias ? e.gravity : Eigen::VectorXd::Zero(e.gravity.size());
}

// (The message is only built for a limit that is not finite: no allocation per set otherwise.)
void check_limits(const Robot& robot, const char* where, bool velocity, bool torque, bool position) {
  const RobotLimits& l = robot.limits();
  const auto finite = [](const Eigen::VectorXd& min, const Eigen::VectorXd& max) {
    return min.allFinite() && max.allFinite();
  };
  if (velocity && !finite(l.dq_min, l.dq_max)) detail::require_finite_limits(where, robot, l.dq_min, l.dq_max, "velocity");
  if (torque && !finite(l.t_min, l.t_max)) detail::require_finite_limits(where, robot, l.t_min, l.t_max, "torque");
  if (position && !finite(l.q_min, l.q_max)) detail::require_finite_limits(where, robot, l.q_min, l.q_max, "position");
}

CapacityPolytope<IchmReport> reachable_space_at(const Robot& robot, const multibody::Evaluation& e,
                                               const RobotCapacityOptions& options,
                                               IchmWarmStart* warm_start) {
  const metrics::robot::ReachableSpaceProblem p = reachable_space_inputs(robot, e, options);
  return metrics::robot::reachable_space_approximation(p, options.reachable_space, warm_start);
}

/// Runs compute() and adds its wall time to *seconds when given.
template <typename Compute>
void timed(double* seconds, Compute&& compute) {
  if (!seconds) return compute();
  const auto start = std::chrono::steady_clock::now();
  compute();
  *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The ellipsoid write(E) computes in place, in the storage of `previous` (the last frame's, moved
/// from; emptied) when there is one: a tracker's ellipsoids allocate nothing from frame to frame.
template <typename Write>
Ellipsoid in_storage_of(std::optional<Ellipsoid>& previous, Write&& write) {
  Ellipsoid E = previous ? std::move(*previous)
                         : Ellipsoid(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1));
  previous.reset();
  write(E);
  return E;
}

}  // namespace

metrics::robot::ReachableSpaceProblem reachable_space_inputs(const Robot& robot, const multibody::Evaluation& e,
                                                             const RobotCapacityOptions& options) {
  const RobotLimits& l = robot.limits();
  metrics::robot::ReachableSpaceProblem p;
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
  return p;
}

void detail::compute_robot_sets(const Robot& robot, const RobotCapacityOptions& options, RobotCapacity& out,
                                IchmWarmStart* warm_start, RobotCapacityTiming* timing,
                                metrics::robot::RobotPolytopeWorkspace* polytopes) {
  const RobotMetricSwitches& on = options.compute;
  const RobotLimits& l = robot.limits();
  std::optional<metrics::robot::RobotPolytopeWorkspace> own;
  if (!polytopes && (on.velocity_polytope || on.force_polytope)) polytopes = &own.emplace();
  out.acceleration_polytope.reset();
  // the previous sets' ellipsoids lend their storage to this one's (reset: empty on a failure)
  std::optional<Ellipsoid> last_velocity = std::move(out.velocity_ellipsoid),
                           last_acceleration = std::move(out.acceleration_ellipsoid),
                           last_force = std::move(out.force_ellipsoid);
  out.velocity_ellipsoid.reset();
  out.acceleration_ellipsoid.reset();
  out.force_ellipsoid.reset();
  out.reachable_space.reset();
  out.failures.clear();
  out.failure_kinds.clear();
  const multibody::Evaluation& e = out.evaluation;
  // the gravity itself as the bias (no copy per frame), or zero
  const Eigen::VectorXd zero_bias = options.gravity_bias ? Eigen::VectorXd() : Eigen::VectorXd::Zero(e.gravity.size());
  const Eigen::Ref<const Eigen::VectorXd> t_bias = options.gravity_bias ? e.gravity : zero_bias;
  const auto velocity_limits = [&](const char* where) { check_limits(robot, where, true, false, false); };
  const auto torque_limits = [&](const char* where) { check_limits(robot, where, false, true, false); };
  const auto slot = [&](double RobotCapacityTiming::*field) -> double* {
    if (!timing) return nullptr;
    timing->*field = 0;
    return &(timing->*field);
  };
  timed(slot(&RobotCapacityTiming::velocity_polytope), [&] {
    metrics::compute_set_in_place(on.velocity_polytope, "velocity_polytope", out.velocity_polytope, out.failures,
                                  [&](CapacityPolytope<HpsmReport>& set) {
      velocity_limits("velocity_polytope");
      metrics::robot::velocity_polytope(e.J, l.dq_min, l.dq_max, options.hpsm, *polytopes, set);
    }, &out.failure_kinds);
  });
  timed(slot(&RobotCapacityTiming::acceleration_polytope), [&] {
    metrics::compute_set(on.acceleration_polytope, "acceleration_polytope", out.acceleration_polytope, out.failures, [&] {
      torque_limits("acceleration_polytope");
      return metrics::robot::acceleration_polytope(e.J, e.M, l.t_min, l.t_max, t_bias, options.hpsm);
    }, &out.failure_kinds);
  });
  timed(slot(&RobotCapacityTiming::force_polytope), [&] {
    metrics::compute_set_in_place(on.force_polytope, "force_polytope", out.force_polytope, out.failures,
                                  [&](CapacityPolytope<Vepoli2Report>& set) {
      torque_limits("force_polytope");
      metrics::robot::force_polytope(e.J, l.t_min, l.t_max, t_bias, options.vepoli2, *polytopes, set);
    }, &out.failure_kinds);
  });
  timed(slot(&RobotCapacityTiming::ellipsoids), [&] {
    metrics::compute_set(on.velocity_ellipsoid, "velocity_ellipsoid", out.velocity_ellipsoid, out.failures, [&] {
      velocity_limits("velocity_ellipsoid");
      return in_storage_of(last_velocity, [&](Ellipsoid& E) { metrics::robot::velocity_ellipsoid(e.J, l.dq_max, E); });
    }, &out.failure_kinds);
    metrics::compute_set(on.acceleration_ellipsoid, "acceleration_ellipsoid", out.acceleration_ellipsoid, out.failures, [&] {
      torque_limits("acceleration_ellipsoid");
      return in_storage_of(last_acceleration,
                           [&](Ellipsoid& E) { metrics::robot::acceleration_ellipsoid(e.J, e.M, l.t_max, E); });
    }, &out.failure_kinds);
    metrics::compute_set(on.force_ellipsoid, "force_ellipsoid", out.force_ellipsoid, out.failures, [&] {
      torque_limits("force_ellipsoid");
      return in_storage_of(last_force, [&](Ellipsoid& E) { metrics::robot::force_ellipsoid(e.J, l.t_max, E); });
    }, &out.failure_kinds);
  });
  timed(slot(&RobotCapacityTiming::reachable_space), [&] {
    metrics::compute_set(on.reachable_space, "reachable_space", out.reachable_space, out.failures, [&] {
      check_limits(robot, "reachable_space", true, true, false);
      return reachable_space_at(robot, e, options, warm_start);
    }, &out.failure_kinds);
  });
  if (warm_start && on.reachable_space && !out.reachable_space) warm_start->clear();
}

RobotCapacity robot_capacity(const Robot& robot, multibody::Workspace& workspace,
                             const Eigen::Ref<const Eigen::VectorXd>& q, const RobotCapacityOptions& options) {
  RobotCapacity out{evaluate(robot, workspace, q), {}, {}, {}, {}, {}, {}, {}, {}, {}};
  detail::compute_robot_sets(robot, options, out, nullptr, nullptr, nullptr);
  return out;
}

RobotCapacity robot_capacity(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const RobotCapacityOptions& options) {
  multibody::Workspace workspace(robot.evaluator());
  return robot_capacity(robot, workspace, q, options);
}

namespace {
template <typename F>
CapacityPolytope<Vepoli2Report> two_arms(const std::string& where, const Robot& robot1,
                                          const Eigen::Ref<const Eigen::VectorXd>& q1,
                                          const Eigen::Matrix3d& R1, const Robot& robot2,
                                          const Eigen::Ref<const Eigen::VectorXd>& q2,
                                          const Eigen::Matrix3d& R2, const RobotCapacityOptions& options,
                                          F&& combine) {
  check_limits(robot1, where.c_str(), false, true, false);
  check_limits(robot2, where.c_str(), false, true, false);
  checks::rotation(where, "R1", R1);
  checks::rotation(where, "R2", R2);
  const multibody::Evaluation e1 = evaluate(robot1, q1), e2 = evaluate(robot2, q2);
  const RobotLimits &l1 = robot1.limits(), &l2 = robot2.limits();
  return combine(Eigen::MatrixXd(R1 * e1.J), Eigen::MatrixXd(R2 * e2.J), l1.t_min, l1.t_max, l2.t_min,
                 l2.t_max, bias(e1, options), bias(e2, options), options.vepoli2);
}
}  // namespace

CapacityPolytope<Vepoli2Report> force_polytope_sum(const Robot& robot1,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q1,
                                                    const Eigen::Matrix3d& R1, const Robot& robot2,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q2,
                                                    const Eigen::Matrix3d& R2,
                                                    const RobotCapacityOptions& options) {
  return two_arms("force_polytope_sum", robot1, q1, R1, robot2, q2, R2, options,
                  [](auto&&... a) { return metrics::robot::force_polytope_sum(a...); });
}

CapacityPolytope<Vepoli2Report> force_polytope_intersection(
    const Robot& robot1, const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Matrix3d& R1,
    const Robot& robot2, const Eigen::Ref<const Eigen::VectorXd>& q2, const Eigen::Matrix3d& R2,
    const RobotCapacityOptions& options) {
  return two_arms("force_polytope_intersection", robot1, q1, R1, robot2, q2, R2, options,
                  [](auto&&... a) { return metrics::robot::force_polytope_intersection(a...); });
}

}  // namespace capkit::robots
