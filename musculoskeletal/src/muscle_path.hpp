#pragma once
// A muscle path over its wrap surfaces at one posture, as OpenSim's GeometryPath builds it
// (applyWrapObjects; docs/wrapping.md "Which segment wraps"): private to the evaluator.
//
// The path starts as its active path points, in order. Each PathWrap, in the path's order, wraps
// ONE segment of its range [first, last] of path points — of the current path, which holds the
// tangent points of the wraps placed before it: the first segment whose wrap is a mandatory_wrap
// (it enters the surface), else the candidate (wrapped) that lengthens the path least; its two
// tangent points T1, T2 are inserted into the path. With two or more PathWraps this is repeated,
// each wrap taken out and placed again against the others' latest tangent points, until the
// length moves by less than kLengthTolerance and the tangent points by less than kPointTolerance
// (OpenSim: 0.5 mm of length; here to convergence, so that the moment arms are those of the
// length), at most kMaxIterations times; after the first round, when
// the first wrap wrapped no segment and the second had a point inside, the two swap places. Where
// the rounds cycle without a fixed point (a wrap hopping between two segments, each placement
// undoing the other: MoBL-ARMS's TRIlong at extreme shoulder elevation, 0.39 m and 0.99 m in
// turn), OpenSim keeps whatever its 8th round leaves. capkit takes the segments each wrap holds in
// the last two rounds, and for each such choice repeats the rounds with every wrap on its segment
// until the tangent points settle: the shorter of these two settled paths is kept (each is a
// fixed point, so its moment arms are those of its length; the shortest round's path when neither
// settles).
//
//   l = Σ_straight |n_{i+1} − n_i| + Σ_wraps arc_w          (n_i the nodes: points and tangent points)
//
// ∂l: every node rides on a body (a path point on its own, a tangent point on its surface's); at
// the converged path every wrap is the shortest for its neighbours, so sliding the tangent points
// changes l only to second order and each straight piece a→b contributes u·(ḃ − ȧ), u its unit
// direction, the arcs nothing (they move rigidly with their surface). A torus adds the turn of its
// cylinder with its contact line (WrapResult::dlength_dP0 and dlength_dS0 at the line's path
// points, the reactions on the torus's body), as does a constrained ellipsoid through its mirrored
// contact point; a zero-length tangent piece (a point on the surface) takes the wrap's own
// derivative at its neighbour. The contact line of a wrap is the line of the path points bounding
// its segment (the segment itself for the first wrap placed on it): so, with c fixed, every wrap is
// the shortest for its neighbours and the rule above is exact on paths over several wraps.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "capkit/musculoskeletal/wrapping.hpp"

namespace capkit::musculoskeletal::detail {

/// One PathWrap of a muscle at a posture: its surface, where the surface is in ground, and its
/// range of path points.
struct PathWrapInGround {
  int object;  ///< the wrap object (two PathWraps over one object share it)
  int body;    ///< the body carrying the surface
  Eigen::Matrix3d R_GW;
  Eigen::Vector3d p_GW;
  const WrapSurface* surface;
  int first, last;  ///< path point indices (0-based, inclusive)
};

/// A node of the path: an active path point (`point` ≥ 0) or a tangent point of wrap `wrap`.
struct PathNode {
  int body = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in ground
  int point = -1;
  int wrap = -1;
};

/// A spatial force on a body: `force` through `point` (ground).
struct BodyForce {
  int body;
  Eigen::Vector3d point, force;
};

/// The path of one muscle and its scratch memory (sized once, reused posture after posture).
struct MusclePath {
  std::vector<PathNode> nodes;
  std::vector<WrapResult> results;  ///< per PathWrap: its result in ground axes while placed
  std::vector<char> placed;         ///< per PathWrap: its T1, T2 are in `nodes`
  std::vector<std::array<int, 2>> line_points;  ///< per PathWrap: the path points of its contact line
  std::vector<int> order;
  std::vector<WrapAction> actions;
  std::vector<std::array<int, 2>> segments;  ///< per PathWrap: the nodes bounding its segment (node_key)
  std::vector<Eigen::Vector3d> previous_tangents;  ///< per PathWrap: T1, T2 of the round before (scratch)
  std::vector<char> previous_placed;
  std::vector<Eigen::Vector3d> gradient;  ///< per node: ∂l/∂(node position)
  std::vector<BodyForce> reactions;       ///< the wraps' reactions on their surfaces' bodies
  std::vector<PathNode> shortest_nodes;   ///< the shortest round's path, kept for a cycle
  std::vector<WrapResult> shortest_results;
  std::vector<std::array<int, 2>> shortest_line_points;
  std::vector<char> shortest_placed;

  static constexpr int kMaxIterations = 32;
  static constexpr double kLengthTolerance = 1e-12;  ///< m, relative to max(1, l)
  /// m: the tangent points too must settle — l is stationary in them, so a length settled to 1e-12
  /// leaves them ~1e-6 m apart, and the moment arms (first order in them) off by ~1e-6 relative.
  static constexpr double kPointTolerance = 1e-11;
};

/// Places the wraps on the path whose `nodes` hold the active path points (in order).
/// @throws SolverError from an ellipsoid wrap that does not converge.
void place_wraps(const std::vector<PathWrapInGround>& wraps, const WrapOptions& options, MusclePath& path);

/// l of the path as it stands.
double path_length(const MusclePath& path);

/// path.gradient (per node) and path.reactions of the placed path (file comment); returns l.
double path_gradient(const std::vector<PathWrapInGround>& wraps, MusclePath& path);

}  // namespace capkit::musculoskeletal::detail
