#include "capkit/capacity/algorithms/vepoli2.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"
#include "algorithms/zonotope.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit {
namespace {
using namespace detail;
constexpr const char* kWhere = "vepoli2";

/// Up to 4 × 4 at compile time, Eigen inverts by cofactors: no LU, and products coefficient-wise
/// instead of through the general (packing) kernels, which dominate at this size.
template <int M>
constexpr bool kSmall = M != Eigen::Dynamic && M <= 4;

/// The index of the lowest set bit of c > 0.
inline Eigen::Index lowest_bit(Eigen::Index c) {
  Eigen::Index j = 0;
  while (!((c >> j) & 1)) ++j;
  return j;
}

/// Whether the m × m matrix S is regular, |det S| > tol: by cofactors when small, else by `lu`
/// (which then holds S's factorisation).
template <int M>
bool regular(const Eigen::Matrix<double, M, M>& S, Eigen::PartialPivLU<Eigen::Matrix<double, M, M>>& lu,
             double tol) {
  if constexpr (kSmall<M>) {
    static_cast<void>(lu);
    return std::abs(S.determinant()) > tol;
  } else {
    lu.compute(S);
    return std::abs(lu.determinant()) > tol;
  }
}

}  // namespace

/// VEPOLI²'s memory, reused from call to call (cleared, never shrunk): the normalised limits, the
/// vertex table and coordinates, and the facet lists.
struct Vepoli2Workspace::Data {
  Eigen::VectorXd row_norm, lo, hi;  // the normalised limits lo <= An x <= hi
  Eigen::MatrixXd An;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> An_rows;  // An, a row at a time
  std::vector<Eigen::Index> rows;
  BitKeyTable table{2, 64};  // active limits: bit 2j lower, bit 2j+1 upper of row j
  std::vector<std::uint64_t> key;
  std::vector<int> subset, order;
  std::vector<double> X;  // the vertices, m coordinates each
  Eigen::MatrixXd values, P, rank_scratch;
  std::vector<int> seen, on;
  std::vector<std::size_t> seen_begin;
  std::vector<double> Hrows, offsets;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::pair<double, int>> by_angle;
};

Vepoli2Workspace::Vepoli2Workspace() : data_(std::make_unique<Data>()) {}
Vepoli2Workspace::~Vepoli2Workspace() = default;
Vepoli2Workspace::Vepoli2Workspace(Vepoli2Workspace&&) noexcept = default;
Vepoli2Workspace& Vepoli2Workspace::operator=(Vepoli2Workspace&&) noexcept = default;

namespace {
using Data = Vepoli2Workspace::Data;

/// The points of {x | w.lo <= w.An x <= w.hi} (An r × m) where m independent limits are active,
/// each once in w.table (keyed by all its active limits, within eps) with its coordinates appended
/// to w.X: every m-subset of the rows, at every lower/upper choice, kept when it satisfies all
/// limits. M is m at compile time (fixed-size LU and products) or Eigen::Dynamic; no allocation per
/// subset.
template <int M>
void enumerate_vertices(Data& w, double tol, double eps, std::int64_t& feasible) {
  constexpr int kCorners = M == Eigen::Dynamic ? Eigen::Dynamic : 1 << M;
  const Eigen::MatrixXd& An = w.An;
  const Eigen::VectorXd &lo = w.lo, &hi = w.hi;
  const Eigen::Index r = An.rows(), m = An.cols();
  const Eigen::Index corners = Eigen::Index{1} << m;
  w.key.assign(static_cast<std::size_t>(w.table.words()), 0);
  std::uint64_t* key = w.key.data();
  w.subset.resize(static_cast<std::size_t>(m));
  std::vector<int>& subset = w.subset;
  std::vector<int>& order = w.order;  // the rows in the order they are checked
  std::iota(subset.begin(), subset.end(), 0);
  Eigen::Matrix<double, M, M> S(m, m);
  Eigen::PartialPivLU<Eigen::Matrix<double, M, M>> lu(m);
  // rhs: the limits of each corner (small: its first m columns the steps S⁻¹ e_j (hi − lo)_j instead)
  Eigen::Matrix<double, M, kCorners> rhs(m, corners), points(m, corners);
  Eigen::MatrixXd& values = w.values;
  values.resize(r, corners);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, M, Eigen::RowMajor>> rows(w.An_rows.data(), r, m);
  for (;;) {
    for (Eigen::Index j = 0; j < m; ++j) S.row(j) = An.row(subset[j]);
    if (regular(S, lu, tol)) {  // rows are unit: |det| <= 1, = 1 when orthogonal
      if constexpr (kSmall<M>) {
        // corner c (bit j: upper limit of subset row j) is S⁻¹ lo_subset + Σ_{j in c} S⁻¹ e_j (hi − lo)_j:
        // each corner the one without its lowest bit plus one column
        const Eigen::Matrix<double, M, M> inverse = S.inverse();
        points.col(0).setZero();
        for (Eigen::Index j = 0; j < m; ++j) {
          points.col(0) += inverse.col(j) * lo(subset[j]);
          rhs.col(j) = inverse.col(j) * (hi(subset[j]) - lo(subset[j]));
        }
        for (Eigen::Index corner = 1; corner < corners; ++corner)
          points.col(corner) = points.col(corner & (corner - 1)) + rhs.col(lowest_bit(corner));
      } else {
        for (Eigen::Index corner = 0; corner < corners; ++corner)
          for (Eigen::Index j = 0; j < m; ++j)
            rhs(j, corner) = ((corner >> j) & 1) ? hi(subset[j]) : lo(subset[j]);
        points = lu.solve(rhs);
        values.noalias() = An * points;  // all limits at all corners
      }
      // the rows outside the subset first (those of the subset hold by construction, up to rounding)
      order.clear();
      for (Eigen::Index j = 0, t = 0; j < r; ++j) {
        if (t < m && subset[t] == j)
          ++t;
        else
          order.push_back(static_cast<int>(j));
      }
      order.insert(order.end(), subset.begin(), subset.end());
      for (Eigen::Index corner = 0; corner < corners; ++corner) {
        auto v = values.col(corner);
        bool inside = true;
        for (Eigen::Index t = 0; t < r && inside; ++t) {
          const int j = order[t];
          // small: the limits one at a time, a candidate ending at the first it violates
          if constexpr (kSmall<M>) v(j) = rows.row(j).dot(points.col(corner));
          inside = v(j) >= lo(j) - eps && v(j) <= hi(j) + eps;
        }
        if (!inside) continue;
        ++feasible;
        std::fill(w.key.begin(), w.key.end(), 0);
        for (Eigen::Index j = 0; j < r; ++j) {
          set_bit(key, 2 * j, v(j) <= lo(j) + eps);
          set_bit(key, 2 * j + 1, v(j) >= hi(j) - eps);
        }
        bool inserted = false;
        w.table.insert(key, inserted);
        if (inserted) w.X.insert(w.X.end(), points.col(corner).data(), points.col(corner).data() + m);
      }
    }
    Eigen::Index j = m - 1;
    while (j >= 0 && subset[j] == r - m + j) --j;
    if (j < 0) break;
    ++subset[j];
    for (Eigen::Index t = j + 1; t < m; ++t) subset[t] = subset[t - 1] + 1;
  }
}

/// Boundedness: rank(A) = m. @throws UnboundedSet.
void check_bounded(const Eigen::Ref<const Eigen::MatrixXd>& A, double largest_row, double tol) {
  const Eigen::Index m = A.cols();
  Eigen::Index rank = 0;
  if (largest_row > 0 && m == 3) {
    // The usual 3-D set in closed form (computeDirect: absolute error ~eps λ_max, far below a
    // smallest eigenvalue 1e-6 λ_max): clearly of full rank; in doubt, the general test below.
    // (A itself in the product, scaled after: scaled operands would be evaluated into temporaries)
    const Eigen::Matrix3d gram = A.transpose().lazyProduct(A) / (largest_row * largest_row);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(gram, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d& lambda = eigen.eigenvalues();
    if (lambda(0) > 1e-6 * lambda(2) && std::sqrt(lambda(0)) > tol * std::max(1.0, std::sqrt(lambda(2)))) return;
  }
  if (largest_row > 0) {
    // Clearly of full rank when the Gram matrix's eigenvalues are (σ_min/σ_max ≥ ~5e-7 ≫ tol):
    // m × m, cheap; otherwise, and for the rank in the message, the singular values.
    const Eigen::MatrixXd gram = (A / largest_row).transpose() * (A / largest_row);
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues();
    if (lambda(0) > 1e3 * std::numeric_limits<double>::epsilon() * lambda(m - 1) &&
        std::sqrt(lambda(0)) > tol * std::max(1.0, std::sqrt(lambda(m - 1))))
      return;
    // Relative to options.tolerance, not the library's rank rule: the rows VEPOLI² keeps and the
    // vertices it accepts are decided to that tolerance, and the rank must agree with them.
    // σ₁ >= 1 here (A / largest_row has a row of norm 1).
    rank = numerical_rank(Eigen::JacobiSVD<Eigen::MatrixXd>(A / largest_row).singularValues(), tol);
  }
  if (rank < m) {
    std::ostringstream s;
    s << kWhere << ": the set {x | b_min <= A x <= b_max} is unbounded: argument 'A' (" << A.rows()
      << "x" << m << ") has rank " << rank << " < " << m
      << ", so x can grow without bound along its null space without changing b";
    throw UnboundedSet(s.str());
  }
}

/// The limits w.lo <= w.An x <= w.hi with the non-zero rows of A normalised (An r × m); a zero row
/// only constrains 0. @throws EmptySet when a zero row's limits exclude 0.
void normalise_limits(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b_min,
                      const Eigen::Ref<const Eigen::VectorXd>& b_max, double largest_row, double tol, Data& w) {
  const Eigen::VectorXd& row_norm = w.row_norm;
  w.rows.clear();
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    if (row_norm(i) > tol * largest_row) {
      w.rows.push_back(i);
    } else if (b_min(i) > 0 || b_max(i) < 0) {
      std::ostringstream s;
      s << kWhere << ": the set {x | b_min <= A x <= b_max} is empty: row " << i
        << " of 'A' is zero, so b_" << i << " = 0, outside [" << b_min(i) << ", " << b_max(i) << "]";
      throw EmptySet(s.str());
    }
  }
  const Eigen::Index r = static_cast<Eigen::Index>(w.rows.size());
  w.An.resize(r, A.cols());
  w.lo.resize(r);
  w.hi.resize(r);
  for (Eigen::Index j = 0; j < r; ++j) {
    const Eigen::Index i = w.rows[static_cast<std::size_t>(j)];
    w.An.row(j) = A.row(i) / row_norm(i);
    w.lo(j) = b_min(i) / row_norm(i);
    w.hi(j) = b_max(i) / row_norm(i);
  }
  w.An_rows.resize(r, A.cols());
  w.An_rows = w.An;
}

/// C(r, m)·2^m, saturating; @throws InvalidArgument naming 'A' above options.max_candidates.
std::int64_t checked_candidates(Eigen::Index r, Eigen::Index m, const Vepoli2Options& options) {
  const std::int64_t subsets = binomial(r, m);
  const std::int64_t corners = m < 62 ? (std::int64_t{1} << m) : INT64_MAX;
  const std::int64_t candidates = subsets > INT64_MAX / corners ? INT64_MAX : subsets * corners;
  if (candidates > options.max_candidates) {
    std::ostringstream s;
    s << "has " << r << " non-zero rows and " << m << " columns, giving C(" << r << ", " << m
      << ")·2^" << m << " = " << candidates << " candidate vertices, more than "
      << "options.max_candidates = " << options.max_candidates
      << " (raise the limit, or use an approximation such as ICHM)";
    checks::fail(kWhere, "A", s.str());
  }
  return candidates;
}

/// A cheap sufficient test that the points V.col(ids) (3-D, at least 3) have affine rank >= 2 for
/// affine_rank(…, tol): the triangle of the first three has its least height h above 8 tol R, R the
/// largest distance to the first point. (No line passes within h/2 of all three corners, and
/// affine_rank's spread is at most 2R: a margin of 2 over its threshold.) False: undecided.
bool clearly_planar_spread(const Eigen::Ref<const Eigen::MatrixXd>& V, const std::vector<int>& ids, double tol) {
  const Eigen::Vector3d a = V.col(ids[0]), ab = V.col(ids[1]) - a, ac = V.col(ids[2]) - a;
  double R2 = 0;
  for (const int id : ids) R2 = std::max(R2, (V.col(id) - a).squaredNorm());
  const double longest2 = std::max({ab.squaredNorm(), ac.squaredNorm(), (ac - ab).squaredNorm()});
  // h = |ab × ac| / longest > 8 tol R, squared
  return ab.cross(ac).squaredNorm() > 64 * tol * tol * R2 * longest2;
}

/// The full-dimensional polytope of vertices V (m × nv, m >= 2, their active limits in w.table),
/// written into `out`: its facets are the limits active at an (m−1)-dimensional set of vertices.
void with_facets(const Eigen::Ref<const Eigen::MatrixXd>& V, Data& w, double tol, Polytope& out) {
  const Eigen::Index r = w.An.rows(), m = V.rows(), nv = V.cols();
  // The vertex sets of the facets found so far, one after another (seen_begin[f] where facet f's
  // starts): two limits that bound the same facet (parallel rows) give it once.
  w.seen.clear();
  w.seen_begin.clear();
  const auto new_facet = [&](const std::vector<int>& on) {
    for (std::size_t f = 0; f < w.seen_begin.size(); ++f) {
      const std::size_t end = f + 1 < w.seen_begin.size() ? w.seen_begin[f + 1] : w.seen.size();
      if (end - w.seen_begin[f] == on.size() && std::equal(on.begin(), on.end(), w.seen.begin() + w.seen_begin[f]))
        return false;
    }
    w.seen_begin.push_back(w.seen.size());
    w.seen.insert(w.seen.end(), on.begin(), on.end());
    return true;
  };
  w.Hrows.clear();
  w.offsets.clear();
  w.triangles.clear();
  w.P.resize(m, nv);
  for (Eigen::Index j = 0; j < r; ++j)
    for (int side : {1, -1}) {
      w.on.clear();
      for (Eigen::Index t = 0; t < nv; ++t)
        if (get_bit(w.table.key(t), 2 * j + (side > 0 ? 1 : 0))) w.on.push_back(static_cast<int>(t));
      const Eigen::Index count = static_cast<Eigen::Index>(w.on.size());
      if (count < m) continue;
      if (!(m == 3 && clearly_planar_spread(V, w.on, tol))) {
        for (Eigen::Index t = 0; t < count; ++t) w.P.col(t) = V.col(w.on[static_cast<std::size_t>(t)]);
        if (affine_rank(w.P.leftCols(count), tol, w.rank_scratch, m - 1) < m - 1) continue;
      }
      if (!new_facet(w.on)) continue;
      for (Eigen::Index i = 0; i < m; ++i) w.Hrows.push_back(side * w.An(j, i));
      w.offsets.push_back(side > 0 ? w.hi(j) : -w.lo(j));
      if (m == 3)
        detail::triangulate_facet(V, side * Eigen::Vector3d(w.An.row(j).transpose()), w.on, w.triangles, w.by_angle);
    }
  const Eigen::Index nf = static_cast<Eigen::Index>(w.offsets.size());
  PolytopeAccess::rewrite_full_dimensional(out, [&](Eigen::MatrixXd& Vout, Eigen::MatrixXd& H, Eigen::VectorXd& d,
                                                    Eigen::MatrixXi& F) {
    Vout.resize(m, nv);
    Vout = V;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    H.resize(nf, m);
    H = Eigen::Map<const RowMajor>(w.Hrows.data(), nf, m);
    d.resize(nf);
    d = Eigen::Map<const Eigen::VectorXd>(w.offsets.data(), nf);
    F.resize(static_cast<Eigen::Index>(w.triangles.size()), 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t) F.row(t) = w.triangles[static_cast<std::size_t>(t)].transpose();
  });
}

}  // namespace

void vepoli2(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b_min,
             const Eigen::Ref<const Eigen::VectorXd>& b_max, const Vepoli2Options& options,
             Vepoli2Workspace& workspace, Vepoli2Result& result) {
  check_matrix_and_limits(kWhere, "A", A, "b_min", b_min, "b_max", b_max, A.rows(),
                          "(the rows of A)", options.tolerance);
  // {x | b_min <= A x <= b_max} = (s_b / s_A) {x | b_min / s_b <= (A / s_A) x <= b_max / s_b}: far
  // from 1, computed at unit scale (exact powers of two)
  const double s_A = unit_power_of_two(A.cwiseAbs().maxCoeff());
  const double s_b = unit_power_of_two(std::max(b_min.cwiseAbs().maxCoeff(), b_max.cwiseAbs().maxCoeff()));
  if (s_A != 1 || s_b != 1) {
    vepoli2(A / s_A, b_min / s_b, b_max / s_b, options, workspace, result);
    result.polytope = scaled(result.polytope, s_b / s_A);
    result.inputs *= s_b;
    return;
  }
  Data& w = workspace.data();
  const Eigen::Index m = A.cols();
  const double tol = options.tolerance;
  w.row_norm.resize(A.rows());
  w.row_norm.noalias() = A.rowwise().norm();
  const double largest_row = w.row_norm.maxCoeff();
  check_bounded(A, largest_row, tol);
  normalise_limits(A, b_min, b_max, largest_row, tol, w);
  const Eigen::Index r = w.An.rows();
  const double size = std::max(w.lo.cwiseAbs().maxCoeff(), w.hi.cwiseAbs().maxCoeff());
  const double eps = tol * size;

  result.report.candidates = checked_candidates(r, m, options);
  result.report.feasible = 0;
  // every m-subset of limits, at every lower/upper choice
  w.table.reset(2 * r, w.table.size());
  w.X.clear();
  std::int64_t& feasible = result.report.feasible;
  switch (m) {  // fixed sizes for the usual 2-D and 3-D outputs
    case 2: enumerate_vertices<2>(w, tol, eps, feasible); break;
    case 3: enumerate_vertices<3>(w, tol, eps, feasible); break;
    default: enumerate_vertices<Eigen::Dynamic>(w, tol, eps, feasible);
  }
  const Eigen::Index nv = w.table.size();
  if (nv == 0) {
    std::ostringstream s;
    s << kWhere << ": the set {x | b_min <= A x <= b_max} is empty: no x satisfies all " << A.rows()
      << " limits at once (the box [b_min, b_max] misses the range of A)";
    throw EmptySet(s.str());
  }
  const Eigen::Map<const Eigen::MatrixXd> V(w.X.data(), m, nv);

  if (affine_rank(V, tol, w.rank_scratch) < m) {  // zero-width limits: a lower-dimensional set
    result.polytope = Polytope::from_vertices(V);
  } else if (m == 1) {
    Eigen::MatrixXd I(1, 2);
    I << V.minCoeff(), V.maxCoeff();
    Eigen::MatrixXd H(2, 1);
    H << 1, -1;
    result.polytope = Polytope::from_vertices_and_halfspaces(I, H, Eigen::Vector2d(I(0, 1), -I(0, 0)));
  } else {
    with_facets(V, w, tol, result.polytope);
  }
  result.inputs.resize(A.rows(), result.polytope.num_vertices());
  result.inputs.noalias() = A.lazyProduct(result.polytope.vertices());
}

Vepoli2Result vepoli2(const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::VectorXd>& b_min,
                      const Eigen::Ref<const Eigen::VectorXd>& b_max, const Vepoli2Options& options) {
  Vepoli2Workspace workspace;
  Vepoli2Result result;
  vepoli2(A, b_min, b_max, options, workspace, result);
  return result;
}

}  // namespace capkit
