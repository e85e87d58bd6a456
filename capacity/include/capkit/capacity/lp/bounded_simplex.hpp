#pragma once
/// @file
/// A dense bounded-variable primal simplex for small linear programmes solved many times.
///
///   maximize / minimize cᵀx  over  P = { x ∈ ℝⁿ | row_lower ≤ A x ≤ row_upper,
///                                              col_lower ≤ x ≤ col_upper }
///
/// For the LPs capacity algorithms solve by the thousand (ICHM: n ≲ 100 boxed variables, m ≲ 10
/// rows, one objective per facet normal). The rows get slacks s = A x, bounded by the row bounds,
/// so the basis is always m × m and never singular for lack of rows: redundant equality rows keep
/// their fixed slack basic, zero-width boxes are fixed nonbasics. The basis inverse is kept
/// explicitly (product-form updates, fresh LU every LpOptions::refactorization_interval pivots or
/// after a small pivot); before optimality (or infeasibility) is declared, the basic values are
/// recomputed from the nonbasic ones through that inverse and the pricing repeated. Pricing is Dantzig's largest reduced cost; the ratio test is
/// Harris's two-pass test; after a run of degenerate pivots, Bland's rule takes over until a pivot
/// makes progress (anti-cycling). Tolerances apply to the internally scaled problem (see
/// LpOptions), hence are relative to the data.
///
/// Phase 1 (minimising the sum of infeasibilities from the slack basis) runs once, in the
/// constructor; its result is phase_one(). Each solve starts from `warm_start` if given — any
/// basis a capkit LP solver returned for this feasible set, e.g. that of a nearby objective, which
/// is primal feasible and usually a few pivots from the new optimum — else from the phase 1 basis,
/// so a result depends only on (c, warm_start), never on earlier calls. A warm start that is
/// singular is replaced by the phase 1 basis (the message says so). A warm start that is primal
/// infeasible but dual feasible for c (the optimal basis for c of other row bounds) is repaired
/// by the dual simplex (leaving row: the largest bound violation; entering column: Harris's
/// two-pass ratio test on the reduced costs); any other infeasible one, or whatever the dual
/// simplex cannot finish (a degenerate run, numerical doubt), by phase 1.
///
/// Not thread-safe per instance (a solve uses the instance's workspace): copy the solver, one copy
/// per thread. Tested against ClpSolver on 10⁵ random LPs and against vertex enumeration.

#include <Eigen/Core>
#include <memory>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit {

class BoundedSimplex {
 public:
  /// Scales `program`, runs phase 1 (see phase_one()). Options are checked (max_iterations ≥ 1,
  /// tolerances > 0, refactorization_interval ≥ 1).
  /// @throws InvalidArgument naming the option.
  explicit BoundedSimplex(LinearProgram program, LpOptions options = {});
  ~BoundedSimplex();
  BoundedSimplex(const BoundedSimplex& other);
  BoundedSimplex& operator=(const BoundedSimplex& other);
  BoundedSimplex(BoundedSimplex&&) noexcept;
  BoundedSimplex& operator=(BoundedSimplex&&) noexcept;

  /// max cᵀx over P, from `warm_start` if given, else from the phase 1 basis.
  /// Status infeasible if P is empty (as found by phase 1), unbounded if cᵀx is unbounded on P.
  /// @throws InvalidArgument if c has not n finite entries or warm_start does not fit P.
  [[nodiscard]] LpResult maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);
  /// min cᵀx over P; as maximize().
  [[nodiscard]] LpResult minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);

  /// max cᵀx over P with its row bounds replaced, for this solve only, by row_lower ≤ A x ≤
  /// row_upper (A and the column bounds unchanged): for LPs that differ in their right-hand side,
  /// e.g. the duals of support LPs max uᵀz over one set in many directions u. The new bounds must
  /// be finite exactly where the program's are, so every basis of the program fits them. A warm
  /// start infeasible for the new bounds (typically the optimal basis of a nearby right-hand side,
  /// which stays dual feasible) is repaired by the dual simplex, else phase 1, from it; without
  /// one, or when that fails, phase 1 starts from the slack basis. Status infeasible if the new set is empty. The
  /// instance's own bounds (and phase_one()) are unchanged afterwards.
  /// @throws InvalidArgument naming row_lower / row_upper on a wrong size, NaN, a changed pattern of
  ///         infinite entries or row_lower > row_upper, and as maximize() otherwise.
  [[nodiscard]] LpResult maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                                  const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                                  const LpBasis* warm_start = nullptr);
  /// min cᵀx with replaced row bounds; as the maximize() above.
  [[nodiscard]] LpResult minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                                  const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                                  const LpBasis* warm_start = nullptr);

  /// The four solves above, writing into `result` and reusing its storage (x, basis, message):
  /// a loop of solves that keeps one LpResult allocates nothing once it is sized. The same
  /// answers, bit for bit, as the value-returning forms.
  void maximize(const Eigen::Ref<const Eigen::VectorXd>& c, const LpBasis* warm_start,
                LpResult& result);
  void minimize(const Eigen::Ref<const Eigen::VectorXd>& c, const LpBasis* warm_start,
                LpResult& result);
  void maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                const Eigen::Ref<const Eigen::VectorXd>& row_upper, const LpBasis* warm_start,
                LpResult& result);
  void minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                const Eigen::Ref<const Eigen::VectorXd>& row_upper, const LpBasis* warm_start,
                LpResult& result);

  /// Phase 1's outcome: status optimal when a feasible point was found (x, basis: that point and
  /// its basis; objective 0), infeasible when P is empty, iteration_limit or numerical_failure.
  [[nodiscard]] const LpResult& phase_one() const;
  /// phase_one().status == LpStatus::optimal.
  [[nodiscard]] bool feasible() const;

  [[nodiscard]] const LinearProgram& program() const;
  [[nodiscard]] const LpOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace capkit
