#pragma once
/// @file
/// Many linear programmes over one feasible set, solved by COIN-OR CLP with warm starts.
///
///   maximize / minimize cᵀx  over  P = { x ∈ ℝⁿ | row_lower ≤ A x ≤ row_upper,
///                                              col_lower ≤ x ≤ col_upper }
///
/// An LpSolver (lp_solver.hpp), the general one of capkit; for small dense LPs solved thousands
/// of times BoundedSimplex (bounded_simplex.hpp) is faster. Built once for P; each solve changes
/// only the objective (and, for that solve, the row bounds if given) and starts CLP's primal
/// simplex from `warm_start` if given, else from the last basis this instance reached (the very
/// first solve runs CLP's dual simplex), so a sequence of nearby objectives costs few pivots and
/// a result can depend on the order of calls where the optimum is not unique (the objective value
/// does not). CLP prints nothing: its log level is 0 and its messages are captured into
/// LpResult::message on failure.
///
/// Not thread-safe per instance (each solve updates the instance's CLP model): use one ClpSolver
/// per thread. Instances share no state. Move-only.

#include <memory>

#include "capkit/capacity/lp/lp_solver.hpp"

namespace capkit {

class ClpSolver final : public LpSolver {
 public:
  /// Loads `program` into CLP. Options are checked (max_iterations ≥ 1, tolerances > 0).
  /// @throws InvalidArgument naming the option.
  explicit ClpSolver(LinearProgram program, LpOptions options = {});
  ~ClpSolver() override;
  ClpSolver(ClpSolver&&) noexcept;
  ClpSolver& operator=(ClpSolver&&) noexcept;
  ClpSolver(const ClpSolver&) = delete;
  ClpSolver& operator=(const ClpSolver&) = delete;

 private:
  void solve(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c, const RowBounds* rows,
             const LpBasis* warm_start, LpResult& result) override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace capkit
