#pragma once
/// @file
/// Human musculoskeletal capacity metrics computed exactly (HPSM and closed forms), with
/// pycapacity's names (human.joint_torques_polytope, …). The ICHM-based ones (force and velocity
/// polytopes, ICHM acceleration polytope) are in human_metrics_ichm.hpp. Units SI: J the task
/// Jacobian (dim × n), N the moment-arm matrix (n × L, m), muscle forces F (N), joint torques τ
/// (N·m), muscle contraction velocities l̇ (m/s), M the joint-space inertia (n × n, kg·m², symmetric
/// positive definite). Bias convention: see robot_metrics.hpp and docs/algorithms.md.
///
///  - joint torque polytope    { N F | F_min <= F <= F_max }                          (HPSM)
///  - acceleration polytope    { J M⁻¹ N F | F_min <= F <= F_max }                    (HPSM)
///  - velocity ellipsoid       { J q̇ | ‖diag(l̇_max)⁻¹ Nᵀ q̇‖ <= 1 }                 (closed form)
///  - acceleration ellipsoid   { J M⁻¹ N F | ‖diag(F_max)⁻¹ F‖ <= 1 }                (closed form)
///  - force ellipsoid          { f | Jᵀ f = N F, ‖diag(F_max)⁻¹ F‖ <= 1 }            (closed form)

#include <Eigen/Core>

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit::metrics::human {

/// { N F | F_min <= F <= F_max } by HPSM (pycapacity human.joint_torques_polytope); inputs: the muscle
/// forces F at each vertex (a corner of the force box) and the joint torques N F.
/// @throws InvalidArgument naming 'N', 'F_min', 'F_max' (or the facet-candidate count).
[[nodiscard]] CapacityPolytope<HpsmReport> joint_torques_polytope(const Eigen::Ref<const Eigen::MatrixXd>& N,
                                                          const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                                          const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                                          const HpsmOptions& options = {});

/// { J M⁻¹ N F | F_min <= F <= F_max } by HPSM, exact (the ICHM variant is
/// acceleration_polytope_ichm in human_metrics_ichm.hpp); inputs: F and N F at each vertex.
/// @throws InvalidArgument naming the argument; 'M' when not symmetric positive definite.
[[nodiscard]] CapacityPolytope<HpsmReport> acceleration_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                         const Eigen::Ref<const Eigen::MatrixXd>& N,
                                                         const Eigen::Ref<const Eigen::MatrixXd>& M,
                                                         const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                                         const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                                         const HpsmOptions& options = {});

/// { J q̇ | ‖diag(l̇_max)⁻¹ Nᵀ q̇‖ <= 1 } = { J K^{-1/2} u | ‖u‖ <= 1 }, K = N diag(l̇_max)⁻² Nᵀ:
/// shape matrix J K⁻¹ Jᵀ. dl_max > 0.
/// @throws InvalidArgument naming the argument; UnboundedSet when K is singular (a joint velocity
///         that stretches no muscle).
[[nodiscard]] Ellipsoid velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::MatrixXd>& N,
                                           const Eigen::Ref<const Eigen::VectorXd>& dl_max);

/// { J M⁻¹ N F | ‖diag(F_max)⁻¹ F‖ <= 1 }: the SVD of J M⁻¹ N diag(F_max). F_max >= 0.
/// @throws InvalidArgument naming the argument.
[[nodiscard]] Ellipsoid acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                               const Eigen::Ref<const Eigen::MatrixXd>& N,
                                               const Eigen::Ref<const Eigen::MatrixXd>& M,
                                               const Eigen::Ref<const Eigen::VectorXd>& F_max);

/// { f | Jᵀ f = N F, ‖diag(F_max)⁻¹ F‖ <= 1 }: the least-norm F gives fᵀ J K⁻¹ Jᵀ f <= 1 with
/// K = N diag(F_max)² Nᵀ; radii 1/√λ and axes the eigenvectors of J K⁻¹ Jᵀ. F_max > 0.
/// @throws InvalidArgument naming the argument; UnboundedSet when rank J < dim; InvalidArgument
///         naming 'N' when N diag(F_max) has rank < n (a joint no muscle moves).
[[nodiscard]] Ellipsoid force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        const Eigen::Ref<const Eigen::MatrixXd>& N,
                                        const Eigen::Ref<const Eigen::VectorXd>& F_max);

}  // namespace capkit::metrics::human
