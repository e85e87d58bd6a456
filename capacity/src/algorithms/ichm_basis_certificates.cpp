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

// Solves the k × k system E X = rhs (or Eᵀ X = rhs) by Gaussian elimination with partial pivoting
// on a copy in `work`, for the right-hand sides in `out` (k × columns; a vector or a matrix), which
// it overwrites with the solutions: false when a pivot falls below 1e-12 of the largest entry (the
// basis is singular for this problem; `out` is then unspecified) or a solution is not finite. k is
// the LP's row count (a few): no allocation once sized.
template <typename Out>
bool solve_square(const Eigen::MatrixXd& E, Eigen::MatrixXd& work, Out& out, bool transposed) {
  const Eigen::Index k = E.rows();
  if (k == 0) return true;
  if (transposed)
    work = E.transpose();
  else
    work = E;
  const double largest = work.cwiseAbs().maxCoeff();
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index r = c + 1; r < k; ++r)
      if (std::abs(work(r, c)) > std::abs(work(p, c))) p = r;
    if (!(std::abs(work(p, c)) > 1e-12 * largest)) return false;
    if (p != c) {
      work.row(p).swap(work.row(c));
      out.row(p).swap(out.row(c));
    }
    for (Eigen::Index r = c + 1; r < k; ++r) {
      const double f = work(r, c) / work(c, c);
      if (f == 0) continue;
      for (Eigen::Index j = c + 1; j < k; ++j) work(r, j) -= f * work(c, j);
      out.row(r) -= f * out.row(c);
    }
  }
  for (Eigen::Index t = 0; t < out.cols(); ++t)
    for (Eigen::Index c = k - 1; c >= 0; --c) {
      double v = out(c, t);
      for (Eigen::Index j = c + 1; j < k; ++j) v -= work(c, j) * out(j, t);
      out(c, t) = v / work(c, c);
    }
  return out.allFinite();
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
  const Eigen::Index n = lp_columns(), m = lp_rows();
  if (r_->z_form) {
    // z: Dⱼᵀz = costⱼ for the basic λⱼ, zᵢ = 0 for the basic rows
    if (basic_columns_.size() + basic_rows_.size() != static_cast<std::size_t>(m)) return false;
    system_.setZero(m, m);
    values_.setZero(m);  // the right-hand side, then z
    Eigen::Index row = 0;
    for (Eigen::Index j : basic_columns_) {
      system_.row(row) = r_->D.col(j).transpose();
      values_(row++) = r_->dual_cost(j);
    }
    for (Eigen::Index i : basic_rows_) system_(row++, i) = 1;
    if (!solve_square(system_, work_, values_, false)) return false;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double excess = r_->D.col(j).dot(values_) - r_->dual_cost(j);
      const double allowed = slack(r_->dual_cost(j));
      if (excess > allowed || (r_->dual_lower(j) == -kInfinity && excess < -allowed)) return false;
    }
    o.z = values_;
    o.y.noalias() = r_->Yz * o.z;
    o.y += r_->y0;
    o.x.noalias() = r_->P * o.z;
    o.has_y = true;
    o.basis = basis;
    return true;
  }
  // y: the nonbasic at their bounds, the basic from the fixed rows
  if (basic_columns_.size() != fixed_rows_.size()) return false;
  Eigen::VectorXd& y = o.y;
  y.resize(n);
  for (Eigen::Index j = 0; j < n; ++j)
    y(j) = st[j] == VariableStatus::at_upper ? r_->y_max(j) : st[j] == VariableStatus::at_lower ? r_->y_min(j) : 0.0;
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  system_.resize(k, k);
  values_.resize(k);  // the right-hand side, then the basic ys
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    double rhs = st[n + i] == VariableStatus::at_upper ? r_->row_upper(i) : r_->row_lower(i);
    for (Eigen::Index j = 0; j < n; ++j)
      if (st[j] != VariableStatus::basic) rhs -= r_->rows(i, j) * y(j);
    values_(a) = rhs;
    for (Eigen::Index b = 0; b < k; ++b) system_(a, b) = r_->rows(i, basic_columns_[static_cast<std::size_t>(b)]);
  }
  if (!solve_square(system_, work_, values_, false)) return false;
  for (Eigen::Index b = 0; b < k; ++b) {
    const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
    const double v = values_(b);
    if (v < r_->y_min(j) - slack(r_->y_min(j)) || v > r_->y_max(j) + slack(r_->y_max(j))) return false;
    y(j) = std::clamp(v, r_->y_min(j), r_->y_max(j));
  }
  for (Eigen::Index i : basic_rows_) {
    const double v = r_->rows.row(i).dot(y);
    if (v < r_->row_lower(i) - slack(r_->row_lower(i)) || v > r_->row_upper(i) + slack(r_->row_upper(i))) return false;
  }
  o.x.noalias() = r_->C.lazyProduct(y);
  o.x += r_->c0;
  o.has_y = true;
  o.basis = basis;
  return true;
}

double SupportSolver::bound_from_basis(int basis, const OutputVector& u) {
  const bool adopted = static_cast<std::size_t>(basis) < adopted_flag_.size() && adopted_flag_[static_cast<std::size_t>(basis)] != 0;
  if (!r_->z_form && !adopted) {
    // y-form, a basis of this solve's LPs (asked again round after round): the Lagrangian bound
    // of its multipliers π = M u, reduced costs d = D u
    const BoundFactor& f = bound_factor(basis);
    if (f.k < 0) return kInfinity;
    const Eigen::Index n = lp_columns(), dim = u.size(), k = f.k;
    const double* lower = bound_data_.data() + f.begin;
    const double* upper = lower + k;
    const Eigen::Map<const Eigen::MatrixXd> M(upper + k, k, dim), D(upper + k + k * dim, n, dim);
    double bound = u.dot(r_->c0);
    for (Eigen::Index a = 0; a < k; ++a) {
      const double pi = M.row(a).dot(u);
      if (pi != 0) bound += pi > 0 ? pi * upper[a] : pi * lower[a];
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = D.row(j).dot(u);
      bound += d >= 0 ? d * r_->y_max(j) : d * r_->y_min(j);
    }
    return std::isfinite(bound) ? bound : kInfinity;
  }
  partition(basis);
  const Eigen::Index n = lp_columns();
  if (basic_columns_.size() != fixed_rows_.size()) return kInfinity;
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  system_.resize(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) {
      const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
      const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
      system_(a, b) = r_->z_form ? r_->D(i, j) : r_->rows(i, j);
    }
  if (r_->z_form) {
    // λ_B from the fixed rows of D λ = w; feasible λ gives costᵀλ ≥ h_X(u)
    const OutputVector w = r_->P.transpose() * u;
    values_.resize(k);  // the right-hand side, then λ_B
    for (Eigen::Index a = 0; a < k; ++a) values_(a) = w(fixed_rows_[static_cast<std::size_t>(a)]);
    if (!solve_square(system_, work_, values_, false)) return kInfinity;
    double bound = 0;
    for (Eigen::Index b = 0; b < k; ++b) {
      const Eigen::Index j = basic_columns_[static_cast<std::size_t>(b)];
      if (r_->dual_lower(j) == 0 && values_(b) < 0) {
        if (values_(b) < -slack(0)) return kInfinity;
        continue;  // 0 within the slack
      }
      bound += r_->dual_cost(j) * values_(b);
    }
    for (Eigen::Index i : basic_rows_) {  // a basic row must hold at w too
      double v = 0;
      for (Eigen::Index b = 0; b < k; ++b) v += r_->D(i, basic_columns_[static_cast<std::size_t>(b)]) * values_(b);
      if (std::abs(v - w(i)) > slack(w(i))) return kInfinity;
    }
    return bound;
  }
  // y-form, a warm start's basis (asked once or twice a solve, where a factor would cost more):
  // π from the basic columns, then the Lagrangian bound (valid for any π)
  Eigen::VectorXd& c = cost_;
  c.noalias() = r_->C.transpose().lazyProduct(u);
  multipliers_.resize(k);  // c_B, then π
  for (Eigen::Index b = 0; b < k; ++b) multipliers_(b) = c(basic_columns_[static_cast<std::size_t>(b)]);
  if (!solve_square(system_, work_, multipliers_, true)) multipliers_.setZero(k);
  double bound = u.dot(r_->c0);
  Eigen::VectorXd& d = c;  // the reduced costs c − Rᵀπ, in place
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    const double pi = multipliers_(a);
    if (pi == 0) continue;
    d.noalias() -= pi * r_->rows.row(i).transpose();
    bound += pi > 0 ? pi * r_->row_upper(i) : pi * r_->row_lower(i);
  }
  for (Eigen::Index j = 0; j < n; ++j) bound += d(j) >= 0 ? d(j) * r_->y_max(j) : d(j) * r_->y_min(j);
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
  const Eigen::Index n = lp_columns(), dim = r_->dim;
  const auto k = static_cast<Eigen::Index>(fixed_rows_.size());
  f.k = k;
  f.begin = bound_data_.size();
  bound_data_.resize(f.begin + static_cast<std::size_t>(2 * k + (k + n) * dim));
  double* lower = bound_data_.data() + f.begin;
  double* upper = lower + k;
  Eigen::Map<Eigen::MatrixXd> M(upper + k, k, dim), D(upper + k + k * dim, n, dim);
  // M from R[fixed, basic]ᵀ M = C[:, basic]ᵀ, the dim right-hand sides at once
  system_.resize(k, k);
  for (Eigen::Index a = 0; a < k; ++a) {
    const Eigen::Index i = fixed_rows_[static_cast<std::size_t>(a)];
    lower[a] = r_->row_lower(i);
    upper[a] = r_->row_upper(i);
    for (Eigen::Index c = 0; c < k; ++c) system_(a, c) = r_->rows(i, basic_columns_[static_cast<std::size_t>(c)]);
  }
  for (Eigen::Index c = 0; c < k; ++c)
    for (Eigen::Index t = 0; t < dim; ++t) M(c, t) = r_->C(t, basic_columns_[static_cast<std::size_t>(c)]);
  if (!solve_square(system_, work_, M, true)) M.setZero();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index t = 0; t < dim; ++t) {
      double v = r_->C(t, j);
      for (Eigen::Index a = 0; a < k; ++a) v -= r_->rows(fixed_rows_[static_cast<std::size_t>(a)], j) * M(a, t);
      D(j, t) = v;
    }
  return f;
}

}  // namespace capkit::detail::ichm_steps
