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

#include <Eigen/Core>

#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal {

struct MovingCoordinates {
  Eigen::MatrixXd idle;   ///< n × k, orthonormal: the directions that move nothing (k = 0 almost everywhere)
  Eigen::MatrixXd basis;  ///< n × (n − k), orthonormal, orthogonal to idle (the identity when k = 0)
  Eigen::MatrixXd J;      ///< dim × (n − k): J_t basis
  Eigen::MatrixXd N;      ///< (n − k) × L: basisᵀ N
  Eigen::MatrixXd M;      ///< (n − k) × (n − k): basisᵀ M basis

  /// basisᵀ τ (τ itself when nothing is idle). @throws InvalidArgument naming 'tau' of a wrong size.
  [[nodiscard]] Eigen::VectorXd reduce(const Eigen::Ref<const Eigen::VectorXd>& tau) const;
  /// basis X: joint quantities in r (rows) back in q (X itself when nothing is idle; an empty X stays
  /// empty). @throws InvalidArgument naming 'X' with a wrong row count.
  [[nodiscard]] Eigen::MatrixXd lift(const Eigen::Ref<const Eigen::MatrixXd>& X) const;
};

/// The moving coordinates of `evaluation` (its M, N and gravity) with the task Jacobian J_t
/// (dim × n, the rows of the task axes).
/// @throws InvalidArgument when the evaluation has no M or no N, or J_t has not n columns.
[[nodiscard]] MovingCoordinates moving_coordinates(const Evaluation& evaluation,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& J_task);

}  // namespace capkit::musculoskeletal
