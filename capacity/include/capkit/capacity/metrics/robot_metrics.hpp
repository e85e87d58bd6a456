#pragma once
/// @file
/// Robot arm capacity metrics with pycapacity's names (robot.velocity_polytope, …). Units SI:
/// J the task Jacobian (dim × n, dim 1…6: m/rad, or a 6 × n spatial Jacobian), joint velocities
/// q̇ (rad/s), joint torques τ (N·m), M the joint-space inertia (n × n, kg·m², symmetric positive
/// definite), task velocities (m/s), accelerations (m/s²), forces (N).
///
/// Bias convention (shared with the human metrics, see docs/algorithms.md): t_bias is the joint
/// torque the actuators must ALSO supply, e.g. the gravity compensation g(q) (and C(q, q̇) q̇) of
///     M q̈ + C(q, q̇) q̇ + g(q) = τ.
/// The force f is the one the end effector applies to the environment, so in static balance
///     τ = Jᵀ f + t_bias,
/// and the acceleration available is q̈ = M⁻¹ (τ − t_bias). Holding a load against gravity
/// therefore leaves less force upwards than downwards. An empty t_bias (size 0) means none.
///
///  - velocity polytope      { J q̇ | q̇_min <= q̇ <= q̇_max }                        (HPSM)
///  - acceleration polytope  { J M⁻¹ (τ − t_bias) | τ_min <= τ <= τ_max }          (HPSM)
///  - force polytope         { f | Jᵀ f + t_bias = τ, τ_min <= τ <= τ_max }        (VEPOLI²)
///  - force polytope sum     P₁ ⊕ P₂ of two arms' force polytopes (Minkowski sum)
///  - force intersection     P₁ ∩ P₂ = { f | τ_min <= J₁ᵀ f + t_bias₁ <= τ_max, same for arm 2 }
///  - velocity ellipsoid     { J q̇ | ‖diag(q̇_max)⁻¹ q̇‖ <= 1 }
///  - acceleration ellipsoid { J M⁻¹ τ | ‖diag(τ_max)⁻¹ τ‖ <= 1 }
///  - force ellipsoid        { f | ‖diag(τ_max)⁻¹ Jᵀ f‖ <= 1 }

#include <Eigen/Core>

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"

namespace capkit::metrics::robot {

/// { J q̇ | q̇_min <= q̇ <= q̇_max } by HPSM; a rank-deficient J gives the flat polytope. The result's
/// inputs.joint_velocities hold q̇ at each vertex.
/// @throws InvalidArgument naming 'J', 'dq_min', 'dq_max'.
[[nodiscard]] CapacityPolytope<HpsmReport> velocity_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                    const Eigen::Ref<const Eigen::VectorXd>& dq_min,
                                                    const Eigen::Ref<const Eigen::VectorXd>& dq_max,
                                                    const HpsmOptions& options = {});

/// { J M⁻¹ (τ − t_bias) | τ_min <= τ <= τ_max } by HPSM (t_bias may be empty); inputs.joint_torques
/// hold τ (t_bias included) at each vertex.
/// @throws InvalidArgument naming the argument; 'M' when not square n × n, not symmetric or not
///         positive definite.
[[nodiscard]] CapacityPolytope<HpsmReport> acceleration_polytope(
    const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& M,
    const Eigen::Ref<const Eigen::VectorXd>& t_min, const Eigen::Ref<const Eigen::VectorXd>& t_max,
    const Eigen::Ref<const Eigen::VectorXd>& t_bias = Eigen::VectorXd(),
    const HpsmOptions& options = {});

/// { f | Jᵀ f + t_bias = τ, τ_min <= τ <= τ_max } by VEPOLI² (t_bias may be empty); inputs.joint_torques
/// hold τ (t_bias included) at each vertex.
/// @throws InvalidArgument naming the argument; UnboundedSet when rank J < dim (a force in the left
///         null space of J costs no torque); EmptySet when the bias leaves no feasible force.
[[nodiscard]] CapacityPolytope<Vepoli2Report> force_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                 const Eigen::Ref<const Eigen::VectorXd>& t_min,
                                                 const Eigen::Ref<const Eigen::VectorXd>& t_max,
                                                 const Eigen::Ref<const Eigen::VectorXd>& t_bias = Eigen::VectorXd(),
                                                 const Vepoli2Options& options = {});

/// Memory that the in-place velocity_polytope and force_polytope below reuse from call to call (the
/// algorithms' scratch, Jᵀ and the torque box less the bias; nothing in it is a result): one per
/// thread, like multibody::Workspace.
struct RobotPolytopeWorkspace {
  HpsmWorkspace hpsm;
  Vepoli2Workspace vepoli2;
  Eigen::MatrixXd A;       ///< Jᵀ
  Eigen::VectorXd lo, hi;  ///< t_min − t_bias, t_max − t_bias
};

/// velocity_polytope() and force_polytope() written into `out`, the previous result (its polytope's
/// and joint quantities' matrices reused), with the scratch of `workspace`: the same sets, vertex for
/// vertex, and the same failures. For a 3-D task space at full rank they allocate nothing once the
/// vertex and facet counts repeat those of the previous call (a controller's frames).
/// @throws as the functions above; `out` is then unspecified.
void velocity_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& dq_min,
                       const Eigen::Ref<const Eigen::VectorXd>& dq_max, const HpsmOptions& options,
                       RobotPolytopeWorkspace& workspace, CapacityPolytope<HpsmReport>& out);
void force_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& t_min,
                    const Eigen::Ref<const Eigen::VectorXd>& t_max, const Eigen::Ref<const Eigen::VectorXd>& t_bias,
                    const Vepoli2Options& options, RobotPolytopeWorkspace& workspace,
                    CapacityPolytope<Vepoli2Report>& out);

// force_polytope_sum and force_polytope_intersection take the same two-arm arguments in
// pycapacity's order, so their declarations look alike; their checks are shared (two_arm_limits).

/// The Minkowski sum of the force polytopes of two arms holding one object (J₁, J₂ dim × n₁, n₂;
/// each arm its own limits and bias). inputs.joint_torques is (n₁ + n₂) × k: [τ₁; τ₂] at each vertex
/// (biases included); the report adds up both arms' VEPOLI² reports.
/// @throws as force_polytope, naming the argument of the arm concerned.
[[nodiscard]] CapacityPolytope<Vepoli2Report> force_polytope_sum(
    const Eigen::Ref<const Eigen::MatrixXd>& J1, const Eigen::Ref<const Eigen::MatrixXd>& J2,
    const Eigen::Ref<const Eigen::VectorXd>& t1_min, const Eigen::Ref<const Eigen::VectorXd>& t1_max,
    const Eigen::Ref<const Eigen::VectorXd>& t2_min, const Eigen::Ref<const Eigen::VectorXd>& t2_max,
    const Eigen::Ref<const Eigen::VectorXd>& t1_bias = Eigen::VectorXd(),
    const Eigen::Ref<const Eigen::VectorXd>& t2_bias = Eigen::VectorXd(),
    const Vepoli2Options& options = {});

/// The intersection of the force polytopes of two arms: the forces both can apply, exactly, by
/// VEPOLI² on the stacked constraints [J₁ᵀ; J₂ᵀ]; inputs.joint_torques is [τ₁; τ₂] as for the sum.
/// @throws as force_polytope; EmptySet when the two polytopes do not meet.
[[nodiscard]] CapacityPolytope<Vepoli2Report> force_polytope_intersection(
    const Eigen::Ref<const Eigen::MatrixXd>& J1, const Eigen::Ref<const Eigen::MatrixXd>& J2,
    const Eigen::Ref<const Eigen::VectorXd>& t1_min, const Eigen::Ref<const Eigen::VectorXd>& t1_max,
    const Eigen::Ref<const Eigen::VectorXd>& t2_min, const Eigen::Ref<const Eigen::VectorXd>& t2_max,
    const Eigen::Ref<const Eigen::VectorXd>& t1_bias = Eigen::VectorXd(),
    const Eigen::Ref<const Eigen::VectorXd>& t2_bias = Eigen::VectorXd(),
    const Vepoli2Options& options = {});

/// { J q̇ | ‖diag(q̇_max)⁻¹ q̇‖ <= 1 }: axes and radii from the SVD of J diag(q̇_max) (pycapacity's
/// convention). q̇_max >= 0; a zero limit or a rank-deficient J gives zero radii.
/// @throws InvalidArgument naming 'J' or 'dq_max'.
[[nodiscard]] Ellipsoid velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::VectorXd>& dq_max);

/// { J M⁻¹ τ | ‖diag(τ_max)⁻¹ τ‖ <= 1 }: the SVD of J M⁻¹ diag(τ_max).
/// @throws InvalidArgument naming 'J', 'M' or 't_max'.
[[nodiscard]] Ellipsoid acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                               const Eigen::Ref<const Eigen::MatrixXd>& M,
                                               const Eigen::Ref<const Eigen::VectorXd>& t_max);

/// { f | ‖diag(τ_max)⁻¹ Jᵀ f‖ <= 1 }: with J diag(τ_max)⁻¹ = U Σ Vᵀ, axes U and radii 1/σ.
/// @throws InvalidArgument naming 'J' or 't_max' (t_max > 0); UnboundedSet when rank J < dim.
[[nodiscard]] Ellipsoid force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        const Eigen::Ref<const Eigen::VectorXd>& t_max);

/// The same ellipsoids written into `out` (any Ellipsoid, e.g. the previous frame's), for loops
/// that follow a motion: `out` keeps its storage when its dimension is J's rows — no allocation
/// (but the acceleration ellipsoid's J M⁻¹, one matrix). Equal to the functions
/// above, bit for bit.
/// @throws as the functions above. `out` is unchanged when the inputs are refused before it is
///         written (J's shape, M, the limits; J's entries for the acceleration ellipsoid); after an
///         exception that follows (J not finite for the velocity and force ellipsoids, found in
///         the pass that scales its columns; UnboundedSet; SolverError) it is the point {0} of J's
///         dimension (a valid Ellipsoid).
void velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& dq_max,
                        Ellipsoid& out);
void acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& M,
                            const Eigen::Ref<const Eigen::VectorXd>& t_max, Ellipsoid& out);
void force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& t_max,
                     Ellipsoid& out);

}  // namespace capkit::metrics::robot
