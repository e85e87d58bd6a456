#pragma once
/// @file
/// A robot's capacity sets followed along a motion, for online use (a control loop): construct once
/// from a robot, the options and the end effector, then update(q) per frame. Each update is
/// robot_capacity() (robot_capacity.hpp) at q for that end effector — the same sets, the same
/// failures:
///
///   velocity polytope      { J dq | dq_min ≤ dq ≤ dq_max }                     (HPSM, exact)
///   acceleration polytope  { J M⁻¹ (τ − t_bias) | t_min ≤ τ ≤ t_max }          (HPSM, exact)
///   force polytope         { f | Jᵀ f + t_bias = τ, t_min ≤ τ ≤ t_max }        (VEPOLI², exact)
///   ellipsoids             velocity, acceleration, force (robot_capacity.hpp)
///   reachable space        { x(q) + J Δq | … } over options.horizon              (ICHM, within tolerance)
///
/// with J, M, g evaluated at q for the end effector. The exact sets are those of a cold computation
/// at q (the same vertices). The reachable space is warm-started from the previous frame's
/// (ichm.hpp "Warm start": the previous vertices re-solved from their LP bases, the facets
/// certified by weak-duality bounds, a cold solve where that does not fit — a jump, a change of
/// rank — its IchmReport saying which). Where the velocity limits imply every torque limit (the
/// Panda over the default 0.2 s) ICHM's LPs are corners of a box, without bases: the warm start
/// then reuses the previous hull only, and a jump is not told apart (it needs no cold solve). The
/// set is certified exactly as a cold solve (every facet within options.reachable_space.tolerance
/// of the true support): another inner approximation than the cold one, not vertex for vertex the
/// same (along the tests' Panda path within that tolerance of it, Hausdorff).
///
/// The result of a frame depends only on (q, the previous frames since the last reset): the same
/// sequence gives the same sets. One tracker per thread: it holds a Workspace (a Simbody State) and
/// the warm start; trackers of one Robot may run in parallel threads.
///
/// Memory: the tracker's own storage (the result, the warm start, the failure maps) is reused from
/// frame to frame. The evaluation (multibody::evaluate into the previous Evaluation), the velocity
/// and force polytopes (written into the previous frame's with the tracker's
/// metrics::robot::RobotPolytopeWorkspace) and the velocity and force ellipsoids (written into the
/// previous frame's, their arrays kept) allocate nothing once their sizes repeat: with only the two
/// polytopes on, an update after the first allocates nothing on every frame whose polytopes have the
/// previous frame's vertex, facet and face counts, and reallocates those matrices (≈ 6) where a count
/// changes — 27 of the 500 frames of the benchmark's Panda path, 162 allocations in all
/// (tests/robots/capacity_tracker_test.cpp, ForceAndVelocityPolytopesAllocateNothingAfterTheFirstFrame;
/// EllipsoidsKeepTheirStorageFromFrameToFrame). The other sets return new results: with every set on,
/// 338 to 366 allocations an update (AllocatesOnlyWhatItsComputationsAllocate), which are those of
///  - HPSM, acceleration polytope (J M⁻¹, generator lists, facet candidates, its Polytope): 72;
///  - the acceleration ellipsoid: 1 (J M⁻¹);
///  - ICHM, reachable space: ≈ 280 (its LP solver and reduction, built per solve, and its result;
///    the solve's working storage is the warm start's and is reused);
///  - the tracker itself: ≈ 12 (the reachable space's problem, J, M and limits copied into its
///    matrices).
/// They do not grow along a motion.

#include <Eigen/Core>

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/multibody/evaluator.hpp"
#include "capkit/robots/robot.hpp"
#include "capkit/robots/robot_capacity.hpp"

namespace capkit::robots {

/// Wall times of one update, s (steady clock); a set switched off takes 0.
struct RobotCapacityTiming {
  double evaluation = 0;  ///< J, J6, M and gravity at q
  double velocity_polytope = 0;
  double acceleration_polytope = 0;
  double force_polytope = 0;
  double ellipsoids = 0;  ///< the three ellipsoids together
  double reachable_space = 0;
  double total = 0;  ///< the whole update
};

class RobotCapacityTracker {
 public:
  /// @param robot    copied (copies share the evaluator: cheap)
  /// @param end_effector the point of the sets (a body, frame or marker of the robot's model + offset)
  /// @param options  as for robot_capacity
  /// @throws InvalidArgument naming 'end_effector' when it names nothing in the model or its offset is not
  ///         finite; naming 'options.horizon' when the reachable space is on and the horizon is not
  ///         finite and > 0.
  RobotCapacityTracker(const Robot& robot, multibody::EndEffector end_effector, RobotCapacityOptions options = {});

  /// The sets at posture q (dof() joint coordinates), the reachable space warm-started from the
  /// previous update. A set that fails at q is in failures (as in robot_capacity); a failed
  /// reachable space makes the next one cold.
  /// @throws InvalidArgument for a bad q (size, NaN/Inf), the tracker unchanged.
  const RobotCapacity& update(const Eigen::Ref<const Eigen::VectorXd>& q);

  /// The last update's result (empty sets before the first).
  [[nodiscard]] const RobotCapacity& current() const { return current_; }
  /// The wall times of the last update.
  [[nodiscard]] const RobotCapacityTiming& timing() const { return timing_; }
  /// Updates since construction or the last reset.
  [[nodiscard]] long updates() const { return updates_; }
  /// Forgets the previous frame: the next reachable space is cold.
  void reset();

  [[nodiscard]] const Robot& robot() const { return robot_; }
  [[nodiscard]] const multibody::EndEffector& end_effector() const { return end_effector_; }
  [[nodiscard]] const RobotCapacityOptions& options() const { return options_; }

 private:
  Robot robot_;
  multibody::EndEffector end_effector_;
  RobotCapacityOptions options_;
  multibody::Workspace workspace_;
  metrics::robot::RobotPolytopeWorkspace polytopes_;  // the velocity and force polytopes' scratch
  IchmWarmStart warm_;
  RobotCapacity current_;
  RobotCapacityTiming timing_;
  long updates_ = 0;
};

}  // namespace capkit::robots
