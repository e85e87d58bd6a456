// A basis kept from an earlier, nearby ICHM solve, evaluated on this problem without a simplex
// (ichm_steps.hpp, the warm start of ichm.hpp): its basic solution — a point of X when feasible —
// and the weak-duality bound on h_X(u) it gives.
//
// y-form, the LP max cᵀy over {y | lᵣ ≤ R y ≤ uᵣ, y_min ≤ y ≤ y_max} (c = Cᵀu, x = C y + c₀): a
// basis fixes every nonbasic y at its bound and every nonbasic row at its bound; the basic ys solve
// R[fixed rows, basic columns] y_B = bound − R[fixed rows, nonbasic] y_N. Its multipliers π on the
// fixed rows solve R[fixed, basic]ᵀ π = c_B (0 on the basic rows); with d = c − Rᵀπ,
//   h_X(u) ≤ uᵀc₀ + Σᵢ max(πᵢlᵣᵢ, πᵢuᵣᵢ) + Σⱼ max(dⱼ y_minⱼ, dⱼ y_maxⱼ)
// for every π (the Lagrangian relaxation of the rows), with equality at an optimal basis.
// z-form, the LP min costᵀλ over {λ | D λ = w, λ_lower ≤ λ} (w = Pᵀu, X = {P z | Dⱼᵀz ≤ costⱼ, =
// for a free λⱼ}): the basic λ solve D[fixed rows, basic] λ_B = w_fixed (nonbasic λ are 0); when
// λ is feasible, costᵀλ ≥ h_X(u) (weak duality). Its dual solution z (Dⱼᵀz = costⱼ for basic λⱼ,
// zᵢ = 0 for a basic row) is a point of X when it satisfies every row.
#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/ichm_steps.hpp"

namespace capkit::detail::ichm_steps {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Feasibility slack of a basic solution, relative to the size of the bound it is checked against
// (the problem is at unit scale, ichm.cpp): that of the LP solver's own optima.
constexpr double kFeasibility = 1e-9;

inline double slack(double bound) { return kFeasibility * (1.0 + std::abs(bound)); }

// Solves A X = B by Gaussian elimination with partial pivoting, A the k × k row-major array `a`
// (overwritten by its elimination), B the k × q right-hand sides at b[r·row_stride + t·col_stride]
// (overwritten with X): false when a pivot falls below 1e-12 of the largest entry of A (the basis is
// singular for this problem; B is then unspecified) or a solution is not finite. Plain arrays: k is
// the LP's row count (a few), where Eigen's dynamic-size expressions cost more than the arithmetic.
// `Rhs` reads and writes B: one vector (the common case, contiguous) or strided columns.
template <typename Rhs>
bool eliminate(Eigen::Index k, double* a, Rhs B, Eigen::Index q) {
  if (k == 0) return true;
  double largest = 0;
  for (Eigen::Index i = 0; i < k * k; ++i) largest = std::max(largest, std::abs(a[i]));
  const double tiny = 1e-12 * largest;
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index p = c;
    double best = std::abs(a[c * k + c]);
    for (Eigen::Index r = c + 1; r < k; ++r)
      if (std::abs(a[r * k + c]) > best) {
        best = std::abs(a[r * k + c]);
        p = r;
      }
    if (!(best > tiny)) return false;
    if (p != c) {
      std::swap_ranges(a + p * k, a + p * k + k, a + c * k);
      for (Eigen::Index t = 0; t < q; ++t) std::swap(B(p, t), B(c, t));
    }
    const double* pivot_row = a + c * k;
    for (Eigen::Index r = c + 1; r < k; ++r) {
      double* row = a + r * k;
      const double f = row[c] / pivot_row[c];
      if (f == 0) continue;
      for (Eigen::Index j = c + 1; j < k; ++j) row[j] -= f * pivot_row[j];
      for (Eigen::Index t = 0; t < q; ++t) B(r, t) -= f * B(c, t);
    }
  }
  bool finite = true;
  for (Eigen::Index t = 0; t < q; ++t)
    for (Eigen::Index c = k - 1; c >= 0; --c) {
      double v = B(c, t);
      for (Eigen::Index j = c + 1; j < k; ++j) v -= a[c * k + j] * B(j, t);
      B(c, t) = v / a[c * k + c];
      finite = finite && std::isfinite(B(c, t));
    }
  return finite;
}

bool solve_square(Eigen::Index k, double* a, double* b, Eigen::Index q, Eigen::Index row_stride,
                  Eigen::Index col_stride) {
  return eliminate(k, a, [&](Eigen::Index r, Eigen::Index t) -> double& { return b[r * row_stride + t * col_stride]; }, q);
}

// The same for one right-hand side, the vector b.
bool solve_square(Eigen::Index k, double* a, double* b) {
  return eliminate(k, a, [b](Eigen::Index r, Eigen::Index) -> double& { return b[r]; }, 1);
}

}  // namespace

const VariableStatus* SupportSolver::partition(int basis) {
  const VariableStatus* st = statuses(basis);
  const Eigen::Index n = lp_columns(), m = lp_rows();
  basic_columns_.clear();
  fixed_rows_.clear();
  basic_rows_.clear();
  for (Eigen::Index j = 0; j < n; ++j)
    if (st[j] == VariableStatus::basic) basic_columns_.push_back(j);
  for (Eigen::Index i = 0; i < m; ++i)
    (st[n + i] == VariableStatus::basic ? basic_rows_ : fixed_rows_).push_back(i);
  return st;
}

bool SupportSolver::point_from_basis(int basis, Optimum& o) {
  const VariableStatus* st = partition(basis);
  const Reduction& r = *r_;
  const Eigen::Index n = lp_columns(), m = lp_rows();
  if (r.z_form) {
    // z: Dⱼᵀz = costⱼ for the basic λⱼ, zᵢ = 0 for the basic rows
    if (basic_columns_.size() + basic_rows_.size() != static_cast<std::size_t>(m)) return false;
    square_.assign(static_cast<std::size_t>(m * m), 0.0);
    values_.setZero(m);  // the right-hand side, then z
    double* E = square_.data();
    Eigen::Index row = 0;
    for (Eigen::Index j : basic_columns_) {
      for (Eigen::Index i = 0; i < m; ++i) E[row * m + i] = r.D(i, j);
      values_(row++) = r.dual_cost(j);
    }
    for (Eigen::Index i : basic_rows_) E[row++ * m + i] = 1;
    if (!solve_square(m, E, values_.data())) return false;
    Eigen::VectorXd& Dz = reduced_;  // Dᵀz, one product
    Dz.noalias() = r.D.transpose() * values_;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double excess = Dz(j) - r.dual_cost(j);
      const double allowed = slack(r.dual_cost(j));
      if (excess > allowed || (r.dual_lower(j) == -kInfinity && excess < -allowed)) return false;
    }
    o.z = values_;
    o.y.noalias() = r.Yz * o.z;
    o.y += r.y0;
    o.x.noalias() = r.P * o.z;
    o.has_y = true;
    o.basis = basis;
    return true;
  }
  // y: the nonbasic at their bounds, the basic from the fixed rows: R[fixed, basic] y_B =
  // bound − (R y_N)[fixed]; R y and x = C y + c₀ from the columns of Rᵀ and Cᵀ (one dot each)
  if (basic_columns_.size() != fixed_rows_.size()) return false;
  Eigen::VectorXd& y = o.y;
  y.resize(n);
  for (Eigen::Index j = 0; j < n; ++j)
    y(j) = st[j] == VariableStatus::at_upper ? r.y_max(j) : st[j] == VariableStatus::at_lower ? r.y_min(j) : 0.0;
  const auto Rt = RCt_.rightCols(m);
  Eigen::VectorXd& Ry = row_values_;
  Ry.noalias() = Rt.transpose() * y;  // R y_N (the basic ys are 0 yet)
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  square_.resize(static_cast<std::size_t>(k * k));
  values_.resize(k);  // the right-hand side, then the basic ys
  double* E = square_.data();
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    values_(a) = (st[n + i] == VariableStatus::at_upper ? r.row_upper(i) : r.row_lower(i)) - Ry(i);
    for (Eigen::Index b = 0; b < k; ++b) E[a * k + b] = Rt(basic_columns_[static_cast<std::size_t>(b)], i);
  }
  if (!solve_square(k, E, values_.data())) return false;
  for (Eigen::Index b = 0; b < k; ++b) {
    const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
    const double v = values_(b);
    if (v < r.y_min(j) - slack(r.y_min(j)) || v > r.y_max(j) + slack(r.y_max(j))) return false;
    y(j) = std::clamp(v, r.y_min(j), r.y_max(j));
    for (Eigen::Index i : basic_rows_) Ry(i) += Rt(j, i) * y(j);
  }
  for (Eigen::Index i : basic_rows_) {
    const double v = Ry(i);
    if (v < r.row_lower(i) - slack(r.row_lower(i)) || v > r.row_upper(i) + slack(r.row_upper(i))) return false;
  }
  o.x.noalias() = RCt_.leftCols(r.dim).transpose() * y;
  o.x += r.c0;
  o.has_y = true;
  o.basis = basis;
  return true;
}

double SupportSolver::bound_from_basis(int basis, const OutputVector& u) {
  const Reduction& r = *r_;
  const Eigen::Index n = lp_columns(), dim = u.size();
  const bool adopted = static_cast<std::size_t>(basis) < adopted_flag_.size() && adopted_flag_[static_cast<std::size_t>(basis)] != 0;
  if (!r.z_form && !adopted) {
    // y-form, a basis of this solve's LPs (asked again round after round): the Lagrangian bound
    // of its multipliers π = M u, reduced costs d = D u
    const BoundFactor& f = bound_factor(basis);
    if (f.k < 0) return kInfinity;
    const Eigen::Index k = f.k;
    const double* lower = bound_data_.data() + f.begin;
    const double* upper = lower + k;
    const Eigen::Map<const Eigen::MatrixXd> M(upper + k, k, dim), D(upper + k + k * dim, n, dim);
    double bound = u.dot(r.c0);
    for (Eigen::Index a = 0; a < k; ++a) {
      const double pi = M.row(a).dot(u);
      if (pi != 0) bound += pi > 0 ? pi * upper[a] : pi * lower[a];
    }
    reduced_.noalias() = D * u;
    return box_term_added(bound);
  }
  partition(basis);
  if (basic_columns_.size() != fixed_rows_.size()) return kInfinity;
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  square_.resize(static_cast<std::size_t>(k * k));
  values_.resize(k);
  double* E = square_.data();
  if (r.z_form) {
    // λ_B from the fixed rows of D λ = w; feasible λ gives costᵀλ ≥ h_X(u)
    const OutputVector w = r.P.transpose() * u;
    for (Eigen::Index a = 0; a < k; ++a) {
      const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
      values_(a) = w(i);  // the right-hand side, then λ_B
      for (Eigen::Index b = 0; b < k; ++b) E[a * k + b] = r.D(i, basic_columns_[static_cast<std::size_t>(b)]);
    }
    if (!solve_square(k, E, values_.data())) return kInfinity;
    double bound = 0;
    for (Eigen::Index b = 0; b < k; ++b) {
      const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
      if (r.dual_lower(j) == 0 && values_(b) < 0) {
        if (values_(b) < -slack(0)) return kInfinity;
        continue;  // 0 within the slack
      }
      bound += r.dual_cost(j) * values_(b);
    }
    for (Eigen::Index i : basic_rows_) {  // a basic row must hold at w too
      double v = 0;
      for (Eigen::Index b = 0; b < k; ++b) v += r.D(i, basic_columns_[static_cast<std::size_t>(b)]) * values_(b);
      if (std::abs(v - w(i)) > slack(w(i))) return kInfinity;
    }
    return bound;
  }
  // y-form, a warm start's basis (asked once or twice a solve, where a factor would cost more):
  // π from R[fixed, basic]ᵀ π = c_B, c = Cᵀu, then the Lagrangian bound (valid for any π) with
  // d = c − Rᵀπ = [Cᵀ Rᵀ] [u; −π] (π 0 on the basic rows), one product
  const Eigen::Index m = lp_rows();
  const auto Ct = RCt_.leftCols(dim);
  const auto Rt = RCt_.rightCols(m);
  for (Eigen::Index b = 0; b < k; ++b) {  // Eᵀ: row b is basic column j_b of R at the fixed rows
    const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
    values_(b) = Ct.row(j).dot(u);  // c_B, then π
    for (Eigen::Index a = 0; a < k; ++a) E[b * k + a] = Rt(j, fixed_rows_[static_cast<std::size_t>(a)]);
  }
  if (!solve_square(k, E, values_.data())) values_.setZero(k);
  Eigen::VectorXd& mix = row_values_;  // [u; −π]
  mix.setZero(dim + m);
  mix.head(dim) = u;
  double bound = u.dot(r.c0);
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    const double pi = values_(a);
    if (pi == 0) continue;
    mix(dim + i) = -pi;
    bound += pi > 0 ? pi * r.row_upper(i) : pi * r.row_lower(i);
  }
  reduced_.noalias() = RCt_ * mix;
  return box_term_added(bound);
}

// bound + Σⱼ max(dⱼ y_minⱼ, dⱼ y_maxⱼ) for the reduced costs d in reduced_ (y_min ≤ y_max: the
// larger product is dⱼ y_maxⱼ when dⱼ ≥ 0, else dⱼ y_minⱼ), or +∞ when not finite.
double SupportSolver::box_term_added(double bound) const {
  const Reduction& r = *r_;
  bound += reduced_.cwiseProduct(r.y_max).cwiseMax(reduced_.cwiseProduct(r.y_min)).sum();
  return std::isfinite(bound) ? bound : kInfinity;
}

// y-form, for every u: π solves R[fixed, basic]ᵀ π = c_B = C[:, basic]ᵀ u, so π = M u with
// M = R[fixed, basic]⁻ᵀ C[:, basic]ᵀ (M = 0 when that matrix is singular: the bound holds for any
// π), and d = c − R[fixed, :]ᵀ π = D u with D = Cᵀ − R[fixed, :]ᵀ M.
const SupportSolver::BoundFactor& SupportSolver::bound_factor(int basis) {
  const auto b = static_cast<std::size_t>(basis);
  if (b >= bound_factor_of_.size()) bound_factor_of_.resize(std::max<std::size_t>(2 * b + 16, 64), -1);
  if (bound_factor_of_[b] >= 0) return bound_factors_[static_cast<std::size_t>(bound_factor_of_[b])];
  bound_factor_of_[b] = static_cast<int>(bound_factors_.size());
  BoundFactor& f = bound_factors_.emplace_back();
  partition(basis);
  if (basic_columns_.size() != fixed_rows_.size()) return f;  // k = −1: no bound
  const Reduction& r = *r_;
  const Eigen::Index n = lp_columns(), m = lp_rows(), dim = r.dim;
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  f.k = k;
  f.begin = bound_data_.size();
  bound_data_.resize(f.begin + static_cast<std::size_t>(2 * k + (k + n) * dim));
  double* lower = bound_data_.data() + f.begin;
  double* upper = lower + k;
  Eigen::Map<Eigen::MatrixXd> M(upper + k, k, dim), D(upper + k + k * dim, n, dim);
  const auto Ct = RCt_.leftCols(dim);
  const auto Rt = RCt_.rightCols(m);
  // M from R[fixed, basic]ᵀ M = C[:, basic]ᵀ, the dim right-hand sides at once
  square_.resize(static_cast<std::size_t>(k * k));
  double* E = square_.data();
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    lower[a] = r.row_lower(i);
    upper[a] = r.row_upper(i);
  }
  for (Eigen::Index c = 0; c < k; ++c) {
    const Eigen::Index j = basic_columns_[static_cast<std::size_t>(c)];
    for (Eigen::Index a = 0; a < k; ++a) E[c * k + a] = Rt(j, fixed_rows_[static_cast<std::size_t>(a)]);
    M.row(c) = Ct.row(j);
  }
  if (!solve_square(k, E, M.data(), dim, 1, k)) M.setZero();
  D = Ct;
  for (Eigen::Index a = 0; a < k; ++a) D.noalias() -= Rt.col(fixed_rows_[static_cast<std::size_t>(a)]) * M.row(a);
  return f;
}

}  // namespace capkit::detail::ichm_steps
