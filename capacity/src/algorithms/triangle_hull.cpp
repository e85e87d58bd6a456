// A 3-D convex hull kept as a closed triangle mesh (triangle_hull.hpp).
#include "algorithms/triangle_hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace capkit::detail {

bool TriangleHull::set_plane(Triangle& t) const {
  const Eigen::Vector3d a = points_.col(t.corner[0]), b = points_.col(t.corner[1]), c = points_.col(t.corner[2]);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double norm = n.norm();
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  if (!(norm > 1e-12 * scale * scale) || !(scale > eps_)) return false;  // degenerate
  t.normal = n / norm;
  t.offset = t.normal.dot(a);
  return true;
}

bool TriangleHull::convex_edge(int a, int i) const {
  const Triangle& t = triangles_[static_cast<std::size_t>(a)];
  const Triangle& u = triangles_[static_cast<std::size_t>(t.neighbour[static_cast<std::size_t>(i)])];
  // u's corner opposite the shared edge
  for (int k = 0; k < 3; ++k) {
    const int v = u.corner[static_cast<std::size_t>(k)];
    if (v == t.corner[static_cast<std::size_t>(i)] || v == t.corner[static_cast<std::size_t>((i + 1) % 3)]) continue;
    return t.normal.dot(points_.col(v)) - t.offset <= eps_;
  }
  return false;
}

bool TriangleHull::link(const std::vector<std::array<int, 3>>& mesh) {
  triangles_.clear();
  triangles_.reserve(4 * mesh.size());
  // every directed edge (from, to, triangle), sorted: each must appear once, and its reverse too
  std::vector<std::array<int, 3>>& edges = edges_;
  edges.clear();
  for (const std::array<int, 3>& c : mesh) {
    Triangle t;
    t.corner = c;
    t.id = next_id_++;
    if (!set_plane(t)) return false;
    const int slot = static_cast<int>(triangles_.size());
    for (std::size_t i = 0; i < 3; ++i) edges.push_back({c[i], c[(i + 1) % 3], slot});
    triangles_.push_back(t);
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t e = 1; e < edges.size(); ++e)
    if (edges[e][0] == edges[e - 1][0] && edges[e][1] == edges[e - 1][1]) return false;  // an edge used twice
  for (Triangle& t : triangles_)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::array<int, 3> twin{t.corner[(i + 1) % 3], t.corner[i], -1};
      const auto it = std::lower_bound(edges.begin(), edges.end(), twin);
      if (it == edges.end() || (*it)[0] != twin[0] || (*it)[1] != twin[1]) return false;  // an open edge
      t.neighbour[i] = (*it)[2];
    }
  return true;
}

namespace {

// Removes vertex v (a point that landed on vertex w) from the closed mesh by collapsing the edge
// v–w: v's star's triangles go, and the hole they leave, bounded by v's link (a cycle through w),
// is closed by a fan from w. False when v and w share no edge, the link is not one simple cycle or
// a diagonal of the fan is an edge already.
bool remove_vertex(std::vector<std::array<int, 3>>& mesh, int v, int w) {
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.size());
  std::vector<std::pair<int, int>> link;  // v's triangles' opposite edges (x → y), outward
  for (const std::array<int, 3>& t : mesh) {
    std::size_t j = 0;
    while (j < 3 && t[j] != v) ++j;
    if (j == 3) {
      kept.push_back(t);
      continue;
    }
    link.emplace_back(t[(j + 1) % 3], t[(j + 2) % 3]);
  }
  const std::size_t k = link.size();
  if (k < 3) return false;
  // the cycle l₀ → l₁ → … → l₀
  std::vector<int> cycle{link[0].first};
  for (std::size_t step = 0; step < k; ++step) {
    const int from = cycle.back();
    int to = -1;
    for (const std::pair<int, int>& e : link)
      if (e.first == from) {
        if (to >= 0) return false;  // a vertex twice on the link
        to = e.second;
      }
    if (to < 0) return false;
    if (step + 1 == k) {
      if (to != cycle.front()) return false;
      break;
    }
    if (std::find(cycle.begin(), cycle.end(), to) != cycle.end()) return false;
    cycle.push_back(to);
  }
  const auto has_edge = [&](int a, int b) {
    for (const std::array<int, 3>& t : kept)
      for (std::size_t i = 0; i < 3; ++i)
        if ((t[i] == a && t[(i + 1) % 3] == b) || (t[i] == b && t[(i + 1) % 3] == a)) return true;
    return false;
  };
  const auto wi = std::find(cycle.begin(), cycle.end(), w);
  if (wi == cycle.end()) return false;  // not an edge: the hull is rebuilt (measured cheaper than flips)
  const auto a = static_cast<std::size_t>(wi - cycle.begin());
  for (std::size_t i = 2; i + 1 < k; ++i)
    if (has_edge(cycle[a], cycle[(a + i) % k])) return false;
  for (std::size_t i = 1; i + 1 < k; ++i) kept.push_back({cycle[a], cycle[(a + i) % k], cycle[(a + i + 1) % k]});
  mesh = std::move(kept);
  return true;
}

}  // namespace

// Every vertex's star convex: the corners of the triangles around each corner of a triangle lie
// on or below its plane. With convex edges this makes the closed mesh locally convex everywhere,
// hence (its Gauss map a covering of the sphere, so one-to-one) the boundary of a convex polytope:
// an edge-convex mesh that folds over itself fails here.
bool TriangleHull::convex_stars() const {
  for (const Triangle& t : triangles_) {
    if (!t.alive) continue;
    for (int v : t.corner) {
      const Triangle* s = &t;
      for (int steps = 0;; ++steps) {
        if (steps > 256) return false;  // not a closed star
        std::size_t j = 0;
        while (j < 3 && s->corner[j] != v) ++j;
        if (j == 3) return false;
        for (int c : s->corner)
          if (t.normal.dot(points_.col(c)) - t.offset > eps_) return false;
        s = &triangles_[static_cast<std::size_t>(s->neighbour[(j + 2) % 3])];  // across (previous, v)
        if (s == &t) break;
      }
    }
  }
  return true;
}

bool TriangleHull::has_edge(int s, int c, int d) const {
  const Triangle* t = &triangles_[static_cast<std::size_t>(s)];
  for (int steps = 0;; ++steps) {
    if (steps > 256) return true;  // not a closed star: refuse the flip
    std::size_t j = 0;
    while (j < 3 && t->corner[j] != c) ++j;
    if (j == 3) return true;
    if (t->corner[(j + 1) % 3] == d) return true;
    t = &triangles_[static_cast<std::size_t>(t->neighbour[(j + 2) % 3])];  // across (previous, c)
    if (t == &triangles_[static_cast<std::size_t>(s)]) return false;
  }
}

void TriangleHull::relink(int slot, int from, int to, int neighbour) {
  Triangle& t = triangles_[static_cast<std::size_t>(slot)];
  for (std::size_t k = 0; k < 3; ++k)
    if (t.corner[k] == from && t.corner[(k + 1) % 3] == to) t.neighbour[k] = neighbour;
}

int TriangleHull::flip(int s, int i) {
  Triangle& t = triangles_[static_cast<std::size_t>(s)];
  const auto ii = static_cast<std::size_t>(i);
  const int other = t.neighbour[ii];
  Triangle& u = triangles_[static_cast<std::size_t>(other)];
  const int a = t.corner[ii], b = t.corner[(ii + 1) % 3], c = t.corner[(ii + 2) % 3];
  std::size_t j = 0;  // u's edge (b, a)
  while (j < 3 && !(u.corner[j] == b && u.corner[(j + 1) % 3] == a)) ++j;
  if (j == 3) return -1;
  const int d = u.corner[(j + 2) % 3];
  if (has_edge(s, c, d)) return 0;
  // no fold: both new triangles face the way the two old ones do together
  const Eigen::Vector3d facing = t.normal + u.normal;
  const Eigen::Vector3d pa = points_.col(a), pb = points_.col(b), pc = points_.col(c), pd = points_.col(d);
  if ((pd - pa).cross(pc - pa).dot(facing) <= 0 || (pb - pd).cross(pc - pd).dot(facing) <= 0) return 0;
  // (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c); only the links across (a, d) and
  // (b, c) move to the other triangle
  const int t_bc = t.neighbour[(ii + 1) % 3], t_ca = t.neighbour[(ii + 2) % 3];
  const int u_ad = u.neighbour[(j + 1) % 3], u_db = u.neighbour[(j + 2) % 3];
  t.corner = {a, d, c};
  t.neighbour = {u_ad, other, t_ca};
  u.corner = {d, b, c};
  u.neighbour = {u_db, t_bc, s};
  relink(u_ad, d, a, s);
  relink(t_bc, c, b, other);
  t.id = next_id_++;
  u.id = next_id_++;
  if (!set_plane(t) || !set_plane(u)) return -1;
  return 1;
}

bool TriangleHull::assign(const Eigen::Matrix3Xd& points, const std::vector<std::array<int, 3>>& triangles,
                          const std::vector<int>& moved, double eps) {
  points_ = points;
  count_ = points.cols();
  eps_ = eps;
  const std::vector<std::array<int, 3>>* mesh = &triangles;
  std::vector<std::array<int, 3>> collapsed;
  // a moved vertex that landed on another is removed (onto that one when they share an edge)
  std::vector<char>& removed = mark_;
  removed.assign(static_cast<std::size_t>(count_), 0);
  for (int v : moved)
    for (Eigen::Index w = 0; w < count_; ++w)
      if (w != v && removed[static_cast<std::size_t>(w)] == 0 && (points_.col(w) - points_.col(v)).norm() <= eps_) {
        if (mesh != &collapsed) collapsed = triangles;
        mesh = &collapsed;
        if (!remove_vertex(collapsed, v, static_cast<int>(w))) return false;
        removed[static_cast<std::size_t>(v)] = 1;
        break;
      }
  if (!link(*mesh)) return false;
  // flip reflex edges, each flip changing two triangles' corners and four links; the triangles a
  // flip touched are checked again, then the whole mesh once no triangle is left to check
  const int limit = 8 + static_cast<int>(triangles_.size()) / 8;
  int flips = 0;
  std::vector<int>& check = stack_;
  check.clear();
  for (int s = static_cast<int>(triangles_.size()) - 1; s >= 0; --s) check.push_back(s);
  bool flipped_since_scan = false;
  while (true) {
    while (!check.empty()) {
      const int s = check.back();
      check.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (convex_edge(s, i)) continue;
        const int other = triangles_[static_cast<std::size_t>(s)].neighbour[static_cast<std::size_t>(i)];
        const int done = flip(s, i);
        if (done < 0) return false;
        if (done == 0) continue;
        if (++flips > limit) return false;
        flipped_since_scan = true;
        check.push_back(other);
        check.push_back(s);
        break;
      }
    }
    bool reflex = false;
    for (int s = static_cast<int>(triangles_.size()) - 1; s >= 0; --s)
      for (int i = 0; i < 3; ++i)
        if (!convex_edge(s, i)) {
          reflex = true;
          check.push_back(s);
          break;
        }
    if (!reflex) return convex_stars();
    if (!flipped_since_scan) return false;  // reflex edges that no flip can remove
    flipped_since_scan = false;
  }
}

bool TriangleHull::build(const Eigen::Matrix3Xd& points, double eps) {
  points_ = points;
  count_ = points.cols();
  eps_ = eps;
  const Eigen::Index n = points.cols();
  if (n < 4) return false;
  // a: lowest x; b: farthest from a; c: farthest from the line ab; d: farthest from the plane abc
  Eigen::Index a = 0, b = 0, c = 0, d = 0;
  points.row(0).minCoeff(&a);
  (points.colwise() - points.col(a)).colwise().squaredNorm().maxCoeff(&b);
  const Eigen::Vector3d ab = (points.col(b) - points.col(a)).normalized();
  double best = -1;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double dist = (points.col(j) - points.col(a)).cross(ab).norm();
    if (dist > best) {
      best = dist;
      c = j;
    }
  }
  const Eigen::Vector3d normal = (points.col(b) - points.col(a)).cross(points.col(c) - points.col(a)).normalized();
  best = -1;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double dist = std::abs(normal.dot(points.col(j) - points.col(a)));
    if (dist > best) {
      best = dist;
      d = j;
    }
  }
  if (!(best > 10 * eps_)) return false;  // flat
  const int A = static_cast<int>(a), B = static_cast<int>(b), C = static_cast<int>(c), D = static_cast<int>(d);
  // outward: d below the face (a, b, c) when it is counter-clockwise seen from outside
  std::vector<std::array<int, 3>> tetrahedron = normal.dot(points.col(d) - points.col(a)) < 0
      ? std::vector<std::array<int, 3>>{{A, B, C}, {A, D, B}, {B, D, C}, {C, D, A}}
      : std::vector<std::array<int, 3>>{{A, C, B}, {A, B, D}, {B, C, D}, {C, A, D}};
  if (!link(tetrahedron)) return false;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (j == a || j == b || j == c || j == d) continue;
    if (insert(static_cast<int>(j)) < 0) return false;
  }
  return true;
}

int TriangleHull::insert(int number, int hint) {
  const Eigen::Vector3d p = points_.col(number);
  // a triangle p sees: the hint's when it sees p, else the one it sees most
  int start = -1;
  if (hint >= 0 && static_cast<std::size_t>(hint) < triangles_.size()) {
    const Triangle& t = triangles_[static_cast<std::size_t>(hint)];
    if (t.alive && t.normal.dot(p) - t.offset > eps_) start = hint;
  }
  double most = eps_;
  for (std::size_t s = 0; s < triangles_.size() && start < 0; ++s) {
    const Triangle& t = triangles_[s];
    if (!t.alive) continue;
    const double above = t.normal.dot(p) - t.offset;
    if (above > most) {
      most = above;
      start = static_cast<int>(s);
    }
  }
  if (start < 0) return 0;
  // the connected region of triangles p sees (by more than eps), and its horizon
  mark_.resize(triangles_.size(), 0);
  std::fill(mark_.begin(), mark_.end(), 0);
  visible_.clear();
  stack_.assign(1, start);
  mark_[static_cast<std::size_t>(start)] = 1;
  horizon_from_.clear();
  horizon_slot_.clear();
  horizon_edge_.clear();
  while (!stack_.empty()) {
    const int s = stack_.back();
    stack_.pop_back();
    visible_.push_back(s);
    const Triangle& t = triangles_[static_cast<std::size_t>(s)];
    for (int i = 0; i < 3; ++i) {
      const int n = t.neighbour[static_cast<std::size_t>(i)];
      const Triangle& u = triangles_[static_cast<std::size_t>(n)];
      if (mark_[static_cast<std::size_t>(n)] == 1) continue;
      if (u.normal.dot(p) - u.offset > eps_) {
        mark_[static_cast<std::size_t>(n)] = 1;
        stack_.push_back(n);
      }
    }
  }
  for (int s : visible_) {
    const Triangle& t = triangles_[static_cast<std::size_t>(s)];
    for (int i = 0; i < 3; ++i)
      if (mark_[static_cast<std::size_t>(t.neighbour[static_cast<std::size_t>(i)])] != 1) {
        horizon_from_.push_back(t.corner[static_cast<std::size_t>(i)]);
        horizon_slot_.push_back(s);
        horizon_edge_.push_back(i);
      }
  }
  // the horizon must be one simple cycle: each vertex starts exactly one edge, and following the
  // edges from the first visits them all
  const std::size_t h = horizon_from_.size();
  if (h < 3) return -1;
  next_of_.assign(h, -1);
  for (std::size_t e = 0; e < h; ++e) {  // (the horizon is short: a linear search)
    const Triangle& t = triangles_[static_cast<std::size_t>(horizon_slot_[e])];
    const int to = t.corner[static_cast<std::size_t>((horizon_edge_[e] + 1) % 3)];
    int found = -1;
    for (std::size_t g = 0; g < h; ++g)
      if (horizon_from_[g] == to) {
        if (found >= 0) return -1;  // a vertex starts two horizon edges: not a simple cycle
        found = static_cast<int>(g);
      }
    if (found < 0) return -1;
    next_of_[e] = found;
  }
  std::size_t seen = 0;
  for (int e = 0; seen < h; e = next_of_[static_cast<std::size_t>(e)]) {
    ++seen;
    if (next_of_[static_cast<std::size_t>(e)] == 0) break;
  }
  if (seen != h) return -1;
  // the cone: one triangle (from, to, p) per horizon edge
  const auto first = static_cast<int>(triangles_.size());
  std::vector<Triangle>& cone = cone_;
  cone.assign(h, Triangle{});
  for (std::size_t e = 0; e < h; ++e) {
    const Triangle& t = triangles_[static_cast<std::size_t>(horizon_slot_[e])];
    const int i = horizon_edge_[e];
    Triangle& c = cone[e];
    c.corner = {t.corner[static_cast<std::size_t>(i)], t.corner[static_cast<std::size_t>((i + 1) % 3)], number};
    if (!set_plane(c)) return -1;
    c.neighbour[0] = t.neighbour[static_cast<std::size_t>(i)];
    c.neighbour[1] = first + next_of_[e];  // across (to, p): the cone triangle of the next edge
  }
  for (std::size_t e = 0; e < h; ++e) cone[static_cast<std::size_t>(next_of_[e])].neighbour[2] = first + static_cast<int>(e);
  // commit
  for (int s : visible_) triangles_[static_cast<std::size_t>(s)].alive = false;
  for (std::size_t e = 0; e < h; ++e) {
    Triangle& outside = triangles_[static_cast<std::size_t>(cone[e].neighbour[0])];
    for (std::size_t k = 0; k < 3; ++k)  // its edge (to, from)
      if (outside.corner[k] == cone[e].corner[1] && outside.corner[(k + 1) % 3] == cone[e].corner[0])
        outside.neighbour[k] = first + static_cast<int>(e);
    cone[e].id = next_id_++;
    triangles_.push_back(cone[e]);
  }
  return 1;
}

int TriangleHull::add(const Eigen::Vector3d& p, int hint) {
  const int number = num_points();
  if (count_ == points_.cols()) points_.conservativeResize(3, std::max<Eigen::Index>(64, 2 * count_));  // room to grow
  points_.col(count_++) = p;
  return insert(number, hint);
}

}  // namespace capkit::detail
