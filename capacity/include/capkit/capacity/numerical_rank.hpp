#pragma once
/// @file
/// The one rule by which capkit tells the numerical rank of a matrix from its singular values
/// (capacity/'s algorithms and metrics, and the model layer's task spaces and coordinate
/// singularities):
///
///     rank(A) = #{ i | σ_i > tol · σ_1,  σ_i > 0 }     (σ decreasing)

#include <Eigen/Core>
#include <Eigen/SVD>

namespace capkit {

/// The relative rank tolerance of capkit::capacity: a singular value counts when it exceeds
/// 1e-10 times the largest. Relative, so that the rank does not depend on the units of the matrix
/// (N·m per N, m per rad), only on its shape. 1e-10, because a Jacobi SVD returns the singular
/// values of an exactly rank-deficient matrix as rounding noise, a small multiple of the machine
/// epsilon (2.2e-16) times σ₁: 1e-10 leaves six orders of magnitude for the rounding of the products
/// the matrix came from, and still counts every direction a model has (a posture so close to
/// singular that σ/σ₁ < 1e-10 needs forces 1e10 times larger along it than along its best one).
inline constexpr double rank_tolerance = 1e-10;

/// The tolerance of the ellipsoid metrics' full-rank check (an ellipsoid's radii are 1/σ): looser
/// than the rule above, because an ellipsoid needs no reduction or pseudo-inverse whose conditioning
/// the rank decides — a thin direction only gives a long, still exact, radius — so only singular
/// values at the rounding level (~1e-16 σ₁ from the Jacobi SVD) mean that the set is unbounded.
inline constexpr double ellipsoid_rank_tolerance = 1e-12;

/// The number r of the singular values σ (decreasing, as Eigen's SVDs return them) with
/// σ_i > `relative` σ₁ and σ_i > 0; 0 for an empty σ. The default `relative` is the rule above;
/// a site asking a different question passes its own, named, and says why.
[[nodiscard]] inline Eigen::Index numerical_rank(const Eigen::Ref<const Eigen::VectorXd>& sigma,
                                                 double relative = rank_tolerance) {
  const double threshold = sigma.size() > 0 ? relative * sigma(0) : 0.0;
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma(rank) > threshold && sigma(rank) > 0) ++rank;
  return rank;
}

/// The number of the singular values σ (decreasing) with σ_i > `floor` (>= 0) and σ_i > 0: the
/// rank at an absolute scale the caller knows (a width in the units of the set), for a question
/// that is not relative to the largest singular value.
[[nodiscard]] inline Eigen::Index rank_above(const Eigen::Ref<const Eigen::VectorXd>& sigma, double floor) {
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma(rank) > floor && sigma(rank) > 0) ++rank;
  return rank;
}

/// The smallest singular value of A (0 for an empty A): how near A is to losing rank — for a hand
/// Jacobian, how little the hand moves per radian along its worst direction (m), the measure of a
/// near-singular posture in sweeps, analyse and the strongest-posture search.
[[nodiscard]] inline double smallest_singular_value(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  return A.size() ? Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues().minCoeff() : 0.0;
}

}  // namespace capkit
