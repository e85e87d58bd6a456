#pragma once
/// @file
/// A posture's matrices in the coordinate directions that move something. At a coordinate
/// singularity some direction v of the independent coordinates moves nothing the capacity sets see:
///
///     M v = 0,   J_t v = 0,   Nᵀ v = 0,   gᵀ v = 0
///
/// (no kinetic energy, the hand, the muscle lengths and the potential energy unchanged). The 7-DOF
/// arm at shoulder elevation 0 is the case in point: the plane of elevation `elv_angle` rotates the
/// humerus about one axis before the elevation and back about the same axis after it, so at zero
/// elevation it moves nothing (the gimbal singularity of the Holzbaur shoulder); M is singular and
/// N rank-deficient there, yet every set is well defined. With `basis` an orthonormal basis of the
/// complement of those directions (q̇ = basis ṙ), every set of human_capacity.hpp is the same set
/// in the coordinates r, with
///
///     J_r = J_t basis,   N_r = basisᵀ N,   M_r = basisᵀ M basis,   τ_r = basisᵀ τ_bias,
///
/// (the rows vᵀ of the constraints read 0 = 0), M_r positive definite and N_r of full row rank where
/// the model is sound, and the sets' joint quantities in q are basis × theirs in r (the
/// minimum-norm ones: the idle directions' share is arbitrary, here 0).
///
/// Found as: the eigenvectors of M with eigenvalues ≤ 1e-10 λ_max (only when M fails the Cholesky
/// test of checks::inertia, so at every regular posture basis is the identity and the matrices are
/// the evaluation's, bit for bit), restricted to the directions w where J_t w, Nᵀ w and gᵀ w are
/// below 1e-9 of ‖J_t‖, ‖N‖ and ‖g‖. A null direction of M that moves the hand, a muscle or the
/// potential energy is not idle: a body moves without inertia (a broken model), and the sets that
/// need M⁻¹ fail as before.
///
/// The hidden rotation: the idle direction stands for a rotation the joint still has (the shoulder
/// turning the arm out of its plane of elevation), which q cannot express at q. With the
/// evaluation's SingularLimit (evaluator.hpp) it becomes one more coordinate w, last, with its
/// limits J_t w = P ∂(J v)/∂q_s, Nᵀ w, gᵀ w and M's row — and every set is the limit of the
/// neighbouring postures' sets, as a person's strength is continuous in the posture. Without it
/// (EvaluationOptions::singular_limit off) the rows vᵀ are dropped, as above: a force along the
/// hidden rotation's motion then costs no joint torque and the force sets reach kilonewtons.
/// Where a body turns with v at q (SingularLimit::inertial: v is not idle, M v ≠ 0), the force and
/// velocity sets take basis ⊥ v and w, and the acceleration sets q itself (w does not accelerate in
/// the limit; v's rows of J, N and g are 0 there) — the `sets` argument says which.

#include <Eigen/Core>

#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal {

/// Which sets the coordinates are for (they differ only when a body turns with the hidden rotation).
enum class SetsOf { force_and_velocity, acceleration };

/// The coordinates r = (basisᵀ q, then w with `hidden_rotation`): m = n − k (+ 1) of them.
struct MovingCoordinates {
  Eigen::MatrixXd idle;   ///< n × k, orthonormal: the directions that move nothing (k = 0 almost everywhere)
  Eigen::MatrixXd basis;  ///< n × (n − k), orthonormal, orthogonal to idle (the identity when k = 0)
  bool hidden_rotation = false;  ///< the last coordinate is w, the evaluation's singular limit
  Eigen::MatrixXd J;      ///< dim × m: J_t basis (then J_t w)
  Eigen::MatrixXd N;      ///< m × L: basisᵀ N (then Nᵀ w)
  Eigen::MatrixXd M;      ///< m × m: basisᵀ M basis (then M's limit row and column for w); 0 × 0 for
                          ///< SetsOf::force_and_velocity when w is SingularLimit::inertial
  Eigen::VectorXd gravity;  ///< m: basisᵀ g (then gᵀ w)

  /// A joint torque τ in r: basisᵀ τ (τ itself when nothing is idle), then 0 along w — a torque
  /// that does not change with the posture and does nothing along v does nothing along w
  /// (gravity's share along w is `gravity`'s). @throws InvalidArgument naming 'tau' of a wrong size.
  [[nodiscard]] Eigen::VectorXd reduce(const Eigen::Ref<const Eigen::VectorXd>& tau) const;
  /// basis X: joint quantities in r (rows) back in q (X itself when nothing is idle; an empty X stays
  /// empty). w's share is left out: no rate or torque of q expresses the hidden rotation at q.
  /// @throws InvalidArgument naming 'X' with a wrong row count.
  [[nodiscard]] Eigen::MatrixXd lift(const Eigen::Ref<const Eigen::MatrixXd>& X) const;
};

/// The moving coordinates of `evaluation` (its J, M, N, gravity and singular limit) for `sets` in
/// the task space of the k × 3 `task_basis` P (J_t = P J; the identity for ground x, y, z).
/// @throws InvalidArgument when the evaluation has no M or no N, or the basis has not 3 columns.
[[nodiscard]] MovingCoordinates moving_coordinates(const Evaluation& evaluation,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& task_basis, SetsOf sets);

}  // namespace capkit::musculoskeletal
