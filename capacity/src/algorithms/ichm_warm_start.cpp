// ICHM's warm start (ichm.hpp): the previous solve's vertices re-solved from their bases, and its
// facets' certifying bases offered to the refinement (ichm_steps.hpp).
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <string>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit {

// (the workspace is kept: its arrays serve the next solve)
void IchmWarmStart::clear() {
  z_form_ = false;
  dim_ = lp_columns_ = lp_rows_ = 0;
  vertex_directions_.resize(0, 0);
  bases_.clear();
  vertex_basis_.clear();
  facet_keys_.clear();
  facet_basis_.clear();
  triangles_.clear();
}

namespace detail::ichm_steps {

WorkspaceSlot::WorkspaceSlot() = default;
WorkspaceSlot::WorkspaceSlot(const WorkspaceSlot&) {}
WorkspaceSlot::WorkspaceSlot(WorkspaceSlot&&) noexcept = default;
WorkspaceSlot& WorkspaceSlot::operator=(const WorkspaceSlot&) { return *this; }
WorkspaceSlot& WorkspaceSlot::operator=(WorkspaceSlot&&) noexcept = default;
WorkspaceSlot::~WorkspaceSlot() = default;
Workspace& WorkspaceSlot::get() {
  if (!workspace_) workspace_ = std::make_unique<Workspace>();
  return *workspace_;
}

// FNV-1a over the sorted identities: equal sets, equal keys. (Two sets with one key would only
// offer a facet another facet's basis: its bound is still an upper bound, merely a loose one.)
std::uint64_t facet_key(std::vector<int>& identities) {
  std::sort(identities.begin(), identities.end());
  std::uint64_t key = 1469598103934665603ULL;
  for (int id : identities) {
    key ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(id));
    key *= 1099511628211ULL;
  }
  return key;
}

int WarmCertificates::basis_for(IndexSpan vertex_points) const {
  if (keys == nullptr) return -1;
  std::vector<int>& ids = scratch;
  ids.clear();
  for (int p : vertex_points) {
    const int id = identity[static_cast<std::size_t>(p)];
    if (id < 0) return -1;  // a new vertex: the facet is new
    ids.push_back(id);
  }
  const std::uint64_t key = facet_key(ids);
  const auto it = std::lower_bound(keys->begin(), keys->end(), std::make_pair(key, -1));
  if (it == keys->end() || it->first != key) return -1;
  return facet_basis[static_cast<std::size_t>(it->second)];
}

bool WarmStartAccess::start(const IchmWarmStart& warm, Supports& s, const Reduction& r,
                            double relative_tolerance, Frame& frame, WarmCertificates& certificates,
                            IchmReport& report, std::string& why) {
  SupportSolver& lp = s.lp;
  if (warm.z_form_ != r.z_form || warm.dim_ != r.dim || warm.lp_columns_ != lp.lp_columns() ||
      warm.lp_rows_ != lp.lp_rows()) {
    why = "the warm start is of another problem shape (" + std::to_string(warm.dim_) + "-D, " +
          std::to_string(warm.lp_columns_) + " × " + std::to_string(warm.lp_rows_) + " LP; now " +
          std::to_string(r.dim) + "-D, " + std::to_string(lp.lp_columns()) + " × " +
          std::to_string(lp.lp_rows()) + ")";
    return false;
  }
  const Eigen::Index V = warm.vertex_directions_.cols();
  const std::size_t size = lp.basis_size();
  const bool bases = size > 0;
  if (!bases && warm.bases_.size() != static_cast<std::size_t>(V * r.y_min.size())) {
    why = "the warm start's corners are of a box of another size";
    return false;
  }
  // the previous solve's distinct bases, kept by the solver
  std::vector<int>& adopted = certificates.adopted;
  adopted.clear();
  if (bases)
    for (std::size_t b = 0; b < warm.bases_.size() / size; ++b) adopted.push_back(lp.adopt(warm.bases_.data() + b * size));
  // 1. each vertex from its basis, or (when it left it) by LP from that basis: point k is vertex k
  std::vector<int> moved_basis;  // the bases of certificates.moved
  certificates.identity.reserve(static_cast<std::size_t>(V));
  const auto L = static_cast<std::size_t>(r.y_min.size());
  for (Eigen::Index k = 0; k < V; ++k) {
    const OutputVector u = warm.vertex_directions_.col(k);
    certificates.identity.push_back(static_cast<int>(k));
    Optimum& o = s.new_point();
    if (!bases) {  // over a box a vertex is a corner of it: the same corner is a point of X now
      const VariableStatus* corner = warm.bases_.data() + static_cast<std::size_t>(k) * L;
      o.y.resize(r.y_min.size());
      for (std::size_t j = 0; j < L; ++j) {
        const auto i = static_cast<Eigen::Index>(j);
        o.y(i) = corner[j] == VariableStatus::at_upper ? r.y_max(i) : r.y_min(i);
      }
      o.x.noalias() = r.C * o.y;
      o.x += r.c0;
      o.has_y = true;
      o.basis = -1;
      s.add_point(u);
      ++report.vertices_from_bases;
      continue;
    }
    const int basis = adopted[static_cast<std::size_t>(warm.vertex_basis_[static_cast<std::size_t>(k)])];
    if (lp.point_from_basis(basis, o)) {
      s.add_point(u);
      ++report.vertices_from_bases;
      continue;
    }
    o.x = OutputVector::Zero(r.dim);
    s.add_point(u);  // a placeholder, solved below unless this is a jump
    certificates.moved.push_back(static_cast<int>(k));
    moved_basis.push_back(basis);
  }
  if (2 * certificates.moved.size() > static_cast<std::size_t>(V)) {
    why = std::to_string(certificates.moved.size()) + " of the " + std::to_string(V) +
          " vertices changed their LP bases (a jump from the previous solve)";
    return false;
  }
  for (std::size_t i = 0; i < certificates.moved.size(); ++i)
    s.solve_into(static_cast<std::size_t>(certificates.moved[i]),
                 warm.vertex_directions_.col(certificates.moved[i]), moved_basis[i]);
  // 2. the frame: the points must span the output space
  const auto n = static_cast<Eigen::Index>(s.points.size());
  Eigen::MatrixXd X(r.dim, n);
  for (Eigen::Index j = 0; j < n; ++j) X.col(j) = s.points[static_cast<std::size_t>(j)].x;
  const Eigen::VectorXd extent = X.rowwise().maxCoeff() - X.rowwise().minCoeff();
  frame.diagonal = extent.norm();
  frame.eps = relative_tolerance * frame.diagonal;
  frame.origin = X.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X.colwise() - frame.origin);
  const Eigen::Index rank = rank_above(svd.singularValues(), frame.eps);
  if (rank < r.dim) {
    why = "the previous vertices now span " + std::to_string(rank) + " of " + std::to_string(r.dim) +
          " dimensions (a change of rank)";
    return false;
  }
  frame.Q = Eigen::MatrixXd::Identity(r.dim, r.dim);
  certificates.triangles = warm.triangles_;  // the points are the previous vertices, in order
  // 3. the certificates of the previous facets
  certificates.keys = &warm.facet_keys_;
  certificates.facet_basis.clear();
  if (bases) {
    const std::size_t facets = warm.facet_keys_.size();
    certificates.facet_basis.reserve(facets);
    for (std::size_t f = 0; f < facets; ++f)
      certificates.facet_basis.push_back(adopted[static_cast<std::size_t>(warm.facet_basis_[f])]);
  } else {
    certificates.keys = nullptr;  // over a box an LP costs what a bound does
  }
  return true;
}

void WarmStartAccess::keep(IchmWarmStart& warm, const Reduction& r, const Supports& s, const Inner& inner,
                           const Frame& frame) {
  warm.clear();
  const SupportSolver& lp = s.lp;
  const auto V = static_cast<Eigen::Index>(inner.vertices.size());
  const std::size_t size = lp.basis_size();
  warm.z_form_ = r.z_form;
  warm.dim_ = r.dim;
  warm.lp_columns_ = lp.lp_columns();
  warm.lp_rows_ = lp.lp_rows();
  warm.vertex_directions_.resize(r.dim, V);
  std::vector<int> position(s.points.size(), -1);
  // each of the solver's bases stored once (by its index: an LP's optimal basis is shared by the
  // facets around its vertex)
  std::vector<int> stored(static_cast<std::size_t>(lp.basis_count()), -1);
  const auto store = [&](int basis) {
    int& b = stored[static_cast<std::size_t>(basis)];
    if (b < 0) {
      b = static_cast<int>(warm.bases_.size() / size);
      const VariableStatus* st = lp.statuses(basis);
      warm.bases_.insert(warm.bases_.end(), st, st + static_cast<std::ptrdiff_t>(size));
    }
    return b;
  };
  Eigen::VectorXd y(size == 0 ? r.y_min.size() : 0);  // over a box: a vertex's corner
  for (Eigen::Index j = 0; j < V; ++j) {
    const auto point = static_cast<std::size_t>(inner.vertices[static_cast<std::size_t>(j)]);
    position[point] = static_cast<int>(j);
    warm.vertex_directions_.col(j) = s.directions[point];
    if (size == 0) {  // over a box: its corner
      lp.y_of(s.points[point], s.directions[point], y);
      for (Eigen::Index i = 0; i < y.size(); ++i)
        warm.bases_.push_back(y(i) == r.y_max(i) && r.y_max(i) != r.y_min(i) ? VariableStatus::at_upper
                                                                             : VariableStatus::at_lower);
      continue;
    }
    warm.vertex_basis_.push_back(store(s.points[point].basis));
  }
  // 3-D: the facets as triangles (a fan over each ring), for the next solve's hull; each triangle is
  // keyed with its facet's certifying basis (the next hull's facets are these triangles)
  const bool three = r.dim == 3;
  std::vector<int> ids;
  std::vector<int> set;
  const std::size_t facets = three ? inner.rings.size() : inner.facet_points.size();
  for (std::size_t f = 0; f < facets; ++f) {
    const IndexSpan ring = three ? inner.rings[f] : inner.facet_points[f];
    ids.clear();
    for (int p : ring) ids.push_back(position[static_cast<std::size_t>(p)]);
    if (std::find(ids.begin(), ids.end(), -1) != ids.end()) {
      warm.triangles_.clear();
      return;  // not a facet of the vertices (cannot happen): no certificates rather than wrong ones
    }
    const int basis = size == 0 ? -1 : inner.facet_basis[f];
    const auto key_with_basis = [&](std::vector<int>& vertices) {  // (sorts them)
      if (basis < 0) return;  // left unmeasured (the LP budget ran out), or no LP over a box
      warm.facet_keys_.emplace_back(facet_key(vertices), static_cast<int>(warm.facet_keys_.size()));
      warm.facet_basis_.push_back(store(basis));
    };
    if (!three) {
      set = ids;
      key_with_basis(set);
      continue;
    }
    // outward: the ring's area vector (Newell's: Σ pᵢ × pᵢ₊₁, robust to collinear vertices) along
    // the facet's normal (rings are in order, either way round)
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector3d p = s.points[static_cast<std::size_t>(ring[i])].x;
      const Eigen::Vector3d q = s.points[static_cast<std::size_t>(ring[(i + 1) % ring.size()])].x;
      area += p.cross(q);
    }
    const Eigen::Vector3d normal = frame.Q * inner.facets[f].normal;
    if (area.dot(normal) < 0) std::reverse(ids.begin(), ids.end());
    for (std::size_t i = 1; i + 1 < ids.size(); ++i) {
      warm.triangles_.push_back({ids[0], ids[i], ids[i + 1]});
      set.assign({ids[0], ids[i], ids[i + 1]});
      key_with_basis(set);
    }
  }
  std::sort(warm.facet_keys_.begin(), warm.facet_keys_.end());
}

}  // namespace detail::ichm_steps
}  // namespace capkit
