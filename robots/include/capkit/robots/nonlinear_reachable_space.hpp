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
/// C_T itself is not convex: with shape = alpha_wrap the result also holds the alpha wrap of the
/// samples (alpha_wrap.hpp: a closed, outward-oriented triangle mesh W ⊇ samples, its vertices at
/// `wrap.offset` from them (within 1 %), so W ⊆ polytope ⊕ ball(1.01 offset); pycapacity's defaults alpha = bounding-box
/// diagonal / 5, offset = 0.01 m).
/// (The same set and sampling as pycapacity's reachable_space_nonlinear, whose n_samples is
/// samples_per_dim − 1 and facet_dim is face_dim; its convex_hull = False is shape = alpha_wrap.)

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "capkit/capacity/geometry/alpha_wrap.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/robots/robot.hpp"

namespace capkit::robots {

/// The shape returned for the sampled reachable set: its convex hull only, or also its alpha wrap.
enum class ReachableShape { convex_hull, alpha_wrap };

struct NonlinearReachableOptions {
  double horizon = 0.2;         ///< T, s, > 0
  int face_dim = 1;             ///< 0 … n: sample the faces of Q_T up to this dimension
  int samples_per_dim = 5;      ///< grid points per joint, ends included (≥ 2)
  int random_samples = 0;       ///< extra uniform samples in Q_T (≥ 0)
  std::uint64_t seed = 1;       ///< for random_samples
  std::int64_t max_samples = 2'000'000;  ///< refuse (InvalidArgument, with the count) beyond this
  HullOptions hull;
  ReachableShape shape = ReachableShape::convex_hull;
  AlphaWrapOptions wrap;  ///< for shape = alpha_wrap
};

struct NonlinearReachableSpace {
  Polytope polytope;        ///< conv of the sampled tool positions (3-D; flat if they are)
  std::optional<AlphaWrap> wrap;  ///< shape = alpha_wrap: the non-convex closed mesh of the samples
  Eigen::MatrixXd points;   ///< 3 × N sampled tool positions (m)
  Eigen::VectorXd q_lower;  ///< n, the joint box Q_T
  Eigen::VectorXd q_upper;
};

/// @throws InvalidArgument (q0 of wrong size or not finite; horizon ≤ 0; face_dim outside 0…n;
///         samples_per_dim < 2; random_samples < 0; more samples than max_samples, with the count;
///         a joint without a finite velocity limit, naming it; options.wrap as alpha_wrap());
///         EmptySet when q0 lies outside the position limits; SolverError from Qhull or CGAL.
[[nodiscard]] NonlinearReachableSpace nonlinear_reachable_space(
    const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q0,
    const NonlinearReachableOptions& options = {});

/// The samples of a joint box {q | q_lower ≤ q ≤ q_upper} (n each, 1 ≤ n ≤ 62) as described above, by
/// the sampling fields of `options` (face_dim, samples_per_dim, random_samples, seed, max_samples;
/// horizon, hull, shape and wrap are not used): an n × N matrix, one sample per column, the grid
/// points first (each once), then the random ones. nonlinear_reachable_space samples Q_T with it;
/// a forward kinematics of one's own can map them (pycapacity's reachable_space_nonlinear in Python).
/// @throws InvalidArgument (q_lower, q_upper not finite, of different sizes or q_lower > q_upper,
///         naming them; n outside 1…62; face_dim outside 0…n; samples_per_dim < 2; random_samples < 0; more samples
///         than max_samples, with the count).
[[nodiscard]] Eigen::MatrixXd joint_box_samples(const Eigen::Ref<const Eigen::VectorXd>& q_lower,
                                                const Eigen::Ref<const Eigen::VectorXd>& q_upper,
                                                const NonlinearReachableOptions& options = {});

}  // namespace capkit::robots
