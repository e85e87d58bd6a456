// ICHM's input checks and the reduction x = C y + c0 subject to the LP rows on y (ichm_steps.hpp).
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit::detail::ichm_steps {

void check_options(const IchmOptions& options) {
  auto require = [](bool holds, const char* field, double value, const char* expected) {
    if (holds) return;
    std::ostringstream s;
    s << "has " << field << " " << value << ", expected " << expected;
    checks::fail(kWhere, "options", s.str());
  };
  require(std::isfinite(options.tolerance) && options.tolerance >= 0, "tolerance", options.tolerance,
          "a finite number >= 0");
  require(options.max_lps >= 1, "max_lps", options.max_lps, "at least 1");
  require(options.relative_tolerance > 0 && options.relative_tolerance < 1e-2, "relative_tolerance",
          options.relative_tolerance, "in (0, 1e-2)");
}

}  // namespace capkit::detail::ichm_steps

namespace capkit {

namespace {

// Rows G y (<= or =) h on y, when given: G r × L, h r, both finite.
void check_rows_on_y(const std::string& where, const std::string& G_name, const Eigen::MatrixXd& G,
                     const std::string& h_name, const Eigen::VectorXd& h, Eigen::Index L) {
  if (G.size() == 0 && h.size() == 0) return;
  checks::shape(where, G_name, G, G.rows(), L, "(the columns of B)");
  checks::finite(where, G_name, G);
  checks::size(where, h_name, h, G.rows(), "(the rows of " + G_name + ")");
  checks::finite(where, h_name, h);
}

}  // namespace

void validate(const IchmProblem& p, const std::string& where) {
  const Eigen::Index k = p.A.rows(), m = p.A.cols(), L = p.B.cols();
  if (m < 1) checks::fail(where, "A", "has 0 columns, expected at least one (the size of z)");
  if (L < 1) checks::fail(where, "B", "has 0 columns, expected at least one (the size of y)");
  checks::finite(where, "A", p.A);
  checks::shape(where, "B", p.B, k, L, "(the rows of A)");
  checks::finite(where, "B", p.B);
  checks::size(where, "y_min", p.y_min, L, "(the columns of B)");
  checks::size(where, "y_max", p.y_max, L, "(the columns of B)");
  checks::bounds(where, "y_min", p.y_min, "y_max", p.y_max);
  if (p.P.size() > 0) {
    checks::shape(where, "P", p.P, p.P.rows(), m, "(the columns of A)");
    checks::finite(where, "P", p.P);
  }
  const Eigen::Index dim = p.P.size() > 0 ? p.P.rows() : m;
  if (dim < 1 || dim > 6) {
    std::ostringstream s;
    s << "gives an output dimension of " << dim << ", expected 1 to 6";
    checks::fail(where, p.P.size() > 0 ? "P" : "A", s.str());
  }
  if (p.b.size() > 0) {
    checks::size(where, "b", p.b, k, "(the rows of A)");
    checks::finite(where, "b", p.b);
  }
  check_rows_on_y(where, "G_in", p.G_in, "h_in", p.h_in, L);
  check_rows_on_y(where, "G_eq", p.G_eq, "h_eq", p.h_eq, L);
}

}  // namespace capkit

namespace capkit::detail::ichm_steps {
namespace {

// Rows G y <= h where two rows are exact negatives of each other become one ranged row.
void merge_inequalities(const Eigen::MatrixXd& G, const Eigen::VectorXd& h, Eigen::MatrixXd& rows,
                        Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  const Eigen::Index r = G.rows();
  std::vector<bool> used(static_cast<std::size_t>(r), false);
  std::vector<Eigen::Index> keep;
  std::vector<double> lo, up;
  for (Eigen::Index i = 0; i < r; ++i) {
    if (used[static_cast<std::size_t>(i)]) continue;
    double low = -std::numeric_limits<double>::infinity();
    for (Eigen::Index j = i + 1; j < r; ++j)
      if (!used[static_cast<std::size_t>(j)] && (G.row(j) + G.row(i)).cwiseAbs().maxCoeff() == 0.0 &&
          G.row(i).cwiseAbs().maxCoeff() > 0.0) {
        used[static_cast<std::size_t>(j)] = true;
        low = std::max(low, -h(j));
      }
    keep.push_back(i);
    lo.push_back(low);
    up.push_back(h(i));
  }
  rows.resize(static_cast<Eigen::Index>(keep.size()), G.cols());
  lower.resize(rows.rows());
  upper.resize(rows.rows());
  for (std::size_t i = 0; i < keep.size(); ++i) {
    rows.row(static_cast<Eigen::Index>(i)) = G.row(keep[i]);
    lower(static_cast<Eigen::Index>(i)) = lo[i];
    upper(static_cast<Eigen::Index>(i)) = up[i];
    if (lo[i] > up[i]) {
      std::ostringstream s;
      s << "ichm: the constraint set is empty: G_in row " << keep[i] << " requires "
        << lo[i] << " <= g y <= " << up[i];
      throw EmptySet(s.str());
    }
  }
}

// A side of a ranged row lower ≤ g y ≤ upper that every y of the box satisfies (interval
// arithmetic: min/max of g y over the box) is dropped (±∞); a row with no side left is removed.
// Each removed row shrinks the simplex basis by one.
void drop_sides_implied_by_the_box(const Eigen::VectorXd& y_min, const Eigen::VectorXd& y_max,
                                   Eigen::MatrixXd& rows, Eigen::VectorXd& lower,
                                   Eigen::VectorXd& upper) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const Eigen::RowVectorXd g = rows.row(i);
    const double highest = g.cwiseMax(0.0).dot(y_max.transpose()) + g.cwiseMin(0.0).dot(y_min.transpose());
    const double lowest = g.cwiseMax(0.0).dot(y_min.transpose()) + g.cwiseMin(0.0).dot(y_max.transpose());
    if (highest <= upper(i)) upper(i) = inf;
    if (lowest >= lower(i)) lower(i) = -inf;
    if (std::isfinite(lower(i)) || std::isfinite(upper(i))) keep.push_back(i);
  }
  if (static_cast<Eigen::Index>(keep.size()) == rows.rows()) return;
  Eigen::MatrixXd kept_rows(static_cast<Eigen::Index>(keep.size()), rows.cols());
  Eigen::VectorXd kept_lower(kept_rows.rows()), kept_upper(kept_rows.rows());
  for (std::size_t j = 0; j < keep.size(); ++j) {
    const auto row = static_cast<Eigen::Index>(j);
    kept_rows.row(row) = rows.row(keep[j]);
    kept_lower(row) = lower(keep[j]);
    kept_upper(row) = upper(keep[j]);
  }
  rows = std::move(kept_rows);
  lower = std::move(kept_lower);
  upper = std::move(kept_upper);
}

// Rows of lower ≤ R z ≤ upper that vanish must admit z = 0, else the set is empty; the rest are
// kept, with the two columns of the dual for each: λ⁺ (cost upper) and λ⁻ (cost −lower), or one
// free multiplier for an equality row.
void build_dual(const Eigen::MatrixXd& R, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                Reduction& r) {
  const Eigen::Index m = R.cols();
  const double scale = std::max(1.0, R.cwiseAbs().maxCoeff());
  std::vector<Eigen::VectorXd> columns;
  std::vector<double> cost, col_lower, col_upper;
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto add = [&](const Eigen::VectorXd& column, double c, double low) {
    columns.push_back(column);
    cost.push_back(c);
    col_lower.push_back(low);
    col_upper.push_back(inf);
  };
  for (Eigen::Index i = 0; i < R.rows(); ++i) {
    const double row_norm = R.row(i).cwiseAbs().maxCoeff();
    if (row_norm <= 1e-12 * scale) {
      const double slack = 1e-9 * std::max({1.0, std::abs(lower(i)), std::abs(upper(i))});
      if (lower(i) > slack || upper(i) < -slack) {
        std::ostringstream s;
        s << "ichm: the constraint set is empty: a constraint on y that z cannot move requires "
          << lower(i) << " <= 0 <= " << upper(i);
        throw EmptySet(s.str());
      }
      continue;
    }
    if (lower(i) == upper(i)) {
      add(R.row(i).transpose(), upper(i), -inf);
      continue;
    }
    if (std::isfinite(upper(i))) add(R.row(i).transpose(), upper(i), 0.0);
    if (std::isfinite(lower(i))) add(-R.row(i).transpose(), -lower(i), 0.0);
  }
  const auto n = static_cast<Eigen::Index>(columns.size());
  r.D.resize(m, n);
  r.dual_cost.resize(n);
  r.dual_lower.resize(n);
  r.dual_upper.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    r.D.col(j) = columns[u];
    r.dual_cost(j) = cost[u];
    r.dual_lower(j) = col_lower[u];
    r.dual_upper(j) = col_upper[u];
  }
}

// The SVD of A (k × m): its rank, the singular vectors V1 (m × rank), U1 (k × rank) of its range
// and, with `complement`, U2 (k × (k − rank)) of the range's complement (the y-form's rows; the
// full U of a tall A costs k × k, which the z-form does without), the singular values.
// @throws UnboundedSet when P maps A's null space to nonzero x (x is then not determined by y).
struct RangeOfA {
  Eigen::Index rank = 0;
  Eigen::MatrixXd V1, U1, U2;
  Eigen::VectorXd sigma;
};

RangeOfA range_of(const Eigen::MatrixXd& A, const Eigen::MatrixXd& P, bool complement) {
  const Eigen::Index k = A.rows(), m = A.cols();
  RangeOfA range{0, Eigen::MatrixXd(m, 0), Eigen::MatrixXd(k, 0), Eigen::MatrixXd::Identity(k, k),
                 Eigen::VectorXd()};
  if (k == 0) {
    if (P.norm() > 0)
      throw UnboundedSet("ichm: the set is unbounded: A has no rows, so z (and x = P z) is free");
    return range;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(
      A, (complement ? Eigen::ComputeFullU : Eigen::ComputeThinU) | Eigen::ComputeFullV);
  range.sigma = svd.singularValues();
  range.rank = numerical_rank(range.sigma);
  const Eigen::Index rank = range.rank;
  range.V1 = svd.matrixV().leftCols(rank);
  range.U1 = svd.matrixU().leftCols(rank);
  range.U2 = complement ? Eigen::MatrixXd(svd.matrixU().rightCols(k - rank)) : Eigen::MatrixXd(k, 0);
  const Eigen::MatrixXd V2 = svd.matrixV().rightCols(m - rank);
  const double leak = (P * V2).norm();
  if (m > rank && leak > 1e-9 * P.norm()) {
    std::ostringstream s;
    s << "ichm: the set is unbounded: A has rank " << rank << " < " << m
      << " (its columns), and P maps A's null space to nonzero x, so x is not determined by y";
    throw UnboundedSet(s.str());
  }
  return range;
}

// The ranged rows lower ≤ rows y ≤ upper of G_in (pairs g, −g merged, sides the box implies
// dropped).
struct RangedRows {
  Eigen::MatrixXd rows;
  Eigen::VectorXd lower, upper;
};

// The z-form (A of full column rank m), when B has full column rank: y = B⁺(A z − b), and A z − b
// must lie in the range of B (U_B2ᵀ(A z − b) = 0). False (r unchanged) when B is rank-deficient.
bool reduce_to_z_form(const IchmProblem& p, const Eigen::MatrixXd& P, const Eigen::VectorXd& b,
                      const RangedRows& in, Reduction& r) {
  const Eigen::Index k = p.A.rows(), m = p.A.cols(), L = p.B.cols();
  Eigen::MatrixXd UB2(k, 0);
  if (k == L && p.B.isIdentity(0.0)) {  // (the velocity polytope's B: y = A z − b, no SVD needed)
    r.Yz = p.A;
    r.y0 = -b;
  } else {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd_b(p.B, Eigen::ComputeFullU | Eigen::ComputeThinV);
    const Eigen::VectorXd sb = svd_b.singularValues();
    if (numerical_rank(sb) != L) return false;
    const Eigen::MatrixXd B_pinv = svd_b.matrixV() * sb.cwiseInverse().asDiagonal() *
                                   svd_b.matrixU().leftCols(L).transpose();
    r.Yz = B_pinv * p.A;
    r.y0 = -B_pinv * b;
    UB2 = svd_b.matrixU().rightCols(k - L);
  }
  r.z_form = true;
  r.P = P;
  const Eigen::Index s = p.G_eq.rows(), q = in.rows.rows();
  Eigen::MatrixXd R(L + (k - L) + s + q, m);
  Eigen::VectorXd lower(R.rows()), upper(R.rows());
  R.topRows(L) = r.Yz;
  lower.head(L) = p.y_min - r.y0;
  upper.head(L) = p.y_max - r.y0;
  if (k > L) {
    R.middleRows(L, k - L) = UB2.transpose() * p.A;
    lower.segment(L, k - L) = upper.segment(L, k - L) = UB2.transpose() * b;
  }
  if (s > 0) {
    R.middleRows(k, s) = p.G_eq * r.Yz;
    lower.segment(k, s) = upper.segment(k, s) = p.h_eq - p.G_eq * r.y0;
  }
  if (q > 0) {
    R.bottomRows(q) = in.rows * r.Yz;
    lower.tail(q) = in.lower - in.rows * r.y0;
    upper.tail(q) = in.upper - in.rows * r.y0;
  }
  build_dual(R, lower, upper, r);
  r.y_min = p.y_min;
  r.y_max = p.y_max;
  return true;
}

// The y-form: z = V1 Σ⁻¹ U1ᵀ (B y + b); the LP rows U2ᵀ B y = −U2ᵀ b, G_eq y = h_eq, then the
// ranged G_in rows. @throws EmptySet when a vanishing equality row has a nonzero right side.
void reduce_to_y_form(const IchmProblem& p, const Eigen::MatrixXd& P, const Eigen::VectorXd& b,
                      const RangeOfA& range, const RangedRows& in, Reduction& r) {
  const Eigen::Index L = p.B.cols();
  const Eigen::MatrixXd& U2 = range.U2;
  const Eigen::MatrixXd Z =
      range.V1 * range.sigma.head(range.rank).cwiseInverse().asDiagonal() * range.U1.transpose();
  r.C = P * Z * p.B;
  r.c0 = P * Z * b;
  r.ZB = Z * p.B;
  r.Zb = Z * b;
  Eigen::MatrixXd eq(U2.cols() + p.G_eq.rows(), L);
  Eigen::VectorXd eq_rhs(eq.rows());
  if (U2.cols() > 0) {
    eq.topRows(U2.cols()) = U2.transpose() * p.B;
    eq_rhs.head(U2.cols()) = -U2.transpose() * b;
  }
  if (p.G_eq.rows() > 0) {
    eq.bottomRows(p.G_eq.rows()) = p.G_eq;
    eq_rhs.tail(p.G_eq.rows()) = p.h_eq;
  }
  // Rows that vanish (B has no component outside A's range there) must have a zero right side.
  std::vector<Eigen::Index> live;
  const double eq_scale = eq.size() > 0 ? std::max(1.0, eq.cwiseAbs().maxCoeff()) : 1.0;
  for (Eigen::Index i = 0; i < eq.rows(); ++i) {
    const double row_norm = eq.row(i).cwiseAbs().maxCoeff();
    if (row_norm > 1e-12 * eq_scale) {
      live.push_back(i);
      continue;
    }
    const double activity_scale =
        row_norm * std::max(p.y_min.cwiseAbs().maxCoeff(), p.y_max.cwiseAbs().maxCoeff());
    if (std::abs(eq_rhs(i)) > 1e-9 * std::max({1.0, std::abs(eq_rhs(i)), activity_scale})) {
      std::ostringstream s;
      s << "ichm: the constraint set is empty: "
        << (i < U2.cols() ? "b has a component outside the range of [A B]"
                          : "a zero row of G_eq has a nonzero h_eq");
      throw EmptySet(s.str());
    }
  }
  const Eigen::Index n_eq = static_cast<Eigen::Index>(live.size());
  r.rows.resize(n_eq + in.rows.rows(), L);
  r.row_lower.resize(r.rows.rows());
  r.row_upper.resize(r.rows.rows());
  for (Eigen::Index i = 0; i < n_eq; ++i) {
    r.rows.row(i) = eq.row(live[static_cast<std::size_t>(i)]);
    r.row_lower(i) = r.row_upper(i) = eq_rhs(live[static_cast<std::size_t>(i)]);
  }
  if (in.rows.rows() > 0) {
    r.rows.bottomRows(in.rows.rows()) = in.rows;
    r.row_lower.tail(in.rows.rows()) = in.lower;
    r.row_upper.tail(in.rows.rows()) = in.upper;
  }
  r.y_min = p.y_min;
  r.y_max = p.y_max;
}

}  // namespace

// The z-form when its basis (m rows) is smaller than the y-form's (the equality and ranged rows
// on y) and y is determined by z; the y-form otherwise.
Reduction reduce(const IchmProblem& p) {
  const Eigen::Index k = p.A.rows(), m = p.A.cols();
  const Eigen::MatrixXd P = p.P.size() > 0 ? p.P : Eigen::MatrixXd::Identity(m, m);
  const Eigen::VectorXd b = p.b.size() > 0 ? p.b : Eigen::VectorXd::Zero(k);
  Reduction r;
  r.dim = P.rows();
  RangedRows in;
  merge_inequalities(p.G_in, p.h_in, in.rows, in.lower, in.upper);
  drop_sides_implied_by_the_box(p.y_min, p.y_max, in.rows, in.lower, in.upper);
  // The z-form needs A's rank only, the y-form also the complement of its range. B of full column
  // rank (the z-form's other condition) needs no more columns than rows: otherwise (the force
  // polytope's N, more muscles than joints) the y-form follows, and A's SVD is the full one at once.
  const bool z_form_possible = p.B.cols() <= k;
  RangeOfA range = range_of(p.A, P, !z_form_possible);
  if (z_form_possible) {
    const Eigen::Index y_form_rows = (k - range.rank) + p.G_eq.rows() + in.rows.rows();
    if (range.rank == m && m < y_form_rows && reduce_to_z_form(p, P, b, in, r)) return r;
    if (k > range.rank) range = range_of(p.A, P, true);
  }
  reduce_to_y_form(p, P, b, range, in, r);
  return r;
}

}  // namespace capkit::detail::ichm_steps
