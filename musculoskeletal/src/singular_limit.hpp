#pragma once
// Private (not installed): the idle directions of a posture (the rule of moving_coordinates.hpp)
// and the limit of the matrices along one (SingularLimit, evaluator.hpp).

#include <Eigen/Core>
#include <optional>

#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal::detail {

/// The directions of q that move nothing at the evaluation's posture, and an orthonormal basis of
/// the others: M's null directions (eigenvalues ≤ 1e-10 λ_max, only when M fails the Cholesky
/// test of checks::inertia) along which J_task, Nᵀ and gᵀ are below 1e-9 of ‖J_task‖, ‖N‖, ‖g‖.
/// `idle` has no column at a regular posture (and `basis` is then the identity).
struct IdleDirections {
  Eigen::MatrixXd idle;   ///< n × k
  Eigen::MatrixXd basis;  ///< n × (n − k): M's regular eigenvectors, then the seen null directions
};
[[nodiscard]] IdleDirections idle_directions(const Evaluation& evaluation, const Eigen::Ref<const Eigen::MatrixXd>& J_task);

/// The limit along the direction the evaluation's J, N and gravity do not see, when there is exactly
/// one (their stacked rows, each scaled by its norm, have one singular value below 1e-9; found by
/// a 1e-12 test on their n × n Gram matrix first, so a regular posture costs one small eigenvalue
/// problem), evaluating the model at q ± 1e-4 e_s for every coordinate s (`options` without the
/// limit); nullopt otherwise, or when no coordinate's change makes the direction move anything.
[[nodiscard]] std::optional<SingularLimit> singular_limit(const Evaluator& evaluator, Workspace& workspace,
                                                          const multibody::EndEffector& end_effector,
                                                          const EvaluationOptions& options, const Evaluation& evaluation);

}  // namespace capkit::musculoskeletal::detail
