#include "capkit/capacity/algorithms/ichm.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "geometry/polytope_internal.hpp"
#include "geometry/qhull.hpp"
#include "numerics/rank.hpp"

namespace capkit {
namespace {

constexpr const char* kWhere = "ichm";
using LpEngine = BoundedSimplex;  // dense, warm-started: the LPs here are small and many

// ------------------------------------------------------------------------------------------------
// Input checks and the reduction x = C y + c0 subject to the LP rows on y.
// ------------------------------------------------------------------------------------------------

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

// The support LPs h_X(u) = max uᵀx in one of two forms (see the file comment of ichm.hpp):
//  y-form: x = C y + c0, z = ZB y + Zb over {y | row_lower ≤ rows y ≤ row_upper, y in box},
//          z eliminated through the SVD of A;
//  z-form: (A and B of full column rank) y = Yz z + y0 is determined by z, x = P z over
//          {z | R_lower ≤ R z ≤ R_upper}, z free; each LP is solved as its dual
//          min costᵀλ s.t. D λ = Pᵀu, λ ≥ 0 (free where the row is an equality), D = [±Rᵢᵀ].
struct Reduction {
  bool z_form = false;
  Eigen::Index dim = 0;
  // y-form
  Eigen::MatrixXd C, ZB;
  Eigen::VectorXd c0, Zb;
  Eigen::MatrixXd rows;
  Eigen::VectorXd row_lower, row_upper, y_min, y_max;
  // z-form
  Eigen::MatrixXd P, Yz, D;
  Eigen::VectorXd y0, dual_cost, dual_lower, dual_upper;
};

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
// and U2 (k × (k − rank)) of the range's complement, the singular values.
// @throws UnboundedSet when P maps A's null space to nonzero x (x is then not determined by y).
struct RangeOfA {
  Eigen::Index rank = 0;
  Eigen::MatrixXd V1, U1, U2;
  Eigen::VectorXd sigma;
};

RangeOfA range_of(const Eigen::MatrixXd& A, const Eigen::MatrixXd& P) {
  const Eigen::Index k = A.rows(), m = A.cols();
  RangeOfA range{0, Eigen::MatrixXd(m, 0), Eigen::MatrixXd(k, 0), Eigen::MatrixXd::Identity(k, k),
                 Eigen::VectorXd()};
  if (k == 0) {
    if (P.norm() > 0)
      throw UnboundedSet("ichm: the set is unbounded: A has no rows, so z (and x = P z) is free");
    return range;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  range.sigma = svd.singularValues();
  range.rank = detail::numerical_rank(range.sigma);
  const Eigen::Index rank = range.rank;
  range.V1 = svd.matrixV().leftCols(rank);
  range.U1 = svd.matrixU().leftCols(rank);
  range.U2 = svd.matrixU().rightCols(k - rank);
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
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_b(p.B, Eigen::ComputeFullU | Eigen::ComputeThinV);
  const Eigen::VectorXd sb = svd_b.singularValues();
  if (detail::numerical_rank(sb) != L) return false;
  r.z_form = true;
  r.P = P;
  const Eigen::MatrixXd B_pinv = svd_b.matrixV() * sb.cwiseInverse().asDiagonal() *
                                 svd_b.matrixU().leftCols(L).transpose();
  r.Yz = B_pinv * p.A;
  r.y0 = -B_pinv * b;
  const Eigen::MatrixXd UB2 = svd_b.matrixU().rightCols(k - L);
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

// The z-form when its basis (m rows) is smaller than the y-form's (the equality and ranged rows
// on y) and y is determined by z; the y-form otherwise.
Reduction reduce(const IchmProblem& p) {
  const Eigen::Index k = p.A.rows(), m = p.A.cols();
  const Eigen::MatrixXd P = p.P.size() > 0 ? p.P : Eigen::MatrixXd::Identity(m, m);
  const Eigen::VectorXd b = p.b.size() > 0 ? p.b : Eigen::VectorXd::Zero(k);
  Reduction r;
  r.dim = P.rows();
  const RangeOfA range = range_of(p.A, P);
  RangedRows in;
  merge_inequalities(p.G_in, p.h_in, in.rows, in.lower, in.upper);
  drop_sides_implied_by_the_box(p.y_min, p.y_max, in.rows, in.lower, in.upper);
  const Eigen::Index y_form_rows = (k - range.rank) + p.G_eq.rows() + in.rows.rows();
  if (range.rank == m && m < y_form_rows && reduce_to_z_form(p, P, b, in, r)) return r;
  reduce_to_y_form(p, P, b, range, in, r);
  return r;
}

// ------------------------------------------------------------------------------------------------
// Support values h_X(u) = max uᵀx, one LP each, warm-started from the basis of an earlier optimum.
// ------------------------------------------------------------------------------------------------

// A point or direction of the output space (dimension ≤ 6), kept off the heap.
using OutputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

struct Optimum {
  OutputVector x;
  Eigen::VectorXd y, z;  // y empty over a box (see SupportSolver::y_of); z only in the z-form (z_of)
  double value = 0;  // uᵀx
  int basis = -1;    // index into SupportSolver::bases (-1: no basis, the LP has no rows)
};

// The corner of the box [y_min, y_max] that maximises costᵀy (y_max where the cost is >= 0), as an
// expression (no temporary).
inline auto box_corner(const Eigen::VectorXd& cost, const Eigen::VectorXd& y_min, const Eigen::VectorXd& y_max) {
  return (cost.array() >= 0).select(y_max, y_min);
}

class SupportSolver {
 public:
  explicit SupportSolver(const Reduction& r) : r_(r) {
    bases_.reserve(4096);
    if (r.z_form) {
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.D.rows());
      solver_ = std::make_unique<LpEngine>(LinearProgram(r.D, zero, zero, r.dual_lower, r.dual_upper));
      lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(r.D.rows());
    } else if (r.rows.rows() > 0) {
      solver_ = std::make_unique<LpEngine>(LinearProgram(r.rows, r.row_lower, r.row_upper, r.y_min,
                                                         r.y_max));
    }
  }

  // The LP in direction u (dim), warm-started from the basis of optimum `warm` when warm >= 0.
  Optimum maximize(const OutputVector& u, int warm) {
    ++lp_count;
    Optimum o = r_.z_form ? maximize_z(u, warm) : maximize_y(u, warm);
    o.value = u.dot(o.x);
    return o;
  }

  // z at an optimum, into `z` (in the y-form computed here, for the few optima that become
  // vertices).
  void z_of(const Optimum& o, const Eigen::VectorXd& y, Eigen::Ref<Eigen::VectorXd> z) const {
    if (r_.z_form)
      z = o.z;
    else
      z = r_.ZB * y + r_.Zb;
  }

  // y at the optimum `o` of direction u. Over a box (no LP rows) y is the corner that u's cost
  // picks, a function of u alone: it is recomputed here for the few optima that become vertices
  // rather than stored for every LP.
  [[nodiscard]] Eigen::VectorXd y_of(const Optimum& o, const OutputVector& u) const {
    if (solver_ || r_.z_form) return o.y;
    const Eigen::VectorXd cost = r_.C.transpose().lazyProduct(u);  // as maximize_y computed it
    return box_corner(cost, r_.y_min, r_.y_max);
  }

  int lp_count = 0;
  long simplex_iterations = 0;

 private:
  // The optimal bases, one after another in one array (columns then rows, n + m statuses each),
  // and one LpBasis that a warm start is copied into: no allocation per LP.
  const LpBasis* warm_start(int warm) {
    if (warm < 0) return nullptr;
    const auto n = static_cast<std::size_t>(solver_->program().num_variables());
    const auto m = static_cast<std::size_t>(solver_->program().num_rows());
    const auto first = bases_.begin() + static_cast<std::ptrdiff_t>(warm) * static_cast<std::ptrdiff_t>(n + m);
    warm_.columns.assign(first, first + static_cast<std::ptrdiff_t>(n));
    warm_.rows.assign(first + static_cast<std::ptrdiff_t>(n), first + static_cast<std::ptrdiff_t>(n + m));
    return &warm_;
  }
  int keep(const LpBasis& basis) {
    bases_.insert(bases_.end(), basis.columns.begin(), basis.columns.end());
    bases_.insert(bases_.end(), basis.rows.begin(), basis.rows.end());
    return stored_++;
  }

  Optimum maximize_y(const OutputVector& u, int warm) {
    Optimum o;
    cost_.noalias() = r_.C.transpose().lazyProduct(u);  // dim ≤ 6 rows: no blocked kernel
    if (!solver_) {  // a box: the optimum is a corner, no simplex needed (y: see y_of)
      o.x.noalias() = r_.C.lazyProduct(box_corner(cost_, r_.y_min, r_.y_max));
      o.x += r_.c0;
      return o;
    }
    solver_->maximize(cost_, warm_start(warm), result_);
    simplex_iterations += result_.iterations;
    if (result_.status == LpStatus::infeasible)
      throw EmptySet("ichm: the constraint set is empty (the LP over y is infeasible: " +
                     result_.message + ")");
    if (!result_.optimal())
      throw SolverError("ichm: an LP failed with status " + to_string(result_.status) + ": " +
                        result_.message);
    o.y = result_.x;
    o.basis = keep(result_.basis);
    o.x.noalias() = r_.C.lazyProduct(o.y);
    o.x += r_.c0;
    return o;
  }

  // The dual min costᵀλ, D λ = w = Pᵀu; z is its row multiplier, from the optimal basis: every
  // basic λⱼ makes its row active (Dⱼᵀ z = costⱼ), every basic row slack has zero multiplier.
  Optimum maximize_z(const OutputVector& u, int warm) {
    cost_.noalias() = r_.P.transpose().lazyProduct(u);  // the right-hand side w
    solver_->minimize(r_.dual_cost, cost_, cost_, warm_start(warm), result_);
    simplex_iterations += result_.iterations;
    if (result_.status == LpStatus::unbounded)
      throw EmptySet("ichm: the constraint set is empty (the LP over z is infeasible: its dual is "
                     "unbounded)");
    if (!result_.optimal())
      throw SolverError("ichm: an LP (the dual of the LP over z) failed with status " +
                        to_string(result_.status) + ": " + result_.message);
    const Eigen::Index m = r_.D.rows();
    Eigen::MatrixXd& E = system_;
    E.setZero(m, m);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
    Eigen::Index row = 0;
    const LpBasis& basis = result_.basis;
    for (std::size_t j = 0; j < basis.columns.size(); ++j)
      if (basis.columns[j] == VariableStatus::basic) {
        E.row(row) = r_.D.col(static_cast<Eigen::Index>(j)).transpose();
        e(row++) = r_.dual_cost(static_cast<Eigen::Index>(j));
      }
    for (std::size_t i = 0; i < basis.rows.size(); ++i)
      if (basis.rows[i] == VariableStatus::basic) E(row++, static_cast<Eigen::Index>(i)) = 1;
    lu_.compute(E);
    Optimum o;
    o.z = lu_.solve(e);
    o.y = r_.Yz * o.z + r_.y0;
    o.x = r_.P * o.z;
    o.basis = keep(basis);
    return o;
  }

  const Reduction& r_;
  std::unique_ptr<LpEngine> solver_;
  LpResult result_;                    // reused by every solve
  Eigen::VectorXd cost_;               // the LP's objective (y-form) or right-hand side (z-form)
  std::vector<VariableStatus> bases_;  // see warm_start()
  int stored_ = 0;
  LpBasis warm_;
  Eigen::MatrixXd system_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// ------------------------------------------------------------------------------------------------
// The inner hull, kept alive across rounds: new vertices are added to it one by one, so it is
// never rebuilt.
// ------------------------------------------------------------------------------------------------

// The (≤ 6-D) hull coordinates: the hull is read every round.
using HullVector = OutputVector;

struct FacetPlane {
  unsigned id = 0;        // Qhull's facet id (never reused)
  HullVector normal;      // unit, outward
  double offset = 0;      // normalᵀξ <= offset
  int first_vertex = -1;  // a point index of one of its vertices (it gives the warm start)
};

struct HullFacet {
  FacetPlane plane;
  std::vector<int> ring;  // 3-D: the point indices of its vertices in order around it
};

class IncrementalHull {
 public:
  // The hull of the columns of `points` (k × n, k >= 2); `ids` gives each column's point index.
  // Facets whose centrums are within `merge_distance` of a neighbour's hyperplane are merged
  // (Qhull's 'C-n'), so coplanar facets of the exact set come out as one. Qhull works on the
  // points divided by `scale` (the extent of the set), so that its decisions do not depend on
  // the units; offsets are returned in the units of the points.
  IncrementalHull(const Eigen::MatrixXd& points, const std::vector<int>& ids, double merge_distance,
                  double scale)
      : k_(static_cast<int>(points.rows())), scale_(scale),
        qhull_(kWhere, points / scale, merge_option(merge_distance / scale)), ids_(ids) {}

  // Adds point ξ with index `id`; false if it lies inside the current hull.
  bool add(const HullVector& xi, int id) {
    HullVector scaled = xi / scale_;
    ids_.push_back(id);
    return qhull_.add(scaled.data());
  }

  // The current facets' planes, into `out` (its storage reused round after round).
  void planes(std::vector<FacetPlane>& out) {
    qhull_.facets(facets_);
    out.clear();
    for (const detail::Qhull::Facet& f : facets_) out.push_back(plane_of(f));
  }

  // The current facets' neighbours (see detail::Qhull::facet_neighbours), facets in the order of
  // planes().
  void neighbours(std::vector<int>& first, std::vector<int>& adjacent) const {
    qhull_.facet_neighbours(first, adjacent);
  }

  // The current facets with (3-D) their ordered rings of vertices.
  [[nodiscard]] std::vector<HullFacet> facets() {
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

  [[nodiscard]] std::vector<int> vertices() const {
    std::vector<int> out = qhull_.vertices();
    for (int& v : out) v = ids_[static_cast<std::size_t>(v)];
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  static std::string merge_option(double merge_distance) {
    char option[64];
    std::snprintf(option, sizeof option, "C-%.17g", merge_distance);
    return option;
  }
  FacetPlane plane_of(const detail::Qhull::Facet& facet) const {
    FacetPlane p;
    p.id = facet.id;
    p.normal = Eigen::Map<const Eigen::VectorXd>(facet.normal, k_);
    p.offset = -facet.offset * scale_;
    p.first_vertex = ids_[static_cast<std::size_t>(facet.first_vertex)];
    return p;
  }

  int k_;
  double scale_;
  detail::Qhull qhull_;
  std::vector<int> ids_;  // the point index of each of Qhull's point numbers
  std::vector<detail::Qhull::Facet> facets_;
};

// Every LP optimum found (the candidate vertices) and every direction solved, with its support
// value (the outer half-spaces).
struct Supports {
  explicit Supports(SupportSolver& solver) : lp(solver) {
    points.reserve(256);
    directions.reserve(256);
    values.reserve(256);
  }
  // The optimum in direction u (valid until the next solve).
  const Optimum& solve(const OutputVector& u, int warm) {
    points.push_back(lp.maximize(u, warm));
    directions.push_back(u);
    values.push_back(points.back().value);
    return points.back();
  }
  [[nodiscard]] int last_basis() const { return points.back().basis; }

  SupportSolver& lp;
  std::vector<Optimum> points;
  std::vector<OutputVector> directions;
  std::vector<double> values;
};

// Orthonormal basis of the columns of `vectors` (dim × n) whose singular values exceed `eps`.
// An absolute floor, not the relative rank rule: the question is whether the optima found span a
// direction wider than the tolerance on x (eps = relative tolerance × the bounding box's diagonal),
// a width in the units of x, whatever the largest spread is.
Eigen::MatrixXd span_basis(const Eigen::MatrixXd& vectors, double eps) {
  if (vectors.cols() == 0) return Eigen::MatrixXd(vectors.rows(), 0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(vectors, Eigen::ComputeThinU);
  return svd.matrixU().leftCols(detail::rank_above(svd.singularValues(), eps));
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

// The affine hull of X, x = origin + Q ξ (Q dim × kdim, orthonormal columns); eps = the relative
// tolerance times the diagonal of X's bounding box: below it a width is zero.
struct Frame {
  Eigen::MatrixXd Q;
  Eigen::VectorXd origin;
  double diagonal = 0;
  double eps = 0;
};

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

// The inner polytope: its vertices (indices into Supports::points, ascending) and, in an affine
// hull of dimension >= 2, its facets; the largest facet gap (measured, or bounded through the
// outer polytope where the LP budget ran out) and whether it ran out.
struct Inner {
  std::vector<int> vertices;
  std::vector<HullFacet> facets;
  double reached = 0;
  bool budget_hit = false;
};

struct MeasuredFacet {
  HullVector normal;
  double offset = 0;
  double gap = 0;  // h_X(normal) − offset
  bool measured = false;
};

// 2. Refinement in the coordinates ξ = Qᵀ(x − origin) of the affine hull (dimension >= 2): each
//    round measures the gap h_X(n) − d of every facet of the hull and adds the LP optima whose gap
//    exceeds the tolerance, until no facet has one.
class Refinement {
 public:
  Refinement(Supports& s, const Frame& frame, double tol, int max_lps)
      : s_(s), frame_(frame), tol_(tol), max_lps_(max_lps) {}

  // One round over the facets of `hull`; false when no new vertex was found (gaps() and unknown()
  // then describe the hull's facets, in the order of its facets()).
  bool round(IncrementalHull& hull) {
    hull.planes(facets_);
    hull.neighbours(first_neighbour_, neighbours_);
    gaps_.assign(facets_.size(), 0.0);
    unknown_.assign(facets_.size(), false);
    doomed_.assign(facets_.size(), false);
    visited_.assign(facets_.size(), 0);
    fresh_.clear();
    fresh_xi_.clear();
    for (std::size_t f = 0; f < facets_.size(); ++f) measure(f);
    if (fresh_.empty()) return false;
    // a point found twice, or swallowed, is skipped
    for (std::size_t i = 0; i < fresh_.size(); ++i) hull.add(fresh_xi_[i], fresh_[i]);
    return true;
  }
  [[nodiscard]] const std::vector<double>& gaps() const { return gaps_; }
  [[nodiscard]] const std::vector<bool>& unknown() const { return unknown_; }
  [[nodiscard]] bool budget_hit() const { return budget_hit_; }

 private:
  // The gap of facet f: remembered when its plane is unchanged, unknown once the budget ran out,
  // else by LP (warm-started from the basis of one of its vertices).
  void measure(std::size_t f) {
    const FacetPlane& facet = facets_[f];
    if (facet.id >= gap_of_.size()) gap_of_.resize(2 * facet.id + 64);
    const MeasuredFacet& cached = gap_of_[facet.id];  // the same facet, if its plane is unchanged
    if (cached.measured && cached.offset == facet.offset && cached.normal == facet.normal) {
      gaps_[f] = cached.gap;
      return;
    }
    if (s_.lp.lp_count >= max_lps_) {
      budget_hit_ = true;
      unknown_[f] = true;
      return;
    }
    if (doomed_[f]) return;
    const OutputVector u = frame_.Q * facet.normal;
    const int warm = s_.points[static_cast<std::size_t>(facet.first_vertex)].basis;
    const Optimum& o = s_.solve(u, warm);
    const double gap = o.value - u.dot(frame_.origin) - facet.offset;
    gaps_[f] = gap;
    gap_of_[facet.id] = MeasuredFacet{facet.normal, facet.offset, gap, true};
    if (gap > tol_) {
      fresh_.push_back(static_cast<int>(s_.points.size()) - 1);
      fresh_xi_.push_back(frame_.Q.transpose() * (o.x - frame_.origin));
      doom_facets_seen_from(f, fresh_xi_.back());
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
      visited_[g] = walk_;
      const double above = facets_[g].normal.dot(xi) - facets_[g].offset;
      if (above > frame_.eps) doomed_[g] = true;
      if (start || above > 0) walk_stack_.push_back(static_cast<int>(g));
    };
    walk_stack_.clear();
    visit(f, true);
    while (!walk_stack_.empty()) {
      const auto g = static_cast<std::size_t>(walk_stack_.back());
      walk_stack_.pop_back();
      for (int k = first_neighbour_[g]; k < first_neighbour_[g + 1]; ++k) {
        const auto h = static_cast<std::size_t>(neighbours_[static_cast<std::size_t>(k)]);
        if (visited_[h] != walk_) visit(h, false);
      }
    }
  }

  Supports& s_;
  const Frame& frame_;
  double tol_;
  int max_lps_;
  bool budget_hit_ = false;
  std::vector<MeasuredFacet> gap_of_;  // measured facet gaps by Qhull facet id (ids are small)
  std::vector<FacetPlane> facets_;
  std::vector<double> gaps_;
  std::vector<bool> unknown_;
  std::vector<int> fresh_;            // this round's new vertices (indices into points)
  std::vector<HullVector> fresh_xi_;  // and their hull coordinates
  std::vector<bool> doomed_;          // by facet: seen from one of fresh_
  std::vector<int> first_neighbour_, neighbours_;  // the facets' neighbours (IncrementalHull::neighbours)
  std::vector<int> visited_, walk_stack_;          // doom_facets_seen_from()' workspace
  int walk_ = 0;
};

// An upper bound on the gaps of the facets left unmeasured (`unknown`): the support of the outer
// polytope (the half-spaces found, in the affine hull) along each one's normal, minus its offset.
double bound_unmeasured(const Supports& s, const Frame& frame, const std::vector<HullFacet>& facets,
                        const std::vector<bool>& unknown) {
  const Eigen::Index kdim = frame.Q.cols();
  Eigen::MatrixXd Hr(static_cast<Eigen::Index>(s.directions.size()), kdim);
  Eigen::VectorXd dr(Hr.rows());
  for (std::size_t i = 0; i < s.directions.size(); ++i) {
    const Eigen::VectorXd nr = frame.Q.transpose() * s.directions[i];
    const double norm = nr.norm();
    const auto row = static_cast<Eigen::Index>(i);
    if (norm <= 1e-12) {  // a direction across the affine hull: no constraint inside it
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
    const FacetPlane& plane = facets[f].plane;
    reached = std::max(reached, support(outer_reduced, plane.normal) - plane.offset);
  }
  return reached;
}

// The refinement from the optima found so far (a segment's two ends are exact; a point is itself).
Inner refine(Supports& s, const Frame& frame, double tol, int max_lps, IchmReport& report) {
  const Eigen::Index kdim = frame.Q.cols();
  Inner inner;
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
  IncrementalHull hull(Xi, ids, frame.eps, frame.diagonal > 0 ? frame.diagonal : 1.0);
  ++report.hull_computations;
  Refinement refinement(s, frame, tol, max_lps);
  do ++report.rounds;
  while (refinement.round(hull));
  inner.vertices = hull.vertices();
  inner.facets = hull.facets();
  inner.budget_hit = refinement.budget_hit();
  for (double g : refinement.gaps()) inner.reached = std::max(inner.reached, g);
  const std::vector<bool>& unknown = refinement.unknown();
  if (std::find(unknown.begin(), unknown.end(), true) != unknown.end())
    inner.reached = std::max(inner.reached, bound_unmeasured(s, frame, inner.facets, unknown));
  return inner;
}

// A full-dimensional inner polytope (dim >= 2) with vertices V (the optima `vertices`) and the
// facets of the hull, each 3-D facet a fan over its ordered ring, turned outward.
Polytope with_hull_facets(const Eigen::MatrixXd& V, const std::vector<int>& vertices,
                          std::size_t point_count, const Frame& frame,
                          const std::vector<HullFacet>& facets) {
  const Eigen::Index dim = V.rows();
  std::vector<int> index_of(point_count, -1);
  for (std::size_t j = 0; j < vertices.size(); ++j)
    index_of[static_cast<std::size_t>(vertices[j])] = static_cast<int>(j);
  Eigen::MatrixXd H(static_cast<Eigen::Index>(facets.size()), dim);
  Eigen::VectorXd d(H.rows());
  std::vector<Eigen::Vector3i> triangles;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto row = static_cast<Eigen::Index>(f);
    const HullFacet& facet = facets[f];
    const OutputVector u = frame.Q * facet.plane.normal;
    H.row(row) = u.transpose() / u.norm();
    d(row) = (facet.plane.offset + u.dot(frame.origin)) / u.norm();
    for (std::size_t i = 1; i + 1 < facet.ring.size(); ++i) {
      Eigen::Vector3i t(index_of[static_cast<std::size_t>(facet.ring[0])],
                        index_of[static_cast<std::size_t>(facet.ring[i])],
                        index_of[static_cast<std::size_t>(facet.ring[i + 1])]);
      const Eigen::Vector3d a = V.col(t(0)), b = V.col(t(1)), c = V.col(t(2));
      const Eigen::Vector3d n = H.row(row).transpose();
      if ((b - a).cross(c - a).dot(n) < 0) std::swap(t(1), t(2));
      triangles.push_back(t);
    }
  }
  return detail::full_dimensional_polytope(V, std::move(H), std::move(d),
                                           detail::to_matrix(triangles));
}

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
    const Eigen::VectorXd y = s.lp.y_of(o, s.directions[point]);
    Y.col(j) = y;
    s.lp.z_of(o, y, Z.col(j));
  }
  if (frame.Q.cols() == dim && dim >= 2) {
    result.polytope = with_hull_facets(V, inner.vertices, s.points.size(), frame, inner.facets);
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
  Eigen::MatrixXd Ho(static_cast<Eigen::Index>(s.directions.size()), dim);
  Eigen::VectorXd dout(Ho.rows());
  for (std::size_t i = 0; i < s.directions.size(); ++i) {
    Ho.row(static_cast<Eigen::Index>(i)) = s.directions[i].transpose();
    dout(static_cast<Eigen::Index>(i)) = s.values[i];
  }
  return Polytope::from_halfspaces(Ho, dout, HullOptions{relative_tolerance});
}

}  // namespace

std::string IchmReport::summary() const {
  std::ostringstream s;
  if (converged)
    s << "converged: every facet within " << tolerance_reached << " of the true support (asked "
      << tolerance_requested << ")";
  else
    s << "NOT converged: a facet gap of up to " << tolerance_reached << " remains (asked "
      << tolerance_requested << ", exceeded by " << tolerance_reached - tolerance_requested << ")"
      << (lp_budget_exhausted ? ", the LP budget ran out" : "");
  s << "; " << lp_count
    << (formulation == IchmFormulation::dual_in_z ? " LPs (duals of the LPs in z), " : " LPs (in y), ")
    << simplex_iterations << " simplex iterations, "
    << hull_computations << " hulls";
  return s.str();
}

namespace {

// max |entry| of the problem's right-hand sides (the limits, b, h_in, h_eq): the scale of y and z.
double limit_scale(const IchmProblem& p) {
  double largest = std::max(p.y_min.cwiseAbs().maxCoeff(), p.y_max.cwiseAbs().maxCoeff());
  for (const Eigen::VectorXd* v : {&p.b, &p.h_in, &p.h_eq})
    if (v->size() > 0) largest = std::max(largest, v->cwiseAbs().maxCoeff());
  return largest;
}

}  // namespace

IchmResult ichm(const IchmProblem& problem, const IchmOptions& options) {
  validate(problem, kWhere);
  check_options(options);
  // The set is linear in (limits, b, h_in, h_eq) together: far from 1, solved at unit scale (an
  // exact power of two) and scaled back, tolerances with it.
  if (const double scale = detail::unit_power_of_two(limit_scale(problem)); scale != 1) {
    IchmProblem unit = problem;
    for (Eigen::VectorXd* v : {&unit.y_min, &unit.y_max, &unit.b, &unit.h_in, &unit.h_eq}) *v /= scale;
    IchmOptions unit_options = options;
    unit_options.tolerance /= scale;
    IchmResult r = ichm(unit, unit_options);
    r.polytope = detail::scaled(r.polytope, scale);
    if (r.outer) r.outer = detail::scaled(*r.outer, scale);
    r.inputs.y *= scale;
    r.inputs.z *= scale;
    r.report.tolerance_requested = options.tolerance;
    r.report.tolerance_reached *= scale;
    return r;
  }
  const Reduction r = reduce(problem);
  SupportSolver lp(r);
  Supports s(lp);
  IchmReport report;
  report.tolerance_requested = options.tolerance;
  const Frame frame = affine_hull_of_x(s, r.dim, options.relative_tolerance);
  const double tol = std::max(options.tolerance, frame.eps);
  report.affine_dimension = static_cast<int>(frame.Q.cols());
  const Inner inner = refine(s, frame, tol, options.max_lps, report);

  IchmResult result;
  set_inner(result, s, frame, inner, problem, options.relative_tolerance);
  if (options.compute_outer) result.outer = outer_polytope(s, r.dim, options.relative_tolerance);
  report.formulation = r.z_form ? IchmFormulation::dual_in_z : IchmFormulation::eliminate_z;
  report.lp_count = lp.lp_count;
  report.simplex_iterations = lp.simplex_iterations;
  report.tolerance_reached = std::max(0.0, inner.reached);
  report.converged = report.tolerance_reached <= tol;
  report.lp_budget_exhausted = inner.budget_hit;
  result.report = report;
  return result;
}

}  // namespace capkit
