// ICHM's affine hull, refinement rounds and result (ichm_steps.hpp, ichm.hpp).
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "geometry/polytope_building.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit::detail::ichm_steps {

namespace {

// Orthonormal basis of the columns of `vectors` (dim × n) whose singular values exceed `eps`.
// An absolute floor, not the relative rank rule: the question is whether the optima found span a
// direction wider than the tolerance on x (eps = relative tolerance × the bounding box's diagonal),
// a width in the units of x, whatever the largest spread is.
Eigen::MatrixXd span_basis(const Eigen::MatrixXd& vectors, double eps) {
  if (vectors.cols() == 0) return Eigen::MatrixXd(vectors.rows(), 0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(vectors, Eigen::ComputeThinU);
  return svd.matrixU().leftCols(rank_above(svd.singularValues(), eps));
}

// Orthonormal completion of Q (dim × q, orthonormal columns) and of `flat` to a basis of ℝ^dim:
// returns the first direction orthogonal to both.
Eigen::VectorXd complement_direction(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& flat) {
  const Eigen::Index dim = Q.rows();
  Eigen::MatrixXd known(dim, Q.cols() + flat.cols());
  known << Q, flat;
  Eigen::MatrixXd full = Eigen::MatrixXd::Identity(dim, dim);
  if (known.cols() > 0) {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(known);
    full = qr.householderQ();
  }
  return full.col(known.cols());
}

}  // namespace

// 1. The bounding box, then the affine hull: every direction orthogonal to the span of the optima
//    found is tested (max and min) until the span is complete or the rest is flat.
Frame affine_hull_of_x(Supports& s, Eigen::Index dim, double relative_tolerance) {
  for (Eigen::Index i = 0; i < dim; ++i) {
    const int warm = s.points.empty() ? -1 : s.last_basis();
    s.solve(Eigen::VectorXd::Unit(dim, i), warm);
    s.solve(-Eigen::VectorXd::Unit(dim, i), s.last_basis());
  }
  Frame frame;
  for (Eigen::Index i = 0; i < dim; ++i) {
    const double width = s.values[static_cast<std::size_t>(2 * i)] +
                         s.values[static_cast<std::size_t>(2 * i + 1)];
    frame.diagonal += width * width;
  }
  frame.diagonal = std::sqrt(frame.diagonal);
  frame.eps = relative_tolerance * frame.diagonal;

  Eigen::MatrixXd flat(dim, 0);
  frame.origin = Eigen::VectorXd::Zero(dim);
  while (true) {
    Eigen::MatrixXd X(dim, static_cast<Eigen::Index>(s.points.size()));
    for (std::size_t j = 0; j < s.points.size(); ++j)
      X.col(static_cast<Eigen::Index>(j)) = s.points[j].x;
    frame.origin = X.rowwise().mean();
    Eigen::MatrixXd centered = X.colwise() - frame.origin;
    if (flat.cols() > 0) centered -= flat * (flat.transpose() * centered);
    frame.Q = span_basis(centered, frame.eps);
    if (frame.Q.cols() + flat.cols() >= dim) break;
    const Eigen::VectorXd w = complement_direction(frame.Q, flat);
    const double high = s.solve(w, s.last_basis()).value;
    const double low = -s.solve(-w, s.last_basis()).value;
    if (high - low <= frame.eps) {
      flat.conservativeResize(dim, flat.cols() + 1);
      flat.col(flat.cols() - 1) = w;
    }
  }
  return frame;
}

namespace {


// 2. Refinement in the coordinates ξ = Qᵀ(x − origin) of the affine hull (dimension >= 2): each
//    round measures the gap h_X(n) − d of every facet of the hull and adds the LP optima whose gap
//    exceeds the tolerance, until no facet has one.
class Refinement {
 public:
  Refinement(Supports& s, const Frame& frame, double tol, int max_lps, const WarmCertificates* certificates,
             IchmReport& report, RefinementStorage& storage)
      : s_(s), frame_(frame), tol_(tol), max_lps_(max_lps), certificates_(certificates), report_(report),
        solve_(++storage.solve), st_(storage) {}

  // One round over the facets of `hull`; false when no new vertex was found (gaps() and unknown()
  // then describe the hull's facets, in the order of its facets()).
  bool round(IncrementalHull& hull) {
    hull.planes(st_.facets);
    hull.neighbours(st_.first_neighbour, st_.neighbours);
    st_.gaps.assign(st_.facets.size(), 0.0);
    st_.unknown.assign(st_.facets.size(), false);
    st_.doomed.assign(st_.facets.size(), false);
    st_.visited.assign(st_.facets.size(), 0);
    st_.fresh.clear();
    st_.fresh_xi.clear();
    st_.fresh_facet.clear();
    st_.certificate.assign(st_.facets.size(), -1);
    if (certificates_ && first_round_) {  // the facets that were facets before: their bases
      hull.facet_points(st_.facet_points);
      for (std::size_t f = 0; f < st_.facets.size(); ++f) st_.certificate[f] = certificates_->basis_for(st_.facet_points[f]);
    }
    first_round_ = false;
    for (std::size_t f = 0; f < st_.facets.size(); ++f) measure(f);
    if (st_.fresh.empty()) return false;
    // a point found twice, or swallowed, is skipped
    for (std::size_t i = 0; i < st_.fresh.size(); ++i)
      hull.add(st_.fresh_xi[i], st_.fresh[i], &st_.facets[static_cast<std::size_t>(st_.fresh_facet[i])]);
    return true;
  }
  [[nodiscard]] const std::vector<double>& gaps() const { return st_.gaps; }
  [[nodiscard]] const std::vector<bool>& unknown() const { return st_.unknown; }
  [[nodiscard]] bool budget_hit() const { return budget_hit_; }
  // The basis that certified facet `plane` (its LP's or its certificate's), or −1.
  [[nodiscard]] int basis_of(const FacetPlane& plane) const {
    return plane.id < st_.gap_of.size() && st_.gap_of[plane.id].solve == solve_ ? st_.gap_of[plane.id].basis : -1;
  }

 private:
  // The gap of facet f: remembered when its plane is unchanged, unknown once the budget ran out,
  // else by LP (warm-started from the basis of one of its vertices).
  void measure(std::size_t f) {
    const FacetPlane& facet = st_.facets[f];
    if (facet.id >= st_.gap_of.size()) st_.gap_of.resize(2 * facet.id + 64);
    const MeasuredFacet& cached = st_.gap_of[facet.id];  // the same facet, if its plane is unchanged
    if (cached.solve == solve_ && cached.offset == facet.offset && cached.normal == facet.normal) {
      st_.gaps[f] = cached.gap;
      return;
    }
    if (s_.lp.lp_count >= max_lps_) {
      budget_hit_ = true;
      st_.unknown[f] = true;
      return;
    }
    if (st_.doomed[f]) return;
    const OutputVector u = frame_.Q * facet.normal;
    int warm = s_.points[static_cast<std::size_t>(facet.first_vertex)].basis;
    int certificate = st_.certificate[f] >= 0 ? st_.certificate[f] : warm;
    if (certificate >= 0) {
      // weak duality: h_X(u) ≤ bound, so the facet is within the tolerance without an LP
      const double bound_gap = s_.lp.bound_from_basis(certificate, u) - u.dot(frame_.origin) - facet.offset;
      if (bound_gap <= tol_) {
        st_.gaps[f] = bound_gap;
        st_.gap_of[facet.id] = MeasuredFacet{facet.normal, facet.offset, bound_gap, certificate, solve_};
        ++report_.facets_certified_by_bounds;
        return;
      }
      warm = certificate;  // the LP starts from the basis that was optimal along this facet before
    }
    const Optimum& o = s_.solve(u, warm);
    const double gap = o.value - u.dot(frame_.origin) - facet.offset;
    st_.gaps[f] = gap;
    st_.gap_of[facet.id] = MeasuredFacet{facet.normal, facet.offset, gap, o.basis, solve_};
    if (gap > tol_) {
      st_.fresh.push_back(static_cast<int>(s_.points.size()) - 1);
      st_.fresh_xi.push_back(frame_.Q.transpose() * (o.x - frame_.origin));
      st_.fresh_facet.push_back(static_cast<int>(f));
      doom_facets_seen_from(f, st_.fresh_xi.back());
    }
  }
  // A facet that one of this round's new vertices sees (by more than eps) is deleted when that
  // vertex is added: its LP would be wasted, so it is marked doomed. (If Qhull keeps it after all,
  // the next round measures it; the last round has no new vertices, so every final facet is
  // measured.) The facets that ξ, found beyond facet f, lies above form a connected region around
  // f (ξ is outside a convex hull): a walk over the neighbours from f finds them all.
  void doom_facets_seen_from(std::size_t f, const HullVector& xi) {
    ++walk_;
    // Visits facet g once: doomed when ξ is above it by more than eps; walked on when above at all
    // (f itself always: ξ was found beyond it).
    const auto visit = [&](std::size_t g, bool start) {
      st_.visited[g] = walk_;
      const double above = st_.facets[g].normal.dot(xi) - st_.facets[g].offset;
      if (above > frame_.eps) st_.doomed[g] = true;
      if (start || above > 0) st_.walk_stack.push_back(static_cast<int>(g));
    };
    st_.walk_stack.clear();
    visit(f, true);
    while (!st_.walk_stack.empty()) {
      const auto g = static_cast<std::size_t>(st_.walk_stack.back());
      st_.walk_stack.pop_back();
      for (int k = st_.first_neighbour[g]; k < st_.first_neighbour[g + 1]; ++k) {
        const auto h = static_cast<std::size_t>(st_.neighbours[static_cast<std::size_t>(k)]);
        if (st_.visited[h] != walk_) visit(h, false);
      }
    }
  }

  Supports& s_;
  const Frame& frame_;
  double tol_;
  int max_lps_;
  const WarmCertificates* certificates_;
  IchmReport& report_;
  bool first_round_ = true;
  bool budget_hit_ = false;
  int walk_ = 0;
  std::uint64_t solve_;  // this solve's number: an entry of st_.gap_of from another solve is not a measure
  RefinementStorage& st_;  // the arrays, in the workspace
};

// An upper bound on the gaps of the facets left unmeasured (`unknown`): the support of the outer
// polytope (the half-spaces found, in the affine hull) along each one's normal, minus its offset.
double bound_unmeasured(const Supports& s, const Frame& frame, const std::vector<FacetPlane>& facets,
                        const std::vector<bool>& unknown) {
  const Eigen::Index kdim = frame.Q.cols();
  Eigen::MatrixXd Hr(static_cast<Eigen::Index>(s.directions.size()), kdim);
  Eigen::VectorXd dr(Hr.rows());
  for (std::size_t i = 0; i < s.directions.size(); ++i) {
    const Eigen::VectorXd nr = frame.Q.transpose() * s.directions[i];
    const double norm = nr.norm();
    const auto row = static_cast<Eigen::Index>(i);
    if (norm <= 1e-12 || !s.supporting[i]) {  // across the affine hull, or a point only: no constraint
      Hr.row(row).setZero();
      dr(row) = 1;
      continue;
    }
    Hr.row(row) = nr.transpose() / norm;
    dr(row) = (s.values[i] - s.directions[i].dot(frame.origin)) / norm;
  }
  const Polytope outer_reduced = Polytope::from_halfspaces(Hr, dr);
  double reached = 0;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (!unknown[f]) continue;
    const FacetPlane& plane = facets[f];
    reached = std::max(reached, support(outer_reduced, plane.normal) - plane.offset);
  }
  return reached;
}

}  // namespace

// The refinement from the optima found so far (a segment's two ends are exact; a point is itself).
const Inner& refine(Workspace& w, const Frame& frame, double tol, int max_lps, IchmReport& report,
                    const WarmCertificates* certificates, bool keep_facet_points) {
  Supports& s = w.supports;
  const Eigen::Index kdim = frame.Q.cols();
  Inner& inner = w.inner;
  inner.clear();
  if (kdim == 1) {
    const Eigen::VectorXd q = frame.Q.col(0);
    s.solve(q, s.last_basis());
    inner.vertices.push_back(static_cast<int>(s.points.size()) - 1);
    s.solve(-q, s.last_basis());
    inner.vertices.push_back(static_cast<int>(s.points.size()) - 1);
    return inner;
  }
  if (kdim == 0) {
    inner.vertices.push_back(0);
    return inner;
  }
  Eigen::MatrixXd Xi(kdim, static_cast<Eigen::Index>(s.points.size()));
  std::vector<int> ids(s.points.size());
  for (std::size_t j = 0; j < s.points.size(); ++j) {
    Xi.col(static_cast<Eigen::Index>(j)) = frame.Q.transpose() * (s.points[j].x - frame.origin);
    ids[j] = static_cast<int>(j);
  }
  const double scale = frame.diagonal > 0 ? frame.diagonal : 1.0;
  IncrementalHull& hull = w.hull;
  if (certificates != nullptr && !certificates->triangles.empty())
    hull.build(Xi, ids, certificates->triangles, certificates->moved, frame.eps, scale);
  else
    hull.build(Xi, ids, frame.eps, scale);
  ++report.hull_computations;
  Refinement refinement(s, frame, tol, max_lps, certificates, report, w.refinement);
  do ++report.rounds;
  while (refinement.round(hull));
  inner.vertices = hull.vertices();
  hull.planes(inner.facets);
  if (kdim == 3) hull.rings(inner.rings);
  inner.facet_basis.reserve(inner.facets.size());
  for (const FacetPlane& f : inner.facets) inner.facet_basis.push_back(refinement.basis_of(f));
  if (keep_facet_points && kdim != 3) hull.facet_points(inner.facet_points);  // (3-D: the rings)
  inner.budget_hit = refinement.budget_hit();
  for (double g : refinement.gaps()) inner.reached = std::max(inner.reached, g);
  const std::vector<bool>& unknown = refinement.unknown();
  if (std::find(unknown.begin(), unknown.end(), true) != unknown.end())
    inner.reached = std::max(inner.reached, bound_unmeasured(s, frame, inner.facets, unknown));
  return inner;
}

namespace {

// A full-dimensional inner polytope (dim >= 2) with vertices V (the optima `vertices`) and the
// facets of the hull, each 3-D facet a fan over its ordered ring (`rings`), turned outward.
Polytope with_hull_facets(const Eigen::MatrixXd& V, const std::vector<int>& vertices,
                          std::size_t point_count, const Frame& frame,
                          const std::vector<FacetPlane>& facets, const IndexLists& rings) {
  const Eigen::Index dim = V.rows();
  std::vector<int> index_of(point_count, -1);
  for (std::size_t j = 0; j < vertices.size(); ++j)
    index_of[static_cast<std::size_t>(vertices[j])] = static_cast<int>(j);
  Eigen::MatrixXd H(static_cast<Eigen::Index>(facets.size()), dim);
  Eigen::VectorXd d(H.rows());
  std::vector<Eigen::Vector3i> triangles;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto row = static_cast<Eigen::Index>(f);
    const FacetPlane& plane = facets[f];
    const OutputVector u = frame.Q * plane.normal;
    H.row(row) = u.transpose() / u.norm();
    d(row) = (plane.offset + u.dot(frame.origin)) / u.norm();
    if (f >= rings.size()) continue;  // (not 3-D: no rings)
    const IndexSpan ring = rings[f];
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
      Eigen::Vector3i t(index_of[static_cast<std::size_t>(ring[0])],
                        index_of[static_cast<std::size_t>(ring[i])],
                        index_of[static_cast<std::size_t>(ring[i + 1])]);
      const Eigen::Vector3d a = V.col(t(0)), b = V.col(t(1)), c = V.col(t(2));
      const Eigen::Vector3d n = H.row(row).transpose();
      if ((b - a).cross(c - a).dot(n) < 0) std::swap(t(1), t(2));
      triangles.push_back(t);
    }
  }
  return detail::full_dimensional_polytope(V, std::move(H), std::move(d),
                                           detail::to_matrix(triangles));
}

}  // namespace

// 3. The result: the inner polytope with the y and z of its vertices. Full-dimensional (the
//    affine hull step found dim directions), its facets from Qhull; lower-dimensional (or 1-D),
//    the geometry layer represents it in its affine hull, and y and z follow its vertex order.
void set_inner(IchmResult& result, const Supports& s, const Frame& frame, const Inner& inner,
               const IchmProblem& problem, double relative_tolerance) {
  const Eigen::Index dim = s.directions.front().size();
  const Eigen::Index n = static_cast<Eigen::Index>(inner.vertices.size());
  Eigen::MatrixXd V(dim, n), Y(problem.B.cols(), n), Z(problem.A.cols(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto point = static_cast<std::size_t>(inner.vertices[static_cast<std::size_t>(j)]);
    const Optimum& o = s.points[point];
    V.col(j) = o.x;
    s.lp.y_of(o, s.directions[point], Y.col(j));
    s.lp.z_of(o, Y.col(j), Z.col(j));
  }
  if (frame.Q.cols() == dim && dim >= 2) {
    result.polytope = with_hull_facets(V, inner.vertices, s.points.size(), frame, inner.facets, inner.rings);
    result.inputs.y = std::move(Y);
    result.inputs.z = std::move(Z);
    return;
  }
  result.polytope = Polytope::from_vertices(V, HullOptions{relative_tolerance});
  const Eigen::MatrixXd& W = result.polytope.vertices();
  result.inputs.y.resize(Y.rows(), W.cols());
  result.inputs.z.resize(Z.rows(), W.cols());
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    Eigen::Index nearest = 0;
    static_cast<void>((V.colwise() - W.col(j)).colwise().squaredNorm().minCoeff(&nearest));
    result.inputs.y.col(j) = Y.col(nearest);
    result.inputs.z.col(j) = Z.col(nearest);
  }
}

// The outer polytope {x | uᵢᵀx ≤ h_X(uᵢ)} of the directions solved.
Polytope outer_polytope(const Supports& s, Eigen::Index dim, double relative_tolerance) {
  const auto count = static_cast<Eigen::Index>(std::count(s.supporting.begin(), s.supporting.end(), true));
  Eigen::MatrixXd Ho(count, dim);
  Eigen::VectorXd dout(count);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < s.directions.size(); ++i) {
    if (!s.supporting[i]) continue;  // a warm start's point, not a support value
    Ho.row(row) = s.directions[i].transpose();
    dout(row++) = s.values[i];
  }
  return Polytope::from_halfspaces(Ho, dout, HullOptions{relative_tolerance});
}

}  // namespace capkit::detail::ichm_steps
