#include "capkit/capacity/lp/bounded_simplex.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "lp/lp_checks.hpp"
#include "lp/lp_scaling.hpp"

namespace capkit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// |α_i| below this never blocks in the ratio test (the scaled problem has entries of order 1).
constexpr double kPivotTolerance = 1e-9;
// Degenerate pivots in a row before Bland's rule takes over.
constexpr int kDegenerateRunBeforeBland = 8;

// y = M x. Below a few hundred entries a sum of M's columns (contiguous, vectorised) beats
// Eigen's blocked matrix-vector kernel, whose set-up dominates at these sizes (the ICHM LPs are
// ≈ 7 × 14), and its coefficient-based product, which walks M's rows with a stride.
void multiply(Eigen::VectorXd& y, const Eigen::MatrixXd& M, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (M.size() > 256) {
    y.noalias() = M * x;
    return;
  }
  const Eigen::Index rows = M.rows();
  y.setZero(rows);
  double* out = y.data();
  for (Eigen::Index k = 0; k < M.cols(); ++k) {
    const double xk = x(k);
    if (xk == 0.0) continue;
    const double* column = M.data() + k * rows;
    for (Eigen::Index i = 0; i < rows; ++i) out[i] += xk * column[i];
  }
}

// y = Mᵀ x: a dot product with each (contiguous) column of M.
void multiply_transposed(Eigen::VectorXd& y, const Eigen::MatrixXd& M, const Eigen::VectorXd& x) {
  if (M.size() > 256) {
    y.noalias() = M.transpose() * x;
    return;
  }
  const Eigen::Index rows = M.rows();
  y.resize(M.cols());
  for (Eigen::Index k = 0; k < M.cols(); ++k) {
    const double* column = M.data() + k * rows;
    double sum = 0.0;
    for (Eigen::Index i = 0; i < rows; ++i) sum += column[i] * x(i);
    y(k) = sum;
  }
}

// P B = L U with partial pivoting (L unit lower, both in LU), P as Eigen's PartialPivLU gives it:
// row i of B is row p(i) of P B. Unblocked, in place: at the sizes of the simplex bases here
// (m ≈ 7) Eigen's blocked driver costs more than the elimination.
struct SmallLu {
  Eigen::MatrixXd LU;
  Eigen::VectorXi p;
  std::vector<Eigen::Index> order;  // compute()'s workspace: the row of B at each position
  void compute(const Eigen::MatrixXd& B) {
    LU = B;
    const Eigen::Index m = B.rows();
    order.resize(static_cast<std::size_t>(m));
    for (Eigen::Index i = 0; i < m; ++i) order[static_cast<std::size_t>(i)] = i;
    for (Eigen::Index c = 0; c < m; ++c) {
      Eigen::Index pivot = c;
      for (Eigen::Index r = c + 1; r < m; ++r)
        if (std::abs(LU(r, c)) > std::abs(LU(pivot, c))) pivot = r;
      if (pivot != c) {
        LU.row(pivot).swap(LU.row(c));
        std::swap(order[static_cast<std::size_t>(pivot)], order[static_cast<std::size_t>(c)]);
      }
      const double d = LU(c, c);
      if (d == 0.0) continue;  // singular: refactor() sees the zero pivot
      for (Eigen::Index r = c + 1; r < m; ++r) {
        const double f = LU(r, c) /= d;
        if (f == 0.0) continue;
        for (Eigen::Index j = c + 1; j < m; ++j) LU(r, j) -= f * LU(c, j);
      }
    }
    p.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) p(order[static_cast<std::size_t>(i)]) = static_cast<int>(i);
  }
};

// The solves with a small LU (P B = L U, L unit lower): x = B⁻¹ b (lu_solve), x = B⁻ᵀ b
// (lu_solve_transposed) and B⁻¹ (lu_inverse), by substitution on the factors in place — Eigen's
// triangular solvers cost several times the arithmetic at m ≈ 7.
void lu_solve(const SmallLu& lu, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  const Eigen::MatrixXd& LU = lu.LU;
  const Eigen::VectorXi& p = lu.p;
  const Eigen::Index m = LU.rows();
  x.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) x(p(i)) = b(i);
  for (Eigen::Index i = 1; i < m; ++i) {
    double v = x(i);
    for (Eigen::Index k = 0; k < i; ++k) v -= LU(i, k) * x(k);
    x(i) = v;
  }
  for (Eigen::Index i = m - 1; i >= 0; --i) {
    double v = x(i);
    for (Eigen::Index k = i + 1; k < m; ++k) v -= LU(i, k) * x(k);
    x(i) = v / LU(i, i);
  }
}

void lu_solve_transposed(const SmallLu& lu, const Eigen::VectorXd& b,
                         Eigen::VectorXd& work, Eigen::VectorXd& x) {
  const Eigen::MatrixXd& LU = lu.LU;
  const Eigen::VectorXi& p = lu.p;
  const Eigen::Index m = LU.rows();
  work = b;  // Uᵀ then Lᵀ, then x = Pᵀ w
  for (Eigen::Index i = 0; i < m; ++i) {
    double v = work(i);
    for (Eigen::Index k = 0; k < i; ++k) v -= LU(k, i) * work(k);
    work(i) = v / LU(i, i);
  }
  for (Eigen::Index i = m - 1; i >= 0; --i) {
    double v = work(i);
    for (Eigen::Index k = i + 1; k < m; ++k) v -= LU(k, i) * work(k);
    work(i) = v;
  }
  x.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) x(i) = work(p(i));
}

void lu_inverse(const SmallLu& lu, Eigen::MatrixXd& inverse) {
  const Eigen::MatrixXd& LU = lu.LU;
  const Eigen::VectorXi& p = lu.p;
  const Eigen::Index m = LU.rows();
  inverse.setZero(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {  // column j: U⁻¹ L⁻¹ e_p(j), zero above p(j) after L⁻¹
    double* x = inverse.col(j).data();
    const Eigen::Index start = p(j);
    x[start] = 1.0;
    for (Eigen::Index i = start + 1; i < m; ++i) {
      double v = 0.0;
      for (Eigen::Index k = start; k < i; ++k) v -= LU(i, k) * x[k];
      x[i] = v;
    }
    for (Eigen::Index i = m - 1; i >= 0; --i) {
      double v = x[i];
      for (Eigen::Index k = i + 1; k < m; ++k) v -= LU(i, k) * x[k];
      x[i] = v / LU(i, i);
    }
  }
}

// For the stages of the simplex loop that it must inline: the pricing, called out of line (GCC
// does not inline it by itself, as it has two callers), costs ≈ 5 % per pivot on the ICHM LPs.
#if defined(__GNUC__)
#define CAPKIT_INLINE_IN_LOOP __attribute__((always_inline)) inline
#else
#define CAPKIT_INLINE_IN_LOOP inline
#endif

// How one simplex phase ended.
enum class Outcome { optimal, infeasible, unbounded, iteration_limit, singular };

}  // namespace

struct BoundedSimplex::Impl {
  LpOptions options;
  detail::ScaledProgram scaled;
  Eigen::Index n, m, N;        // variables, rows, variables + slacks
  Eigen::MatrixXd W;           // [A' −I]: W z = 0 with z = (y, s)
  Eigen::MatrixXd Wt;          // Wᵀ, stored: pricing Wᵀπ is then a column-major product
  Eigen::VectorXd lower, upper;  // bounds of z
  LpResult phase_one_result;

  // The simplex state, reused across solves (the instance's workspace).
  std::vector<Eigen::Index> head;       // basic variable of each basis row
  std::vector<VariableStatus> status;   // of every z
  Eigen::VectorXd z;                    // values of every z
  Eigen::MatrixXd Binv;                 // inverse of the basis matrix W(:, head), when inverse_ready
  bool inverse_ready = false;           // false after a fresh LU until the first pivot needs it
  int updates = 0;                      // product-form updates since the last LU
  bool fresh = false;                   // basic values recomputed since the last move
  Eigen::VectorXd may_increase, may_decrease, score;  // pricing masks and scores
  Eigen::VectorXd cost, cost_basic, dual, reduced, alpha, rhs, basic_values, row_alpha, rho, work;
  Eigen::MatrixXd basis_matrix;
  SmallLu lu;
  // The last warm start, loaded and factorised (its statuses and pricing masks, LU, inverse once
  // built, and — for the program's own row bounds — its values): runs of LPs warm-started from one
  // basis (ICHM: the facets around one new vertex) skip the check, the load and the LU. A hit
  // restores exactly what load_basis() and refactor() compute, so a result still depends only on
  // (c, warm start).
  struct WarmFactor {
    std::vector<VariableStatus> statuses;
    std::vector<Eigen::Index> head;
    Eigen::VectorXd may_increase, may_decrease, z;
    SmallLu lu;
    Eigen::MatrixXd inverse;
    bool has_inverse = false;
    bool has_values = false;  // z is that of the program's own row bounds
    bool valid = false;
    [[nodiscard]] bool holds(const LpBasis& basis) const {
      const auto n = static_cast<std::ptrdiff_t>(basis.columns.size());
      return valid && statuses.size() == basis.columns.size() + basis.rows.size() &&
             std::equal(basis.columns.begin(), basis.columns.end(), statuses.begin()) &&
             std::equal(basis.rows.begin(), basis.rows.end(), statuses.begin() + n);
    }
  } warm_factor;
  bool factor_is_warm = false;  // lu is warm_factor.lu (no refactorisation since)

  Impl(const LinearProgram& program, const LpOptions& o)
      : options(o),
        scaled(program),
        n(program.num_variables()),
        m(program.num_rows()),
        N(n + m),
        W(m, N),
        lower(N),
        upper(N) {
    W.leftCols(n) = scaled.A;
    W.rightCols(m) = -Eigen::MatrixXd::Identity(m, m);
    Wt = W.transpose();
    lower << scaled.col_lower, scaled.row_lower;
    upper << scaled.col_upper, scaled.row_upper;
    head.resize(static_cast<std::size_t>(m));
    status.resize(static_cast<std::size_t>(N));
    z.resize(N);
    Binv.resize(m, m);
    cost.resize(N);
    cost_basic.resize(m);
    dual.resize(m);
    reduced.resize(N);
    alpha.resize(m);
    row_alpha.resize(N);
    rho.resize(m);
    work.resize(m);
    basis_matrix.resize(m, m);
    may_increase.resize(N);
    may_decrease.resize(N);
    score.resize(N);
    rhs.resize(m);
    basic_values.resize(m);
    lu.LU.resize(m, m);
    lu.p.resize(m);
    run_phase_one();
  }

  [[nodiscard]] VariableStatus status_of(Eigen::Index k) const {
    return status[static_cast<std::size_t>(k)];
  }
  // Sets a status and the pricing masks: may_increase(k) / may_decrease(k) are 1 when a nonbasic
  // z(k) can move up / down (so pricing is a branch-free product).
  void set_status(Eigen::Index k, VariableStatus s) {
    status[static_cast<std::size_t>(k)] = s;
    const bool movable = upper(k) > lower(k);
    may_increase(k) =
        movable && (s == VariableStatus::at_lower || s == VariableStatus::at_zero) ? 1.0 : 0.0;
    may_decrease(k) =
        movable && (s == VariableStatus::at_upper || s == VariableStatus::at_zero) ? 1.0 : 0.0;
  }
  [[nodiscard]] Eigen::Index& head_of(Eigen::Index i) { return head[static_cast<std::size_t>(i)]; }

  // The value a nonbasic variable takes for its status.
  [[nodiscard]] double nonbasic_value(Eigen::Index k) const {
    switch (status[static_cast<std::size_t>(k)]) {
      case VariableStatus::at_lower: return lower(k);
      case VariableStatus::at_upper: return upper(k);
      default: return 0.0;
    }
  }

  [[nodiscard]] VariableStatus default_nonbasic(Eigen::Index k) const {
    if (std::isfinite(lower(k))) return VariableStatus::at_lower;
    if (std::isfinite(upper(k))) return VariableStatus::at_upper;
    return VariableStatus::at_zero;
  }

  // The slack basis: every x nonbasic at a bound (or zero if free), every slack basic.
  void load_slack_basis() {
    for (Eigen::Index k = 0; k < n; ++k) set_status(k, default_nonbasic(k));
    for (Eigen::Index i = 0; i < m; ++i) {
      set_status(n + i, VariableStatus::basic);
      head_of(i) = n + i;
    }
  }

  void load_basis(const LpBasis& basis) {
    Eigen::Index row = 0;
    for (Eigen::Index k = 0; k < N; ++k) {
      set_status(k, k < n ? basis.columns[static_cast<std::size_t>(k)]
                          : basis.rows[static_cast<std::size_t>(k - n)]);
      if (status_of(k) == VariableStatus::basic) head_of(row++) = k;
    }
  }

  [[nodiscard]] LpBasis current_basis() const {
    LpBasis basis;
    basis.columns.assign(status.begin(), status.begin() + n);
    basis.rows.assign(status.begin() + n, status.end());
    return basis;
  }

  // Every nonbasic variable at the value of its status (the basic ones 0, until computed).
  void set_nonbasic_values() {
    for (Eigen::Index k = 0; k < N; ++k)
      z(k) = status_of(k) == VariableStatus::basic ? 0.0 : nonbasic_value(k);
  }

  // Fresh LU of the basis matrix; recomputes every value from the nonbasic ones.
  // False if the basis matrix is singular.
  bool refactor() {
    factor_is_warm = false;
    updates = 0;
    set_nonbasic_values();
    if (m == 0) {  // a box: no basis
      inverse_ready = true;  // the empty one
      fresh = true;
      return true;
    }
    for (Eigen::Index i = 0; i < m; ++i) basis_matrix.col(i) = W.col(head_of(i));
    // Partial pivoting with a threshold test on the pivots, as simplex codes do: a basis whose
    // smallest pivot is below 1e-11 of the largest is singular (the scaled data are of order 1).
    lu.compute(basis_matrix);
    const auto pivots = lu.LU.diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > 1e-11 * pivots.maxCoeff())) return false;
    inverse_ready = false;  // a solve from an optimal warm start never needs it
    recompute_basic_values();
    return true;
  }

  // load_basis() and refactor() for a warm start, from warm_factor when it holds the same basis
  // (`own_bounds`: the solve uses the program's row bounds, so the cached values apply).
  // `held`: warm_factor.holds(basis), found by the caller.
  bool load_warm_start(const LpBasis& basis, bool held, bool own_bounds) {
    if (m > 0 && held) {
      lu = warm_factor.lu;  // the LU depends on the basis only; the rest also on the bounds
      factor_is_warm = true;
      inverse_ready = false;
      updates = 0;
      if (own_bounds && warm_factor.has_values) {
        status = warm_factor.statuses;
        head = warm_factor.head;
        may_increase = warm_factor.may_increase;
        may_decrease = warm_factor.may_decrease;
        z = warm_factor.z;
        fresh = true;
      } else {
        load_basis(basis);
        set_nonbasic_values();
        recompute_basic_values();
      }
      return true;
    }
    load_basis(basis);
    warm_factor.valid = false;
    if (!refactor()) return false;
    if (m == 0) return true;
    // Field by field, the factorisation kept for the next warm start (alike only in shape to the
    // options structs that bindings fill field by field).
    warm_factor.statuses = status;
    warm_factor.head = head;
    warm_factor.may_increase = may_increase;
    warm_factor.may_decrease = may_decrease;
    warm_factor.lu = lu;
    warm_factor.has_inverse = false;
    warm_factor.has_values = own_bounds;
    if (own_bounds) warm_factor.z = z;
    warm_factor.valid = true;
    factor_is_warm = true;
    return true;
  }

  // The explicit inverse from the current LU, before the first pivot after a refactorisation.
  void ensure_inverse() {
    if (inverse_ready) return;
    if (factor_is_warm && warm_factor.has_inverse) {
      Binv = warm_factor.inverse;
    } else {
      lu_inverse(lu, Binv);  // column by column, by substitution
      if (factor_is_warm) {
        warm_factor.inverse = Binv;
        warm_factor.has_inverse = true;
      }
    }
    inverse_ready = true;
  }

  // π = B⁻ᵀ c_B (through the LU while the inverse is not built: P B = L U, so
  // π = Pᵀ L⁻ᵀ U⁻ᵀ c_B, solved in place; Eigen's lu.transpose().solve() allocates temporaries).
  void compute_dual() {
    if (inverse_ready) {
      multiply_transposed(dual, Binv, cost_basic);
      return;
    }
    lu_solve_transposed(lu, cost_basic, work, dual);
  }

  // The basic values from the nonbasic ones through the current inverse: removes the drift of
  // the incremental updates (the inverse itself is refreshed by refactor()).
  void recompute_basic_values() {
    for (Eigen::Index i = 0; i < m; ++i) z(head_of(i)) = 0.0;
    multiply(rhs, W, z);  // (negated below: −(W z) would evaluate into a temporary)
    rhs = -rhs;
    if (inverse_ready)
      multiply(basic_values, Binv, rhs);
    else
      lu_solve(lu, rhs, basic_values);
    for (Eigen::Index i = 0; i < m; ++i) z(head_of(i)) = basic_values(i);
    fresh = true;
  }

  // Largest violation of a bound by a basic variable.
  [[nodiscard]] double primal_infeasibility() const {
    double worst = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index k = head[static_cast<std::size_t>(i)];
      worst = std::max({worst, lower(k) - z(k), z(k) - upper(k)});
    }
    return worst;
  }

  // Phase 1's basic costs: −1 below its lower bound, +1 above its upper bound, 0 within (ptol).
  // False if every basic variable is within its bounds.
  bool set_phase_one_costs() {
    const double ptol = options.primal_tolerance;
    bool infeasible = false;
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index k = head_of(i);
      cost_basic(i) = z(k) < lower(k) - ptol ? -1.0 : (z(k) > upper(k) + ptol ? 1.0 : 0.0);
      infeasible = infeasible || cost_basic(i) != 0.0;
    }
    return infeasible;
  }

  void set_phase_two_costs() {
    for (Eigen::Index i = 0; i < m; ++i) cost_basic(i) = cost(head_of(i));
  }

  // The reduced costs for cost_basic (phase 1: −Wᵀπ; phase 2: cost − Wᵀπ) and their pricing
  // scores: how much a nonbasic variable improves the objective per unit in an allowed direction.
  CAPKIT_INLINE_IN_LOOP void price(bool phase1) {
    compute_dual();
    multiply(reduced, Wt, dual);
    if (phase1)
      reduced = -reduced;
    else
      reduced = cost - reduced;
    score.noalias() = may_increase.cwiseProduct(-reduced).cwiseMax(may_decrease.cwiseProduct(reduced));
  }

  // The entering variable after price(): Dantzig's largest score, or Bland's smallest index
  // (after a run of degenerate pivots); −1 if no score exceeds the dual tolerance.
  [[nodiscard]] Eigen::Index entering_variable(bool bland) const {
    const double dtol = options.dual_tolerance;
    if (bland) {
      for (Eigen::Index k = 0; k < N; ++k)
        if (score(k) > dtol) return k;
      return -1;
    }
    Eigen::Index best = 0;
    return N > 0 && score.maxCoeff(&best) > dtol ? best : -1;
  }

  // The outcome of a primal ratio test: a step of `length` along the entering direction, then
  // the basic variable of `leaving_row` leaves at `target` (leaving_row < 0: a bound flip of the
  // entering variable). `unbounded`: nothing blocks and the entering range is infinite.
  struct Step {
    double length = 0.0;
    Eigen::Index leaving_row = -1;
    double target = 0.0;
    bool unbounded = false;
  };

  // Harris's two-pass ratio test for z_entering moving in `direction`, alpha = B⁻¹ W_entering.
  // Pass 1: the largest step keeping every basic variable within ptol of its bounds. A bound flip
  // when the entering range is no longer; else pass 2: among the rows blocking before that step,
  // the largest pivot (Bland: the smallest ratio, ties to the smallest variable index).
  [[nodiscard]] Step ratio_test(bool phase1, bool bland, Eigen::Index entering,
                                double direction) const {
    const double ptol = options.primal_tolerance;
    double step_bound = kInf;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double rate = -direction * alpha(i);  // d z_B(i) / d step
      if (std::abs(alpha(i)) <= kPivotTolerance) continue;
      const Eigen::Index k = head[static_cast<std::size_t>(i)];
      const double target = blocking_bound(phase1, rate, k, ptol);
      if (!std::isfinite(target)) continue;
      const double room = rate < 0.0 ? z(k) - target : target - z(k);
      step_bound = std::min(step_bound, std::max(0.0, room + ptol) / std::abs(rate));
    }
    Step step;
    const double range = upper(entering) - lower(entering);
    if (range <= step_bound) {
      step.length = range;  // bound flip
      step.unbounded = !std::isfinite(range);
      return step;
    }
    double best_pivot = 0.0, best_ratio = kInf;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double rate = -direction * alpha(i);
      if (std::abs(alpha(i)) <= kPivotTolerance) continue;
      const Eigen::Index k = head[static_cast<std::size_t>(i)];
      const double target = blocking_bound(phase1, rate, k, ptol);
      if (!std::isfinite(target)) continue;
      const double ratio = std::max(0.0, (target - z(k)) / rate);
      if (ratio > step_bound) continue;
      const bool better =
          bland ? (ratio < best_ratio - 1e-12 ||
                   (ratio <= best_ratio + 1e-12 && step.leaving_row >= 0 &&
                    k < head[static_cast<std::size_t>(step.leaving_row)]))
                : std::abs(alpha(i)) > best_pivot;
      if (step.leaving_row < 0 || better) {
        step.leaving_row = i;
        step.target = target;
        best_pivot = std::abs(alpha(i));
        best_ratio = ratio;
      }
    }
    step.length = best_ratio;
    return step;
  }

  // z_entering += direction · step; the basic variables follow (z_B −= direction · step · alpha).
  void move(Eigen::Index entering, double direction, double step) {
    for (Eigen::Index i = 0; i < m; ++i) z(head_of(i)) -= direction * alpha(i) * step;
    z(entering) += direction * step;
    fresh = false;
  }

  enum class Exchange { updated, refactorised, singular };

  // The basis exchange after move(): the basic variable of row r leaves at `target`, `entering`
  // takes its row; product-form update of the inverse (alpha = B⁻¹ W_entering, `largest_alpha`
  // its largest magnitude), or a fresh LU every refactorization_interval updates and after a
  // small pivot.
  Exchange exchange(Eigen::Index r, Eigen::Index entering, double target, double largest_alpha) {
    const Eigen::Index leaving = head_of(r);
    set_status(leaving, target == lower(leaving) ? VariableStatus::at_lower : VariableStatus::at_upper);
    z(leaving) = target;
    set_status(entering, VariableStatus::basic);
    head_of(r) = entering;
    const double pivot = alpha(r);
    Binv.row(r) /= pivot;
    for (Eigen::Index i = 0; i < m; ++i)
      if (i != r && alpha(i) != 0.0) Binv.row(i) -= alpha(i) * Binv.row(r);
    ++updates;
    if (!(updates >= options.refactorization_interval || std::abs(pivot) < 1e-7 * largest_alpha))
      return Exchange::updated;
    return refactor() ? Exchange::refactorised : Exchange::singular;
  }

  // One phase of the primal simplex: minimises Σ infeasibilities (phase1) or cost·z.
  Outcome iterate(bool phase1, int& iterations) {
    int degenerate_run = 0;
    while (true) {
      if (phase1 && !set_phase_one_costs()) {
        if (fresh) return Outcome::optimal;
        recompute_basic_values();  // confirm on fresh values
        continue;
      }
      if (!phase1) set_phase_two_costs();
      price(phase1);
      const bool bland = degenerate_run >= kDegenerateRunBeforeBland;
      const Eigen::Index entering = entering_variable(bland);
      if (entering < 0) {
        // Optimal on fresh values; phase 2 reports lost feasibility (drift) as infeasible.
        if (fresh)
          return phase1 || primal_infeasibility() > options.primal_tolerance ? Outcome::infeasible
                                                                             : Outcome::optimal;
        recompute_basic_values();  // confirm on fresh values
        // Phase 2's reduced costs depend on the basis alone, not on the values: pricing again
        // would find no entering variable again.
        if (!phase1)
          return primal_infeasibility() > options.primal_tolerance ? Outcome::infeasible : Outcome::optimal;
        continue;
      }
      if (iterations >= options.max_iterations) return Outcome::iteration_limit;
      ++iterations;
      const double direction = reduced(entering) < 0.0 ? 1.0 : -1.0;
      ensure_inverse();
      multiply(alpha, Binv, W.col(entering));
      const Step step = ratio_test(phase1, bland, entering, direction);
      if (step.unbounded) return phase1 ? Outcome::singular : Outcome::unbounded;
      move(entering, direction, step.length);
      const double largest_alpha = m > 0 ? alpha.cwiseAbs().maxCoeff() : 0.0;
      degenerate_run = step.length * (1.0 + largest_alpha) <= 1e-12 ? degenerate_run + 1 : 0;
      if (step.leaving_row < 0) {  // bound flip
        set_status(entering, direction > 0 ? VariableStatus::at_upper : VariableStatus::at_lower);
        z(entering) = nonbasic_value(entering);
        continue;
      }
      if (exchange(step.leaving_row, entering, step.target, largest_alpha) == Exchange::singular)
        return Outcome::singular;
    }
  }

  // Reduced costs of the phase 2 cost for the current basis; true if it is dual feasible (no
  // nonbasic variable may move in an allowed direction with a reduced cost beyond the tolerance).
  bool dual_feasible() {
    set_phase_two_costs();
    price(false);
    return N == 0 || score.maxCoeff() <= options.dual_tolerance;
  }

  // The dual simplex's leaving row: the basic variable with the largest bound violation beyond
  // ptol, and the bound it leaves at; −1 when none.
  [[nodiscard]] Eigen::Index dual_leaving_row(double& target) const {
    Eigen::Index r = -1;
    double worst = options.primal_tolerance;
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index k = head[static_cast<std::size_t>(i)];
      if (lower(k) - z(k) > worst) worst = lower(k) - z(k), r = i, target = lower(k);
      if (z(k) - upper(k) > worst) worst = z(k) - upper(k), r = i, target = upper(k);
    }
    return r;
  }

  // The dual simplex's entering variable for leaving row r, whose basic variable must move up
  // (sense +1) or down (−1); row_alpha = row r of B⁻¹W. Variable j may enter moving in direction
  // sign(−sense α_rj) (which moves z_leaving towards its target) if its status allows that
  // direction; its dual slack is direction · d_j ≥ 0. Harris's two passes: the largest dual step
  // keeping every reduced cost within dtol of its sign, then among the ratios within it the
  // largest |α_rj|. −1 if no variable can repair row r.
  [[nodiscard]] Eigen::Index dual_entering_variable(double sense) {
    const double dtol = options.dual_tolerance;
    // pass 1: the candidates (allowed to move that way) with their ratios, and the step bound
    candidates.clear();
    double step_bound = kInf;
    for (Eigen::Index j = 0; j < N; ++j) {
      const double rate = -sense * row_alpha(j);
      const bool allowed = rate > kPivotTolerance ? may_increase(j) > 0
                                                  : rate < -kPivotTolerance && may_decrease(j) > 0;
      if (!allowed) continue;
      const double magnitude = std::abs(rate);
      const double slack = std::max(rate > 0 ? reduced(j) : -reduced(j), 0.0);
      step_bound = std::min(step_bound, (slack + dtol) / magnitude);
      candidates.push_back({j, slack / magnitude, magnitude});
    }
    // pass 2: among the ratios within the bound, the largest |α_rj| (the first one on ties)
    Eigen::Index entering = -1;
    double best_pivot = -1.0;
    for (const Candidate& c : candidates)
      if (c.ratio <= step_bound && c.magnitude > best_pivot) {
        best_pivot = c.magnitude;
        entering = c.index;
      }
    return best_pivot > 0 ? entering : -1;
  }
  struct Candidate {
    Eigen::Index index;
    double ratio, magnitude;
  };
  std::vector<Candidate> candidates;  // dual_entering_variable()'s, storage kept between pivots

  // The dual simplex from a dual feasible basis (a warm start for other row bounds; `reduced`
  // holds its reduced costs, see dual_feasible()): the basic variable with the largest bound
  // violation leaves at that bound; the entering variable is the one whose reduced cost reaches
  // zero first (Harris's two passes), so the basis stays dual feasible. Optimal when no bound is
  // violated (on fresh values). Anything else — a row no variable can repair, a run of degenerate
  // pivots, the iteration limit — returns singular and leaves the basis to the primal phase 1
  // (which decides infeasibility).
  Outcome dual_iterate(int& iterations) {
    int degenerate_run = 0;
    while (true) {
      double target = 0.0;
      const Eigen::Index r = dual_leaving_row(target);
      if (r < 0) {
        if (fresh) return Outcome::optimal;
        recompute_basic_values();  // confirm on fresh values
        continue;
      }
      if (iterations >= options.max_iterations || degenerate_run > 2 * kDegenerateRunBeforeBland)
        return Outcome::singular;
      const Eigen::Index leaving = head_of(r);
      const double sense = target > z(leaving) ? 1.0 : -1.0;  // z_leaving must go up (+1) or down
      ensure_inverse();
      rho = Binv.row(r).transpose();
      multiply(row_alpha, Wt, rho);  // row r of B⁻¹W: z_leaving changes by −α_rj per unit of z_j
      const Eigen::Index entering = dual_entering_variable(sense);
      if (entering < 0) return Outcome::singular;  // no variable repairs row r: phase 1 decides
      const double entering_direction = -sense * row_alpha(entering) > 0 ? 1.0 : -1.0;
      ++iterations;
      multiply(alpha, Binv, W.col(entering));
      const double pivot = alpha(r);
      if (std::abs(pivot - row_alpha(entering)) > 1e-7 * (1.0 + std::abs(pivot)))
        return Outcome::singular;  // row and column disagree: phase 1 takes over
      const double theta = reduced(entering) / row_alpha(entering);  // the dual step
      degenerate_run = std::abs(theta) <= 1e-12 ? degenerate_run + 1 : 0;
      reduced -= theta * row_alpha;
      reduced(entering) = 0.0;
      // Primal move: z_entering by direction · step brings z_leaving to its target.
      move(entering, entering_direction, (target - z(leaving)) / (-pivot * entering_direction));
      const Exchange e = exchange(r, entering, target, alpha.cwiseAbs().maxCoeff());
      if (e == Exchange::singular) return Outcome::singular;
      if (e == Exchange::refactorised)
        static_cast<void>(dual_feasible());  // fresh reduced costs for the new inverse
    }
  }

  // The bound basic variable k runs into when moving at `rate`: the bound ahead of it if it is
  // feasible; in phase 1 an infeasible variable moving towards its bounds stops at the first it
  // reaches, and one moving away never blocks. ±inf when nothing blocks.
  [[nodiscard]] double blocking_bound(bool phase1, double rate, Eigen::Index k, double ptol) const {
    if (rate < 0.0) {
      if (phase1 && z(k) < lower(k) - ptol) return -kInf;
      if (phase1 && z(k) > upper(k) + ptol) return upper(k);
      return lower(k);
    }
    if (phase1 && z(k) > upper(k) + ptol) return kInf;
    if (phase1 && z(k) < lower(k) - ptol) return lower(k);
    return upper(k);
  }

  void run_phase_one() {
    load_slack_basis();
    int iterations = 0;
    refactor();  // the slack basis −I is never singular
    const Outcome outcome = iterate(true, iterations);
    LpResult& r = phase_one_result;
    r.iterations = iterations;
    r.x = z.head(n).cwiseProduct(scaled.col_scale);
    std::ostringstream s;
    s << "BoundedSimplex phase 1: ";
    switch (outcome) {
      case Outcome::optimal:
        r.status = LpStatus::optimal;
        r.objective = 0.0;
        r.basis = current_basis();
        s << "feasible point found after " << iterations << " iterations";
        break;
      case Outcome::infeasible:
        r.status = LpStatus::infeasible;
        s << "the feasible set is empty (no basis brings every bound violation below the "
             "primal tolerance; the least infeasible basis found violates a bound by "
          << primal_infeasibility() << " in scaled units)";
        break;
      case Outcome::iteration_limit:
        r.status = LpStatus::iteration_limit;
        s << "no feasible point within the iteration limit (" << options.max_iterations
          << " iterations, LpOptions::max_iterations)";
        break;
      default:
        r.status = LpStatus::numerical_failure;
        s << "the basis became singular";
        break;
    }
    r.message = s.str();
  }

  // Phase 1 if needed, then phase 2, from warm_start (else, or if that fails, phase 1's basis).
  // With `rows`, the row bounds are replaced for this solve, and the fallback is phase 1 from the
  // slack basis (the constructor's phase 1 was for the program's own bounds). `sense`: +1 to
  // maximise, −1 to minimise. Writes into `result`, reusing its storage.
  void solve(const char* where, const LinearProgram& program, double sense,
             const Eigen::Ref<const Eigen::VectorXd>& c, const LpSolver::RowBounds* rows,
             const LpBasis* warm_start, LpResult& result) {
    detail::check_objective(where, program, c);
    if (rows != nullptr) detail::check_row_bounds(where, program, rows->lower, rows->upper);
    // (a warm start held by warm_factor passed this check when it was stored)
    const bool held = warm_start != nullptr && warm_factor.holds(*warm_start);
    if (warm_start != nullptr && !held)
      detail::check_basis(where, "warm_start", program, *warm_start);
    result.objective = std::numeric_limits<double>::quiet_NaN();
    result.iterations = 0;
    result.basis.columns.clear();
    result.basis.rows.clear();
    if (rows == nullptr && phase_one_result.status != LpStatus::optimal) {
      result.status = phase_one_result.status;
      result.x = phase_one_result.x;
      result.message = phase_one_result.message;
      return;
    }
    if (rows != nullptr) {
      lower.tail(m) = rows->lower.cwiseProduct(scaled.row_scale);
      upper.tail(m) = rows->upper.cwiseProduct(scaled.row_scale);
    }
    scaled.objective(c, cost.head(n));  // minimise cost · z
    cost.head(n) *= -sense;
    cost.tail(m).setZero();
    std::string note;  // what happened to the warm start, if anything
    int iterations = 0;
    const Outcome outcome = run_phases(warm_start, held, rows == nullptr, iterations, note);
    report(outcome, c, sense, iterations, note, result);
    if (rows != nullptr) {  // the program's own bounds again
      lower.tail(m) = scaled.row_lower;
      upper.tail(m) = scaled.row_upper;
    }
  }

  // The simplex phases of a solve whose costs and bounds are set: attempt 0 from the warm start
  // (`held`: warm_factor holds it), attempt 1 — or the first, without one — from phase 1's basis
  // (`own_bounds`: the program's row bounds) or the slack basis. What went wrong with an attempt
  // is appended to `note`.
  Outcome run_phases(const LpBasis* warm_start, bool held, bool own_bounds, int& iterations,
                     std::string& note) {
    Outcome outcome = Outcome::singular;
    bool empty = false;  // phase 1 from the slack basis found the (new) feasible set empty
    for (int attempt = warm_start != nullptr ? 0 : 1; attempt < 2 && outcome == Outcome::singular;
         ++attempt) {
      const bool from_warm_start = attempt == 0;
      bool factorised;
      if (from_warm_start) {
        factorised = load_warm_start(*warm_start, held, own_bounds);
      } else {
        if (own_bounds)
          load_basis(phase_one_result.basis);
        else
          load_slack_basis();
        factorised = refactor();
      }
      if (!factorised) {
        note += "the warm start basis is singular, started from the phase 1 basis; ";
        continue;
      }
      // A basis returned for this feasible set is feasible. One optimal for other row bounds is
      // still dual feasible: the dual simplex repairs it. Phase 1 repairs any other (drifted,
      // foreign) one, whatever the dual simplex left, and feasibility lost to round-off in phase 2.
      if (from_warm_start && primal_infeasibility() > options.primal_tolerance && dual_feasible() &&
          dual_iterate(iterations) != Outcome::optimal && !refactor()) {
        note += "the basis became singular in the dual simplex, started from the phase 1 basis; ";
        continue;
      }
      for (int round = 0; round < 3; ++round) {
        const bool start_infeasible = primal_infeasibility() > options.primal_tolerance;
        outcome = start_infeasible ? iterate(true, iterations) : Outcome::optimal;
        if (outcome == Outcome::infeasible && !from_warm_start && !own_bounds && round == 0)
          empty = true;  // phase 1 from the slack basis, as in the constructor
        if (outcome != Outcome::optimal) break;
        outcome = iterate(false, iterations);
        if (outcome != Outcome::infeasible) break;
      }
      if (outcome == Outcome::infeasible && !empty) {
        note += (from_warm_start ? "feasibility could not be regained from the warm start, "
                                "restarted from the phase 1 basis; "
                              : "feasibility could not be regained; ");
        outcome = Outcome::singular;
      }
    }
    return outcome;
  }

  // The result of a solve that ended with `outcome`: status, x, objective, message (after
  // `note`), and the final basis where it means something.
  void report(Outcome outcome, const Eigen::Ref<const Eigen::VectorXd>& c, double sense,
              int iterations, const std::string& note, LpResult& result) const {
    result.iterations = iterations;
    result.x = z.head(n).cwiseProduct(scaled.col_scale);
    result.message.clear();
    result.message.reserve(note.size() + 96);  // at most one allocation for the message
    result.message += note;
    result.message += "BoundedSimplex: ";
    switch (outcome) {
      case Outcome::optimal:
        result.status = LpStatus::optimal;
        result.objective = c.dot(result.x);
        result.message += "optimal after ";
        result.message += std::to_string(iterations);
        result.message += " iterations";
        break;
      case Outcome::infeasible:
        result.status = LpStatus::infeasible;
        result.message += "the feasible set is empty for these row bounds (phase 1 from the slack "
                          "basis leaves a bound violated by " +
                          std::to_string(primal_infeasibility()) + " in scaled units)";
        break;
      case Outcome::unbounded:
        result.status = LpStatus::unbounded;
        result.objective = sense * kInf;
        result.message += "the objective is unbounded on the feasible set";
        break;
      case Outcome::iteration_limit:
        result.status = LpStatus::iteration_limit;
        result.objective = c.dot(result.x);
        result.message += "stopped at the iteration limit (" +
                          std::to_string(options.max_iterations) +
                          " iterations, LpOptions::max_iterations) before reaching an optimum";
        break;
      default:
        result.status = LpStatus::numerical_failure;
        result.message += "the basis became singular or feasibility was lost; try ClpSolver";
        break;
    }
    if (outcome == Outcome::optimal || outcome == Outcome::unbounded ||
        outcome == Outcome::iteration_limit) {
      result.basis.columns.assign(status.begin(), status.begin() + n);
      result.basis.rows.assign(status.begin() + n, status.end());
    }
  }
};

BoundedSimplex::BoundedSimplex(LinearProgram program, LpOptions options)
    : LpSolver("BoundedSimplex", std::move(program), options) {
  if (options.refactorization_interval < 1)
    checks::fail("BoundedSimplex", "options.refactorization_interval",
                 "is " + std::to_string(options.refactorization_interval) + ", expected at least 1");
  impl_ = std::make_unique<Impl>(this->program(), options);
}

BoundedSimplex::~BoundedSimplex() = default;
BoundedSimplex::BoundedSimplex(const BoundedSimplex& other)
    : LpSolver(other), impl_(std::make_unique<Impl>(*other.impl_)) {}
BoundedSimplex& BoundedSimplex::operator=(const BoundedSimplex& other) {
  if (this != &other) {
    impl_ = std::make_unique<Impl>(*other.impl_);
    LpSolver::operator=(other);
  }
  return *this;
}
BoundedSimplex::BoundedSimplex(BoundedSimplex&&) noexcept = default;
BoundedSimplex& BoundedSimplex::operator=(BoundedSimplex&&) noexcept = default;

void BoundedSimplex::solve(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c,
                           const RowBounds* rows, const LpBasis* warm_start, LpResult& result) {
  const bool max = sense == Sense::maximize;
  impl_->solve(max ? "BoundedSimplex::maximize" : "BoundedSimplex::minimize", program(),
               max ? 1.0 : -1.0, c, rows, warm_start, result);
}

const LpResult& BoundedSimplex::phase_one() const { return impl_->phase_one_result; }
bool BoundedSimplex::feasible() const { return impl_->phase_one_result.status == LpStatus::optimal; }

}  // namespace capkit
