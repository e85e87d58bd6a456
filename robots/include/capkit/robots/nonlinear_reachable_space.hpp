#pragma once
/// @file
/// The non-linear reachable space of a robot's tool point over a time horizon T, by sampling the
/// joint box through forward kinematics (no linearisation; the linearised ICHM approximation is
/// robot_metrics.hpp):
///
///   Q_T = { q | max(q_min, q₀ + dq_min·T) ≤ q ≤ min(q_max, q₀ + dq_max·T) }   (the joint box)
///   C_T = { x(q) | q ∈ Q_T }  ⊆  conv( x(samples of Q_T) )  approximately,
///
/// x(q) the tool position (forward kinematics). Samples: the points of a regular grid with
/// `samples_per_dim` points per joint (ends included) lying on the faces of Q_T of dimension at most
/// `face_dim` (0: the 2ⁿ corners; 1: the edges; …; n: the whole grid), each point once, plus
/// `random_samples` points drawn uniformly in Q_T from a std::mt19937_64 seeded with `seed` — so the
/// result is deterministic. The returned polytope is the convex hull of the sampled tool positions
/// (Qhull); it is an inner approximation of conv(C_T) that tends to it as the sampling is refined.
/// (The same set and sampling as pycapacity's reachable_space_nonlinear with convex_hull = True.)

#include <Eigen/Core>
#include <cstdint>

#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/robots/robot.hpp"

namespace capkit::robots {

struct NonlinearReachableOptions {
  double horizon = 0.2;         ///< T, s, > 0
  int face_dim = 1;             ///< 0 … n: sample the faces of Q_T up to this dimension
  int samples_per_dim = 5;      ///< grid points per joint, ends included (≥ 2)
  int random_samples = 0;       ///< extra uniform samples in Q_T (≥ 0)
  std::uint64_t seed = 1;       ///< for random_samples
  std::int64_t max_samples = 2'000'000;  ///< refuse (InvalidArgument, with the count) beyond this
  HullOptions hull;
};

struct NonlinearReachableSpace {
  Polytope polytope;        ///< conv of the sampled tool positions (3-D; flat if they are)
  Eigen::MatrixXd points;   ///< 3 × N sampled tool positions (m)
  Eigen::VectorXd q_lower;  ///< n, the joint box Q_T
  Eigen::VectorXd q_upper;
};

/// @throws InvalidArgument (q0 of wrong size or not finite; horizon ≤ 0; face_dim outside 0…n;
///         samples_per_dim < 2; random_samples < 0; more samples than max_samples, with the count;
///         a joint without a finite velocity limit, naming it); EmptySet when q0 lies outside the
///         position limits; SolverError from Qhull.
[[nodiscard]] NonlinearReachableSpace nonlinear_reachable_space(
    const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q0,
    const NonlinearReachableOptions& options = {});

}  // namespace capkit::robots
