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
    : k_(static_cast<int>(points.rows())), scale_(scale),
      qhull_(kWhere, points / scale, merge_option(merge_distance / scale)), ids_(ids) {}

bool IncrementalHull::add(const HullVector& xi, int id) {
  HullVector scaled = xi / scale_;
  ids_.push_back(id);
  return qhull_.add(scaled.data());
}

void IncrementalHull::planes(std::vector<FacetPlane>& out) {
  qhull_.facets(facets_);
  out.clear();
  for (const detail::Qhull::Facet& f : facets_) out.push_back(plane_of(f));
}

void IncrementalHull::neighbours(std::vector<int>& first, std::vector<int>& adjacent) const {
  qhull_.facet_neighbours(first, adjacent);
}

std::vector<HullFacet> IncrementalHull::facets() {
  qhull_.facets(facets_);
  std::vector<std::vector<int>> rings;
  if (k_ == 3) rings = qhull_.facet_vertices(true);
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
  std::vector<int> out = qhull_.vertices();
  for (int& v : out) v = ids_[static_cast<std::size_t>(v)];
  std::sort(out.begin(), out.end());
  return out;
}

std::string IncrementalHull::merge_option(double merge_distance) {
  char option[64];
  std::snprintf(option, sizeof option, "C-%.17g", merge_distance);
  return option;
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
