#pragma once
/// @file
/// The interface of capkit's LP solvers: many linear programmes over one feasible set,
///
///   maximize / minimize cᵀx  over  P = { x ∈ ℝⁿ | row_lower ≤ A x ≤ row_upper,
///                                              col_lower ≤ x ≤ col_upper }
///
/// (P a LinearProgram, linear_program.hpp), each solve from a warm start if one is given, and
/// optionally with P's row bounds replaced for that solve only. Two solvers implement it:
/// ClpSolver (clp_solver.hpp: COIN-OR CLP, the general one) and BoundedSimplex
/// (bounded_simplex.hpp: dense, for small LPs solved thousands of times). Code that solves LPs
/// takes an LpSolver& and runs on either; the two differ only in where a solve without a warm
/// start begins (see each solver) and in speed. Each solve costs one virtual call and, with the
/// forms that write into a caller's LpResult, no allocation of the interface's own.
///
/// Not thread-safe per instance (a solve updates the instance's model or workspace): one instance
/// per thread. Instances share no state.

#include <Eigen/Core>
#include <cstdint>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit {

class LpSolver {
 public:
  virtual ~LpSolver();

  /// max cᵀx over P, from `warm_start` if given (any basis a capkit LP solver returned for P, or
  /// for P with other row bounds), else from the solver's own start (see each solver).
  /// Status infeasible if P is empty, unbounded if cᵀx is unbounded on P.
  /// @throws InvalidArgument if c has not n finite entries or warm_start does not fit P.
  [[nodiscard]] LpResult maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);
  /// min cᵀx over P; as maximize().
  [[nodiscard]] LpResult minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);

  /// max cᵀx over P with its row bounds replaced, for this solve only, by row_lower ≤ A x ≤
  /// row_upper (A and the column bounds unchanged): for LPs that differ in their right-hand side,
  /// e.g. the duals of support LPs max uᵀz over one set in many directions u. The new bounds must
  /// be finite exactly where the program's are, so every basis of the program fits them. Status
  /// infeasible if the new set is empty. The instance's own bounds are unchanged afterwards.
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
  /// the same answers as the value-returning forms. With BoundedSimplex a loop of solves that
  /// keeps one LpResult allocates nothing once it is sized.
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

  /// The feasible set P, as given to the constructor.
  [[nodiscard]] const LinearProgram& program() const { return program_; }
  [[nodiscard]] const LpOptions& options() const { return options_; }

 protected:
  /// Checks the options every solver uses (max_iterations ≥ 1, tolerances > 0).
  /// @throws InvalidArgument "<solver>: argument 'options.…' …".
  LpSolver(const char* solver, LinearProgram program, LpOptions options);
  LpSolver(const LpSolver&) = default;
  LpSolver& operator=(const LpSolver&) = default;
  LpSolver(LpSolver&&) noexcept = default;
  LpSolver& operator=(LpSolver&&) noexcept = default;

  enum class Sense : std::uint8_t { maximize, minimize };
  /// Row bounds replacing the program's for one solve.
  struct RowBounds {
    const Eigen::Ref<const Eigen::VectorXd>& lower;
    const Eigen::Ref<const Eigen::VectorXd>& upper;
  };
  /// One solve of every form above: `rows` null for the program's own row bounds. Checks c, rows
  /// and warm_start, and writes every field of `result`.
  virtual void solve(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c,
                     const RowBounds* rows, const LpBasis* warm_start, LpResult& result) = 0;

 private:
  /// solve() into a new LpResult (the value-returning forms).
  LpResult solved(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c, const RowBounds* rows,
                  const LpBasis* warm_start);

  LinearProgram program_;
  LpOptions options_;
};

}  // namespace capkit
