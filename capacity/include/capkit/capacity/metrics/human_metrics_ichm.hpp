#pragma once
/// @file
/// Human musculoskeletal capacity polytopes computed by ICHM (ichm.hpp), with pycapacity's names.
/// All units SI: J the task Jacobian (dim × n, dim 1…6: m per rad, or a 6 × n wrench Jacobian),
/// N the moment-arm matrix (n × L, m), muscle forces F (N), joint torques τ (N·m), joint velocities
/// q̇ (rad/s), muscle contraction velocities l̇ (m/s), M the joint-space inertia (n × n, kg·m², symmetric
/// positive definite: checks::inertia).
///
/// Bias convention (shared with the robot metrics' t_bias, see docs/algorithms.md): τ_bias is the
/// joint torque the muscles must ALSO supply, e.g. the gravity compensation g(q) of
/// M q̈ + C(q, q̇) q̇ + g(q) = τ. The force f is the one the hand applies to the environment, so in
/// static balance N F = Jᵀ f + τ_bias. Holding an arm still against gravity therefore leaves less
/// force upwards than downwards.

#include <Eigen/Core>
#include <optional>

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit::metrics::human {

/// The force and acceleration polytopes below are inner approximations (see IchmReport) with the
/// muscle forces F and joint torques N F at each vertex; the velocity polytopes carry the joint
/// velocities q̇ and muscle velocities l̇ = −Nᵀ q̇ (none without N). `outer` ⊇ the true set with
/// IchmOptions::compute_outer. With a `warm_start` (the previous posture's, e.g. the last frame of
/// a motion; see ichm.hpp) the set is warm-started from it and it is replaced by this solve's.

/// The force polytope { f | Jᵀ f = N F − τ_bias, F_min ≤ F ≤ F_max } (pycapacity
/// human.force_polytope; Skuric et al. 2022).
/// @param tau_bias n entries, or empty for none (see the bias convention above)
/// @throws InvalidArgument naming the argument (sizes, NaN/Inf, F_min > F_max, options);
///         UnboundedSet when J has rank < dim (forces in J's left null space cost no torque);
///         EmptySet when no F in the box balances τ_bias (e.g. a bias beyond the muscles' reach).
[[nodiscard]] CapacityPolytope<IchmReport> force_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& N,
                                                  const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                                  const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                                  const Eigen::Ref<const Eigen::VectorXd>& tau_bias,
                                                  const IchmOptions& options = {},
                                                  IchmWarmStart* warm_start = nullptr);

/// The acceleration polytope { J q̈ | M q̈ = N F − τ_bias, F_min ≤ F ≤ F_max } by ICHM (at rest; the
/// HPSM path, without bias, is acceleration_polytope of human_metrics.hpp: the same set for an
/// empty τ_bias); inputs also hold the joint accelerations q̈ at each vertex.
/// @param tau_bias n entries, or empty for none (the bias convention above)
/// @throws InvalidArgument naming the argument; 'M' when not n × n, not symmetric or not positive
///         definite (checks::inertia).
[[nodiscard]] CapacityPolytope<IchmReport> acceleration_polytope_ichm(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& N,
    const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& F_min,
    const Eigen::Ref<const Eigen::VectorXd>& F_max, const Eigen::Ref<const Eigen::VectorXd>& tau_bias,
    const IchmOptions& options = {}, IchmWarmStart* warm_start = nullptr);

/// The velocity polytope with muscle contraction limits
/// { J q̇ | l̇ = −Nᵀ q̇, l̇_min ≤ l̇ ≤ l̇_max } (pycapacity human.velocity_polytope).
/// A rank-deficient J gives the flat (lower-dimensional) polytope.
/// @throws InvalidArgument naming the argument; UnboundedSet when some joint velocity moves no
///         muscle (Nᵀ has a null space that J sees): add joint velocity limits (overload below).
[[nodiscard]] CapacityPolytope<IchmReport> velocity_polytope(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& N,
    const Eigen::Ref<const Eigen::VectorXd>& dl_min, const Eigen::Ref<const Eigen::VectorXd>& dl_max,
    const IchmOptions& options = {}, IchmWarmStart* warm_start = nullptr);

/// The velocity polytope with both muscle contraction and joint velocity limits
/// { J q̇ | l̇ = −Nᵀ q̇, l̇_min ≤ l̇ ≤ l̇_max, q̇_min ≤ q̇ ≤ q̇_max }.
/// @throws InvalidArgument naming the argument; EmptySet when the limits exclude every q̇.
[[nodiscard]] CapacityPolytope<IchmReport> velocity_polytope(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& N,
    const Eigen::Ref<const Eigen::VectorXd>& dl_min, const Eigen::Ref<const Eigen::VectorXd>& dl_max,
    const Eigen::Ref<const Eigen::VectorXd>& dq_min, const Eigen::Ref<const Eigen::VectorXd>& dq_max,
    const IchmOptions& options = {});

/// The velocity polytope with joint velocity limits only { J q̇ | q̇_min ≤ q̇ ≤ q̇_max } by ICHM.
[[nodiscard]] CapacityPolytope<IchmReport> velocity_polytope_joint_limits(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& dq_min,
    const Eigen::Ref<const Eigen::VectorXd>& dq_max, const IchmOptions& options = {});

/// The constraint sets of the functions above in ICHM's general form (for check_support and for
/// users who want the matrices): same arguments, same checks.
[[nodiscard]] IchmProblem force_polytope_problem(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& N,
                                                 const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                                 const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                                 const Eigen::Ref<const Eigen::VectorXd>& tau_bias);
[[nodiscard]] IchmProblem velocity_polytope_problem(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& N,
    const Eigen::Ref<const Eigen::VectorXd>& dl_min, const Eigen::Ref<const Eigen::VectorXd>& dl_max);

}  // namespace capkit::metrics::human
