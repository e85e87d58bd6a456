// Building blocks shared by the zonotope (HPSM) and polytope-section (VEPOLI²) algorithms: the
// planar walk, the facets and sign vectors of a zonotope, facet bases, the affine rank.
#include "algorithms/zonotope.hpp"

#include "capkit/capacity/checks.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace capkit::detail {

void check_matrix_and_limits(const char* where, const char* name,
                             const Eigen::Ref<const Eigen::MatrixXd>& matrix, const char* min_name,
                             const Eigen::Ref<const Eigen::VectorXd>& min, const char* max_name,
                             const Eigen::Ref<const Eigen::VectorXd>& max, Eigen::Index count,
                             const char* count_note, double tolerance) {
  if (matrix.rows() < 1 || matrix.cols() < 1) {
    std::ostringstream s;
    s << "is " << matrix.rows() << "x" << matrix.cols()
      << ", expected at least one row and one column";
    checks::fail(where, name, s.str());
  }
  // the checks' names and notes are strings: made only when a check fails (no allocation per call)
  if (!matrix.allFinite()) checks::finite(where, name, matrix);
  if (min.size() != count || max.size() != count || !min.allFinite() || !max.allFinite() ||
      (min.array() > max.array()).any()) {
    checks::size(where, min_name, min, count, count_note);
    checks::size(where, max_name, max, count, count_note);
    checks::bounds(where, min_name, min, max_name, max);
  }
  if (!(tolerance > 0 && tolerance < 1e-2))
    checks::fail(where, "options.tolerance",
                 "is " + std::to_string(tolerance) + ", expected a number in (0, 1e-2)");
}

std::int64_t binomial(std::int64_t n, std::int64_t k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  long double r = 1;
  for (std::int64_t i = 1; i <= k; ++i) r = r * static_cast<long double>(n - k + i) / i;
  return r > 9.0e18L ? INT64_MAX : static_cast<std::int64_t>(std::llround(r));
}

void walk_polygon(const Eigen::Ref<const Eigen::Matrix2Xd>& h, Walk& w) {
  const Eigen::Index q = h.cols();
  w.flip.resize(q);
  w.order.resize(q);
  for (Eigen::Index j = 0; j < q; ++j) {
    const bool flip = h(1, j) < 0 || (h(1, j) == 0 && h(0, j) < 0);
    w.flip[j] = flip ? -1 : 1;
  }
  std::iota(w.order.begin(), w.order.end(), 0);
  // The flipped generators lie in the upper half-plane (angles in [0, π)) and are pairwise
  // non-parallel: a comes before b exactly when the cross product of the flipped a and b is > 0.
  std::sort(w.order.begin(), w.order.end(), [&](int a, int b) {
    return w.flip[a] * w.flip[b] * (h(0, a) * h(1, b) - h(1, a) * h(0, b)) > 0;
  });
}

void generalized_cross(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::VectorXd> n) {
  const Eigen::Index k = A.rows();
  if (k == 2) {
    n << A(1, 0), -A(0, 0);
  } else if (k == 3) {
    n = Eigen::Vector3d(A.col(0)).cross(Eigen::Vector3d(A.col(1)));
  } else {
    Eigen::MatrixXd minor(k - 1, k - 1);
    for (Eigen::Index r = 0; r < k; ++r) {
      minor.topRows(r) = A.topRows(r);
      minor.bottomRows(k - 1 - r) = A.bottomRows(k - 1 - r);
      n(r) = ((r % 2) ? -1.0 : 1.0) * minor.partialPivLu().determinant();
    }
  }
}

namespace {

/// Greedy (lexicographically first) basis of the generators in `in_plane` (ascending indices):
/// whether it equals `subset`. A facet is accepted only from this one subset of its generators.
bool is_first_basis(const Eigen::Ref<const Eigen::MatrixXd>& G, const std::vector<int>& in_plane,
                    const std::vector<int>& subset, double tolerance) {
  const Eigen::Index k = G.rows();
  if (k == 3) {  // any two non-parallel generators span the plane: the first two must be `subset`
    return in_plane.size() >= 2 && in_plane[0] == subset[0] && in_plane[1] == subset[1];
  }
  Eigen::MatrixXd Q(k, static_cast<Eigen::Index>(subset.size()));
  std::size_t rank = 0;
  for (int i : in_plane) {
    Eigen::VectorXd r = G.col(i);
    const double norm = r.norm();
    for (std::size_t b = 0; b < rank; ++b) r -= Q.col(b).dot(r) * Q.col(b);
    if (r.norm() <= tolerance * norm) continue;
    if (i != subset[rank]) return false;
    Q.col(rank++) = r.normalized();
    if (rank == subset.size()) return true;
  }
  return false;
}

}  // namespace

void for_each_facet(const Eigen::Ref<const Eigen::MatrixXd>& G, double tolerance,
                    const std::function<void(const Eigen::VectorXd& normal,
                                             const Eigen::VectorXd& projections,
                                             const std::vector<int>& in_plane)>& facet) {
  const Eigen::Index k = G.rows();
  const int m = static_cast<int>(G.cols());
  const int s = static_cast<int>(k) - 1;
  if (m < s) return;
  const Eigen::VectorXd lengths = G.colwise().norm();
  std::vector<int> subset(s);
  std::iota(subset.begin(), subset.end(), 0);
  Eigen::MatrixXd A(k, s);
  Eigen::VectorXd n(k), p(m);  // reused: no allocation per subset
  std::vector<int> in_plane;
  in_plane.reserve(m);
  for (;;) {
    double product = 1;
    for (int j = 0; j < s; ++j) {
      A.col(j) = G.col(subset[j]);
      product *= lengths(subset[j]);
    }
    generalized_cross(A, n);
    const double norm = n.norm();
    if (norm > tolerance * product) {
      n /= norm;
      p.noalias() = G.transpose().lazyProduct(n);  // coefficient-wise: no GEMV set-up for k this small
      in_plane.clear();
      for (int i = 0; i < m; ++i)
        if (std::abs(p(i)) <= tolerance * lengths(i)) in_plane.push_back(i);
      if (is_first_basis(G, in_plane, subset, tolerance)) facet(n, p, in_plane);
    }
    // next subset in lexicographic order
    int j = s - 1;
    while (j >= 0 && subset[j] == m - s + j) --j;
    if (j < 0) break;
    ++subset[j];
    for (int t = j + 1; t < s; ++t) subset[t] = subset[t - 1] + 1;
  }
}

std::vector<std::vector<signed char>> zonotope_sign_vectors(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                                            double tolerance) {
  const Eigen::Index k = G.rows();
  const Eigen::Index q = G.cols();
  std::vector<std::vector<signed char>> out;
  if (k == 1) {
    std::vector<signed char> s(q);
    for (Eigen::Index i = 0; i < q; ++i) s[i] = G(0, i) >= 0 ? 1 : -1;
    out.push_back(s);
    for (auto& v : s) v = static_cast<signed char>(-v);
    out.push_back(s);
    return out;
  }
  if (k == 2) {
    Walk w;
    walk_polygon(G, w);
    for (Eigen::Index v = 0; v < 2 * q; ++v) {
      std::vector<signed char> s(q);
      for (Eigen::Index t = 0; t < q; ++t) s[w.order[t]] = static_cast<signed char>(w.sign(v, t));
      out.push_back(std::move(s));
    }
    return out;
  }
  std::set<std::vector<signed char>> unique;
  for_each_facet(G, tolerance, [&](const Eigen::VectorXd& n, const Eigen::VectorXd& p,
                                   const std::vector<int>& in_plane) {
    const Eigen::MatrixXd basis = facet_basis(n);
    Eigen::MatrixXd sub(k - 1, static_cast<Eigen::Index>(in_plane.size()));
    for (std::size_t j = 0; j < in_plane.size(); ++j) sub.col(j) = basis.transpose() * G.col(in_plane[j]);
    const auto inner = zonotope_sign_vectors(sub, tolerance);
    for (int side : {1, -1})
      for (const auto& si : inner) {
        std::vector<signed char> s(q);
        for (Eigen::Index i = 0; i < q; ++i) s[i] = static_cast<signed char>(side * (p(i) >= 0 ? 1 : -1));
        for (std::size_t j = 0; j < in_plane.size(); ++j) s[in_plane[j]] = si[j];
        unique.insert(std::move(s));
      }
  });
  out.assign(unique.begin(), unique.end());
  return out;
}

Eigen::Matrix<double, 3, 2> facet_basis_3d(const Eigen::Vector3d& n) {
  // e1 × e2 = n: counter-clockwise in (e1, e2) is counter-clockwise seen from outside
  const Eigen::Vector3d a = std::abs(n(0)) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (a - a.dot(n) * n).normalized();
  Eigen::Matrix<double, 3, 2> E;
  E << e1, n.cross(e1);
  return E;
}

Eigen::MatrixXd facet_basis(const Eigen::VectorXd& n) {
  const Eigen::Index k = n.size();
  if (k == 3) return facet_basis_3d(n);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(n);
  return Eigen::MatrixXd(qr.householderQ()).rightCols(k - 1);
}

Eigen::Index affine_rank(const Eigen::Ref<const Eigen::MatrixXd>& P, double tolerance) {
  Eigen::MatrixXd scratch;
  return affine_rank(P, tolerance, scratch);
}

namespace {

/// affine_rank() with the points as Dim-vectors (fixed for 2 and 3: no loop set-up per point).
template <int Dim>
Eigen::Index affine_rank_of(const Eigen::Ref<const Eigen::MatrixXd>& P, double tolerance, Eigen::MatrixXd& scratch,
                            Eigen::Index enough) {
  using Point = Eigen::Matrix<double, Dim, 1>;
  const Eigen::Index n = P.cols(), dim = P.rows();
  // scratch: the centred points in columns 0 … n−1; column n the direction q
  if (scratch.rows() != dim || scratch.cols() < n + 1) scratch.resize(dim, std::max(n + 1, scratch.cols()));
  const auto point = [&](Eigen::Index c) { return Eigen::Map<Point>(scratch.col(c).data(), dim); };
  const auto input = [&](Eigen::Index c) { return Eigen::Map<const Point>(P.col(c).data(), dim); };
  Eigen::Map<Point> q = point(n);
  q = input(0);  // the centroid, summed a point at a time (no reduction set-up for a few points)
  for (Eigen::Index c = 1; c < n; ++c) q += input(c);
  q /= static_cast<double>(n);
  for (Eigen::Index c = 0; c < n; ++c) point(c) = input(c) - q;
  // The column of largest squared norm (the first of equal ones) and that norm.
  const auto farthest = [&](Eigen::Index& far) {
    double largest = -1;
    for (Eigen::Index c = 0; c < n; ++c)
      if (const double norm2 = point(c).squaredNorm(); norm2 > largest) {
        largest = norm2;
        far = c;
      }
    return largest;
  };
  Eigen::Index far = 0;
  const double spread = std::sqrt(farthest(far));
  if (spread == 0) return 0;
  for (Eigen::Index c = 0; c < n; ++c) point(c) /= spread;
  // pivoted Gram–Schmidt: the point farthest from the span found so far gives its next direction
  Eigen::Index rank = 0;
  for (; rank < std::min(dim, enough); ++rank) {
    if (!(farthest(far) > tolerance * tolerance)) break;
    q = point(far).normalized();
    for (Eigen::Index c = 0; c < n; ++c) point(c) -= q.dot(point(c)) * q;
  }
  return rank;
}

}  // namespace

Eigen::Index affine_rank(const Eigen::Ref<const Eigen::MatrixXd>& P, double tolerance, Eigen::MatrixXd& scratch,
                         Eigen::Index enough) {
  if (P.cols() < 2 || enough == 0) return 0;
  if (enough < 0) enough = P.rows();  // Eigen::Dynamic: the rank itself
  switch (P.rows()) {
    case 2: return affine_rank_of<2>(P, tolerance, scratch, enough);
    case 3: return affine_rank_of<3>(P, tolerance, scratch, enough);
    default: return affine_rank_of<Eigen::Dynamic>(P, tolerance, scratch, enough);
  }
}

}  // namespace capkit::detail
