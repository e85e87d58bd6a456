#pragma once
/// @file
/// A linear programme's feasible set, and the types every LP solver of capkit shares: options,
/// status, basis (for warm starts) and result.
///
/// The feasible set, with A an m × n matrix (m ≥ 0 rows, n ≥ 1 variables):
///
///   P = { x ∈ ℝⁿ | row_lower ≤ A x ≤ row_upper,  col_lower ≤ x ≤ col_upper }
///
/// Any bound may be infinite (−∞ for a lower bound, +∞ for an upper bound); row_lower(i) ==
/// row_upper(i) makes row i an equality row, col_lower(j) == col_upper(j) fixes variable j.
/// Solvers: the LpSolver interface (lp_solver.hpp), implemented by ClpSolver (clp_solver.hpp,
/// general, COIN-OR CLP) and BoundedSimplex (bounded_simplex.hpp, dense, for small LPs solved many
/// times). See docs/linear-programming.md.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace capkit {

/// The feasible set { x | row_lower ≤ A x ≤ row_upper, col_lower ≤ x ≤ col_upper }.
/// An immutable value type whose invariants are checked on construction.
class LinearProgram {
 public:
  /// @param A          m × n constraint matrix, finite (m may be 0).
  /// @param row_lower  m lower bounds of A x, each finite or −∞.
  /// @param row_upper  m upper bounds of A x, each finite or +∞, row_lower ≤ row_upper.
  /// @param col_lower  n lower bounds of x, each finite or −∞.
  /// @param col_upper  n upper bounds of x, each finite or +∞, col_lower ≤ col_upper.
  /// @throws InvalidArgument naming the argument (and the index) on wrong sizes, NaN, a non-finite
  ///         entry of A, a lower bound of +∞, an upper bound of −∞, or lower > upper.
  LinearProgram(const Eigen::Ref<const Eigen::MatrixXd>& A,
                const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                const Eigen::Ref<const Eigen::VectorXd>& col_lower,
                const Eigen::Ref<const Eigen::VectorXd>& col_upper);

  /// { x | A_eq x = b_eq, G x ≤ h, col_lower ≤ x ≤ col_upper }: the rows of A_eq first, then those
  /// of G. A_eq (or G) may have zero rows. h may hold +∞ (an inactive row).
  /// @throws InvalidArgument naming the argument, as the constructor.
  [[nodiscard]] static LinearProgram from_equalities_and_inequalities(
      const Eigen::Ref<const Eigen::MatrixXd>& A_eq, const Eigen::Ref<const Eigen::VectorXd>& b_eq,
      const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& h,
      const Eigen::Ref<const Eigen::VectorXd>& col_lower,
      const Eigen::Ref<const Eigen::VectorXd>& col_upper);

  [[nodiscard]] Eigen::Index num_variables() const { return A_.cols(); }
  [[nodiscard]] Eigen::Index num_rows() const { return A_.rows(); }
  [[nodiscard]] const Eigen::MatrixXd& A() const { return A_; }
  [[nodiscard]] const Eigen::VectorXd& row_lower() const { return row_lower_; }
  [[nodiscard]] const Eigen::VectorXd& row_upper() const { return row_upper_; }
  [[nodiscard]] const Eigen::VectorXd& col_lower() const { return col_lower_; }
  [[nodiscard]] const Eigen::VectorXd& col_upper() const { return col_upper_; }

  /// The largest violation of any bound by x, relative to the data: for every row and column,
  /// max(lower − v, v − upper, 0) / (1 + |bound|), where v is (A x)(i) or x(j).
  /// @throws InvalidArgument if x has not n entries.
  [[nodiscard]] double max_relative_violation(const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd row_lower_, row_upper_, col_lower_, col_upper_;
};

/// Options of every LP solver; the tolerances apply to the solver's internally scaled problem
/// (columns scaled by their bound magnitude, rows by their largest entry, the objective by its
/// largest entry), so they are relative to the data.
struct LpOptions {
  int max_iterations = 100000;      ///< simplex pivots per solve; beyond: LpStatus::iteration_limit
  double primal_tolerance = 1e-9;   ///< allowed (scaled) bound violation
  double dual_tolerance = 1e-9;     ///< allowed (scaled) wrong-sign reduced cost
  int refactorization_interval = 50;  ///< BoundedSimplex: pivots between fresh LU factorisations
};

/// How a solve ended. Reported in LpResult, never printed.
enum class LpStatus : std::uint8_t {
  optimal,            ///< x is optimal within the tolerances
  infeasible,         ///< the feasible set is empty
  unbounded,          ///< the feasible set is not empty and the objective is unbounded on it
  iteration_limit,    ///< LpOptions::max_iterations pivots were made without reaching an optimum
  numerical_failure,  ///< the solver could not continue (singular basis, lost feasibility)
};

/// "optimal", "infeasible", "unbounded", "iteration_limit", "numerical_failure".
[[nodiscard]] std::string to_string(LpStatus status);

/// Status of one variable x(j), or of one row activity (A x)(i), in a simplex basis.
enum class VariableStatus : std::uint8_t {
  basic,     ///< in the basis
  at_lower,  ///< nonbasic at its lower bound (also used for fixed variables and equality rows)
  at_upper,  ///< nonbasic at its upper bound
  at_zero,   ///< nonbasic free variable (both bounds infinite), held at 0
};

/// A simplex basis: one status per variable and per row; exactly num_rows() entries are basic.
/// Any basis returned by any solver for a LinearProgram may be passed back as a warm start for any
/// objective to any LpSolver (ClpSolver, BoundedSimplex) built on the same feasible set.
struct LpBasis {
  std::vector<VariableStatus> columns;  ///< n statuses of x
  std::vector<VariableStatus> rows;     ///< m statuses of A x
  [[nodiscard]] bool empty() const { return columns.empty() && rows.empty(); }
};

/// The outcome of one solve of max cᵀx or min cᵀx over a LinearProgram.
struct LpResult {
  LpStatus status = LpStatus::numerical_failure;
  Eigen::VectorXd x;   ///< n entries: the optimum when optimal; the last iterate otherwise
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< cᵀx; ±∞ when unbounded
  int iterations = 0;  ///< simplex pivots of this solve (phase 1 included)
  std::string message;  ///< what happened, in words (the solver's own words when it failed)
  LpBasis basis;        ///< the final basis (empty if the solver has none), for warm starts
  [[nodiscard]] bool optimal() const { return status == LpStatus::optimal; }
};

}  // namespace capkit
