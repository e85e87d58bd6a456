// ICHM's inner hull, kept alive across rounds (ichm_steps.hpp): new vertices are added to it one by
// one, so it is never rebuilt.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "algorithms/ichm_steps.hpp"

namespace capkit::detail::ichm_steps {

IncrementalHull::IncrementalHull(const Eigen::MatrixXd& points, const std::vector<int>& ids,
                                 double merge_distance, double scale)
    : k_(static_cast<int>(points.rows())), scale_(scale), merge_distance_(merge_distance), ids_(ids) {
  build_qhull(points / scale);
}

IncrementalHull::IncrementalHull(const Eigen::MatrixXd& points, const std::vector<int>& ids,
                                 const std::vector<std::array<int, 3>>& triangles,
                                 const std::vector<int>& moved, double merge_distance, double scale)
    : k_(static_cast<int>(points.rows())), scale_(scale), merge_distance_(merge_distance), ids_(ids) {
  const Eigen::MatrixXd scaled = points / scale;
  if (k_ != 3 || (!mesh_.assign(scaled, triangles, moved, merge_distance / scale) &&
                  !mesh_.build(scaled, merge_distance / scale)))
    build_qhull(scaled);
}

void IncrementalHull::build_qhull(const Eigen::MatrixXd& scaled_points) {
  qhull_ = std::make_unique<detail::Qhull>(kWhere, scaled_points, merge_option(merge_distance_ / scale_));
}

bool IncrementalHull::add(const HullVector& xi, int id) {
  HullVector scaled = xi / scale_;
  ids_.push_back(id);
  if (qhull_) return qhull_->add(scaled.data());
  const int added = mesh_.add(Eigen::Vector3d(scaled(0), scaled(1), scaled(2)));
  if (added >= 0) return added == 1;
  build_qhull(mesh_.points());  // a configuration the triangle hull does not settle: Qhull does
  return true;
}

void IncrementalHull::planes(std::vector<FacetPlane>& out) {
  out.clear();
  if (!qhull_) {
    for (const detail::TriangleHull::Triangle& t : mesh_.slots())
      if (t.alive) out.push_back(plane_of(t));
    return;
  }
  qhull_->facets(facets_);
  for (const detail::Qhull::Facet& f : facets_) out.push_back(plane_of(f));
}

void IncrementalHull::neighbours(std::vector<int>& first, std::vector<int>& adjacent) const {
  if (qhull_) {
    qhull_->facet_neighbours(first, adjacent);
    return;
  }
  const std::vector<detail::TriangleHull::Triangle>& slots = mesh_.slots();
  std::vector<int> position(slots.size(), -1);
  int alive = 0;
  for (std::size_t s = 0; s < slots.size(); ++s)
    if (slots[s].alive) position[s] = alive++;
  first.clear();
  adjacent.clear();
  for (const detail::TriangleHull::Triangle& t : slots) {
    if (!t.alive) continue;
    first.push_back(static_cast<int>(adjacent.size()));
    for (int n : t.neighbour) adjacent.push_back(position[static_cast<std::size_t>(n)]);
  }
  first.push_back(static_cast<int>(adjacent.size()));
}

std::vector<HullFacet> IncrementalHull::facets() {
  if (!qhull_) {
    std::vector<HullFacet> out;
    for (const detail::TriangleHull::Triangle& t : mesh_.slots()) {
      if (!t.alive) continue;
      out.push_back(HullFacet{plane_of(t), {}});
      for (int c : t.corner) out.back().ring.push_back(ids_[static_cast<std::size_t>(c)]);
    }
    return out;
  }
  qhull_->facets(facets_);
  std::vector<std::vector<int>> rings;
  if (k_ == 3) rings = qhull_->facet_vertices(true);
  std::vector<HullFacet> out;
  out.reserve(facets_.size());
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    out.push_back(HullFacet{plane_of(facets_[f]), {}});
    if (k_ != 3) continue;
    for (int& number : rings[f]) number = ids_[static_cast<std::size_t>(number)];
    out.back().ring = std::move(rings[f]);
  }
  return out;
}

std::vector<int> IncrementalHull::vertices() const {
  std::vector<int> out;
  if (qhull_) {
    out = qhull_->vertices();
  } else {
    for (const detail::TriangleHull::Triangle& t : mesh_.slots())
      if (t.alive) out.insert(out.end(), t.corner.begin(), t.corner.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  for (int& v : out) v = ids_[static_cast<std::size_t>(v)];
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<int>> IncrementalHull::facet_points() const {
  if (!qhull_) {
    std::vector<std::vector<int>> out;
    for (const detail::TriangleHull::Triangle& t : mesh_.slots())
      if (t.alive)
        out.push_back({ids_[static_cast<std::size_t>(t.corner[0])], ids_[static_cast<std::size_t>(t.corner[1])],
                       ids_[static_cast<std::size_t>(t.corner[2])]});
    return out;
  }
  std::vector<std::vector<int>> out = qhull_->facet_vertices(false);
  for (std::vector<int>& facet : out)
    for (int& number : facet) number = ids_[static_cast<std::size_t>(number)];
  return out;
}

std::string IncrementalHull::merge_option(double merge_distance) {
  char option[64];
  std::snprintf(option, sizeof option, "C-%.17g", merge_distance);
  return option;
}

FacetPlane IncrementalHull::plane_of(const detail::TriangleHull::Triangle& t) const {
  FacetPlane p;
  p.id = t.id;
  p.normal = t.normal;
  p.offset = t.offset * scale_;
  p.first_vertex = ids_[static_cast<std::size_t>(t.corner[0])];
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
