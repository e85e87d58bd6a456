#pragma once
/// @file
/// A human arm and a robot side by side, holding one object: their force capacities in one task
/// frame, alone and acting together. Pure matrix level (the models produce J, N, limits and biases;
/// see docs/robots.md for the definitions and the robots/ wrapper that builds them from a posture).
///
/// The force set of one arm, with every quantity expressed in the task frame:
///
///   F = { f ∈ ℝᵐ | Jᵀ f = N u − τ_bias,  u_min ≤ u ≤ u_max }
///
/// J (m × n): the task-frame Jacobian of the point where the arm applies its force; N (n × k): the
/// map from actuator forces u to joint torques (the identity for a robot, u = joint torques; the
/// moment-arm matrix for a human, u = muscle forces); τ_bias (n): joint torques the actuators must
/// supply besides the task (gravity compensation ∂V/∂q, positive as the torque that holds the arm),
/// so τ_actuators = Jᵀ f + τ_bias. Both arms apply their forces to the same object: the pair
/// produces f = f_human + f_robot, so the pair's force set is the Minkowski sum F_h ⊕ F_r.
///
/// Quantities (each a function below):
///  - the maximal force along a direction d (a unit vector, normalised on input):
///      h_F(d) = max { dᵀ f | f ∈ F }   (N), by an LP on the constraints above (CLP);
///    for the pair h_{F_h ⊕ F_r}(d) = h_{F_h}(d) + h_{F_r}(d);
///  - the polytopes of both and of the pair (vertex sums, convex hull), their volumes and the volume
///    ratio vol(F_h) / vol(F_r);
///  - for a required task force f*: whether the human alone can produce it (f* ∈ F_h), whether the
///    pair can (f* ∈ F_h ⊕ F_r), and the smallest robot contribution
///      f_r* = argmin { ‖f_r‖₁ | f* − f_r ∈ F_h, f_r ∈ F_r }
///    (an LP; ‖·‖₁ is the sum of the absolute task-frame components, so it depends on the task
///    frame's axes; f_r* = 0 exactly when the human alone can produce f*).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "capkit/capacity/lp/linear_program.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit::metrics {

/// The force set { f | Jᵀ f = N u − τ_bias, u_min ≤ u ≤ u_max } of one arm (see the file comment).
/// Immutable value type; the constructor checks shapes, finiteness and u_min ≤ u_max.
class ArmForceModel {
 public:
  /// @param J       m × n task-frame Jacobian (m ≥ 1, n ≥ 1).
  /// @param N       n × k actuator-to-joint-torque map (k ≥ 1).
  /// @param u_min   k actuator lower limits.
  /// @param u_max   k actuator upper limits, u_min ≤ u_max.
  /// @param tau_bias n joint torques the actuators must also supply.
  /// @throws InvalidArgument naming the argument.
  ArmForceModel(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& N,
                const Eigen::Ref<const Eigen::VectorXd>& u_min,
                const Eigen::Ref<const Eigen::VectorXd>& u_max,
                const Eigen::Ref<const Eigen::VectorXd>& tau_bias);

  /// A robot: N = I, u = joint torques in [t_min, t_max], t_bias e.g. the gravity torques.
  [[nodiscard]] static ArmForceModel robot(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::VectorXd>& t_min,
                                           const Eigen::Ref<const Eigen::VectorXd>& t_max,
                                           const Eigen::Ref<const Eigen::VectorXd>& t_bias);

  [[nodiscard]] Eigen::Index task_dim() const { return J_.rows(); }
  [[nodiscard]] const Eigen::MatrixXd& J() const { return J_; }
  [[nodiscard]] const Eigen::MatrixXd& N() const { return N_; }
  [[nodiscard]] const Eigen::VectorXd& u_min() const { return u_min_; }
  [[nodiscard]] const Eigen::VectorXd& u_max() const { return u_max_; }
  [[nodiscard]] const Eigen::VectorXd& tau_bias() const { return tau_bias_; }

 private:
  Eigen::MatrixXd J_, N_;
  Eigen::VectorXd u_min_, u_max_, tau_bias_;
};

/// A named task direction, e.g. {"up", (0, 0, 1)}; normalised on use (must be non-zero).
struct NamedDirection {
  std::string name;
  Eigen::VectorXd direction;
};

/// The maximal force along one named direction: of the human, of the robot, of both together (N).
struct DirectionalForce {
  std::string name;
  Eigen::VectorXd direction;  ///< the unit direction
  double human = 0;
  double robot = 0;
  double together = 0;  ///< human + robot (the support of the Minkowski sum)
};

/// h_F(d) = max { dᵀ f | f ∈ F } for the unit vector d = direction / ‖direction‖ (N).
/// @throws InvalidArgument (direction of wrong size, non-finite or zero); EmptySet when F is empty
///         (τ_bias beyond the actuator limits); UnboundedSet when F is unbounded along d (J rank
///         deficient); SolverError when CLP fails.
[[nodiscard]] double max_force_along(const ArmForceModel& arm,
                                     const Eigen::Ref<const Eigen::VectorXd>& direction,
                                     const LpOptions& options = {});

/// max_force_along for each direction, for the human, the robot and both.
/// @throws InvalidArgument if the task dimensions differ or a direction is bad (naming it), and as
///         max_force_along.
[[nodiscard]] std::vector<DirectionalForce> max_forces_along(
    const ArmForceModel& human, const ArmForceModel& robot,
    const std::vector<NamedDirection>& directions, const LpOptions& options = {});

/// The force polytopes of the human, the robot and the pair (F_h ⊕ F_r, minkowski_sum.hpp), with
/// their volumes (volume.hpp: length, area, volume … of the set; 0 when it is not full-dimensional).
struct CooperativeForcePolytopes {
  Polytope human, robot, together;
  double human_volume = 0, robot_volume = 0, together_volume = 0;
  double volume_ratio = 0;  ///< human_volume / robot_volume (+∞ if the robot's is 0 and the human's not)
};

/// Combines two force polytopes computed in the same task frame (e.g. by the human and robot force
/// polytope functions).
/// @throws InvalidArgument if a polytope is a placeholder, the dimensions differ, or the vertex pairs
///         exceed max_vertex_pairs; SolverError from Qhull.
[[nodiscard]] CooperativeForcePolytopes cooperative_force_polytopes(
    const Polytope& human, const Polytope& robot, const HullOptions& options = {},
    Eigen::Index max_vertex_pairs = 4'000'000);

/// What the human, alone or helped by the robot, can do about one required task force.
struct TaskForceAssessment {
  Eigen::VectorXd required;     ///< f* (m)
  bool human_alone = false;     ///< f* ∈ F_h
  bool together = false;        ///< f* ∈ F_h ⊕ F_r
  /// The smallest robot contribution f_r* (0 when human_alone; NaN entries when !together).
  Eigen::VectorXd robot_force;
  double robot_force_norm = 0;  ///< ‖f_r*‖₁ (N; NaN when !together)
  Eigen::VectorXd human_force;  ///< f* − f_r* (NaN entries when !together)
  Eigen::VectorXd human_actuation;  ///< u_h realising human_force (k_h; NaN when !together)
  Eigen::VectorXd robot_actuation;  ///< u_r realising robot_force (k_r; NaN when !together)
};

struct TaskForceReport {
  int lps_solved = 0;
  int iterations = 0;  ///< simplex pivots, all LPs
};

/// One assessment per required force, and over the whole set: whether the human alone can produce
/// every force, whether the pair can, and the largest smallest-robot-contribution needed.
struct TaskForceResult {
  std::vector<TaskForceAssessment> forces;
  bool human_alone = false;
  bool together = false;
  double max_robot_force_norm = 0;  ///< max over the forces of ‖f_r*‖₁ (NaN if !together)
  TaskForceReport report;
};

/// Assesses each column of `required` (m × K, K ≥ 1) against the human's and the robot's force sets.
/// An unreachable force is an answer (together = false), not an error.
/// @throws InvalidArgument (task dimensions differ, required of wrong shape or non-finite);
///         SolverError when CLP fails (status and message in the text).
[[nodiscard]] TaskForceResult assess_task_forces(const ArmForceModel& human,
                                                 const ArmForceModel& robot,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& required,
                                                 const LpOptions& options = {});

}  // namespace capkit::metrics
