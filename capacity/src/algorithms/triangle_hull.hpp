#pragma once
// Private (not installed): a 3-D convex hull kept as a closed triangle mesh, for ICHM's warm start
// (ichm_steps.hpp). Qhull builds a hull from scratch at ≈ 20 000 instructions a point; a warm
// start already has the previous frame's triangles, whose vertices moved a little. This hull takes
// them as they are when every edge is still convex, and adds points incrementally (the facets a
// point sees, found by a walk from the one it sees most, are replaced by a cone over their
// horizon). It never guesses: a configuration it cannot settle — an edge that turned reflex, a
// visible region that is not a disk, a degenerate triangle — is reported (false), and the caller
// builds the hull with Qhull instead.
//
// Triangles are oriented outward (counter-clockwise seen from outside); edge i of a triangle goes
// from corner i to corner i + 1, and its neighbour across it is neighbour[i].
#include <Eigen/Core>
#include <array>
#include <vector>

namespace capkit::detail {

class TriangleHull {
 public:
  struct Triangle {
    std::array<int, 3> corner{};     // point numbers
    std::array<int, 3> neighbour{};  // triangle slots
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, outward
    double offset = 0;                                 // normalᵀp ≤ offset inside
    unsigned id = 0;                                   // never reused
    bool alive = true;
  };

  // Points are numbered 0 … n − 1 (columns of `points`); `triangles` (each three point numbers,
  // outward) must form a closed mesh, the previous hull of these vertices, which have since moved.
  // A point of `moved` (re-solved elsewhere) that now coincides with another vertex is removed
  // (its star re-triangulated); then reflex edges are flipped, each flip relinking only the two
  // triangles and their four neighbours (a few flips, as a perturbed convex mesh needs). False,
  // leaving *this unusable, when a removal or flip cannot be made, an edge is not shared by exactly
  // two triangles, a triangle is degenerate, or an edge stays reflex by more than `eps`.
  // No points and no triangles: the state of a new hull (its arrays kept for the next).
  void clear() {
    count_ = 0;
    triangles_.clear();
    eps_ = 0;
    next_id_ = 0;
  }

  bool assign(const Eigen::Matrix3Xd& points, const std::vector<std::array<int, 3>>& triangles,
              const std::vector<int>& moved, double eps);

  // The hull of the columns of `points` from scratch: a tetrahedron of extreme points, then the
  // others one by one. False (unusable) when the points span no volume or an addition cannot be
  // settled.
  bool build(const Eigen::Matrix3Xd& points, double eps);

  // Adds point p as number num_points(), or inserts point `number` (one of points()). Returns +1
  // when added, 0 when it is inside the hull or on it (within eps; numbered all the same), −1 when
  // the configuration cannot be settled (the hull is then unchanged but for the point's number,
  // and the caller should rebuild it). `hint`: the slot of a triangle the point is likely to see
  // (the facet it was found beyond), which spares the search over every triangle when it does.
  int add(const Eigen::Vector3d& p, int hint = -1);
  int insert(int number, int hint = -1);

  [[nodiscard]] int num_points() const { return static_cast<int>(count_); }
  [[nodiscard]] auto points() const { return points_.leftCols(count_); }
  [[nodiscard]] const std::vector<Triangle>& slots() const { return triangles_; }  // alive or not
  [[nodiscard]] double eps() const { return eps_; }

 private:
  bool set_plane(Triangle& t) const;
  // triangles_ from `mesh`: planes and neighbours; false on a degenerate triangle or an edge not
  // shared by exactly two triangles in opposite directions.
  bool link(const std::vector<std::array<int, 3>>& mesh);
  [[nodiscard]] bool convex_stars() const;
  // Is the edge between triangle a's edge i and its neighbour convex (within eps)?
  [[nodiscard]] bool convex_edge(int a, int i) const;
  // Flips the edge i of triangle s (a, b, c) and its neighbour (b, a, d) into (a, d, c) and
  // (d, b, c), relinking only the triangles around them: 1 when flipped, 0 when it cannot be (c–d
  // is an edge already, or the two would fold), −1 on a broken mesh or a degenerate triangle.
  int flip(int s, int i);
  // Is there an edge c → d around c (triangle s has corner c)?
  [[nodiscard]] bool has_edge(int s, int c, int d) const;
  // In triangle `slot`, the neighbour across its edge (from, to) becomes `neighbour`.
  void relink(int slot, int from, int to, int neighbour);

  Eigen::Matrix3Xd points_;  // the first count_ columns: the points (the rest is room for more)
  Eigen::Index count_ = 0;
  std::vector<Triangle> triangles_;
  double eps_ = 0;
  unsigned next_id_ = 0;
  // add()'s workspace
  std::vector<int> visible_, stack_, horizon_from_, horizon_slot_, horizon_edge_, next_of_;
  std::vector<char> mark_;
  std::vector<Triangle> cone_;
  std::vector<std::array<int, 3>> edges_;  // link()'s workspace
};

}  // namespace capkit::detail
