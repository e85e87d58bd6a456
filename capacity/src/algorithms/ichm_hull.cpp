// ICHM's inner hull, kept alive across rounds (ichm_steps.hpp): new vertices are added to it one by
// one, so it is never rebuilt.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "algorithms/ichm_steps.hpp"

namespace capkit::detail::ichm_steps {

void IncrementalHull::reset(int k, const std::vector<int>& ids, double merge_distance, double scale) {
  k_ = k;
  scale_ = scale;
  merge_distance_ = merge_distance;
  qhull_.reset();
  mesh_.clear();
  merge_coplanar_ = false;
  merged_ = false;
  facet_count_ = 0;
  pair_tests_.clear();  // (their ids are the new mesh's)
  ids_ = ids;
}

void IncrementalHull::build(const Eigen::MatrixXd& points, const std::vector<int>& ids, double merge_distance,
                            double scale) {
  reset(static_cast<int>(points.rows()), ids, merge_distance, scale);
  scaled_ = points / scale;
  merge_coplanar_ = true;
  if (k_ != 3 || !mesh_.build(scaled_, merge_distance / scale)) build_qhull(scaled_);
}

void IncrementalHull::build(const Eigen::MatrixXd& points, const std::vector<int>& ids,
                            const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& moved,
                            double merge_distance, double scale) {
  reset(static_cast<int>(points.rows()), ids, merge_distance, scale);
  scaled_ = points / scale;
  if (k_ != 3 || (!mesh_.assign(scaled_, triangles, moved, merge_distance / scale) &&
                  !mesh_.build(scaled_, merge_distance / scale)))
    build_qhull(scaled_);
}

void IncrementalHull::build_qhull(const Eigen::MatrixXd& scaled_points) {
  qhull_ = std::make_unique<detail::Qhull>(kWhere, scaled_points, merge_option(merge_distance_ / scale_));
}

bool IncrementalHull::add(const HullVector& xi, int id, const FacetPlane* beyond) {
  HullVector scaled = xi / scale_;
  ids_.push_back(id);
  if (qhull_) return qhull_->add(scaled.data());
  const int added = mesh_.add(Eigen::Vector3d(scaled(0), scaled(1), scaled(2)), beyond ? beyond->slot : -1);
  if (added == 1) merged_ = false;
  if (added >= 0) return added == 1;
  build_qhull(Eigen::MatrixXd(mesh_.points()));  // a configuration the triangle hull does not settle: Qhull does
  return true;
}

void IncrementalHull::planes(std::vector<FacetPlane>& out) {
  out.clear();
  if (!qhull_) {
    merge();
    for (std::size_t g = 0; g < facet_count_; ++g) out.push_back(plane_of(mesh_facets_[g]));
    return;
  }
  qhull_->facets(facets_);
  for (const detail::Qhull::Facet& f : facets_) out.push_back(plane_of(f));
}

void IncrementalHull::neighbours(std::vector<int>& first, std::vector<int>& adjacent) {
  if (qhull_) {
    qhull_->facet_neighbours(first, adjacent);
    return;
  }
  merge();
  first.clear();
  adjacent.clear();
  const std::vector<detail::TriangleHull::Triangle>& slots = mesh_.slots();
  for (std::size_t g = 0; g < facet_count_; ++g) {
    const MeshFacet& f = mesh_facets_[g];
    const auto begin = static_cast<std::ptrdiff_t>(adjacent.size());
    first.push_back(static_cast<int>(begin));
    for (int s : triangles_of(f))
      for (int n : slots[static_cast<std::size_t>(s)].neighbour) {
        const int h = facet_of_[static_cast<std::size_t>(n)];
        if (h != static_cast<int>(g) && std::find(adjacent.begin() + begin, adjacent.end(), h) == adjacent.end())
          adjacent.push_back(h);
      }
  }
  first.push_back(static_cast<int>(adjacent.size()));
}

void IncrementalHull::rings(IndexLists& out) {
  out.clear();
  if (!qhull_) {
    merge();
    for (std::size_t g = 0; g < facet_count_; ++g) {
      for (int c : ring_of(mesh_facets_[g])) out.items.push_back(ids_[static_cast<std::size_t>(c)]);
      out.end_list();
    }
    return;
  }
  const std::vector<std::vector<int>> rings = qhull_->facet_vertices(true);
  for (const std::vector<int>& ring : rings) {
    for (int number : ring) out.items.push_back(ids_[static_cast<std::size_t>(number)]);
    out.end_list();
  }
}

std::vector<int> IncrementalHull::vertices() {
  std::vector<int> out;
  if (qhull_) {
    out = qhull_->vertices();
  } else {
    merge();
    for (std::size_t g = 0; g < facet_count_; ++g) {
      const IndexSpan ring = ring_of(mesh_facets_[g]);
      out.insert(out.end(), ring.begin(), ring.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  for (int& v : out) v = ids_[static_cast<std::size_t>(v)];
  std::sort(out.begin(), out.end());
  return out;
}

void IncrementalHull::facet_points(IndexLists& out) {
  if (!qhull_) {
    rings(out);  // the rings are the facets' vertices
    return;
  }
  out.clear();
  for (const std::vector<int>& facet : qhull_->facet_vertices(false)) {
    for (int number : facet) out.items.push_back(ids_[static_cast<std::size_t>(number)]);
    out.end_list();
  }
}

IncrementalHull::MeshFacet& IncrementalHull::new_facet() {
  if (facet_count_ == mesh_facets_.size()) mesh_facets_.emplace_back();
  MeshFacet& f = mesh_facets_[facet_count_++];
  f = MeshFacet{};
  return f;
}

void IncrementalHull::merge() {
  if (merged_) return;
  merged_ = true;
  const std::vector<detail::TriangleHull::Triangle>& slots = mesh_.slots();
  const auto points = mesh_.points();
  const double eps = mesh_.eps();
  // coplanar neighbours (each one's far corner within eps of the other's plane) are joined
  facet_of_.assign(slots.size(), -1);
  facet_count_ = 0;
  if (!merge_coplanar_) {
    singleton_facets();
    return;
  }
  std::vector<int>& parent = parent_;
  parent.resize(slots.size());
  for (std::size_t s = 0; s < slots.size(); ++s) parent[s] = static_cast<int>(s);
  const auto root = [&](int s) {
    while (parent[static_cast<std::size_t>(s)] != s) s = parent[static_cast<std::size_t>(s)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(s)])];
    return s;
  };
  const auto far_corner_within = [&](const detail::TriangleHull::Triangle& t, const detail::TriangleHull::Triangle& u) {
    for (int c : u.corner)
      if (std::find(t.corner.begin(), t.corner.end(), c) == t.corner.end())
        return std::abs(t.normal.dot(points.col(c)) - t.offset) <= eps;
    return false;
  };
  bool joined = false;
  // a pair's test is kept with the two triangles' ids (triangles never change, ids are never
  // reused): the next merge repeats it only for the pairs that are new
  if (pair_tests_.size() < slots.size()) pair_tests_.resize(slots.size());
  for (std::size_t s = 0; s < slots.size(); ++s) {
    const detail::TriangleHull::Triangle& t = slots[s];
    if (!t.alive) continue;
    PairTests& kept = pair_tests_[s];
    if (kept.id != t.id) kept = PairTests{t.id, {kNoId, kNoId, kNoId}, 0};
    for (std::size_t i = 0; i < 3; ++i) {
      const int n = t.neighbour[i];
      const detail::TriangleHull::Triangle& u = slots[static_cast<std::size_t>(n)];
      if (static_cast<std::size_t>(n) < s) continue;
      if (kept.neighbour[i] != u.id) {
        kept.neighbour[i] = u.id;
        const auto bit = static_cast<unsigned char>(1U << i);
        kept.coplanar = static_cast<unsigned char>(far_corner_within(t, u) && far_corner_within(u, t)
                                                       ? kept.coplanar | bit : kept.coplanar & ~bit);
      }
      if ((kept.coplanar >> i & 1U) == 0) continue;
      const int a = root(static_cast<int>(s)), b = root(n);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      joined = true;
    }
  }
  if (joined) {
    // the facets, numbered in the order of their first triangle; their triangles counted, then
    // listed (in ascending slots) at their ranges of facet_triangles_
    std::size_t alive = 0;
    for (std::size_t s = 0; s < slots.size(); ++s) {
      if (!slots[s].alive) continue;
      ++alive;
      const auto r = static_cast<std::size_t>(root(static_cast<int>(s)));
      if (facet_of_[r] < 0) {
        facet_of_[r] = static_cast<int>(facet_count_);
        new_facet();
      }
      facet_of_[s] = facet_of_[r];
      ++mesh_facets_[static_cast<std::size_t>(facet_of_[s])].triangles_count;
    }
    std::size_t begin = 0;
    for (std::size_t g = 0; g < facet_count_; ++g) {
      mesh_facets_[g].triangles_begin = begin;
      begin += mesh_facets_[g].triangles_count;
      mesh_facets_[g].triangles_count = 0;
    }
    facet_triangles_.resize(alive);
    for (std::size_t s = 0; s < slots.size(); ++s) {
      if (!slots[s].alive) continue;
      MeshFacet& f = mesh_facets_[static_cast<std::size_t>(facet_of_[s])];
      facet_triangles_[f.triangles_begin + f.triangles_count++] = static_cast<int>(s);
    }
    facet_rings_.clear();
    if (merge_facets()) return;
    facet_of_.assign(slots.size(), -1);
    facet_count_ = 0;
  }
  singleton_facets();
}

void IncrementalHull::singleton_facets() {
  // each triangle a facet of its own, every corner a vertex
  const std::vector<detail::TriangleHull::Triangle>& slots = mesh_.slots();
  facet_triangles_.clear();
  facet_rings_.clear();
  for (std::size_t s = 0; s < slots.size(); ++s) {
    if (!slots[s].alive) continue;
    facet_of_[s] = static_cast<int>(facet_count_);
    MeshFacet& f = new_facet();
    f.triangles_begin = facet_triangles_.size();
    f.triangles_count = 1;
    facet_triangles_.push_back(static_cast<int>(s));
    f.ring_begin = facet_rings_.size();
    f.ring_count = 3;
    facet_rings_.insert(facet_rings_.end(), slots[s].corner.begin(), slots[s].corner.end());
    f.normal = slots[s].normal;
    f.offset = slots[s].offset;
    f.id = slots[s].id;
  }
}

bool IncrementalHull::merge_facets() {
  const std::vector<detail::TriangleHull::Triangle>& slots = mesh_.slots();
  const auto points = mesh_.points();
  const double eps = mesh_.eps();
  // a point of a merged facet's boundary is a vertex when three facets or more meet at it (not
  // when it lies on an edge): the facets around it, counted as the changes of facet along its star
  const auto walk_is_vertex = [&](int s, int p) {
    int changes = 0;
    const detail::TriangleHull::Triangle* t = &slots[static_cast<std::size_t>(s)];
    for (int steps = 0; steps <= 256; ++steps) {
      std::size_t j = 0;
      while (j < 3 && t->corner[j] != p) ++j;
      if (j == 3) return true;  // (cannot happen in a closed mesh: keep the point)
      const int across = t->neighbour[(j + 2) % 3];
      if (facet_of_[static_cast<std::size_t>(across)] != facet_of_[static_cast<std::size_t>(t - slots.data())]) ++changes;
      t = &slots[static_cast<std::size_t>(across)];
      if (t == &slots[static_cast<std::size_t>(s)]) break;
    }
    return changes >= 3;
  };
  // (the count is the point's, whichever triangle of its star the walk starts from: kept by point
  // for this merge, as a point on a boundary is asked by every merged facet around it)
  vertex_of_.assign(static_cast<std::size_t>(points.cols()), -1);
  const auto is_vertex = [&](int s, int p) {
    signed char& known = vertex_of_[static_cast<std::size_t>(p)];
    if (known < 0) known = walk_is_vertex(s, p) ? 1 : 0;
    return known == 1;
  };
  std::vector<std::pair<int, int>>& boundary = boundary_;
  for (std::size_t g = 0; g < facet_count_; ++g) {
    MeshFacet& f = mesh_facets_[g];
    const IndexSpan triangles = triangles_of(f);
    f.ring_begin = facet_rings_.size();
    if (triangles.size() == 1) {  // a triangle: its plane, its corners
      const detail::TriangleHull::Triangle& t = slots[static_cast<std::size_t>(triangles.front())];
      facet_rings_.insert(facet_rings_.end(), t.corner.begin(), t.corner.end());
      f.ring_count = 3;
      f.normal = t.normal;
      f.offset = t.offset;
      f.id = t.id;
      continue;
    }
    // the plane: the area-weighted normal, the offset of its outermost corner; every corner
    // within eps of it
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    unsigned id = slots[static_cast<std::size_t>(triangles.front())].id;
    for (int s : triangles) {
      const detail::TriangleHull::Triangle& t = slots[static_cast<std::size_t>(s)];
      area += (points.col(t.corner[1]) - points.col(t.corner[0])).cross(points.col(t.corner[2]) - points.col(t.corner[0]));
      id = std::min(id, t.id);
    }
    if (!(area.norm() > 0)) return false;
    f.normal = area.normalized();
    f.id = id;
    double high = -std::numeric_limits<double>::infinity(), low = -high;
    for (int s : triangles)
      for (int c : slots[static_cast<std::size_t>(s)].corner) {
        const double h = f.normal.dot(points.col(c));
        high = std::max(high, h);
        low = std::min(low, h);
      }
    if (high - low > eps) return false;
    f.offset = high;
    // the ring: the boundary edges (from, to) chained, the vertices kept
    boundary.clear();
    boundary_slot_.clear();
    for (int s : triangles) {
      const detail::TriangleHull::Triangle& t = slots[static_cast<std::size_t>(s)];
      for (std::size_t i = 0; i < 3; ++i)
        if (facet_of_[static_cast<std::size_t>(t.neighbour[i])] != static_cast<int>(g)) {
          boundary.emplace_back(t.corner[i], t.corner[(i + 1) % 3]);
          boundary_slot_.push_back(s);
        }
    }
    // (edge_from_: by point, the boundary edge leaving it; −1 again once the ring is made)
    edge_from_.resize(static_cast<std::size_t>(points.cols()), -1);
    bool disk = true;
    for (std::size_t e = 0; e < boundary.size(); ++e) {
      int& from = edge_from_[static_cast<std::size_t>(boundary[e].first)];
      if (from >= 0) disk = false;  // a point starts two boundary edges
      from = static_cast<int>(e);
    }
    std::vector<int>& ring = ring_;
    ring.clear();
    int at = boundary.front().first;
    for (std::size_t step = 0; step < boundary.size() && disk; ++step) {
      const int e = edge_from_[static_cast<std::size_t>(at)];
      if (e < 0) {
        disk = false;
        break;
      }
      if (is_vertex(boundary_slot_[static_cast<std::size_t>(e)], at)) ring.push_back(at);
      at = boundary[static_cast<std::size_t>(e)].second;
    }
    for (const std::pair<int, int>& e : boundary) edge_from_[static_cast<std::size_t>(e.first)] = -1;
    if (!disk || at != boundary.front().first || ring.size() < 3) return false;  // not one cycle
    facet_rings_.insert(facet_rings_.end(), ring.begin(), ring.end());
    f.ring_count = ring.size();
  }
  return true;
}

std::string IncrementalHull::merge_option(double merge_distance) {
  char option[64];
  std::snprintf(option, sizeof option, "C-%.17g", merge_distance);
  return option;
}

FacetPlane IncrementalHull::plane_of(const MeshFacet& f) const {
  FacetPlane p;
  p.id = f.id;
  p.normal = f.normal;
  p.offset = f.offset * scale_;
  // the newest of its vertices (as Qhull's first vertex is): the LPs of the facets around a new
  // vertex then start from one basis, whose factorisation the LP solver keeps
  const IndexSpan ring = ring_of(f);
  p.first_vertex = ids_[static_cast<std::size_t>(*std::max_element(ring.begin(), ring.end()))];
  p.slot = triangles_of(f).front();
  return p;
}

FacetPlane IncrementalHull::plane_of(const detail::Qhull::Facet& facet) const {
  FacetPlane p;
  p.id = facet.id;
  p.normal = Eigen::Map<const Eigen::VectorXd>(facet.normal, k_);
  p.offset = -facet.offset * scale_;
  p.first_vertex = ids_[static_cast<std::size_t>(facet.first_vertex)];
  return p;
}

}  // namespace capkit::detail::ichm_steps
